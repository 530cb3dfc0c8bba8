"""The identified values written back: the description (or URDF and sidecar) they give is the
model they came from.

At the description's own parameters (``nominal_parameters``), the written files load into the
same links, rotors, springs and friction, and the same mixed inertia matrix, to round-off: on
YAML arms and on URDF ones (whose inertials move into a new URDF, fixed links merged).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.identify.writeback import identified_yaml
from mixedctl.identify.writeback_urdf import identified_urdf
from mixedctl.model.dynamics import build_dynamics
from mixedctl.model.loader import load_description
from mixedctl.model.regressor import nominal_parameters, parameter_names


def _written(robot: str, tmp: Path) -> Path:
    path = ROBOTS_DIR / f"{robot}.yaml"
    desc = load_description(path)
    pi, names = nominal_parameters(desc), parameter_names(desc)
    if desc.kinematics == "urdf":
        sidecar, urdf = identified_urdf(path, desc, pi, names, urdf_name="identified.urdf")
        (tmp / "identified.urdf").write_bytes(urdf)
        (tmp / "identified.yaml").write_bytes(sidecar)
    else:
        (tmp / "identified.yaml").write_bytes(identified_yaml(path, desc, pi, names))
    return tmp / "identified.yaml"


@pytest.mark.parametrize("robot", ["5r_mixed", "ur5_mixed", "panda_mixed"])
def test_the_written_description_is_the_model(
    robot: str, tmp_path: Path, rng: np.random.Generator
) -> None:
    original = load_description(ROBOTS_DIR / f"{robot}.yaml")
    written = load_description(_written(robot, tmp_path))
    for a, b in zip(original.joints, written.joints, strict=True):
        for x, y in [(a.link.mass, b.link.mass), (a.link.com, b.link.com),
                     (a.link.inertia, b.link.inertia),
                     (a.motor.rotor_inertia, b.motor.rotor_inertia),
                     (a.stiffness or 0.0, b.stiffness or 0.0)]:  # fmt: skip
            x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
            assert np.abs(x - y).max() <= 1e-12 * max(1.0, float(np.abs(x).max())), a.name
        fa = (0.0, 0.0) if a.friction is None else (a.friction.viscous, a.friction.coulomb)
        fb = (0.0, 0.0) if b.friction is None else (b.friction.viscous, b.friction.coulomb)
        assert np.allclose(fa, fb, rtol=1e-12, atol=0)
    m_a, m_b = build_dynamics(original).f_M_mixed, build_dynamics(written).f_M_mixed
    q = rng.uniform(-1.0, 1.0, original.n_joints)
    expected = np.asarray(m_a(q))
    assert np.abs(np.asarray(m_b(q)) - expected).max() <= 1e-12 * np.abs(expected).max()
