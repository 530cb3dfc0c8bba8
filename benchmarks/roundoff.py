"""Round-off of the exact controller on long elastic chains, direct against deviation.

Planar all-elastic arms of 3 to 7 joints (``tests/helpers.planar_data``, seed 7: every upper
entry of ``S_EE`` nonzero, chains of ``2 N + 2``), poles -10, a 4 s rest-to-rest move of 0.3 rad
per joint, from the matched start (the closed loop's exact solution is zero tracking error):
the peak ``|q_d - q|`` during the move is pure round-off, on the compiled rollout (RK4) at
several steps, for both realizations of the same controller (``control/deviation.py``). Also
the 7-joint arm asked for 0.3 rad in 1 s.

Single precision: every shipped arm's controller compiled in float (``sim/float_loop.py``) on
the double plant, from the matched start, RK4 1e-3 over the whole reference, both
realizations.

Run: ``python benchmarks/roundoff.py [--sizes 3,4,5,6,7] [--steps 1e-3,1e-4,1e-5]
[--arms all|none|2r_mixed,...]`` (part of ``make bench``; the float builds of the UR5 and
Panda deviation controllers take minutes each). Rows are kept in
``benchmarks/results/roundoff.json`` (a run replaces the rows it measured, so a partial run
updates the table) and written to ``benchmarks/results/roundoff.md``, which ``BENCHMARKS.md``
includes.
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

from mixedctl.control.deviation import with_realization  # noqa: E402
from mixedctl.control.prepare import prepare  # noqa: E402
from mixedctl.errors import NumericalFaultError  # noqa: E402
from mixedctl.sim.float_loop import build_float_loop, run_float_loop  # noqa: E402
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
    if prep.controller.realization == "deviation":  # the controller's floor, apart from the
        # simulator's: the same controller (double) on the plant in long double
        loop = build_float_loop(prep.controller, precision="double", plant="long double")
        row["peak_exact_plant"] = {}
        for h in steps:
            try:
                run = run_float_loop(loop, prep.controller, prep.reference, prep.gains, x0=x0,
                                     xi0=xi0, step=h, t_final=t_final)  # fmt: skip
                row["peak_exact_plant"][f"{h:g}"] = float(np.abs(run.error).max())
            except NumericalFaultError:
                row["peak_exact_plant"][f"{h:g}"] = None
    return row


def cpu_fields() -> dict[str, str]:
    """``/proc/cpuinfo``'s first value of each key (empty where there is none)."""
    try:
        info = Path("/proc/cpuinfo").read_text()
    except OSError:
        return {}
    fields: dict[str, str] = {}
    for line in info.splitlines():
        key, _, value = line.partition(":")
        fields.setdefault(key.strip(), value.strip())
    return fields


def vector_width(fields: dict[str, str] | None = None) -> str:
    """The widest SIMD registers ``-march=native`` builds for on this CPU."""
    flags = (cpu_fields() if fields is None else fields).get("flags", "").split()
    return "AVX-512" if "avx512f" in flags else "AVX2" if "avx2" in flags else "no AVX2"


def cpu_name() -> str:
    """The CPU's model name, family and vector width (a table names the machine it came from).

    The family tells same-named cloud CPUs apart: an "AMD EPYC" of family 25 without AVX-512
    is a Zen 3, one of family 26 a Zen 5.
    """
    fields = cpu_fields()
    if not fields:
        return platform.machine()
    model = fields.get("model name", platform.machine())
    family = f"family {fields['cpu family']}, " if "cpu family" in fields else ""
    return f"{model} ({family}{vector_width(fields)})"


# the float table's controllers: (row label, realization, where the feedforward is computed)
VARIANTS = {"direct": ("direct", "controller"), "deviation": ("deviation", "controller"),
            "split": ("deviation", "double")}  # fmt: skip


def float_row(path: Path, variant: str) -> dict[str, Any]:
    """Peak tracking error of the float controller on the double plant, matched start."""
    realization, feedforward = VARIANTS[variant]
    prep = prepare(path)
    controller = with_realization(prep.controller, realization)
    start = time.perf_counter()
    loop = build_float_loop(controller, feedforward=feedforward)
    build_s = time.perf_counter() - start
    x0, xi0 = matched_state(controller, prep.reference)
    t_final = float(prep.reference.knots[-1])
    row: dict[str, Any] = {"arm": path.stem, "realization": variant, "T": t_final,
                           "ops": loop.operations, "build_s": build_s,
                           "sinf": "c_math"}  # fmt: skip
    try:
        run = run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                             step=1e-3, t_final=t_final)  # fmt: skip
        row["peak"] = float(np.abs(run.error).max())
    except NumericalFaultError as exc:
        row["peak"], row["fault"] = None, str(exc).split(": ", 1)[-1]
    return row


