"""Reliability, third round: the URDF, sidecar, CSV and YAML inputs.

Each test names its fault class; each failed on the code before the fix (a wrong model with
exit 0, a traceback, or a message echoing a file's content). Bad input is one line naming the
file and the key or element, exit 2, and nothing written.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml
from helpers import ROBOTS_DIR

from mixedctl.cli import main
from mixedctl.errors import DescriptionError
from mixedctl.model.loader import load_description, parse_description

ARM = ROBOTS_DIR / "2r_mixed.yaml"

_LINK = """<link name="{name}"><inertial><origin xyz="{cx} 0 0"/><mass value="{mass}"/>
  <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>"""
_JOINT = """<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>
  <origin xyz="{x} 0 0" rpy="{rpy}"/><axis xyz="{axis}"/>
  <limit lower="{lower}" upper="{upper}" velocity="{velocity}" effort="{effort}"/></joint>"""


def _urdf(**over: Any) -> str:
    """A two-link arm, base -> l1 -> l2 (joints j1, j2); ``over`` replaces any field."""
    f: dict[str, Any] = {"m1": "2", "m2": "1", "ixx": "0.01", "j1": "j1", "j2": "j2",
                         "axis": "0 0 1", "x2": "0.5", "rpy": "0 0 0", "lower": "-2",
                         "upper": "2", "velocity": "3", "effort": "50", "extra": ""}  # fmt: skip
    f.update(over)
    links = [
        '<link name="base"/>',
        _LINK.format(name="l1", cx="0.2", mass=f["m1"], ixx=f["ixx"]),
        _LINK.format(name="l2", cx="0.2", mass=f["m2"], ixx="0.01"),
    ]
    joints = [
        _JOINT.format(name=f["j1"], parent="base", child="l1", x="0", rpy="0 0 0", axis="0 0 1",
                      lower="-2", upper="2", velocity="3", effort="50"),
        _JOINT.format(name=f["j2"], parent="l1", child="l2", x=f["x2"], rpy=f["rpy"],
                      axis=f["axis"], lower=f["lower"], upper=f["upper"],
                      velocity=f["velocity"], effort=f["effort"]),
    ]  # fmt: skip
    return '<robot name="two">\n' + "\n".join([*links, *joints, f["extra"]]) + "\n</robot>\n"


def _described(tmp: Path, text: str, actuators: Any = None, **top: Any) -> Path:
    """``tmp/arm.urdf`` holding ``text`` and its sidecar description ``tmp/two.yaml``."""
    (tmp / "arm.urdf").write_text(text)
    default = {"j2": {"elastic": True, "stiffness": 1000,
                      "motor": {"rotor_inertia": 0.01, "gear_ratio": 10}}}  # fmt: skip
    data: dict[str, Any] = {"name": "two", "urdf": "arm.urdf", "base": "base", "tip": "l2",
                            "actuators": default if actuators is None else actuators}  # fmt: skip
    data.update(top)
    path = tmp / "two.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _refused(
    capsys: pytest.CaptureFixture[str], path: Path, *needles: str, command: str = "analyze"
) -> str:
    """``mixedctl <command> path``: exit 2, one line holding every needle, nothing written."""
    out = path.parent / "out"
    args = [command, str(path)] + (["--out", str(out)] if command == "codegen" else [])
    code = main(args)
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert code == 2, err
    assert len(lines) == 1, err
    for needle in needles:
        assert needle in lines[0], lines[0]
    assert not out.exists() or not any(out.rglob("*.[ch]"))
    return lines[0]


def test_the_template_is_accepted(tmp_path: Path) -> None:
    desc = load_description(_described(tmp_path, _urdf()))
    assert [j.name for j in desc.joints] == ["j1", "j2"] and desc.joints[1].elastic


# --- wrong model with exit 0 ----------------------------------------------------------------


@pytest.mark.parametrize("first", [True, False])
def test_link_with_two_parent_joints_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], first: bool
) -> None:
    """l2 the child of j2 and of j3: which one moved it depended on the XML's order."""
    extra = _JOINT.format(name="j3", parent="base", child="l2", x="0.3", rpy="0 0 0",
                          axis="0 1 0", lower="-1", upper="1", velocity="1",
                          effort="1")  # fmt: skip
    text = _urdf(extra=extra)
    if first:  # j3 before j2 in the file
        j2 = text[text.index('<joint name="j2"') : text.index("</joint>", text.index('"j2"')) + 8]
        text = text.replace(j2, "").replace(extra, extra + "\n" + j2)
    _refused(capsys, _described(tmp_path, text), "arm.urdf", "child", "'l2'", "tree")


