"""Shared test helpers: project tolerances and robot lists."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from mixedctl.control.prepare import Prepared
from mixedctl.model.description import RobotDescription
from mixedctl.model.dynamics import DynamicsModel, build_dynamics
from mixedctl.model.loader import load_description, parse_description
from mixedctl.sim.runtime import CompiledRobot

ROOT = Path(__file__).resolve().parent.parent
ROBOTS_DIR = ROOT / "robots"
SHIPPED_ALL = sorted(p.name for p in ROBOTS_DIR.glob("*.yaml"))
# the real arms from URDFs take about a minute each to generate and compile: their own tests
# (test_urdf.py) check them against Pinocchio and for exactness; the per-robot code-generation
# and C tests run on the DH and planar robots
SHIPPED_URDF = ["panda_elastic.yaml", "panda_mixed.yaml", "ur5_elastic.yaml", "ur5_mixed.yaml"]
SHIPPED = [name for name in SHIPPED_ALL if name not in SHIPPED_URDF]

# Project tolerances (see DESIGN.md, "Tests, in layers").
TOL = {
    "closed_form": 1e-12,  # model vs hand-derived expressions
    "pinocchio": 1e-9,  # rigid-body part vs Pinocchio
    "codegen": 1e-12,  # compiled C vs CasADi graphs (double)
}


def assert_allclose(
    actual: ArrayLike,
    desired: ArrayLike,
    *,
    kind: str | None = None,
    rtol: float | None = None,
    atol: float = 0.0,
) -> None:
    """``numpy.testing.assert_allclose`` with the project tolerance named by ``kind``."""
    tol = TOL[kind] if kind is not None else (rtol if rtol is not None else 1e-12)
    np.testing.assert_allclose(actual, desired, rtol=tol, atol=atol)


_MODELS: dict[str, DynamicsModel] = {}


def shipped_model(name: str) -> DynamicsModel:
    """Build (once per session) the dynamic model of a shipped robot."""
    if name not in _MODELS:
        _MODELS[name] = build_dynamics(load_description(ROBOTS_DIR / name))
    return _MODELS[name]


def random_state(model: DynamicsModel, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Random ``(q, qd)``: angles in [-pi, pi], prismatic in [-0.2, 0.2] m, speeds in [-2, 2]."""
    scale = np.array([np.pi if j.type == "revolute" else 0.2 for j in model.desc.joints])
    q = rng.uniform(-1, 1, model.n_joints) * scale
    qd = rng.uniform(-2, 2, model.n_joints)
    return q, qd


def planar_data(
    pattern: str, *, rotors: bool = True, seed: int = 0, gravity: tuple[float, ...] = (0, 0, 0)
) -> dict[str, Any]:
    """A random planar arm with the given R/E pattern (rotors on the previous links), as data.

    Masses 1-5 kg, lengths 0.2-0.6 m, rotor inertias 0.01-0.1 kg m^2 with gear ratios 1-3
    (so every upper entry of S is nonzero), stiffnesses 500-2000 N m/rad.
    """
    rng = np.random.default_rng(seed)
    joints = []
    for k, letter in enumerate(pattern):
        joint: dict[str, Any] = {
            "name": f"j{k}",
            "type": "revolute",
            "elastic": letter == "E",
            "length": float(rng.uniform(0.2, 0.6)),
            "link": {
                "mass": float(rng.uniform(1, 5)),
                "com": [float(rng.uniform(0.1, 0.3)), 0.0],
                "inertia": float(rng.uniform(0.01, 0.1)),
            },
            "motor": {
                "rotor_mass": float(rng.uniform(0.1, 0.5)),
                "rotor_inertia": float(rng.uniform(0.01, 0.1)) if rotors or letter == "E" else 0.0,
                "gear_ratio": float(rng.uniform(1, 3)),
            },
        }
        if letter == "E":
            joint["stiffness"] = float(rng.uniform(500, 2000))
        joints.append(joint)
    return {"name": "arm", "kinematics": "planar", "gravity": list(gravity), "joints": joints}


def planar(pattern: str, *, rotors: bool = True, seed: int = 0) -> RobotDescription:
    """:func:`planar_data` parsed into a description."""
    return parse_description(planar_data(pattern, rotors=rotors, seed=seed), "test")


def wrist_data(*, third_elastic: bool = True) -> dict[str, Any]:
    """A DH 4R arm whose wrist rotor spins about an axis not parallel to the earlier joint
    axes, so that ``S`` depends on the configuration (``control/couplings.py``)."""

    def joint(name: str, elastic: bool, **dh: Any) -> dict[str, Any]:
        out: dict[str, Any] = {
            "name": name,
            "type": "revolute",
            "elastic": elastic,
            **dh,
            "link": {"mass": 1, "inertia": [0.01, 0.01, 0.01, 0, 0, 0]},
            "motor": {"rotor_inertia": 0.01},
        }
        if elastic:
            out["stiffness"] = 100
        return out

    return {
        "name": "wrist",
        "kinematics": "dh",
        "joints": [
            joint("a", False, alpha="pi/2", d=0.3),
            joint("b", True, a=0.3),
            joint("c", third_elastic, alpha="pi/2"),
            joint("d", not third_elastic),
        ],
    }


def assert_one_line_error(
    capsys: Any, args: list[str], *, path: Path, message: str, out_dir: Path
) -> None:
    """The command ``args`` fails on ``path`` with exit 2 and one line naming the file and
    ``message``, prints nothing on stdout, and writes nothing into ``out_dir``."""
    from mixedctl.cli import main

    assert main(args) == 2
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert out == "" and len(lines) == 1, lines
    assert str(path) in lines[0] and message in lines[0], lines[0]
    assert not out_dir.exists()  # nothing half-written


# ``shipped(name)`` of conftest.py: a shipped robot prepared and built once per test run
Build = Callable[[str], tuple[Prepared, CompiledRobot]]
