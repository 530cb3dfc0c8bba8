"""The sampled loop's settings, written once: the record, its packed layout and its C view.

The compiled loops take their settings as one array of doubles ``sc``; :class:`Layout`
packs a :class:`LoopSettings` into it, reads it back, and emits the offsets as named C
macros (``<P>_SC_T``, ``<P>_SC_RES_Q``, ...), so the C, the Python mirror and the manifest
read names, never positions. :class:`Fault` holds every loop's fault codes and messages.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "HEAD",
    "Fault",
    "Layout",
    "LinkSource",
    "LoopSettings",
    "fault_defines",
    "link_defines",
]

FloatArray = NDArray[np.float64]


class LinkSource(enum.IntEnum):
    """Where an elastic joint's link position comes from."""

    ENCODER = 0  # its link encoder
    TORQUE = 1  # theta - tau_J / K from its joint torque sensor
    MOTOR = 2  # the motor position itself


class Fault(enum.IntEnum):
    """Fault codes of the rollout and of the sampled loops (``fault[0]`` or the return)."""

    NONE = 0
    NONFINITE = 1  # a non-finite state; fault[1]: its index
    BOUND = 2  # |X| beyond the caller's bounds (rollout)
    REFERENCE = 3  # n_pieces < 1 or degree < L
    SINGULAR = 4  # rho_k below the singular ratio (rollout)
    SETTINGS = 5  # a loop setting out of range (kind, n_sub, T, link source)
    RANGE = 6  # a coordinate beyond the lane sine's exact range (batched loop)

    @property
    def message(self) -> str:
        """What the fault means, for an error message."""
        return _MESSAGES[self]

    @classmethod
    def describe(cls, code: int) -> str:
        """The message of ``code``, or the bare code for one no loop emits."""
        try:
            return cls(code).message
        except ValueError:
            return f"fault {code}"


_MESSAGES = {
    Fault.NONE: "no fault",
    Fault.NONFINITE: "non-finite plant state",
    Fault.BOUND: "bound exceeded",
    Fault.REFERENCE: "unusable reference table",
    Fault.SINGULAR: "decoupling matrix near singular",
    Fault.SETTINGS: "bad loop settings",
    Fault.RANGE: "a coordinate beyond 1e5 (the lane sine's range)",
}


def link_defines(prefix: str) -> str:
    """``#define <P>_LINK_<SOURCE> <code>`` for every link position source."""
    p = prefix.upper()
    return "".join(f"#define {p}_LINK_{s.name} {int(s)}\n" for s in LinkSource)


def fault_defines(prefix: str) -> str:
    """``#define <P>_FAULT_<NAME> <code>`` for every fault code."""
    p = prefix.upper()
    return "".join(f"#define {p}_FAULT_{f.name} {int(f)} /* {f.message} */\n" for f in Fault)


@dataclass(frozen=True)
class LoopSettings:
    """Everything the sampled loop reads besides states, gains and the reference.

    Attributes:
        T: controller period [s].
        n_sub: RK4 steps of the plant per period.
        exact: the compensator's exact polynomial update (else Euler).
        delay: one sample of delay between measurement and torque.
        alpha: the velocity filter's constant (0: measured velocities).
        sd_q, sd_theta, sd_qd, sd_thetad: noise standard deviations of link and motor
            positions [rad or m] and velocities [rad/s or m/s].
        midpoint: hold the torque of the middle of the period (controllers with a
            predictor).
        link_src: :class:`LinkSource` of the elastic joints' link positions.
        tau_res, tau_sd, tau_alpha: the torque sensors' resolution and noise [N m or N]
            and their low-pass constant (0: unfiltered).
        estimator: the Kalman filter gives the controller its state.
        res_q: link position resolutions (N,) [rad or m], 0 exact.
        res_theta: motor position resolutions (NE,).
        tau_limit: torque limits (N,) [N m or N] (1e300: none).
        tau_offset: torque sensor offsets (NE,) [N m or N].
        gain: the estimator's gain ``L`` (NX, N + NE), zeros without an estimator.
        p_est: the estimator model's parameters (NP,), the description's nominal ones.
    """

    T: float
    n_sub: int
    exact: bool
    delay: bool
    alpha: float
    sd_q: float
    sd_theta: float
    sd_qd: float
    sd_thetad: float
    midpoint: bool
    link_src: LinkSource
    tau_res: float
    tau_sd: float
    tau_alpha: float
    estimator: bool
    res_q: FloatArray
    res_theta: FloatArray
    tau_limit: FloatArray
    tau_offset: FloatArray
    gain: FloatArray
    p_est: FloatArray