def test_duplicate_urdf_joint_and_link_names_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _refused(capsys, _described(tmp_path, _urdf(j1="j2")), "joint[j2]", "duplicate joint name")
    text = _urdf().replace('<link name="base"/>', '<link name="base"/><link name="base"/>')
    _refused(capsys, _described(tmp_path, text), "link[base]", "duplicate link name")


@pytest.mark.parametrize(
    "name", ["a*/ int x; /*", "j 2", "2j", "j\u00e9", "a" * 65, "defaults", "j-2", "j.2"]
)
def test_joint_names_are_identifiers_in_both_routes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], name: str
) -> None:
    """A name holding */ reached the generated header; 'defaults' is the sidecar's own key."""
    xml_name = name.replace("&", "&amp;").replace('"', "&quot;")
    path = _described(tmp_path, _urdf(j2=xml_name), actuators={})
    _refused(capsys, path, "arm.urdf", ".name", command="codegen")
    data = yaml.safe_load(ARM.read_text())
    data["joints"][1]["name"] = name
    with pytest.raises(DescriptionError, match=r"joints\[1\]\.name"):
        parse_description(data, "x.yaml")


# (URDF text, YAML value, accepted): one range for both routes
MASSES = [("2", 2.0, True), ("0", 0.0, False), ("1e7", 1e7, False), ("-1", -1.0, False),
          ("1e-7", 1e-7, False), ("1000000", 1e6, True)]  # fmt: skip


@pytest.mark.parametrize(("text", "value", "accepted"), MASSES)
def test_link_masses_share_the_yaml_range(
    tmp_path: Path, text: str, value: float, accepted: bool
) -> None:
    path = _described(tmp_path, _urdf(m2=text))
    data = yaml.safe_load(ARM.read_text())
    data["joints"][1]["link"]["mass"] = value
    outcomes = []
    for load in (lambda: load_description(path), lambda: parse_description(data, "x.yaml")):
        try:
            load()
            outcomes.append(True)
        except DescriptionError as exc:
            assert "mass" in str(exc), exc
            outcomes.append(False)
    assert outcomes == [accepted, accepted]


@pytest.mark.parametrize("text", ["1_0", "\u0661", "inf", "nan", "0x10", "1e", "+-1", "1,5"])
def test_urdf_numbers_are_ascii_decimals(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str
) -> None:
    """float() reads '1_0' as 10 and Arabic-Indic digits as digits: a silent model."""
    _refused(capsys, _described(tmp_path, _urdf(m2=text)), "link[l2].inertial.mass")
    data = yaml.safe_load(ARM.read_text())
    data["joints"][1]["link"]["mass"] = text
    if text not in ("inf", "nan"):  # (those two are YAML strings refused as not finite too)
        with pytest.raises(DescriptionError, match=r"joints\[1\]\.link\.mass"):
            parse_description(data, "x.yaml")


@pytest.mark.parametrize(
    ("over", "needle"),
    [({"lower": "1", "upper": "-1"}, "limit.upper"), ({"velocity": "-3"}, "limit.velocity"),
     ({"effort": "-50"}, "limit.effort"), ({"upper": "1e7"}, "limit.upper")],
)  # fmt: skip
def test_bad_urdf_limits_are_refused_not_dropped(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], over: dict[str, str], needle: str
) -> None:
    _refused(capsys, _described(tmp_path, _urdf(**over)), f"joint[j2].{needle}")


def test_urdf_zero_rates_and_equal_bounds_mean_not_given(tmp_path: Path) -> None:
    desc = load_description(_described(tmp_path, _urdf(lower="0", upper="0", velocity="0")))
    limits = desc.joints[1].limits
    assert limits is not None and limits.lower is None and limits.velocity is None
    assert limits.torque == 50.0
    assert any("no position range" in note for note in desc.notes)


# --- tracebacks where one line is due ------------------------------------------------------


