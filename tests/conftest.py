"""Fixtures shared by the test suite."""

from __future__ import annotations

import os

import numpy as np
import pytest

# MuJoCo picks its GL back end when first imported (tests import it directly): offscreen EGL
# on a machine without a display, as mixedctl's own import does
if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)
