"""Side by side with FIGAROH: an all-rigid UR5, one log, the same base parameters.

FIGAROH (PyPI ``figaroh``) identifies rigid arms: Pinocchio's joint-torque regressor with
viscous and Coulomb friction and an actuator inertia per joint, base parameters by a double
QR decomposition, least squares. Here both tools read one log of the UR5 from its URDF, every
joint rigid, motors in the base (``motor.link: 0``: FIGAROH's actuator inertia ``I_a qdd_j``
is such a rotor, ``I_a = k_r^2 I_m``, without the spin's coupling to the carrying link). The
plant is Pinocchio's inverse dynamics with the armature and friction added, so neither
tool wrote it. FIGAROH gets the log's motion as mixedctl filters it, its regressor
through the same parallel filter, rows and weights, and solves with its own QR.

The one modelling difference: FIGAROH's Coulomb column is ``sign(v)``, mixedctl's the
smoothed ``v / sqrt(v^2 + v_s^2)`` (``COULOMB_SPEED``). With that column alone made
mixedctl's, every base parameter agrees to 1e-6; as FIGAROH ships, the difference stays
far within the estimates' own deviations.
"""

from __future__ import annotations

import importlib.util
import types
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
import pytest

from mixedctl.identify.jets import Motion, motion_from_log
from mixedctl.identify.least_squares import Estimate, decimation, filtered_system, solve_system
from mixedctl.model.base_parameters import BaseParameters, base_parameters
from mixedctl.model.description import COULOMB_SPEED, RobotDescription
from mixedctl.model.loader import load_description
from mixedctl.model.regressor import Regressor, build_regressor, nominal_parameters
from mixedctl.sampled.log import LoopLog

ROOT = Path(__file__).resolve().parents[1]
URDF = ROOT / "robots" / "urdf" / "ur5_robot.urdf"
JOINTS = ("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
          "wrist_2_joint", "wrist_3_joint")  # fmt: skip
GEAR = 100.0
ROTOR = (6e-5, 6e-5, 4e-5, 1.5e-5, 1.2e-5, 1e-5)  # [kg m^2], as robots/ur5_mixed.yaml's
VISCOUS = np.array([0.3, 0.4, 0.3, 0.1, 0.1, 0.1])  # [N m s/rad]
COULOMB = np.array([0.2, 0.3, 0.2, 0.05, 0.05, 0.05])  # [N m]
PINOCCHIO = ("m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz")  # its order
OURS = dict(
    zip(PINOCCHIO, ("m", "hx", "hy", "hz", "ixx", "ixy", "iyy", "ixz", "iyz", "izz"), strict=True)
)


def _figaroh(name: str) -> Any:
    """One of FIGAROH's tool modules, loaded from its file.

    ``figaroh.tools``' package import pulls in its visualization (meshcat, a ZeroMQ event
    loop); the regressor and QR modules need only NumPy, SciPy and Pinocchio.
    """
    spec = importlib.util.find_spec("figaroh")
    assert spec is not None and spec.origin is not None, "figaroh is a dev dependency"
    path = Path(spec.origin).parent / "tools" / f"{name}.py"
    module_spec = importlib.util.spec_from_file_location(f"figaroh_tools_{name}", path)
    assert module_spec is not None and module_spec.loader is not None
    module = importlib.util.module_from_spec(module_spec)
    module_spec.loader.exec_module(module)
    return module


def _description(folder: Path, *, in_base: bool = True) -> RobotDescription:
    """The UR5 from its URDF, every joint rigid, each rotor in the base (or, not
    ``in_base``, on the previous link: the sidecar's default)."""
    where = ", link: 0, axis: [0, 0, 1]" if in_base else ""
    lines = [f"name: ur5_rigid\nurdf: {URDF}\nbase: base_link\ntip: wrist_3_link",
             "gravity: [0, 0, -9.81]\nactuators:"]  # fmt: skip
    for name, rotor in zip(JOINTS, ROTOR, strict=True):
        motor = f"rotor_inertia: {rotor}, gear_ratio: {GEAR}{where}"
        lines.append(f"  {name}: {{motor: {{{motor}}}}}")
    lines.append("controller: {poles: -15}")
    lines.append("trajectory: {start: [0, 0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 0], duration: 1}")
    path = folder / "ur5_rigid.yaml"
    path.write_text("\n".join(lines) + "\n")
    return load_description(path)