@pytest.mark.parametrize("end", ["parent", "child"])
def test_joint_naming_an_undeclared_link(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], end: str
) -> None:
    text = _urdf().replace(f'<{end} link="{"l1" if end == "parent" else "l2"}"/>',
                           f'<{end} link="ghost"/>')  # fmt: skip
    _refused(capsys, _described(tmp_path, text), f"joint[j2].{end}", "'ghost'", "not declared")
    missing = _urdf().replace('<parent link="l1"/>', "")
    _refused(capsys, _described(tmp_path, missing), "joint[j2].parent", "missing")


@pytest.mark.parametrize("motor", [5, None, "fast", [1, 2], True])
@pytest.mark.parametrize("where", ["own", "defaults"])
def test_sidecar_motor_must_be_a_mapping(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], motor: Any, where: str
) -> None:
    actuators: dict[str, Any] = {"j2": {"elastic": True, "stiffness": 1000}}
    if where == "own":
        actuators["j2"]["motor"] = motor
        key = "actuators.j2.motor"
    else:
        actuators["defaults"] = {"motor": motor}
        key = "actuators.defaults.motor"
    _refused(capsys, _described(tmp_path, _urdf(), actuators), key, "mapping")


def test_nul_byte_in_a_urdf_or_csv_path(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _described(tmp_path, _urdf(), urdf="arm\0.urdf")
    _refused(capsys, path, "urdf", "NUL")
    data = yaml.safe_load(ARM.read_text())
    data["trajectory"] = {"csv": "moves\0.csv"}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(data))
    _refused(capsys, tmp_path / "c.yaml", "trajectory.csv", "NUL")


@pytest.mark.parametrize(
    ("over", "needle"),
    [({"ixx": "1e308"}, "link[l1].inertial.inertia.ixx"), ({"axis": "1e308 0 0"}, "joint[j2].axis"),
     ({"axis": "0 1e308 1e308"}, "joint[j2].axis"), ({"x2": "1e308"}, "joint[j2].origin.xyz"),
     ({"rpy": "1e308 0 0"}, "joint[j2].origin.rpy"), ({"m1": "1e308"}, "link[l1].inertial.mass")],
)  # fmt: skip
def test_overflowing_urdf_values_blame_their_element(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], over: dict[str, str], needle: str
) -> None:
    """1e308 printed numpy overflow warnings (errors here: filterwarnings) or blamed the
    sidecar's actuators.j2.motor.axis for the URDF's axis."""
    line = _refused(capsys, _described(tmp_path, _urdf(**over)), "arm.urdf", needle)
    assert "actuators" not in line


def test_csv_header_error_does_not_echo_the_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    secret = tmp_path / "secret.txt"
    secret.write_text("admin:XK7Q-s3cr3t-TOKEN:19000:0:99999:7:::\nline two\n")
    data = yaml.safe_load(ARM.read_text())
    data["trajectory"] = {"csv": str(secret)}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(data))
    line = _refused(capsys, tmp_path / "c.yaml", "row 1", "missing shoulder, elbow")
    assert "s3cr3t" not in line and "admin" not in line


# --- left from the second round: the YAML path ---------------------------------------------


@pytest.mark.parametrize("encoding", ["nul", "utf-16-le", "utf-16-be"])
def test_nul_bytes_and_utf16_without_bom(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], encoding: str
) -> None:
    text = ARM.read_text()
    path = tmp_path / "d.yaml"
    if encoding == "nul":
        path.write_bytes(text.replace("elastic: true", "elastic: tr\0ue", 1).encode())
        _refused(capsys, path, "d.yaml", "NUL")
    else:
        path.write_bytes(text.encode(encoding))
        _refused(capsys, path, "d.yaml", "UTF-16")


@pytest.mark.parametrize("where", ["stiffness", "list"])
def test_five_thousand_digit_integer_names_its_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], where: str
) -> None:
    data = copy.deepcopy(yaml.safe_load(ARM.read_text()))
    if where == "stiffness":
        data["joints"][1]["stiffness"] = 7
        key = "joints[1].stiffness"
    else:
        data["simulation"]["initial_q"] = [0, 7]
        key = "simulation.initial_q[1]"
    text = yaml.safe_dump(data).replace(": 7\n", ": " + "7" * 5000 + "\n").replace(
        "- 7\n", "- " + "7" * 5000 + "\n")  # fmt: skip
    path = tmp_path / "d.yaml"
    path.write_text(text)
    _refused(capsys, path, key, "5000 digits")
