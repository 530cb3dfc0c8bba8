"""The real loop: the tables of docs/real_loop.md, from one run.

1. The paper's 2R from its initial error: ``|e(1 s)|`` of the sampled loop (ZOH torque, exact
   compensator update, no noise, no mismatch) against the continuous rollout, as the rate drops,
   for both holds.
2. the recommended ``inverse`` against exact, rigid, PD and passivity on the 2R, the 5R and
   the UR5 mixed at 1 kHz, with (a) link and motor encoders and (b) motor encoders and joint
   torque sensors, nominal and with an unknown tip payload of 10 % and 20 % of the links'
   mass: peak tracking error, and the recommended one's ratio to the best practical baseline;
3. the 5R with the encoders of (a) from 250 Hz to 10 kHz;
4. the 2R at 10 kHz, no noise, as the unknown tip payload grows.

Run: ``.venv/bin/python benchmarks/scenarios.py`` (writes ``benchmarks/results/scenarios.md``).
"""

from __future__ import annotations

import os
import platform
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent

from mixedctl.control.prepare import initial_q, prepare  # noqa: E402
from mixedctl.sampled.scenario import load_scenario, parse_scenario  # noqa: E402
from mixedctl.sim.rollout import compiled_robot, simulate_compiled  # noqa: E402
from mixedctl.sim.scenario_run import Metrics, metrics, run_scenario  # noqa: E402
from mixedctl.sim.simulate import at_rest_state  # noqa: E402

WORK = Path(os.environ.get("MIXEDCTL_BENCH_DIR", "/tmp/mixedctl-bench")) / "scenarios"
TIPS = {  # the payload's position in the tip link's frame, and where that is
    "2r_mixed": ([0.5, 0.0, 0.0], "the last link's far end"),
    "5r_mixed": ([0.2, 0.0, 0.0], "the last link's far end"),
    "ur5_mixed": ([0.0, 0.0, 0.0], "the flange (wrist 3 frame)"),
}


