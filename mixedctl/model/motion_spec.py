"""The ``trajectory`` section and the joints' ``limits`` and ``friction``: parsing, validation.

```yaml
trajectory:                 # a rest-to-rest move
  start: [0, 0]
  goal: [pi/2, pi/2]
  duration: 10
trajectory:                 # through waypoints at given times (or timed by the limits)
  waypoints: [[0, 0], [0.5, 0.2], [1.0, -0.3]]
  times: [0, 1.5, 4]        # optional: without it, from the velocity/acceleration limits
trajectory:
  csv: moves.csv            # header: t (optional), then every joint name; one row a knot
  dither:                   # optional, any form: sines on top (trajectory.dithered)
    fade: 1.0               # [s] rise and fall of their envelope (default 1)
    joints: {elbow: {frequency: 2.0, amplitude: 0.01}}   # [Hz], [rad or m]
```

Every form takes ``order`` (the derivatives that vanish at both ends and are continuous at
every knot; default: what the controller's chains need).
"""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..errors import DescriptionError
from .description import Dither, Joint, JointFriction, JointLimits, TrajectorySpec
from .expr import ExpressionError, parse_number
from .ranges import DITHER_AMPLITUDE, DITHER_FREQUENCY, FRICTION, LIMIT_POSITION, LIMIT_RATE
from .reader import Reader, kind, read_text

__all__ = [
    "FRICTION_KEYS",
    "LIMIT_KEYS",
    "check_within_limits",
    "parse_friction",
    "parse_limits",
    "parse_trajectory",
]

LIMIT_KEYS = ("lower", "upper", "velocity", "acceleration", "torque", "deflection")
FRICTION_KEYS = ("viscous", "coulomb")
MAX_WAYPOINTS = 1000
MAX_CSV_BYTES = 1 << 20


def parse_friction(
    reader: Reader, value: object, key: str, *, base: JointFriction | None = None
) -> JointFriction | None:
    """A joint's ``friction`` mapping (``viscous``, ``coulomb``), over ``base`` (a URDF's).

    ``None`` where both are 0 (no term in the model).
    """
    data = reader.mapping(value, key, FRICTION_KEYS)
    start = base or JointFriction()
    friction = JointFriction(
        viscous=reader.within(data.get("viscous", start.viscous), f"{key}.viscous", FRICTION),
        coulomb=reader.within(data.get("coulomb", start.coulomb), f"{key}.coulomb", FRICTION),
    )
    return None if friction == JointFriction() else friction


def parse_limits(
    reader: Reader, value: object, key: str, *, elastic: bool, base: JointLimits | None = None
) -> JointLimits:
    """A joint's ``limits`` mapping, over ``base`` (e.g. a URDF's ``<limit>``)."""
    data = reader.mapping(value, key, LIMIT_KEYS)
    out = dict(vars(base)) if base is not None else {}
    for name in ("lower", "upper"):
        if name in data:
            out[name] = reader.within(data[name], f"{key}.{name}", LIMIT_POSITION)
    for name in ("velocity", "acceleration", "torque", "deflection"):
        if name in data:
            out[name] = reader.within(data[name], f"{key}.{name}", LIMIT_RATE)
    if "deflection" in data and not elastic:
        raise reader.fail(f"{key}.deflection", "only an elastic joint has a deflection")
    limits = JointLimits(**out)
    if limits.lower is not None and limits.upper is not None and limits.lower >= limits.upper:
        raise reader.fail(f"{key}.upper", f"must be > lower ({limits.lower:g})")
    return limits


def parse_trajectory(
    reader: Reader, value: object, joints: Sequence[Joint], source: str
) -> TrajectorySpec:
    """The ``trajectory`` section, checked against the joints (count, position limits)."""
    keys = ("start", "goal", "duration", "waypoints", "times", "csv", "order", "dither")
    data = reader.mapping(value, "trajectory", keys)
    spec = _path(reader, data, joints, source)
    if "dither" not in data:
        return spec
    return replace(spec, dither=_dither(reader, data["dither"], joints))


