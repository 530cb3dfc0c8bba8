"""The sampled loop's contract written once (``mixedctl/sampled/``), and checked inputs first.

The settings' layout, the fault codes and the controller kinds are one record each: the
generated C, the manifest, the scenario format and the command help are made from them (these
tests fail when one of them is retyped). Every refusal of a command's inputs that needs no
library comes before the build: on the 5R, whose controller and library take 20 s, each
refusal is timed and leaves nothing generated.
"""

from __future__ import annotations

import re
import time
from dataclasses import fields, replace
from pathlib import Path

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, Build, assert_one_line_error

from mixedctl.cli import main
from mixedctl.codegen.c_instances import template
from mixedctl.sampled.inputs import layout_of, loop_settings
from mixedctl.sampled.kinds import KINDS, NAMES, RECOMMENDED, build_kind, help_text
from mixedctl.sampled.layout import HEAD, Fault, Layout, LinkSource, LoopSettings
from mixedctl.sampled.scenario import CONTROLLERS, parse_scenario

FIVE = ROBOTS_DIR / "5r_mixed.yaml"


def _settings(layout: Layout, rng: np.random.Generator) -> LoopSettings:
    n_pos = layout.n + layout.ne
    return LoopSettings(
        T=1e-3, n_sub=7, exact=True, delay=True, alpha=0.25, sd_q=1e-4, sd_theta=2e-4,
        sd_qd=3e-3, sd_thetad=4e-3, midpoint=False, link_src=LinkSource.TORQUE, tau_res=0.02,
        tau_sd=0.01, tau_alpha=0.5, estimator=True, res_q=rng.random(layout.n),
        res_theta=rng.random(layout.ne), tau_limit=rng.random(layout.n),
        tau_offset=rng.random(layout.ne), gain=rng.random((layout.nx, n_pos)),
        p_est=rng.random(layout.n_par),
    )  # fmt: skip


def test_the_layout_packs_every_setting_once_and_reads_it_back(rng: np.random.Generator) -> None:
    layout = Layout(n=5, ne=3, n_par=36)
    s = _settings(layout, rng)
    sc = layout.pack(s)
    assert sc.size == layout.size
    back = layout.unpack(sc)
    for f in fields(LoopSettings):
        assert np.array_equal(np.asarray(getattr(back, f.name)), np.asarray(getattr(s, f.name)))
    # the offsets tile sc without gaps or overlaps, in the record's order
    offsets, sizes = layout.offsets(), layout.sizes()
    assert list(offsets) == [f.name for f in fields(LoopSettings)]
    ends = [offsets[k] + sizes[k] for k in offsets]
    assert [0, *ends[:-1]] == list(offsets.values()) and ends[-1] == layout.size
    with pytest.raises(ValueError, match="res_q: expected 5 entries, got 4"):
        layout.pack(replace(s, res_q=s.res_q[:4]))
    with pytest.raises(ValueError, match=rf"sc: expected \({layout.size},\)"):
        layout.unpack(sc[:-1])


def test_the_generated_c_reads_the_layout_by_name(shipped: Build) -> None:
    """The header's offsets, kinds, faults and link sources are the records' (no C retypes
    them), and the loop's C reads ``sc`` only through the named offsets."""
    prep, robot = shipped("2r_mixed")
    header = (robot.directory / "arm2r.h").read_text()
    macros = dict(re.findall(r"#define ARM2R_(\w+) (-?\d+)\b", header))
    layout = layout_of(prep.desc)
    for name, offset in layout.offsets().items():
        assert int(macros[f"SC_{name.upper()}"]) == offset, name
    assert int(macros["NSC"]) == layout.size == robot.dims["NSC"]
    for i, name in enumerate(NAMES):
        assert int(macros[f"KIND_{name.upper()}"]) == i
    for fault in Fault:
        assert int(macros[f"FAULT_{fault.name}"]) == fault
    for source in LinkSource:
        assert int(macros[f"LINK_{source.name}"]) == source
    assert [k["name"] for k in robot.manifest["sampled"]["kinds"]] == list(NAMES)
    assert robot.manifest["sampled"]["sc"] == layout.manifest()
    body = template("sampled_loop.c")
    assert not re.search(r"sc\[\d", body) and "sc + MX_SC_" in body
    source = (robot.directory / "arm2r.c").read_text()
    batch = source[source.index("batched sampled-data loop (W lanes)") :]
    assert not re.search(r"sc\[\d", batch)


def test_every_kind_is_one_row(shipped: Build) -> None:
    """The scenario's names, the help and the builders all come from ``KINDS``; a builder that
    disagrees with its row (predictor, windup) is refused."""
    prep, _ = shipped("2r_mixed")
    assert CONTROLLERS == NAMES == tuple(k.name for k in KINDS)
    assert sum(k.recommended for k in KINDS) == 1 and RECOMMENDED == "inverse"
    text = help_text()
    assert all(f"{k.name}" in text for k in KINDS)
    for row in KINDS:
        built = build_kind(row.name, prep.controller)
        assert (built.predictor is not None) == row.predictor and built.windup == row.windup
    with pytest.raises(ValueError, match="unknown controller 'lqr'"):
        build_kind("lqr", prep.controller)
    with pytest.raises(Exception, match="controllers"):
        parse_scenario({"controllers": ["lqr"]}, "s.yaml", n_joints=2)


