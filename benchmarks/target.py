"""The generated controller on emulated Cortex-M boards: instructions, cycles, memory.

Every shipped arm of the table (2R, 5R, UR5 mixed, and the all-elastic Panda as the largest:
its controller part takes the cross compiler about 95 s with CasADi's bodies, the build's
default) is generated in double, as ``mixedctl codegen`` writes it, and run by ``mixedctl.embedded`` on QEMU's ``mps2-an386`` (Cortex-M4F, the
source built in float with ``-DMIXEDCTL_SINGLE=1``) and ``mps2-an500`` (Cortex-M7, double), at
samples along the arm's own reference: the reference jet, the controller and the compensator
update, one control period. Counts are QEMU's executed instructions (exact); M4 cycles are the
technical reference manual's table (``mixedctl/embedded/cycles.py``, memory without wait
states, a taken branch at its upper refill of 3); the M7 is dual-issue and its cycles are not
modelled: its budget is stated at one instruction per cycle. The paper's 2R also runs the
embedded example's whole ``control_tick`` (``examples/embedded``).

Run: ``.venv/bin/python benchmarks/target.py [--arms 2r_mixed,5r_mixed,ur5_mixed,panda_elastic]``
(part of ``make bench``; writes ``benchmarks/results/target.md``, which ``BENCHMARKS.md``
includes).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from roundoff import cpu_name  # noqa: E402

from mixedctl.codegen.artifacts import generate_and_build  # noqa: E402
from mixedctl.control.prepare import prepare  # noqa: E402
from mixedctl.embedded.bench import (  # noqa: E402
    CROSS,
    ROUNDING,
    TARGET_TUNING,
    TargetRun,
    cross_compiler,
    run_bench,
)
from mixedctl.embedded.boards import BOARDS  # noqa: E402
from mixedctl.embedded.inputs import planner_feedforward, sample_inputs  # noqa: E402
from mixedctl.embedded.program import (  # noqa: E402
    controller_calls,
    controller_program,
    feedback_calls,
    feedback_program,
    tick_program,
)
from mixedctl.embedded.qemu import qemu_available  # noqa: E402

PERIOD_S = 1e-3


def _row(arm: str, what: str, result: TargetRun, seconds: float) -> dict[str, Any]:
    board = result.board
    costs = {c.function.rsplit("_", 1)[-1] if "control_tick" not in c.function else "tick": c
             for c in result.costs}  # fmt: skip
    cycles = sum(c.cycles or c.instructions for c in result.costs)
    return {
        "arm": arm, "what": what, "board": board.core, "precision": result.precision,
        "clock_mhz": board.clock_hz / 1e6,
        "counts": {k: c.instructions for k, c in costs.items()},
        "cycles": {k: c.cycles for k, c in costs.items()},
        "period_share": cycles / (board.clock_hz * PERIOD_S),
        "stack": result.stack_bytes, "flash": result.flash_bytes,
        "bit_identical": result.bit_identical, "ulps": result.ulp_difference,
        "soft_double": list(result.soft_double),
        "seconds": seconds,
    }  # fmt: skip


def measure(arm: str, work: Path) -> list[dict[str, Any]]:
    """Every board's run of one arm (and, for the 2R, the embedded loop)."""
    path = ROOT / "robots" / f"{arm}.yaml"
    prep = prepare(path)
    name = prep.desc.name
    if arm == "2r_mixed":
        generated = ROOT / "generated" / "2r_mixed"
    else:
        built = generate_and_build(prep, out_root=work / "gen", stem=arm)
        generated = built.directory
    n, nxi = prep.controller.model.n_joints, prep.controller.layout.dim
    inputs = sample_inputs(prep, samples=3)
    rows = []
    for key in ("m4", "m7"):
        board = BOARDS[key]
        folder = work / f"{arm}_{key}"
        folder.mkdir()
        t0 = time.perf_counter()
        program = controller_program(name, inputs, precision=board.precision)
        result = run_bench(generated, name, program, board, work=folder,
                           precision=board.precision, calls=controller_calls(name),
                           n_values=n + nxi)  # fmt: skip
        rows.append(_row(arm, "controller", result, time.perf_counter() - t0))
        print(rows[-1], flush=True)
    if arm == "5r_mixed":
        rows.append(_feedback_row(prep, work))
        print(rows[-1], flush=True)
    if arm == "2r_mixed":
        folder = work / "tick"
        folder.mkdir()
        embedded = ROOT / "examples" / "embedded"
        t0 = time.perf_counter()
        result = run_bench(generated, name, tick_program(name, inputs, precision="float"),
                           BOARDS["m4"], work=folder, precision="float", calls=("control_tick",),
                           n_values=n, sources=(embedded / "control_loop.c",),
                           includes=(embedded,))  # fmt: skip
        rows.append(_row(arm, "embedded control_tick", result, time.perf_counter() - t0))
        print(rows[-1], flush=True)
    return rows