def _dither(reader: Reader, value: object, joints: Sequence[Joint]) -> Dither:
    """``trajectory.dither``: a sine per named joint, their envelope's fade."""
    data = reader.mapping(value, "trajectory.dither", ("fade", "joints"))
    fade = reader.number(data.get("fade", 1.0), "trajectory.dither.fade", positive=True,
                         limit=1e6, smallest=1e-3)  # fmt: skip
    names = [j.name for j in joints]
    sines = reader.mapping(reader.require(data, "joints", "trajectory.dither"),
                           "trajectory.dither.joints", names)  # fmt: skip
    if not sines:
        raise reader.fail("trajectory.dither.joints", "must name at least one joint")
    frequency, amplitude = [0.0] * len(names), [0.0] * len(names)
    for name, sine in sines.items():
        key = f"trajectory.dither.joints.{name}"
        spec = reader.mapping(sine, key, ("frequency", "amplitude"))
        k = names.index(name)
        frequency[k] = reader.within(reader.require(spec, "frequency", key), f"{key}.frequency",
                                     DITHER_FREQUENCY)  # fmt: skip
        amplitude[k] = reader.within(reader.require(spec, "amplitude", key), f"{key}.amplitude",
                                     DITHER_AMPLITUDE)  # fmt: skip
    return Dither(frequency=tuple(frequency), amplitude=tuple(amplitude), fade=fade)


def _path(reader: Reader, data: Any, joints: Sequence[Joint], source: str) -> TrajectorySpec:
    """The path: a rest-to-rest move, inline waypoints or a CSV file's."""
    n = len(joints)
    forms = [f for f in ("start", "waypoints", "csv") if f in data]
    if len(forms) != 1:
        raise reader.fail("trajectory", "give exactly one of start/goal/duration, waypoints or csv")
    order = data.get("order")
    if order is not None and (
        isinstance(order, bool) or not isinstance(order, int) or not 1 <= order <= 20
    ):
        raise reader.fail("trajectory.order", "must be an integer from 1 to 20")
    if forms[0] == "start":
        for bad in ("times",):
            if bad in data:
                raise reader.fail(f"trajectory.{bad}", "not a rest-to-rest key (use waypoints)")
        start = reader.vector(
            reader.require(data, "start", "trajectory"), "trajectory.start", n, limit=1e6
        )
        goal = reader.vector(
            reader.require(data, "goal", "trajectory"), "trajectory.goal", n, limit=1e6
        )
        duration = reader.number(
            reader.require(data, "duration", "trajectory"),
            "trajectory.duration",
            positive=True,
            limit=1e6,
            smallest=1e-3,
        )
        spec = TrajectorySpec(
            waypoints=(tuple(start), tuple(goal)), times=(0.0, duration), order=order, source=source
        )
        _check_positions(reader, spec, joints, ("trajectory.start", "trajectory.goal"))
        return spec
    for bad in ("goal", "duration"):
        if bad in data:
            raise reader.fail(f"trajectory.{bad}", "a rest-to-rest key (use start with it)")
    if forms[0] == "waypoints":
        points, times = _inline(reader, data, n)
        where = source
    else:
        if "times" in data:
            raise reader.fail("trajectory.times", "the CSV file's t column holds the times")
        points, times, where = _csv(reader, data["csv"], joints, source)
    spec = TrajectorySpec(waypoints=points, times=times, order=order, source=where)
    keys_of = tuple(f"trajectory.waypoints[{k}]" for k in range(len(points)))
    if where != source:
        keys_of = tuple(f"row {k + 2}" for k in range(len(points)))
    _check_positions(Reader(where) if where != source else reader, spec, joints, keys_of)
    return spec


def _times(reader: Reader, values: list[float], key: str, count: int) -> tuple[float, ...]:
    if len(values) != count:
        raise reader.fail(key, f"must have {count} entries (one per waypoint), got {len(values)}")
    if values[0] < 0.0:
        raise reader.fail(f"{key}[0]", "must be >= 0")
    for k in range(1, count):
        if not values[k] - values[k - 1] >= 1e-3:
            raise reader.fail(
                f"{key}[{k}]",
                f"must exceed the previous time by at least 1e-3 s ({values[k]:g} after "
                f"{values[k - 1]:g}): times must increase",
            )
    return tuple(values)


def _inline(
    reader: Reader, data: Any, n: int
) -> tuple[tuple[tuple[float, ...], ...], tuple[float, ...] | None]:
    raw = data["waypoints"]
    if not isinstance(raw, list) or not 2 <= len(raw) <= MAX_WAYPOINTS:
        raise reader.fail(
            "trajectory.waypoints",
            f"must be a list of 2 to {MAX_WAYPOINTS} "
            f"waypoints (lists of {n} numbers), got {kind(raw)}",
        )
    points = tuple(
        tuple(reader.vector(p, f"trajectory.waypoints[{k}]", n, limit=1e6))
        for k, p in enumerate(raw)
    )
    if "times" not in data:
        return points, None
    raw_t = data["times"]
    if not isinstance(raw_t, list):
        raise reader.fail("trajectory.times", f"must be a list of numbers, got {kind(raw_t)}")
    values = [reader.number(v, f"trajectory.times[{k}]", limit=1e6) for k, v in enumerate(raw_t)]
    return points, _times(reader, values, "trajectory.times", len(points))


