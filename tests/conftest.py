"""Fixtures shared by the test suite."""

from __future__ import annotations

import os

import numpy as np
import pytest
from helpers import ROBOTS_DIR, Build

from mixedctl.control.prepare import Prepared, prepare
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.runtime import CompiledRobot

# MuJoCo picks its GL back end when first imported (tests import it directly): offscreen EGL
# on a machine without a display, as mixedctl's own import does
if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)


@pytest.fixture(scope="session")
def shipped(tmp_path_factory: pytest.TempPathFactory, worker_id: str) -> Build:
    """``shipped("2r_mixed")``: a shipped robot prepared and built once per test run.

    Every module reads the same build (both xdist workers build into one folder: the second
    finds the library built, under the build's own folder lock), so a module must not change
    the library or its folder; a test that does builds its own.
    """
    base = tmp_path_factory.getbasetemp()
    root = (base if worker_id == "master" else base.parent) / "shipped"  # one per run
    cache: dict[str, tuple[Prepared, CompiledRobot]] = {}

    def get(name: str) -> tuple[Prepared, CompiledRobot]:
        if name not in cache:
            prep = prepare(ROBOTS_DIR / f"{name}.yaml")
            robot, _ = compiled_robot(prep, out_root=root, stem=name)
            cache[name] = (prep, robot)
        return cache[name]

    return get
