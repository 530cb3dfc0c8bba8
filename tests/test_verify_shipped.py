"""``mixedctl verify`` with its defaults passes on every shipped robot.

Every description in ``robots/`` is verified as a user runs it: its own realization (chosen
from the round-off prediction), both paths (the Python loop over the graphs and the compiled
rollout), its step and a quarter of it, 1 s, the 1e-8 tolerance. About 9 minutes of CPU, most
of it the Python loop on the largest arms, so ``make test`` leaves it out and ``make
test-long`` runs it; CI runs both (``.ci/run``).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from helpers import ROBOTS_DIR

from mixedctl.cli import main
from mixedctl.model.loader import load_description

ROBOTS = sorted(p.stem for p in ROBOTS_DIR.glob("*.yaml"))
# longest first: the Panda elastic alone is about a third of the whole
ORDER = ["panda_elastic", "ur5_elastic", "ur5_mixed", "panda_mixed", "5r_mixed", "3r_elbow"]

pytestmark = pytest.mark.long


def test_every_shipped_robot_is_listed() -> None:
    assert len(ROBOTS) == 8 and set(ORDER) <= set(ROBOTS)


@pytest.mark.parametrize("robot", ORDER + [r for r in ROBOTS if r not in ORDER])
def test_verify_passes_with_the_defaults(
    robot: str, shipped_out: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = ROBOTS_DIR / f"{robot}.yaml"
    code = main(["verify", str(path), "--json", "--out", str(shipped_out)])
    report = json.loads(capsys.readouterr().out)
    assert code == 0 and report["passed"], report["problems"]
    step = load_description(path).simulation.step
    assert report["step"] == step and report["t_final"] == 1.0 and report["tolerance"] == 1e-8
    checks = {(c["path"], c["step"]): c["max_linearity_error"] for c in report["checks"]}
    assert set(checks) == {(p, s) for p in ("python", "compiled") for s in (step, step / 4)}
    assert max(checks.values()) < 1e-8
