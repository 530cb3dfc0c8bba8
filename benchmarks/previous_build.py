"""Side-by-side timing against the code an earlier commit generates (same run, same machine).

The earlier package is taken from git (``git archive``) into a temporary folder and run in a
child process, which generates and compiles each robot there; the earlier libraries are then
called through ctypes directly (they predate the identity checks of today's runtime, which
would rightly refuse them) and timed interleaved with today's, so that machine noise hits both.
"""

from __future__ import annotations

import ctypes
import io
import json
import statistics
import subprocess
import sys
import tarfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from mixedctl.control.prepare import initial_q, prepare
from mixedctl.control.trajectory import Reference, smoothstep_coefficients
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.simulate import at_rest_state

# the child must import the archived package, not the editable install of the work tree
_CHILD = """
import sys
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in repr(f)]
sys.path.insert(0, {src!r})
import mixedctl
assert mixedctl.__file__.startswith({src!r}), mixedctl.__file__
from pathlib import Path
from mixedctl.control.prepare import prepare
from mixedctl.sim.rollout import compiled_robot
for yaml in {robots!r}:
    compiled_robot(prepare(yaml), out_root=Path({out!r}), stem=Path(yaml).stem)
"""


# description keys an earlier commit does not know, and the value that reproduces its model
_NEWER_KEYS = {"rotor_transverse_inertia": 0.0}  # issue 28 (default 0: the earlier model)


def legacy_copies(robots: list[Path], work: Path) -> list[Path]:
    """Copies of ``robots`` without the keys earlier commits refuse, for both sides.

    Both builds of a side-by-side run read the copy, so they model the same arm (the earlier
    model: no rotor transverse inertia; on the planar 2R it has no effect at all). Same
    stems.
    """
    folder = work / "legacy"
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for path in robots:
        data = yaml.safe_load(path.read_text())
        for joint in data.get("joints", []):
            for key in _NEWER_KEYS:
                joint.get("motor", {}).pop(key, None)
        copy = folder / path.name
        copy.write_text(yaml.safe_dump(data))
        out.append(copy)
    return out


def build_at_commit(root: Path, commit: str, robots: list[Path], work: Path) -> Path:
    """Generate and compile ``robots`` with the package as it was at ``commit``.

    Returns:
        The output root (``<out>/<stem>/`` per robot).
    """
    src = work / f"src-{commit}"
    out = work / f"gen-{commit}"
    if not (src / "mixedctl").exists():
        archive = subprocess.run(
            ["git", "-C", str(root), "archive", "--format=tar", commit, "mixedctl"],
            capture_output=True,
            check=True,
        ).stdout
        with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
            tar.extractall(src, filter="data")
    code = _CHILD.format(src=str(src), robots=[str(r) for r in robots], out=str(out))
    subprocess.run([sys.executable, "-c", code], check=True)
    return out


class _EarlierLibrary:
    """``<name>_rollout_ws`` of an earlier build, same C signature as today's."""

    def __init__(self, directory: Path) -> None:
        manifest = json.loads((directory / "manifest.json").read_text())
        self.dims = manifest["dimensions"]
        self.work = manifest["rollout_work"]
        self._lib = ctypes.CDLL(str((directory / manifest["library"]).resolve()))
        p = ctypes.POINTER(ctypes.c_double)
        fn = getattr(self._lib, f"{manifest['robot']}_rollout_ws")
        fn.argtypes = [
            p,
            p,
            p,
            p,
            ctypes.c_double,
            ctypes.c_double,
            ctypes.c_int,
            p,
            p,
            p,
            ctypes.POINTER(ctypes.c_int),
            ctypes.POINTER(ctypes.c_longlong),
            p,
        ]
        fn.restype = ctypes.c_int
        self._fn = fn

    def rollout(
        self,
        x0: np.ndarray,
        *,
        coeffs: np.ndarray,
        window: np.ndarray,
        gains: np.ndarray,
        t0: float,
        h: float,
        n_steps: int,
    ) -> Any:
        p = ctypes.POINTER(ctypes.c_double)
        x_out = np.empty((n_steps + 1, self.dims["NS"]))
        tau = np.empty((n_steps + 1, self.dims["N"]))
        iw = np.zeros(self.work["sz_iw"] + 1, dtype=np.int64)
        w = np.zeros(self.work["rollout_sz_w"])
        fault = (ctypes.c_int * 2)()
        c_f, g_f = np.asfortranarray(coeffs), np.asfortranarray(gains)
        self._fn(
            x0.ctypes.data_as(p),
            c_f.ctypes.data_as(p),
            window.ctypes.data_as(p),
            g_f.ctypes.data_as(p),
            t0,
            h,
            n_steps,
            None,
            x_out.ctypes.data_as(p),
            tau.ctypes.data_as(p),
            fault,
            iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
            w.ctypes.data_as(p),
        )

        class _Out:
            X = x_out

        return _Out


