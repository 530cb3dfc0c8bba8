"""The loop's log from a ROS 2 bag (rosbag2, SQLite or MCAP) of ``sensor_msgs/JointState``.

A drive on ROS 2 publishes what it measures and applies as ``JointState`` messages, one per
control period on each topic, all stamped alike. A small mapping file says which field of
which topic is which of the log's columns (``sampled/log.py``), and how the messages name
the joints where they do not use the description's names:

```yaml
q: {topic: /joint_states, field: position}      # link positions (every joint that has one)
theta: {topic: /motor_states, field: position}  # motor positions, link side of the gear
tau: {topic: /motor_states, field: effort}      # the torques applied, link side of the gear
tauJ: {topic: /joint_states, field: effort}     # joint torque sensors (optional)
names: {elbow_motor: elbow}                     # optional: a message's name -> the joint's
```

Values are in the model's units (rad, m, N m, N); a rigid joint's motor position and torque
sensor are left out (its motor is its link: ``q``). Rows are the header stamps of the
messages, each needing every column; ``t`` is the stamp from the first one [s]. The bag is
read through ``rosbags`` (pure Python, no ROS install) and checked as a CSV log is.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import DescriptionError
from ..model.description import RobotDescription
from ..model.reader import Reader, read_text
from ..model.strict_yaml import load_yaml
from .log import MAX_LOG_BYTES, LogError, LoopLog, check_header

__all__ = ["is_bag", "read_bag"]

KINDS = ("q", "theta", "tau", "tauJ")
FIELDS = ("position", "velocity", "effort")


def is_bag(path: Path) -> bool:
    """Whether ``path`` is a rosbag2 (its folder, or its ``.db3`` or ``.mcap`` file)."""
    return path.is_dir() or path.suffix in (".db3", ".mcap")


def _mapping(path: Path) -> tuple[dict[str, tuple[str, str]], dict[str, str]]:
    """``(kind -> (topic, field), message name -> joint)`` of the mapping file."""
    source = str(path)
    try:
        text = read_text(path, limit=1 << 16)
    except OSError as exc:
        raise DescriptionError(source, "", f"cannot read file: {exc.strerror or exc}") from None
    r = Reader(source)
    top = r.mapping(load_yaml(text, source), "", (*KINDS, "names"))
    kinds = {}
    for kind in KINDS:
        if kind not in top:
            if kind == "tauJ":
                continue
            raise r.fail(kind, "missing (which topic and field it is read from)")
        spec = r.mapping(top[kind], kind, ("topic", "field"))
        topic = r.require(spec, "topic", kind)
        if not isinstance(topic, str) or not topic.startswith("/"):
            raise r.fail(f"{kind}.topic", "must be a topic name such as /joint_states")
        kinds[kind] = (topic, r.choice(r.require(spec, "field", kind), f"{kind}.field", FIELDS))
    raw = top.get("names", {}) or {}
    if not isinstance(raw, Mapping) or not all(isinstance(v, str) for v in raw.values()):
        raise r.fail("names", "must map a message's joint names to the description's")
    return kinds, {str(k): str(v) for k, v in raw.items()}


def _size(path: Path) -> int:
    files = [p for p in path.rglob("*") if p.is_file()] if path.is_dir() else [path]
    return sum(p.stat().st_size for p in files)


def read_bag(
    path: Path, desc: RobotDescription, *, topics: Path, rate: float | None = None
) -> LoopLog:
    """The log of the rosbag2 at ``path`` through the mapping file ``topics``.

    Raises:
        DescriptionError: a bad mapping file (its key named).
        LogError: one line naming the bag and the topic, joint or stamp.
    """
    try:
        from rosbags.highlevel import AnyReader  # here: only bag logs need it
    except ImportError:  # pragma: no cover - make install has it
        raise LogError(f"{path}: a rosbag2 log needs rosbags (pip install .[ros])") from None

    kinds, renames = _mapping(topics)
    try:
        size = _size(path)
    except OSError as exc:
        raise LogError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if size > MAX_LOG_BYTES:
        raise LogError(f"{path}: size: {size} bytes, over the {MAX_LOG_BYTES} a log may have")
    joints = {j.name for j in desc.joints}
    rigid = {j.name for j in desc.joints if not j.elastic}
    rows: dict[int, dict[str, float]] = {}
    wanted = {topic for topic, _ in kinds.values()}
    try:
        with AnyReader([path]) as reader:
            connections = [c for c in reader.connections if c.topic in wanted]
            missing = wanted - {c.topic for c in connections}
            if missing:
                raise LogError(f"{path}: topic {sorted(missing)[0]}: not in the bag ({topics})")
            for c in connections:
                if c.msgtype != "sensor_msgs/msg/JointState":
                    raise LogError(f"{path}: topic {c.topic}: {c.msgtype}, not JointState")
            for connection, _, raw in reader.messages(connections=connections):
                message: Any = reader.deserialize(raw, connection.msgtype)
                stamp = int(message.header.stamp.sec) * 10**9 + int(message.header.stamp.nanosec)
                row = rows.setdefault(stamp, {})
                for kind, (topic, field) in kinds.items():
                    if topic != connection.topic:
                        continue
                    values = np.asarray(getattr(message, field), dtype=float)
                    for name, value in zip(message.name, values, strict=False):
                        joint = renames.get(name, name)
                        if joint not in joints:
                            raise LogError(f"{path}: topic {topic}: joint {name!r} is not the "
                                           f"description's (names: in {topics})")  # fmt: skip
                        if kind in ("theta", "tauJ") and joint in rigid:
                            continue  # a rigid joint's motor is its link: its q is the log's
                        column = f"{kind}_{joint}"
                        if column in row:  # two readings of one period: neither is dropped
                            raise LogError(f"{path}: topic {topic}, stamp {_seconds(stamp)} "
                                           f"s: {column} twice (a message repeated?)")  # fmt: skip
                        row[column] = float(value)
    except LogError:
        raise
    except Exception as exc:  # rosbags' own errors: a folder that is no bag, a broken file
        raise LogError(f"{path}: cannot read as a rosbag2: {exc}") from None
    return _log(path, desc, rows, rate)


def _seconds(stamp: int) -> str:
    """A header stamp [ns] as seconds, every digit exact (a double holds 16 of its 19)."""
    sign = "-" if stamp < 0 else ""
    return f"{sign}{abs(stamp) // 10**9}.{abs(stamp) % 10**9:09d}"


def _log(
    path: Path, desc: RobotDescription, rows: Mapping[int, dict[str, float]], rate: float | None
) -> LoopLog:
    """The rows by stamp as a checked log."""
    if len(rows) < 2:
        raise LogError(f"{path}: rows: {len(rows)} stamp(s); a log needs at least two periods")
    stamps = sorted(rows)
    present = set().union(*(set(r) for r in rows.values()))
    order = [f"{kind}_{j.name}" for kind in KINDS for j in desc.joints]
    header = ("t", *(c for c in order if c in present))
    check_header(path, header, desc)
    values = np.empty((len(stamps), len(header)))
    for k, stamp in enumerate(stamps):
        row = rows[stamp]
        absent = [c for c in header[1:] if c not in row]
        if absent:
            raise LogError(f"{path}: stamp {_seconds(stamp)} s: no {absent[0]} (every period "
                           "needs a message on every mapped topic)")  # fmt: skip
        values[k, 0] = (stamp - stamps[0]) * 1e-9
        values[k, 1:] = [row[c] for c in header[1:]]
    bad = np.argwhere(~np.isfinite(values))
    if bad.size:
        k, c = bad[0]
        raise LogError(f"{path}: stamp {_seconds(stamps[k])} s, {header[c]}: not finite")
    steps = np.diff(np.array(stamps, dtype=np.int64))
    period = int(sorted(steps.tolist())[len(steps) // 2])  # the median step [ns]
    uneven = np.flatnonzero(np.abs(steps - period) > max(1, period // 10**6))
    if uneven.size:
        at = stamps[int(uneven[0]) + 1]
        raise LogError(f"{path}: stamp {_seconds(at)} s: step {steps[uneven[0]] * 1e-9:.6g} s, the "
                       f"log's period is {period * 1e-9:.6g} s")  # fmt: skip
    if rate is not None and abs(period * 1e-9 * rate - 1) > 1e-6:
        raise LogError(f"{path}: period {period * 1e-9:.6g} s, the loop's rate is {rate:g} Hz")
    return LoopLog(columns=header, values=values)