# the scalar settings, in their packed order (the first entries of ``sc``), then the arrays
HEAD = tuple(f.name for f in fields(LoopSettings) if f.type != "FloatArray")
_ARRAYS = tuple(f.name for f in fields(LoopSettings) if f.type == "FloatArray")


@dataclass(frozen=True)
class Layout:
    """Where each setting lies in ``sc`` for a robot of ``n`` joints, ``ne`` elastic.

    Attributes:
        n: joints. ne: elastic joints. n_par: plant parameters (``NP``).
    """

    n: int
    ne: int
    n_par: int

    @property
    def nx(self) -> int:
        """Plant state size ``2 (N + NE)``."""
        return 2 * (self.n + self.ne)

    def sizes(self) -> dict[str, int]:
        """Every setting's entries in ``sc``, in order."""
        n_pos = self.n + self.ne
        arrays = (self.n, self.ne, self.n, self.ne, self.nx * n_pos, self.n_par)
        return {**dict.fromkeys(HEAD, 1), **dict(zip(_ARRAYS, arrays, strict=True))}

    def offsets(self) -> dict[str, int]:
        """Every setting's first index in ``sc``."""
        out, at = {}, 0
        for name, size in self.sizes().items():
            out[name], at = at, at + size
        return out

    @property
    def size(self) -> int:
        """Entries of ``sc`` (``NSC``)."""
        return sum(self.sizes().values())

    def pack(self, s: LoopSettings) -> FloatArray:
        """``sc`` of ``s``, checked against this layout.

        Raises:
            ValueError: an array of ``s`` with the wrong number of entries.
        """
        sizes = self.sizes()
        parts = [np.array([float(getattr(s, k)) for k in HEAD], dtype=float)]
        for name in _ARRAYS:
            value = np.asarray(getattr(s, name), dtype=float).ravel()
            if value.size != sizes[name]:
                raise ValueError(f"{name}: expected {sizes[name]} entries, got {value.size}")
            parts.append(value)
        return np.concatenate(parts)

    def unpack(self, sc: FloatArray) -> LoopSettings:
        """The settings packed in ``sc`` (views into it for the arrays)."""
        if sc.shape != (self.size,):
            raise ValueError(f"sc: expected {(self.size,)}, got {sc.shape}")
        at, size = self.offsets(), self.sizes()
        head = {k: sc[at[k]] for k in HEAD}
        arrays = {k: sc[at[k] : at[k] + size[k]] for k in _ARRAYS}
        arrays["gain"] = arrays["gain"].reshape(self.nx, self.n + self.ne)
        return LoopSettings(
            T=float(head["T"]),
            n_sub=int(head["n_sub"]),
            exact=bool(head["exact"]),
            delay=bool(head["delay"]),
            alpha=float(head["alpha"]),
            sd_q=float(head["sd_q"]),
            sd_theta=float(head["sd_theta"]),
            sd_qd=float(head["sd_qd"]),
            sd_thetad=float(head["sd_thetad"]),
            midpoint=bool(head["midpoint"]),
            link_src=LinkSource(int(head["link_src"])),
            tau_res=float(head["tau_res"]),
            tau_sd=float(head["tau_sd"]),
            tau_alpha=float(head["tau_alpha"]),
            estimator=bool(head["estimator"]),
            **arrays,
        )

    def readings(self) -> dict[str, int]:
        """Each sensor's first entry in a period's row of readings (``read_out``, the log).

        Link positions ``q`` (N), motor positions ``theta`` (NE), spring torques ``tau_J``
        (NE), joint order within each.
        """
        return {"q": 0, "theta": self.n, "tau_j": self.n + self.ne}

    @property
    def n_read(self) -> int:
        """Entries of a period's row of readings (``NREAD``)."""
        return self.n + 2 * self.ne

    def c_defines(self, prefix: str) -> str:
        """``#define <P>_SC_<SETTING> <offset>`` per setting, ``<P>_NSC``; the readings' too.

        The readings' offsets are ``<P>_READ_<SENSOR>``, their row ``<P>_NREAD``.
        """
        p = prefix.upper()
        lines = [f"#define {p}_SC_{k.upper()} {v}\n" for k, v in self.offsets().items()]
        lines += [f"#define {p}_READ_{k.upper()} {v}\n" for k, v in self.readings().items()]
        return "".join(lines) + f"#define {p}_NSC {self.size}\n#define {p}_NREAD {self.n_read}\n"

    def manifest(self) -> list[str]:
        """The settings' names with their sizes, as the manifest lists them."""
        sizes = {
            "res_q": "[N]",
            "res_theta": "[NE]",
            "tau_limit": "[N]",
            "tau_offset": "[NE]",
            "gain": "[NX][N + NE]",
            "p_est": "[NP]",
        }
        return [*HEAD, *(k + sizes[k] for k in _ARRAYS)]