def _monomial_reference(reference: Reference, n_coef: int) -> tuple[np.ndarray, np.ndarray]:
    """The earlier rollouts' reference: ``q_d,i(t) = sum_k a[i, k] t^k`` on ``[0, T]``.

    One rest-to-rest piece; the monomial basis is fine at the shipped robots' orders.
    """
    coeffs = smoothstep_coefficients(reference.order)
    delta = reference.goal - reference.start
    a = np.zeros((reference.start.size, n_coef))
    for k, c in enumerate(coeffs):
        a[:, k] = delta * (c / reference.duration**k)
    a[:, 0] += reference.start
    return a, np.array([0.0, reference.duration])


def compare_rollouts(
    root: Path, commit: str, work: Path, *, horizons: dict[str, float], repeats: int = 11
) -> dict[str, Any]:
    """Rollout wall time today vs at ``commit`` for each robot (stem -> simulated seconds).

    Each entry: medians and ranges of both, the ratio today / then, and the largest
    difference between the two trajectories (the builds round differently).
    """
    robots = legacy_copies([root / "robots" / f"{stem}.yaml" for stem in horizons], work)
    old_root = build_at_commit(root, commit, robots, work)
    out: dict[str, Any] = {"commit": commit}
    for yaml in robots:
        prep = prepare(yaml)
        new, _ = compiled_robot(prep, out_root=work, stem=yaml.stem)
        old = _EarlierLibrary(old_root / yaml.stem)
        x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
        big_x0 = np.concatenate([x0, xi0])
        h = 1e-4
        n_steps = round(horizons[yaml.stem] / h)
        walls: dict[str, list[float]] = {"today": [], "previous": []}
        final: dict[str, np.ndarray] = {}
        for _ in range(repeats + 1):  # the first round warms up and is dropped
            table = prep.reference.table(new.dims["L"])
            coeffs, window = _monomial_reference(prep.reference, old.dims["NCOEF"])
            start = time.perf_counter()
            run = new.rollout(big_x0, table=table, gains=prep.gains, t0=0.0, h=h,
                              n_steps=n_steps)  # fmt: skip
            walls["today"].append(time.perf_counter() - start)
            final["today"] = run.X
            start = time.perf_counter()
            run = old.rollout(big_x0, coeffs=coeffs, window=window, gains=prep.gains, t0=0.0,
                              h=h, n_steps=n_steps)  # fmt: skip
            walls["previous"].append(time.perf_counter() - start)
            final["previous"] = run.X
        stats = {k: {"median": statistics.median(v[1:]), "min": min(v[1:]), "max": max(v[1:])}
                 for k, v in walls.items()}  # fmt: skip
        out[yaml.stem] = {
            "steps": n_steps,
            "wall_s": stats,
            "ratio_today_to_previous": stats["today"]["median"] / stats["previous"]["median"],
            "max_abs_state_difference": float(np.abs(final["today"] - final["previous"]).max()),
        }
    return out
