"""Fixtures shared by the test suite."""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from pathlib import Path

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


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--long",
        action="store_true",
        help="run only the tests marked long (make test-long; CI runs it after make test)",
    )


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """``make test`` leaves the ``long`` tests out (verify on every shipped robot, the 7-joint
    all-elastic arm's runs, rounds of concurrent processes: minutes of CPU,
    docs/reliability.md); ``make test-long`` runs them alone, and CI runs both."""
    wanted = bool(config.getoption("--long"))
    keep = [item for item in items if (item.get_closest_marker("long") is not None) == wanted]
    if len(keep) != len(items):
        config.hook.pytest_deselected(items=[item for item in items if item not in keep])
        items[:] = keep


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)


def _run_root(tmp_path_factory: pytest.TempPathFactory, worker_id: str) -> Path:
    """A folder of this test run that every xdist worker shares."""
    base = tmp_path_factory.getbasetemp()
    return base if worker_id == "master" else base.parent


@pytest.fixture(scope="session", autouse=True)
def compiler_cache(tmp_path_factory: pytest.TempPathFactory, worker_id: str) -> Iterator[None]:
    """Compile through ccache, in one cache per test run, where ccache is installed.

    Many tests build the same C (a robot's library in several folders, a concurrency test's
    rebuilds): a hit gives the same object file, so the numbers tested are those of a plain
    build. The cache starts empty with each run; a test that sets ``CC`` keeps its compiler.
    """
    ccache = shutil.which("ccache")
    if ccache is None or "CC" in os.environ:
        yield
        return
    settings = {
        "CC": f"{ccache} cc",
        "CCACHE_DIR": str(_run_root(tmp_path_factory, worker_id) / "ccache"),
        "CCACHE_MAXSIZE": "20G",  # no eviction within a run
    }
    saved = {k: os.environ.get(k) for k in settings}
    os.environ.update(settings)
    yield
    for key, value in saved.items():
        if value is None:
            os.environ.pop(key, None)
        else:
            os.environ[key] = value


@pytest.fixture(scope="session")
def shipped_out(tmp_path_factory: pytest.TempPathFactory, worker_id: str) -> Path:
    """The output folder of the shipped robots' builds, one per test run (``--out`` of a
    command that builds a shipped robot as it is finds its library there)."""
    return _run_root(tmp_path_factory, worker_id) / "shipped"


@pytest.fixture(scope="session")
def shipped(shipped_out: Path) -> Build:
    """``shipped("2r_mixed")``: a shipped robot prepared and built once per test run.

    Every module reads the same build (both xdist workers build into one folder: the second
    finds the library built, under the build's own folder lock), so a module must not change
    the library or its folder; a test that does builds its own.
    """
    root = shipped_out
    cache: dict[str, tuple[Prepared, CompiledRobot]] = {}

    def get(name: str) -> tuple[Prepared, CompiledRobot]:
        if name not in cache:
            prep = prepare(ROBOTS_DIR / f"{name}.yaml")
            robot, _ = compiled_robot(prep, out_root=root, stem=name)
            cache[name] = (prep, robot)
        return cache[name]

    return get
