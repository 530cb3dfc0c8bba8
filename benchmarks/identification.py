"""Identification from simulated logs, as a user runs it: log, identify, rebuild, rerun.

Per arm (2R, 5R, UR5 mixed): an excitation through random waypoints about the shipped
reference's start is run with the recommended controller in ``scenarios/1khz_encoders.yaml`` on
a plant that is not the description (stiffness -20 %, rotors, link masses and inertias +10 %,
a tip payload of 10 % of the links' mass, motor viscous 0.3 N m s/rad and Coulomb 0.1 N m,
spring damping 1 N m s/rad) and logged (``simulate --scenario --log``); ``mixedctl identify``
(timed, in a child process) estimates the base parameters, compared with the plant's own. For
the YAML arms the loop is then closed: the true plant written as a description of its own,
the recommended controller built from the true, the identified and the nominal parameters,
each run on it (``plant:``) along the shipped reference, peak errors side by side.

Run: ``.venv/bin/python benchmarks/identification.py`` (writes ``results/identification.*``).
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from run import machine  # noqa: E402
from summary import host_text  # noqa: E402

from mixedctl.control.prepare import load  # noqa: E402
from mixedctl.identify.spring import spring_dither  # noqa: E402
from mixedctl.identify.writeback_urdf import identified_files  # noqa: E402
from mixedctl.model.base_parameters import base_parameters  # noqa: E402
from mixedctl.model.dynamics import build_dynamics  # noqa: E402
from mixedctl.model.regressor import build_regressor, parameter_names  # noqa: E402
from mixedctl.model.regressor import plant_parameters as pi_of  # noqa: E402
from mixedctl.sampled.inputs import plant_parameters  # noqa: E402
from mixedctl.sampled.scenario import load_scenario  # noqa: E402

# (duration [s], waypoints, amplitude about the reference's start [rad])
ARMS = {"2r_mixed": (15.0, 6, 1.0), "5r_mixed": (40.0, 16, 0.9), "ur5_mixed": (60.0, 20, 0.7)}
# torque-sensed logs: identify's filter cutoff [Hz]; the 2R's motor encoders read the link
# side at 4.8e-5 rad (17 bits, k_r = 1), whose steps need the lower one
SENSED_CUTOFF = {"2r_mixed": 10.0, "5r_mixed": 25.0, "ur5_mixed": 25.0}
DITHER_TORQUE = 3.0  # [N m]: each spring's torque swing in the dithered excitation


def _mixedctl(*args: str) -> tuple[dict[str, Any], float]:
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "mixedctl", *args, "--json"],
                          capture_output=True, text=True, check=False)  # fmt: skip
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        raise SystemExit(f"mixedctl {' '.join(args)}: {proc.stderr.strip()}")
    return json.loads(proc.stdout.strip().splitlines()[-1]), wall


def _files(name: str, tmp: Path) -> tuple[Path, Path, Path]:
    """The excitation description, the perturbed scenario and the scenario on the true plant."""
    duration, count, amplitude = ARMS[name]
    shipped = ROOT / "robots" / f"{name}.yaml"
    data = yaml.safe_load(shipped.read_text())
    if "urdf" in data:
        data["urdf"] = str((shipped.parent / data["urdf"]).resolve())
    start = np.asarray(load(shipped).reference.jet(0.0, 0)[:, 0], dtype=float)
    rng = np.random.default_rng(1)
    points = [start, *(start + amplitude * rng.uniform(-1, 1, start.size) for _ in range(count)),
              start]  # fmt: skip
    data["trajectory"] = {"waypoints": [p.tolist() for p in points],
                          "times": np.linspace(0.0, duration, len(points)).tolist()}  # fmt: skip
    data["simulation"].update(t_final=duration, initial_q=start.tolist())
    excite = tmp / f"{name}_excite.yaml"
    excite.write_text(yaml.safe_dump(data))
    desc = load(shipped).desc
    links = sum(j.link.mass for j in desc.joints)
    spatial = desc.gravity != (0.0, 0.0, 0.0)
    tip = [0.05, 0.02, 0.03 if spatial else 0.0]
    loop = yaml.safe_load((ROOT / "scenarios" / "1khz_encoders.yaml").read_text())
    loop.update(controllers=["inverse"], start="reference")
    perturbed = {**loop, "t_final": duration}
    perturbed["mismatch"] = {"link_mass": 0.1, "link_inertia": 0.1, "stiffness": -0.2,
                             "rotor_inertia": 0.1,
                             "payload": {"mass": 0.1 * links, "com": tip}}  # fmt: skip
    perturbed["friction"] = {"viscous": 0.3, "coulomb": 0.1, "spring_damping": 1.0}
    (tmp / "perturbed.yaml").write_text(yaml.safe_dump(perturbed))
    # MuJoCo's plant has no smoothed Coulomb friction: the same plant without it
    no_coulomb = {**perturbed, "friction": {"viscous": 0.3, "spring_damping": 1.0}}
    (tmp / "mujoco.yaml").write_text(yaml.safe_dump(no_coulomb))
    own = {**loop, "friction": {"spring_damping": 1.0}}
    (tmp / "own.yaml").write_text(yaml.safe_dump(own))
    (tmp / "on_true.yaml").write_text(yaml.safe_dump({**own, "plant": "true.yaml"}))
    return excite, tmp / "perturbed.yaml", tmp / "own.yaml"


def _arm(name: str, tmp: Path) -> dict[str, Any]:
    shipped = ROOT / "robots" / f"{name}.yaml"
    excite, perturbed, own = _files(name, tmp)
    out, log = str(tmp / "gen"), str(tmp / "log.csv")
    _mixedctl("simulate", str(excite), "--scenario", str(perturbed), "--out", out, "--log", log)
    identified = tmp / "identified.yaml"
    report, wall = _mixedctl("identify", str(shipped), "--log", log, "--out", str(identified))
    desc = load(shipped).desc
    p_true = plant_parameters(load_scenario(perturbed, n_joints=desc.n_joints), desc)
    row: dict[str, Any] = {
        "arm": name, "seconds": ARMS[name][0], "rank": len(report["base"]),
        "condition": report["condition"], **_errors(shipped, perturbed, report),
        "identify_s": wall, "held_out": max(report["validation"]["relative"]),
    }  # fmt: skip
    row["mujoco"] = _mujoco_row(name, tmp, excite, shipped)
    row["sensed"] = _sensed_row(name, tmp, excite, shipped)
    # the loop closed on the true plant, written as a description of its own
    true = tmp / "true.yaml"
    pi, names = pi_of(desc, p_true), parameter_names(desc)
    for path, data in identified_files(shipped, desc, pi, names, out=true).items():
        path.write_bytes(data)
    on_true = tmp / "on_true.yaml"
    peaks = {}
    for label, robot, scenario in [("true", true, own), ("identified", identified, on_true),
                                   ("nominal", shipped, on_true)]:  # fmt: skip
        run, _ = _mixedctl("simulate", str(robot), "--scenario", str(scenario), "--out", out)
        peaks[label] = max(run["results"][0]["peak_error"])
    row["peaks"] = peaks
    return row


def _errors(shipped: Path, scenario: Path, report: dict[str, Any]) -> dict[str, Any]:
    """The report's base parameters against the scenario's plant: worst errors, sigmas."""
    desc = load(shipped).desc
    p_true = plant_parameters(load_scenario(scenario, n_joints=desc.n_joints), desc)
    base = base_parameters(desc, build_regressor(desc))
    truth = base.of(pi_of(desc, p_true))
    value = np.array([b["value"] for b in report["base"]])
    std = np.array([b["std"] for b in report["base"]])
    names = [b["name"] for b in report["base"]]
    sigma = np.abs(value - truth) / std

    def worst(kind: str) -> float:
        rows = [k for k, n in enumerate(names) if n.split(" ")[0].endswith(kind) and truth[k]]
        return float(max(abs(value[k] - truth[k]) / abs(truth[k]) for k in rows))

    return {"stiffness": worst(".stiffness"), "rotor": worst(".rotor_inertia"),
            "viscous": worst(".viscous"), "sigma_rms": float(np.sqrt(np.mean(sigma**2))),
            "sigma_max": float(sigma.max()),
            "beyond_3": int(np.count_nonzero(sigma > 3))}  # fmt: skip


def _sensed_row(name: str, tmp: Path, excite: Path, shipped: Path) -> dict[str, Any]:
    """``scenarios/1khz_torque_sensors.yaml``'s sensors: the excitation alone and dithered."""
    sensed = yaml.safe_load((ROOT / "scenarios" / "1khz_torque_sensors.yaml").read_text())
    perturbed = yaml.safe_load((tmp / "perturbed.yaml").read_text())
    sensed.update({k: perturbed[k] for k in ("mismatch", "friction", "t_final", "controllers",
                                              "start")})  # fmt: skip
    scenario = tmp / "sensed.yaml"
    scenario.write_text(yaml.safe_dump(sensed))
    loaded = load(excite)
    dither = spring_dither(build_dynamics(loaded.desc), loaded.reference, torque=DITHER_TORQUE)
    names = [j.name for j in loaded.desc.joints]
    data = yaml.safe_load(excite.read_text())
    data["trajectory"]["dither"] = {
        "joints": {
            names[i]: {"frequency": f, "amplitude": a}
            for i, (f, a) in enumerate(zip(dither.frequency, dither.amplitude, strict=True))
            if f > 0
        }
    }
    shaken = tmp / f"{name}_dithered.yaml"
    shaken.write_text(yaml.safe_dump(data))
    out: dict[str, Any] = {"frequencies": [f for f in dither.frequency if f > 0]}
    # MuJoCo's plant has no smoothed Coulomb friction: its scenario has none
    on_mujoco = tmp / "sensed_mujoco.yaml"
    on_mujoco.write_text(
        yaml.safe_dump({**sensed, "friction": {"viscous": 0.3, "spring_damping": 1.0}})
    )
    for label, robot, command, loop in (("slow", excite, "simulate", scenario),
                                        ("dithered", shaken, "simulate", scenario),
                                        ("mujoco", shaken, "mujoco", on_mujoco)):  # fmt: skip
        log = str(tmp / f"sensed_{label}.csv")
        _mixedctl(command, str(robot), "--scenario", str(loop), "--out", str(tmp / "gen"),
                  "--log", log)  # fmt: skip
        report, wall = _mixedctl("identify", str(shipped), "--log", log, "--cutoff",
                                 str(SENSED_CUTOFF[name]))  # fmt: skip
        out[label] = {**_errors(shipped, loop, report), "identify_s": wall}
    return out