def test_loop_settings_are_the_scenarios(shipped: Build) -> None:
    prep, _ = shipped("2r_mixed")
    sc = parse_scenario({"rate": 500, "delay": 1, "hold": "plain", "compensator": "euler",
                         "encoders": {"link": 4096, "motor": 1024},
                         "velocity": {"filter_hz": 100}, "torque_limit": [30, 20]},
                        "s.yaml", n_joints=2)  # fmt: skip
    s = loop_settings(sc, prep.desc)
    assert (s.T, s.n_sub, s.delay, s.midpoint, s.exact) == (2e-3, sc.plant_substeps, True,
                                                           False, False)  # fmt: skip
    assert s.link_src is LinkSource.ENCODER and not s.estimator
    assert 0 < s.alpha < 1 and list(s.tau_limit) == [30.0, 20.0]
    assert HEAD[0] == "T" and HEAD[-1] == "estimator"


# --- every refusal before the build: on the 5R, timed ----------------------------------------


def _scenario(tmp_path: Path, name: str, data: dict[str, object]) -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


REFUSALS = {
    "unknown key": ({"rate": 1000, "encoder": {"motor": 4096}}, "encoder"),
    "sensors": ({"rate": 1000, "link_position": "torque", "encoders": {"motor": 4096},
                 "torque_sensors": {"resolution": 0.01, "offset": [0.1, 0, 0, 0, 0]}},
                "torque_sensors.offset[0]"),
    "estimator gain": ({"rate": 1000, "encoders": {"motor": 4096, "link": 4096},
                        "estimator": {"torque_noise": 1e-30}}, "estimator.torque_noise"),
}  # fmt: skip


@pytest.mark.parametrize("command", ["simulate", "montecarlo", "mujoco"])
@pytest.mark.parametrize("kind", sorted(REFUSALS))
def test_every_refusal_comes_before_the_build(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], command: str, kind: str
) -> None:
    data, key = REFUSALS[kind]
    if command == "montecarlo" and kind == "estimator gain":
        key = "estimator"  # its loop has no estimator at all: refused by name
    path = _scenario(tmp_path, kind.replace(" ", "_"), data)
    out = tmp_path / "gen"
    argv = [command, str(FIVE), "--scenario", str(path), "--out", str(out)]
    if command == "montecarlo":
        argv += ["--samples", "8"]
    start = time.perf_counter()
    assert_one_line_error(capsys, argv, path=path, message=key, out_dir=out)
    elapsed = time.perf_counter() - start
    assert elapsed < 2.0, f"{command} refused {kind} after {elapsed:.1f} s"


def test_what_mujoco_cannot_hold_is_refused_before_the_build(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """MuJoCo's plant has no smoothed Coulomb friction, and a tip plane must be finite."""
    out = tmp_path / "gen"
    path = _scenario(tmp_path, "coulomb", {"rate": 1000, "friction": {"coulomb": 0.1}})
    for argv, where, message in (
        (["--scenario", str(path)], path, "friction.coulomb"),
        (["--plane", "nan"], Path("--plane"), "finite"),
    ):
        start = time.perf_counter()
        assert_one_line_error(capsys, ["mujoco", str(FIVE), *argv, "--out", str(out)],
                              path=where, message=message, out_dir=out)  # fmt: skip
        assert time.perf_counter() - start < 2.0
    assert main(["mujoco", str(FIVE), "--mjcf", str(tmp_path / "five.xml")]) == 0
    assert (tmp_path / "five.xml").read_text().startswith("<mujoco")


# --- the scenario format, specified once ------------------------------------------------------


def _spec_keys(spec: str) -> dict[str, set[str]]:
    """Top-level keys of the YAML spec and the sub-keys listed under (or inline after) each."""
    keys: dict[str, set[str]] = {}
    top = ""
    for line in spec.splitlines():
        m = re.match(r"^(\w+):\s*(\{[^}]*\})?", line)
        if m:
            top = m.group(1)
            inline = m.group(2) or ""
            keys[top] = set(re.findall(r"(\w+):", inline))
            continue
        sub = re.match(r"^  (\w+):", line)
        if sub and top:
            keys[top].add(sub.group(1))
    return keys


def test_the_scenario_format_is_specified_once() -> None:
    """The docs show the parser's own docstring, and it names exactly the keys the parser
    accepts (each section's too)."""
    import textwrap

    import mixedctl.sampled.scenario as scenario_module

    doc = scenario_module.__doc__ or ""
    spec = textwrap.dedent(doc.split("::\n\n", 1)[1].split("\n\n", 1)[0])
    page = (ROBOTS_DIR.parent / "docs" / "real_loop.md").read_text()
    start = page.index("```yaml\n", page.index("A scenario file")) + len("```yaml\n")
    assert page[start : page.index("```", start)] == spec.rstrip("\n") + "\n"
    keys = _spec_keys(spec)
    assert set(keys) == set(scenario_module._KEYS)
    assert keys["encoders"] == {"link", "linear", "motor"}
    assert keys["noise"] == {"q", "theta", "qd", "thetad"}
    assert keys["torque_sensors"] == set(scenario_module.TORQUE_SENSOR_DEFAULTS)
    assert keys["friction"] == {"viscous", "coulomb", "coulomb_speed", "spring_damping"}
    assert keys["mismatch"] == {"link_mass", "link_inertia", "stiffness", "rotor_inertia",
                                "payload"}  # fmt: skip
    # each documented key is accepted: a file of the spec's own values parses
    example = {k: v for k, v in yaml.safe_load(spec.replace("...", "null")).items()
               if k not in ("pd", "montecarlo", "estimator", "torque_sensors")}  # fmt: skip
    example["velocity"] = {"filter_hz": 200}
    parse_scenario(example, "spec.yaml", n_joints=2)