def _merge(old: list[dict[str, Any]], new: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """``old`` with the rows of ``new`` in place of those with the same arm and realization."""
    key = {(r["arm"], r["realization"]): r for r in old}
    key.update({(r["arm"], r["realization"]): r for r in new})
    return list(key.values())


def main() -> None:
    """Print the tables (and ``--json``); update the results files."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--sizes", default="3,4,5,6,7")
    parser.add_argument("--steps", default="1e-3,1e-4,1e-5")
    parser.add_argument("--arms", default="all", help="shipped arms for the float table")
    parser.add_argument("--variants", default=",".join(VARIANTS), help="float table's")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    sizes = [int(v) for v in args.sizes.split(",")] if args.sizes != "none" else []
    steps = [float(v) for v in args.steps.split(",")]
    robots = sorted((ROOT / "robots").glob("*.yaml"))
    if args.arms != "all":
        wanted = [] if args.arms == "none" else args.arms.split(",")
        robots = [ROOT / "robots" / f"{name}.yaml" for name in wanted]
    store = ROOT / "benchmarks" / "results" / "roundoff.json"
    previous = json.loads(store.read_text()) if store.is_file() else {}
    results: dict[str, Any] = {"cpu": cpu_name(), "rows": [], "float": []}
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
        if 7 in sizes:
            for realization in ("direct", "deviation"):
                fast = peak_error(arm(7, realization, work, duration=1.0), [1e-4], work, 2.0)
                fast |= {"arm": "7E, 0.3 rad in 1 s", "realization": realization}
                results.setdefault("fast", {})[realization] = fast
                print(
                    f"7E 0.3 rad in 1 s {realization:9s}: peak {fast['peak']['0.0001']} final "
                    f"{fast.get('final')} {fast.get('fault', '')}",
                    flush=True,
                )
    for path in robots:
        for variant in args.variants.split(","):
            row = float_row(path, variant)
            results["float"].append(row)
            print(f"float {path.stem:16s} {variant:9s} ops {row['ops']:7d} peak "
                  f"{row['peak']} (build {row['build_s']:.0f} s)", flush=True)  # fmt: skip
    if args.json:
        print(json.dumps(results))
    merged = {"cpu": results["cpu"], "steps": [f"{h:g}" for h in steps],
              "rows": _merge(previous.get("rows", []), results["rows"]),
              "float": _merge(previous.get("float", []), results["float"]),
              "fast": results.get("fast", previous.get("fast", {}))}  # fmt: skip
    if previous and previous.get("cpu") != results["cpu"]:
        merged = results | {"steps": merged["steps"]}  # never mix machines in one table
    store.write_text(json.dumps(merged, indent=1))
    (ROOT / "benchmarks" / "results" / "roundoff.md").write_text(markdown(merged, steps))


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
        "(`controller: {realization: deviation}`, after; in deflection coordinates, "
        "`docs/roundoff.md`). Rows are kept across the script's runs on this one machine "
        "(`benchmarks/results/roundoff.json`; another CPU starts a new table).",
        "",
        f"| arm | P | L | realization | controller ops | {head} |",
        "| --- | --- | --- | --- | --- | " + " | ".join("---" for _ in steps) + " |",
    ]
    order = {"direct": 0, "deviation": 1}
    for row in sorted(results["rows"], key=lambda r: (r["arm"], order[r["realization"]])):
        cells = " | ".join("diverged" if v is None else f"{v:.1e}" for v in row["peak"].values())
        if len(row["peak"]) < len(steps):
            cells += " |" * (len(steps) - len(row["peak"]))
        lines.append(f"| {row['arm']} | {row['P']} | {row['L']} | {row['realization']} | "
                     f"{row['ops']:,} | {cells} |")  # fmt: skip
    exact = [r for r in results["rows"] if r.get("peak_exact_plant")]
    if exact:
        lines += [
            "",
            "The same deviation controllers (in double, reading the state rounded to double as "
            "from a sensor) on the plant integrated in `long double` (`sim/float_loop.py`, "
            '`plant="long double"`): the controller\'s own round-off floor, without the '
            "simulator's (the double plant's state and rate add theirs in the table above).",
            "",
            f"| arm | realization | {head} |",
            "| --- | --- | " + " | ".join("---" for _ in steps) + " |",
        ]
        for row in sorted(exact, key=lambda r: r["arm"]):
            cells = " | ".join("diverged" if v is None else f"{v:.1e}"
                               for v in row["peak_exact_plant"].values())  # fmt: skip
            lines.append(f"| {row['arm']} | {row['realization']} | {cells} |")
        lines.append("")
    for realization, fast in results.get("fast", {}).items():
        peak = fast["peak"].get("0.0001")
        outcome = fast.get("fault") or f"peak {peak:.2g}, final {fast.get('final', 0):.2g} rad"
        lines.append(f"- The 7-joint arm asked for 0.3 rad in 1 s ({realization}, h = 1e-4, "
                     f"run anyway by the script): {outcome}. `simulate` refuses it.")  # fmt: skip
    if results.get("float"):
        lines += [
            "",
            "Single precision (`sim/float_loop.py`): each shipped arm's controller compiled in "
            "float (float literals, `sinf`; the compensator stored in float) on the plant in "
            "double, from the matched start, RK4 1e-3 over the whole reference (T s). Targets of "
            "issue 29: 2R 1e-5 rad, 3R and 5R 1e-4 rad. `split`: the deviation controller with "
            "its feedforward of the reference in double (where the reference is planned) and "
            "only the feedback in float (`control.deviation.feedforward_split`; ops: the "
            "feedback's).",
            "",
            "| arm | T [s] | direct ops | direct peak | deviation ops | deviation peak "
            "| split ops | split peak |",
            "| --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        by_arm: dict[str, dict[str, Any]] = {}
        for row in results["float"]:
            by_arm.setdefault(row["arm"], {})[row["realization"]] = row
        for name, rows in sorted(by_arm.items()):
            cells = []
            for realization in VARIANTS:
                row = rows.get(realization)
                peak = None if row is None else row.get("peak")
                cells += ["" if row is None else f"{row['ops']:,}",
                          "diverged" if row is not None and peak is None else
                          "" if peak is None else f"{peak:.1e}"]  # fmt: skip
            t_final = next(iter(rows.values()))["T"]
            # rows from before the math layer ran the C library's sinf (not rerun: hours)
            old = any("sinf" not in row for row in rows.values())
            label = f"{name} (glibc `sinf`, earlier run)" if old else name
            lines.append(f"| {label} | {t_final:g} | " + " | ".join(cells) + " |")
    lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