def _plant() -> pin.Model:
    """Pinocchio's UR5 with the rotors as armature ``k_r^2 I_m``."""
    model = pin.buildModelFromUrdf(str(URDF))
    assert tuple(model.names[1:]) == JOINTS
    model.armature = np.array(ROTOR) * GEAR**2
    return model


def _log(model: pin.Model, *, seconds: float, rate: float, seed: int) -> LoopLog:
    """A log of the plant along sums of sines: 20-bit encoders, 0.02 N m torque noise.

    Each row's torque is the one held over its period, the inverse dynamics at the period's
    middle (as a zero-order hold applies it).
    """
    rng = np.random.default_rng(seed)
    start = np.array([0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0])
    freq = 2 * np.pi * rng.uniform(0.05, 0.3, (6, 4))
    amp, phase = rng.uniform(0.1, 0.35, (6, 4)), rng.uniform(0, 2 * np.pi, (6, 4))

    def jets(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        arg = freq * t[:, None, None] + phase
        return (start + (amp * np.sin(arg)).sum(-1), (amp * freq * np.cos(arg)).sum(-1),
                (-amp * freq**2 * np.sin(arg)).sum(-1))  # fmt: skip

    t = np.arange(round(seconds * rate)) / rate
    q, _, _ = jets(t)
    qm, vm, am = jets(t + 0.5 / rate)
    data = model.createData()
    tau = np.array([pin.rnea(model, data, qm[k], vm[k], am[k]) for k in range(t.size)])
    tau += VISCOUS * vm + COULOMB * np.sign(vm) + rng.normal(0.0, 0.02, tau.shape)
    step = 2 * np.pi / 2**20
    read = np.round(q / step) * step
    columns = ("t", *(f"q_{j}" for j in JOINTS), *(f"theta_{j}" for j in JOINTS),
               *(f"tau_{j}" for j in JOINTS))  # fmt: skip
    return LoopLog(columns=columns, values=np.column_stack([t, read, read, tau]))


def _names() -> list[str]:
    """FIGAROH's parameter names: Pinocchio's ten per body, then fv, fs, Ia per joint."""
    n = len(JOINTS)
    return [f"{p}{j + 1}" for j in range(n) for p in PINOCCHIO] + [
        f"{block}{j + 1}" for block in ("fv", "fs", "Ia") for j in range(n)
    ]


def _ours_to_figaroh(regressor: Regressor) -> np.ndarray:
    """``L``: FIGAROH's standard parameters of a mixedctl ``pi`` (``theta = L pi``)."""
    names = _names()
    out = np.zeros((len(names), len(regressor.names)))
    for j, joint in enumerate(JOINTS, start=1):
        for p in PINOCCHIO:
            out[names.index(f"{p}{j}"), regressor.names.index(f"{joint}.{OURS[p]}")] = 1.0
        out[names.index(f"fv{j}"), regressor.names.index(f"{joint}.viscous")] = 1.0
        out[names.index(f"fs{j}"), regressor.names.index(f"{joint}.coulomb")] = 1.0
        out[names.index(f"Ia{j}"), regressor.names.index(f"{joint}.rotor_inertia")] = GEAR**2
    return out


@pytest.fixture(scope="module")
def side_by_side(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """Both tools on one log: mixedctl's estimate and what FIGAROH needs."""
    desc = _description(tmp_path_factory.mktemp("figaroh"))
    model = _plant()
    log = _log(model, seconds=30.0, rate=1000.0, seed=1)
    regressor = build_regressor(desc)
    base = base_parameters(desc, regressor)
    motion = motion_from_log(log, desc, source="ur5 log")
    y_b, rhs, kept = filtered_system(regressor, base, motion)
    names = [base.describe(k) for k in range(base.rank)]
    estimate = solve_system(y_b, rhs, kept, names=names, source="ur5 log")
    truth = nominal_parameters(desc)
    for j, joint in enumerate(JOINTS):
        truth[regressor.names.index(f"{joint}.viscous")] = VISCOUS[j]
        truth[regressor.names.index(f"{joint}.coulomb")] = COULOMB[j]
    return {"desc": desc, "model": model, "regressor": regressor, "base": base,
            "motion": motion, "y_b": y_b, "rhs": rhs, "kept": kept, "estimate": estimate,
            "truth": truth}  # fmt: skip


def _figaroh_regressor(model: pin.Model, motion: Motion, *, smoothed: bool) -> np.ndarray:
    """FIGAROH's regressor at the motion's samples, (K, N, P), its Coulomb column optionally
    mixedctl's smoothed sign."""
    regressor = _figaroh("regressor")
    robot = types.SimpleNamespace(model=model, data=model.createData())
    config = {"has_friction": True, "has_actuator_inertia": True,
              "act_idxv": list(range(len(JOINTS)))}  # fmt: skip
    w = regressor.build_regressor_basic(robot, motion.z, motion.zd, motion.zdd, config)
    count, n = motion.z.shape[0], len(JOINTS)
    w = w.reshape(n, count, -1).transpose(1, 0, 2)  # FIGAROH stacks joint by joint
    if smoothed:
        v = motion.zd
        for j in range(n):
            w[:, j, 11 * n + j] = v[:, j] / np.sqrt(v[:, j] ** 2 + COULOMB_SPEED**2)
    return w


def _figaroh_solve(data: dict[str, Any], *, smoothed: bool) -> tuple[np.ndarray, np.ndarray]:
    """FIGAROH's base parameters on mixedctl's filtered rows and weights, and ``M L``.

    ``M`` is FIGAROH's map from its standard parameters to its base ones.
    """
    motion, kept, estimate = data["motion"], data["kept"], data["estimate"]
    w = _figaroh_regressor(data["model"], motion, smoothed=smoothed)
    w = motion.parallel(w)[:: decimation(motion)]
    weights = (kept * estimate.weights[None, :])[:, :, None]
    a = (w * weights).transpose(1, 0, 2).reshape(-1, w.shape[2])
    b = (data["rhs"] * weights[:, :, 0]).T.reshape(-1)
    regressor, qr = _figaroh("regressor"), _figaroh("qrdecomposition")
    names = _names()
    eliminated, remaining = regressor.get_index_eliminate(a, dict.fromkeys(names, 0.0))
    decomposer = qr.QRDecomposer()
    _, _, _, phi = decomposer.double_decomposition(
        b, regressor.build_regressor_reduced(a, eliminated), remaining
    )
    ours = _ours_to_figaroh(data["regressor"])[[names.index(p) for p in remaining]]
    return np.asarray(phi), decomposer.get_M() @ ours


def _consistent(base: BaseParameters, estimate: Estimate, nominal: np.ndarray) -> np.ndarray:
    """A ``pi`` whose base parameters are the estimate's (the dependent ones nominal)."""
    pi = nominal.copy()
    pi[base.independent] = estimate.value - base.beta @ nominal[base.dependent]
    return pi


def _deviations(ml: np.ndarray, base: BaseParameters, estimate: Estimate) -> np.ndarray:
    """The standard deviations of mixedctl's estimate in FIGAROH's base parameters."""
    t = ml[:, base.independent]  # a consistent pi's dependent part is fixed
    out: np.ndarray = np.sqrt(np.diag(t @ estimate.covariance @ t.T))
    return out


def test_mixedctl_identifies_the_pinocchio_plant(side_by_side: dict[str, Any]) -> None:
    """The plant neither tool wrote: mixedctl's estimate within its deviations."""
    base, estimate = side_by_side["base"], side_by_side["estimate"]
    errors = (estimate.value - base.of(side_by_side["truth"])) / estimate.std
    assert base.rank == 52
    assert np.abs(errors).max() < 4.0 and np.sqrt(np.mean(errors**2)) < 1.5


def test_the_regressors_agree_but_for_the_coulomb_column(side_by_side: dict[str, Any]) -> None:
    """Pinocchio's regressor (FIGAROH's) and mixedctl's Lagrangian one, filtered alike."""
    data = side_by_side
    base, y_b = data["base"], data["y_b"]
    w = _figaroh_regressor(data["model"], data["motion"], smoothed=False)
    w = data["motion"].parallel(w)[:: decimation(data["motion"])]
    theirs = w @ _ours_to_figaroh(data["regressor"])[:, base.independent]
    scale = np.abs(y_b).max(axis=(0, 1))
    gap = (np.abs(theirs - y_b) * data["kept"][:, :, None]).max(axis=(0, 1)) / scale
    coulomb = np.array(["coulomb" in data["regressor"].names[i] for i in base.independent])
    assert gap[~coulomb].max() < 1e-9
    # sign(v) against v / sqrt(v^2 + v_s^2): 1.25e-3 at the slowest kept speed, 20 v_s
    assert 1e-4 < gap[coulomb].max() < 5e-3


def test_figaroh_finds_the_same_base_parameters(side_by_side: dict[str, Any]) -> None:
    """Its Coulomb column made mixedctl's, FIGAROH's base parameters are mixedctl's to 1e-6.

    Compared in FIGAROH's base: ``M L pi`` of a ``pi`` consistent with mixedctl's estimate,
    which is the same whatever ``pi``'s unidentifiable part (checked: ``M L`` vanishes on
    mixedctl's null directions).
    """
    data = side_by_side
    base, estimate = data["base"], data["estimate"]
    phi, ml = _figaroh_solve(data, smoothed=True)
    assert phi.size == base.rank
    null = np.zeros((len(base.names), base.dependent.size))
    null[base.independent] = -base.beta
    null[base.dependent, np.arange(base.dependent.size)] = 1.0
    leak = np.abs(ml @ null).max(axis=1)
    assert np.all(leak <= 1e-10 * np.abs(ml).max(axis=1))
    ours = ml @ _consistent(base, estimate, nominal_parameters(data["desc"]))
    gap, deviation = np.abs(ours - phi), _deviations(ml, base, estimate)
    seen = np.abs(phi) > 3.0 * deviation  # the others are zero within the log's noise
    assert (gap / np.abs(phi))[seen].max() <= 1e-6
    assert (gap / deviation)[~seen].max() <= 1e-5


def test_as_figaroh_ships_the_difference_is_within_the_deviations(
    side_by_side: dict[str, Any],
) -> None:
    """With its own ``sign(v)``, FIGAROH's estimates differ from mixedctl's by a small part
    of their standard deviations (mapped into FIGAROH's base)."""
    data = side_by_side
    base, estimate = data["base"], data["estimate"]
    phi, ml = _figaroh_solve(data, smoothed=False)
    t_std = _deviations(ml, base, estimate)
    ours = ml @ _consistent(base, estimate, nominal_parameters(data["desc"]))
    assert np.abs(ours - phi).max() > 0.0
    assert np.all(np.abs(ours - phi) < 0.25 * t_std)


def test_a_rotor_on_the_previous_link_is_in_figaroh_span(tmp_path: Path) -> None:
    """The spin's coupling to the carrying link, for a rigid joint, is no new column.

    A rotor on link ``j-1`` spinning about joint ``j``'s axis ``a`` turns at ``r = s + k_r
    qd_j`` with ``s = a . omega_{j-1}``, and ``r^2 = k_r (s + qd_j)^2 - (k_r - 1) s^2 + k_r
    (k_r - 1) qd_j^2``: inertias of links ``j`` and ``j-1`` about ``a`` and an armature, all
    columns of FIGAROH's regressor. So the UR5's own rotors are identified by it too (as
    base combinations); only an elastic joint's motor needs mixedctl's.
    """
    desc = _description(tmp_path, in_base=False)
    assert all(j.motor.link == i for i, j in enumerate(desc.joints))
    regressor, pi = build_regressor(desc), nominal_parameters(desc)
    model = pin.buildModelFromUrdf(str(URDF))
    data = model.createData()
    rng = np.random.default_rng(0)
    ours, theirs = [], []
    for _ in range(300):
        q, v, a = rng.uniform(-np.pi, np.pi, 6), rng.uniform(-2, 2, 6), rng.uniform(-5, 5, 6)
        ours.append(regressor.evaluate(q, v, a) @ pi)
        w = pin.computeJointTorqueRegressor(model, data, q, v, a)
        theirs.append(np.hstack([w, np.diag(v), np.diag(np.sign(v)), np.diag(a)]))
    tau, w = np.concatenate(ours), np.vstack(theirs)
    fit, *_ = np.linalg.lstsq(w, tau, rcond=None)
    assert np.linalg.norm(tau - w @ fit) <= 1e-10 * np.linalg.norm(tau)
