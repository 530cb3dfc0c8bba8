"""Round-off of the exact controller on long elastic chains (issue 29), direct against deviation.

Planar all-elastic arms of 3 to 7 joints (``tests/helpers.planar_data``, seed 7: every upper
entry of ``S_EE`` nonzero, chains of ``2 N + 2``), poles -10, a 4 s rest-to-rest move of 0.3 rad
per joint, from the matched start (the closed loop's exact solution is zero tracking error):
the peak ``|q_d - q|`` during the move is pure round-off, on the compiled rollout (RK4) at
several steps, for both realizations of the same controller (``control/deviation.py``). Also
the 7-joint arm asked for 0.3 rad in 1 s.

Run: ``python benchmarks/roundoff.py [--sizes 3,4,5,6,7] [--steps 1e-3,1e-4,1e-5]`` (part of
``make bench``); writes ``benchmarks/results/roundoff.md``, which ``BENCHMARKS.md`` includes.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "tests")]
from helpers import planar_data  # noqa: E402

from mixedctl.control.prepare import prepare  # noqa: E402
from mixedctl.errors import NumericalFaultError  # noqa: E402
from mixedctl.sim.rollout import compiled_robot, simulate_compiled  # noqa: E402
from mixedctl.sim.simulate import matched_state  # noqa: E402


def arm(n: int, realization: str, work: Path, *, duration: float = 4.0) -> Path:
    """The planar all-elastic ``n``-joint arm, poles -10, a ``duration`` s move of 0.3 rad."""
    data = planar_data("E" * n, seed=7)
    data["controller"] = {"poles": -10, "realization": realization}
    data["simulation"] = {"step": 1e-3, "t_final": duration}
    data["trajectory"] = {"start": [0.0] * n, "goal": [0.3] * n, "duration": duration}
    path = work / f"e{n}_{realization}_{duration:g}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def peak_error(path: Path, steps: list[float], work: Path, t_final: float) -> dict[str, Any]:
    """Peak tracking error from the matched start at each step (``None`` if it diverged)."""
    prep = prepare(path)
    robot, _ = compiled_robot(prep, out_root=work / "gen", stem=path.stem)
    x0, xi0 = matched_state(prep.controller, prep.reference)
    row: dict[str, Any] = {"ops": prep.controller.operations, "P": prep.controller.layout.dim,
                           "L": prep.controller.chain_length, "peak": {}, "wall_s": {}}  # fmt: skip
    for h in steps:
        start = time.perf_counter()
        try:
            run = simulate_compiled(prep, robot, x0=x0, xi0=xi0, step=h, t_final=t_final)
            row["peak"][f"{h:g}"] = float(np.abs(run.error).max())
            row["final"] = float(np.abs(run.error[-1]).max())
        except NumericalFaultError as exc:
            row["peak"][f"{h:g}"] = None
            row["fault"] = str(exc).split(": ", 1)[-1]  # (without the temporary path)
        row["wall_s"][f"{h:g}"] = time.perf_counter() - start
    return row


def cpu_name() -> str:
    """The CPU's model name and vector width (a table names the machine it came from)."""
    try:
        info = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.machine()
    model = next((line.split(":", 1)[1].strip() for line in info.splitlines()
                  if line.startswith("model name")), platform.machine())  # fmt: skip
    width = "AVX-512" if "avx512f" in info else "AVX2" if "avx2" in info else "no AVX2"
    return f"{model} ({width})"


def main() -> None:
    """Print the table (and ``--json``)."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--sizes", default="3,4,5,6,7")
    parser.add_argument("--steps", default="1e-3,1e-4,1e-5")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    sizes = [int(v) for v in args.sizes.split(",")]
    steps = [float(v) for v in args.steps.split(",")]
    results: dict[str, Any] = {"cpu": cpu_name(), "rows": []}
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for n in sizes:
            for realization in ("direct", "deviation"):
                row = peak_error(arm(n, realization, work), steps, work, 4.0)
                row |= {"arm": f"{n}E", "realization": realization}
                results["rows"].append(row)
                cells = " ".join("diverged" if v is None else f"{v:.1e}"
                                 for v in row["peak"].values())  # fmt: skip
                print(
                    f"{n}E P={row['P']:3d} L={row['L']:2d} {realization:9s} ops "
                    f"{row['ops']:7d}  peak |e| at h = {args.steps}: {cells}",
                    flush=True,
                )
        for realization in ("direct", "deviation"):
            fast = peak_error(arm(7, realization, work, duration=1.0), [1e-4], work, 2.0)
            fast |= {"arm": "7E, 0.3 rad in 1 s", "realization": realization}
            results.setdefault("fast", {})[realization] = fast
            print(
                f"7E 0.3 rad in 1 s {realization:9s}: peak {fast['peak']['0.0001']} final "
                f"{fast.get('final')} {fast.get('fault', '')}",
                flush=True,
            )
    if args.json:
        print(json.dumps(results))
    (ROOT / "benchmarks" / "results" / "roundoff.md").write_text(markdown(results, steps))


def markdown(results: dict[str, Any], steps: list[float]) -> str:
    """The BENCHMARKS.md section of a run."""
    head = " | ".join(f"h = {h:g}" for h in steps)
    lines = [
        "## 6. Round-off on long elastic chains (issue 29)",
        "",
        f"`benchmarks/roundoff.py` on {results['cpu']} ({platform.system()}): planar "
        "all-elastic arms (`planar_data(..., seed=7)`), poles -10, 0.3 rad in 4 s, from the "
        "matched start, compiled rollout (RK4): the peak tracking error during the move is "
        "round-off only. `direct` is the construction as written (before), `deviation` the "
        "same controller computing exact differences from the desired jet's matched state "
        "(`controller: {realization: deviation}`, after; `docs/roundoff.md`).",
        "",
        f"| arm | P | L | realization | controller ops | {head} |",
        "| --- | --- | --- | --- | --- | " + " | ".join("---" for _ in steps) + " |",
    ]
    for row in results["rows"]:
        cells = " | ".join("diverged" if v is None else f"{v:.1e}" for v in row["peak"].values())
        if len(row["peak"]) < len(steps):
            cells += " |" * (len(steps) - len(row["peak"]))
        lines.append(f"| {row['arm']} | {row['P']} | {row['L']} | {row['realization']} | "
                     f"{row['ops']:,} | {cells} |")  # fmt: skip
    for realization, fast in results.get("fast", {}).items():
        peak = fast["peak"].get("0.0001")
        outcome = fast.get("fault") or f"peak {peak:.2g}, final {fast.get('final', 0):.2g} rad"
        lines.append(f"- The 7-joint arm asked for 0.3 rad in 1 s ({realization}, h = 1e-4, "
                     f"run anyway by the script): {outcome}. `simulate` refuses it.")  # fmt: skip
    lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