def rate_table() -> list[str]:
    """The 2R's |e(1 s)| of the sampled loop against the continuous rollout, by rate and hold."""
    prep = prepare(ROOT / "robots" / "2r_mixed.yaml")
    robot, _ = compiled_robot(prep, out_root=WORK, stem="2r_mixed")
    x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    cont = simulate_compiled(prep, robot, x0=x0, xi0=xi0, step=1e-4, t_final=1.0)
    e_c = np.abs(cont.q_des[-1] - cont.x[-1, :2])
    lines = [
        f"Continuous rollout (RK4, 1e-4 s): |e(1 s)| = {e_c[0]:.4e}, {e_c[1]:.4e} rad.", "",
        "| rate | hold | \\|e1(1 s)\\| | \\|e2(1 s)\\| | deviation from continuous (joint 1, 2) |",
        "| --- | --- | --- | --- | --- |",
    ]  # fmt: skip
    for rate in (10_000, 5_000, 2_000, 1_000, 500):
        for hold in ("midpoint", "plain"):
            sc = parse_scenario({"rate": rate, "plant_substeps": max(1, 10_000 // rate),
                                 "hold": hold, "t_final": 1.0}, "rates", n_joints=2)  # fmt: skip
            run = run_scenario(prep, robot, sc)["exact"]
            e = np.abs(run.error[-1])
            dev = np.abs(e - e_c) / e_c
            lines.append(f"| {rate} Hz | {hold} | {e[0]:.4e} | {e[1]:.4e} | "
                         f"{100 * dev[0]:.3g} %, {100 * dev[1]:.3g} % |")  # fmt: skip
    return lines


SENSORS = {
    "a": ("1khz_encoders.yaml", "20-bit link + 17-bit motor encoders"),
    "b": (
        "1khz_torque_sensors.yaml",
        "17-bit motor encoders + joint torque sensors, no link encoder",
    ),
}
SHOWN = ("inverse", "exact", "rigid", "pd", "passivity")
BASELINES = ("rigid", "pd", "passivity")  # the practical ones the recommended must halve


def _cell(m: object) -> str:
    assert isinstance(m, Metrics)
    if m.diverged_at is not None:
        return f"diverged at {m.diverged_at:g} s"
    return f"{max(m.peak_error):.2e}"


def comparison(robot_name: str) -> tuple[list[str], list[float]]:
    """Every sensor set and plant of one arm, every controller's peak error.

    With the ratio of the recommended one to the best practical baseline (returned too).
    """
    prep = prepare(ROOT / "robots" / f"{robot_name}.yaml")
    robot, _ = compiled_robot(prep, out_root=WORK, stem=robot_name)
    links = sum(j.link.mass for j in prep.desc.joints)
    tip = TIPS[robot_name]
    lines = [
        f"**{prep.desc.name}** ({prep.desc.pattern}, chains of {prep.controller.chain_length}), "
        f"1 kHz; payload: a point mass of 10 % or 20 % of the links' {links:.2f} kg "
        f"({0.1 * links:.2f} or {0.2 * links:.2f} kg) at {tip[1]}, unknown to every "
        "controller. Peak \\|e\\| over the run [rad].", "",
        "| sensors | plant | " + " | ".join(SHOWN) + " | inverse / best of "
        + ", ".join(BASELINES) + " |",
        "| --- | --- | " + " | ".join("---" for _ in SHOWN) + " | --- |",
    ]  # fmt: skip
    ratios = []
    for key, (path, _) in SENSORS.items():
        base = load_scenario(ROOT / "scenarios" / path, n_joints=prep.desc.n_joints)
        base = replace(base, controllers=SHOWN)
        for frac in (0.0, 0.1, 0.2):
            sc = replace(base, mismatch=replace(base.mismatch, payload_mass=frac * links,
                                                payload_com=tuple(tip[0])))  # fmt: skip
            results = {name: metrics(run) for name, run in run_scenario(prep, robot, sc).items()}
            best = min(max(results[b].peak_error) if results[b].diverged_at is None
                       else float("inf") for b in BASELINES)  # fmt: skip
            mine = results["inverse"]
            ratio = max(mine.peak_error) / best if mine.diverged_at is None else float("inf")
            ratios.append(ratio)
            label = "nominal" if frac == 0 else f"+{100 * frac:.0f} % payload"
            lines.append(f"| ({key}) | {label} | " + " | ".join(_cell(results[n]) for n in SHOWN)
                         + f" | {ratio:.2f} |")  # fmt: skip
    return lines, ratios


def estimator_rows(robot_name: str) -> list[str]:
    """The Kalman filter (``estimator: {torque_noise: 1}``) in place of the velocity filter.

    For the recommended and the exact controller, both sensor sets, nominal and +10 %.
    """
    prep = prepare(ROOT / "robots" / f"{robot_name}.yaml")
    robot, _ = compiled_robot(prep, out_root=WORK, stem=robot_name)
    links = sum(j.link.mass for j in prep.desc.joints)
    tip = TIPS[robot_name]
    lines = []
    for key, (path, _) in SENSORS.items():
        base = load_scenario(ROOT / "scenarios" / path, n_joints=prep.desc.n_joints)
        for frac in (0.0, 0.1):
            cells = []
            for estimator in (None, 1.0):
                sc = replace(base, controllers=("inverse", "exact"), estimator=estimator,
                             filter_hz=base.filter_hz if estimator is None else None,
                             mismatch=replace(base.mismatch, payload_mass=frac * links,
                                              payload_com=tuple(tip[0])))  # fmt: skip
                results = {n: metrics(r) for n, r in run_scenario(prep, robot, sc).items()}
                cells += [_cell(results["inverse"]), _cell(results["exact"])]
            label = "nominal" if frac == 0 else "+10 % payload"
            lines.append(f"| {prep.desc.name} | ({key}) | {label} | {cells[0]} | {cells[2]} | "
                         f"{cells[1]} | {cells[3]} |")  # fmt: skip
    return lines


def rate_sweep() -> list[str]:
    """The 5R with the encoders of (a) from 250 Hz to 10 kHz.

    Peak error of the recommended controller and of the baselines (velocity filter at
    min(450 Hz, rate / 4)); the lowest rate from which up it stays under 1e-3 rad.
    """
    prep = prepare(ROOT / "robots" / "5r_mixed.yaml")
    robot, _ = compiled_robot(prep, out_root=WORK, stem="5r_mixed")
    base = load_scenario(ROOT / "scenarios" / SENSORS["a"][0], n_joints=prep.desc.n_joints)
    lines = ["| rate | inverse | rigid | pd | passivity |", "| --- | --- | --- | --- | --- |"]
    lowest, failed = None, False
    for rate in (10_000, 5_000, 2_000, 1_000, 500, 250):
        sc = replace(base, rate=float(rate), plant_substeps=max(1, 10_000 // rate),
                     filter_hz=min(450.0, rate / 4),
                     controllers=("inverse", *BASELINES))  # fmt: skip
        results = {name: metrics(run) for name, run in run_scenario(prep, robot, sc).items()}
        m = results["inverse"]
        if m.diverged_at is None and max(m.peak_error) < 1e-3 and not failed:
            lowest = rate
        else:
            failed = True
        lines.append(f"| {rate} Hz | " + " | ".join(_cell(results[n])
                     for n in ("inverse", *BASELINES)) + " |")  # fmt: skip
    lines += ["", f"Lowest rate with the recommended controller under 1e-3 rad: "
              f"{lowest} Hz." if lowest else "No rate kept it under 1e-3 rad."]  # fmt: skip
    return lines


def payload_sweep() -> list[str]:
    """The 2R at 10 kHz, no noise: how much unmodeled tip payload each controller takes."""
    prep = prepare(ROOT / "robots" / "2r_mixed.yaml")
    robot, _ = compiled_robot(prep, out_root=WORK, stem="2r_mixed")
    lines = ["| tip payload [kg] | inverse peak \\|e\\| [rad] | exact peak \\|e\\| [rad] | "
             "rigid peak \\|e\\| [rad] | pd peak \\|e\\| [rad] |",
             "| --- | --- | --- | --- | --- |"]  # fmt: skip
    for mass in (0.0, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5):
        sc = parse_scenario({"rate": 10_000, "plant_substeps": 1, "start": "reference",
                             "controllers": ["inverse", "exact", "rigid", "pd"],
                             "mismatch": {"payload": {"mass": mass, "com": TIPS["2r_mixed"][0]}}},
                            "payload", n_joints=2)  # fmt: skip
        cells = []
        for run in run_scenario(prep, robot, sc).values():
            m = metrics(run)
            cells.append(f"diverged at {m.diverged_at:g} s" if m.diverged_at is not None
                         else f"{max(m.peak_error):.2e}")  # fmt: skip
        lines.append(f"| {mass:g} | " + " | ".join(cells) + " |")
    return lines


def main() -> None:
    """Every table, printed and written to ``benchmarks/results/scenarios.md``."""
    WORK.mkdir(parents=True, exist_ok=True)
    cpu = platform.processor() or platform.machine()
    lines = [f"Run on {_cpu_name() or cpu}.", "", "## Sampled-data loop: rate", "",
             *rate_table(), "", "## Controllers side by side", "",
             *(f"- ({k}) `scenarios/{v[0]}`: {v[1]}." for k, v in SENSORS.items()), ""]  # fmt: skip
    worst = 0.0
    for name in ("2r_mixed", "5r_mixed", "ur5_mixed"):
        table, ratios = comparison(name)
        worst = max(worst, *ratios)
        lines += [*table, ""]
    lines += [f"Worst ratio of the recommended controller to the best practical baseline over "
              f"every row: {worst:.2f} (target at most 0.5).", "",
              "## The Kalman filter in place of the velocity estimate", "",
              "Peak \\|e\\| [rad]; `estimator: {torque_noise: 1.0}` (control/estimator.py), "
              "else the scenario's 450 Hz filtered difference.", "",
              "| arm | sensors | plant | inverse, filtered | inverse, Kalman | exact, filtered "
              "| exact, Kalman |", "| --- | --- | --- | --- | --- | --- | --- |",
              *(row for name in ("2r_mixed", "5r_mixed", "ur5_mixed")
                for row in estimator_rows(name)), "",
              "## Rate sweep (5R, encoders of (a), on the reference)", "", *rate_sweep(), "",
              "## Unmodeled tip payload (2R, 10 kHz, no noise, on the reference)", "",
              *payload_sweep(), ""]  # fmt: skip
    out = ROOT / "benchmarks" / "results" / "scenarios.md"
    out.write_text("\n".join(lines))
    print("\n".join(lines))


def _cpu_name() -> str | None:
    """The CPU's model name and widest vector unit, from /proc/cpuinfo."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return None
    name = next((line.split(":", 1)[1].strip() for line in text.splitlines()
                 if line.startswith("model name")), None)  # fmt: skip
    flags = next((line.split(":", 1)[1].split() for line in text.splitlines()
                  if line.startswith("flags")), [])  # fmt: skip
    width = "AVX-512" if "avx512f" in flags else "AVX2" if "avx2" in flags else "no AVX2"
    return f"{name} ({width}, {os.cpu_count()} cores)" if name else None


if __name__ == "__main__":
    main()