def _csv(
    reader: Reader, value: object, joints: Sequence[Joint], source: str
) -> tuple[tuple[tuple[float, ...], ...], tuple[float, ...] | None, str]:
    """Waypoints from a CSV file.

    A header (``t`` optional, then every joint name), one row per knot. Errors name the CSV
    file and the row (1 is the header) and column.
    """
    if not isinstance(value, str) or not value:
        raise reader.fail("trajectory.csv", "must be a file name (relative to this file)")
    path = Path(source).parent / value
    where = str(path)
    try:
        text = read_text(path, limit=MAX_CSV_BYTES, encoding="utf-8-sig")
    except OSError as exc:
        raise reader.fail("trajectory.csv", f"cannot read {where}: {exc.strerror or exc}") from None
    parser = csv.reader(io.StringIO(text, newline=""), strict=True)
    try:
        rows = [r for r in parser if r]
    except csv.Error as exc:
        raise DescriptionError(where, f"row {parser.line_num}", f"malformed CSV: {exc}") from None
    if not rows:
        raise DescriptionError(where, "", "empty: expected a header and at least 2 rows")
    header = [h.strip() for h in rows[0]]
    names = [j.name for j in joints]
    has_t = bool(header) and header[0] == "t"
    columns = header[1:] if has_t else header
    if sorted(columns) != sorted(names) or len(set(columns)) != len(columns):
        # what is wrong, in the joints' names only: never the file's text (a csv: path may
        # name any file; its first line is not echoed)
        missing = [n for n in names if n not in columns]
        extra = sum(c not in names for c in columns)
        repeated = len(columns) - len(set(columns))
        what = "; ".join(
            w
            for w in (
                f"missing {', '.join(missing)}" if missing else "",
                f"{extra} column(s) that name no joint" if extra else "",
                f"{repeated} repeated column(s)" if repeated else "",
            )
            if w
        )
        raise DescriptionError(
            where,
            "row 1",
            f"header must be t (optional) and every joint name once ({', '.join(names)}): {what}",
        )
    order = [columns.index(name) + (1 if has_t else 0) for name in names]
    body = rows[1:]
    if not 2 <= len(body) <= MAX_WAYPOINTS:
        raise DescriptionError(
            where, "", f"needs 2 to {MAX_WAYPOINTS} waypoint rows, got {len(body)}"
        )
    points, times = [], []
    for r, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise DescriptionError(
                where, f"row {r}", f"expected {len(header)} values, got {len(row)}"
            )
        values = []
        for c, cell in enumerate(row):
            try:
                number = parse_number(cell.strip())
            except ExpressionError as exc:
                raise DescriptionError(where, f"row {r}, column {header[c]}", str(exc)) from None
            if abs(number) > 1e6:
                raise DescriptionError(
                    where, f"row {r}, column {header[c]}", "magnitude must be <= 1e+06"
                )
            values.append(number)
        points.append(tuple(values[k] for k in order))
        if has_t:
            times.append(values[0])
    timed = _times(Reader(where), times, "column t", len(points)) if has_t else None
    return tuple(points), timed, where


def _check_positions(
    reader: Reader, spec: TrajectorySpec, joints: Sequence[Joint], keys: Sequence[str]
) -> None:
    for key, point in zip(keys, spec.waypoints, strict=True):
        problem = check_within_limits(point, joints)
        if problem:
            raise reader.fail(key, problem)


def check_within_limits(point: Sequence[float], joints: Sequence[Joint]) -> str:
    """Why ``point`` lies outside the joints' position limits, or ``""``."""
    for joint, value in zip(joints, point, strict=True):
        lim = joint.limits
        if lim is None:
            continue
        if lim.lower is not None and value < lim.lower:
            return f"{joint.name} = {value:g} is below its lower limit {lim.lower:g}"
        if lim.upper is not None and value > lim.upper:
            return f"{joint.name} = {value:g} is above its upper limit {lim.upper:g}"
    return ""