def _mujoco_row(name: str, tmp: Path, excite: Path, shipped: Path) -> dict[str, Any]:
    """The same excitation logged on MuJoCo (``mujoco --log``), identified."""
    log = str(tmp / "mujoco.csv")
    _mixedctl("mujoco", str(excite), "--scenario", str(tmp / "mujoco.yaml"), "--out",
              str(tmp / "gen"), "--log", log)  # fmt: skip
    report, wall = _mixedctl("identify", str(shipped), "--log", log)
    return {**_errors(shipped, tmp / "mujoco.yaml", report), "identify_s": wall,
            "condition": report["condition"]}  # fmt: skip


def main() -> None:
    """Every arm's identification and closed loop; the table."""
    rows = []
    for name in ARMS:
        with tempfile.TemporaryDirectory(prefix="mixedctl-identify-") as tmp:
            rows.append(_arm(name, Path(tmp)))
        print(json.dumps(rows[-1]), flush=True)
    record = {"machine": machine(), "rows": rows}
    results = ROOT / "benchmarks" / "results"
    (results / "identification.json").write_text(json.dumps(record, indent=2) + "\n")
    lines = [
        "## Identification from simulated logs", "",
        f"`benchmarks/identification.py` ({host_text(record['machine'])}, "
        f"{record['machine']['cores']} cores): 1 kHz, 20-bit link and 17-bit motor encoders, "
        "the recommended controller on an excitation through random waypoints; the plant: "
        "stiffness -20 %, rotors, link masses and inertias +10 %, a tip payload of 10 % of the "
        "links' mass, motor friction, spring damping (docs/identification.md). Errors are the "
        "worst base parameter of each kind relative to the truth; sigma: each base "
        "parameter's error over its standard deviation. `identify`: the command's wall time, "
        "a child process.", "",
        "| arm | log | base parameters | condition | stiffness | rotor | viscous | sigma RMS "
        "/ max (beyond 3) | held-out error | identify |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]  # fmt: skip
    for r in rows:
        lines.append(
            f"| {r['arm']} | {r['seconds']:.0f} s | {r['rank']} | {r['condition']:.0f} | "
            f"{r['stiffness']:.1e} | {r['rotor']:.1e} | {r['viscous']:.1e} | "
            f"{r['sigma_rms']:.2f} / {r['sigma_max']:.2f} ({r['beyond_3']}) | "
            f"{r['held_out']:.1%} | {r['identify_s']:.1f} s |"
        )
    lines += ["", "The same excitations logged on MuJoCo (`mujoco --log`; the plant without "
              "Coulomb friction, which MuJoCo's has not), identified:", "",
              "| arm | condition | stiffness | rotor | viscous | sigma RMS / max (beyond 3) |",
              "| --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    for r in rows:
        m = r["mujoco"]
        lines.append(f"| {r['arm']} | {m['condition']:.0f} | {m['stiffness']:.1e} | "
                     f"{m['rotor']:.1e} | {m['viscous']:.1e} | {m['sigma_rms']:.2f} / "
                     f"{m['sigma_max']:.2f} ({m['beyond_3']}) |")  # fmt: skip
    lines += ["", "Torque-sensed (`scenarios/1khz_torque_sensors.yaml`: 17-bit motor encoders, "
              "0.01 N m joint torque sensors, no link encoder; the same plant), the excitation "
              f"alone and with `spring_dither`'s sines ({DITHER_TORQUE:g} N m of spring torque "
              "each, at half the springs' natural frequencies, at most 10 Hz; "
              "`excite --dither`), identified with the cutoff shown:", "",
              "| arm | dither [Hz] | cutoff | stiffness (alone) | stiffness | rotor | viscous | "
              "sigma RMS / max (beyond 3) | identify |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    for r in rows:
        sd, slow = r["sensed"]["dithered"], r["sensed"]["slow"]
        hz = ", ".join(f"{f:.2g}" for f in r["sensed"]["frequencies"])
        lines.append(f"| {r['arm']} | {hz} | {SENSED_CUTOFF[r['arm']]:g} Hz | "
                     f"{slow['stiffness']:.1e} | {sd['stiffness']:.1e} | {sd['rotor']:.1e} | "
                     f"{sd['viscous']:.1e} | {sd['sigma_rms']:.2f} / {sd['sigma_max']:.2f} "
                     f"({sd['beyond_3']}) | {sd['identify_s']:.1f} s |")  # fmt: skip
    lines += ["", "The dithered excitations logged on MuJoCo (`mujoco --log`, torque sensors, the "
              "plant without Coulomb friction), identified:", "",
              "| arm | stiffness | rotor | viscous | sigma RMS / max (beyond 3) |",
              "| --- | --- | --- | --- | --- |"]  # fmt: skip
    for r in rows:
        m = r["sensed"]["mujoco"]
        lines.append(f"| {r['arm']} | {m['stiffness']:.1e} | {m['rotor']:.1e} | "
                     f"{m['viscous']:.1e} | {m['sigma_rms']:.2f} / {m['sigma_max']:.2f} "
                     f"({m['beyond_3']}) |")  # fmt: skip
    lines += ["", "Identified, rebuilt, rerun on the true plant (`plant:`), along the shipped "
              "reference: the recommended controller's worst peak error [rad] built from each "
              "description.", "", "| arm | true parameters | identified | nominal |",
              "| --- | --- | --- | --- |"]  # fmt: skip
    for r in rows:
        if "peaks" in r:
            p = r["peaks"]
            lines.append(f"| {r['arm']} | {p['true']:.2e} | {p['identified']:.2e} "
                         f"({p['identified'] / p['true']:.2f}x) | {p['nominal']:.2e} "
                         f"({p['nominal'] / p['true']:.1f}x) |")  # fmt: skip
    (results / "identification.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