def _feedback_row(prep: Any, work: Path) -> dict[str, Any]:
    """The 5R in the deviation realization as a float drive runs it: the planner's
    feedforward (double, streamed as float) and ``<name>_feedback`` on the M4F.
    """
    data = yaml.safe_load(Path(prep.desc.source).read_text())
    data["controller"]["realization"] = "deviation"
    path = work / "5r_deviation.yaml"
    path.write_text(yaml.safe_dump(data))
    dev = prepare(path)
    built = generate_and_build(dev, out_root=work / "gen", stem="5r_deviation")
    name, c = dev.desc.name, dev.controller
    inputs = sample_inputs(dev, samples=3)
    y, ff = planner_feedforward(dev, inputs)
    folder = work / "5r_feedback"
    folder.mkdir()
    t0 = time.perf_counter()
    program = feedback_program(name, inputs, y=y, feedforward=ff, precision="float")
    result = run_bench(built.directory, name, program, BOARDS["m4"], work=folder,
                       precision="float", calls=feedback_calls(name),
                       n_values=c.model.n_joints + c.layout.dim)  # fmt: skip
    return _row("5r_mixed", "deviation feedback, planner feedforward", result,
                time.perf_counter() - t0)  # fmt: skip


def markdown(rows: list[dict[str, Any]], cpu: str | None) -> str:
    """The BENCHMARKS.md section of a run."""
    lines = [
        "## 7. The generated controller on Cortex-M cores (issue 27)",
        "",
        f"`benchmarks/target.py` (host {cpu}): QEMU 7.2's `mps2-an386` (Cortex-M4F, the "
        "double source built in float with `-DMIXEDCTL_SINGLE=1`) and `mps2-an500` "
        f"(Cortex-M7, double), `{' '.join((CROSS, *ROUNDING, *TARGET_TUNING))}`, "
        "3 samples along each arm's reference, the largest per call. Instructions are "
        "QEMU's executed count (exact). M4 cycles: the Cortex-M4 TRM's table (no wait "
        "states, taken branches at the upper refill of 3); the M7 (dual issue) at one "
        "instruction per cycle. Period share: jet + controller + update at the board's "
        "clock, 1 kHz. Bit-identical: the board printed the host build's bits for every "
        "torque and compensator value; where not, the largest difference in units of the "
        "last place. In float both sides run the project's `sinf`/`cosf` (`c_math`); in "
        "double each its C library's `sin`/`cos`, and newlib's differ from glibc's by one "
        "ulp on 3.4 % of 3,000 arguments in [-4, 4] (measured on the M7 board), which the "
        "5R's controller carries to 161 ulp of a small torque (3.6e-14 relative: its torques "
        "are sums of far larger terms).",
        "",
        "| arm | what | core, precision | controller instr. | controller cycles | "
        "reference jet instr. | update instr. | share of 1 ms | stack B | flash B | "
        "bit-identical | double routines |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        agree = "yes" if r["bit_identical"] else f"no: {r['ulps']:.0f} ulp"
        c, cy = r["counts"], r["cycles"]
        key = next(k for k in ("controller", "feedback", "tick") if k in c)
        ctrl, ctrl_cy = c[key], cy[key]
        lines.append(
            f"| {r['arm']} | {r['what']} | {r['board']} at {r['clock_mhz']:.0f} MHz, "
            f"{r['precision']} | {ctrl:,} | {'n/a' if ctrl_cy is None else f'{ctrl_cy:,}'} | "
            f"{c.get('jet', 0):,} | {c.get('update', 0):,} | {100 * r['period_share']:.2f} % | "
            f"{r['stack']:,} | {r['flash']:,} | {agree} | "
            f"{', '.join(r['soft_double']) or 'none'} |"
        )
    return "\n".join(lines) + "\n"


def main() -> None:
    """Run the bench for the chosen arms and write results/target.md."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--arms", default="2r_mixed,5r_mixed,ur5_mixed,panda_elastic")
    args = parser.parse_args()
    why = qemu_available() or cross_compiler()
    if why is not None:
        print(f"target bench skipped: {why}")
        return
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory(prefix="mixedctl-target-") as tmp:
        for arm in args.arms.split(","):
            rows += measure(arm, Path(tmp))
    text = markdown(rows, f"{cpu_name()}, {os.cpu_count()} cores")
    (ROOT / "benchmarks" / "results" / "target.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
