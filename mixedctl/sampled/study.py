"""The ``montecarlo`` section of a scenario: what varies from sample to sample.

::

    montecarlo:
      controller: exact          # the study's controller (default: the scenario's first)
      compare: [rigid]           # controllers run on the same samples beside it
      perturb:                   # drawn per sample, on top of the scenario's mismatch
        link_mass: {normal: 0.05}        # relative error: standard deviation (a normal
                                         #   truncated at 3 sd), a number or one per joint
        link_inertia: {uniform: 0.1}     # relative error uniform in [-0.1, 0.1]
        stiffness: {normal: [0, 0.1]}
        rotor_inertia: {uniform: 0.05}
        payload_mass: {uniform: [0, 1.5]}     # [kg] uniform in the range (at mismatch's com)
        viscous: {uniform: [0, 0.2]}          # unmodeled friction, uniform in the range
        coulomb: {uniform: [0, 0.1]}          #   (every joint draws its own)
        spring_damping: {uniform: [0, 1]}
      bins: 100                  # time bins of the error envelopes
      worst: 3                   # worst samples whose trajectories are kept

Every sample also draws its own noise seed. Sample ``s``'s draws depend only on the study seed
and ``s`` (blocks of ``BLOCK`` samples, each from its own generator), never on how the study
is split between threads or workers, nor on the sample count.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ..model.reader import Reader

__all__ = ["ABSOLUTE", "RELATIVE", "Distribution", "Study", "parse_study"]

RELATIVE = ("link_mass", "link_inertia", "stiffness", "rotor_inertia")
ABSOLUTE = ("payload_mass", "viscous", "coulomb", "spring_damping")
_LIMIT = {"payload_mass": 1e4, "viscous": 1e6, "coulomb": 1e6, "spring_damping": 1e6}


@dataclass(frozen=True)
class Distribution:
    """One perturbed group.

    Attributes:
        kind: ``normal`` (relative, truncated at 3 sd) or ``uniform``.
        scale: per joint: the standard deviation or half-width (relative groups), or the
            range's low end (absolute groups).
        high: the range's high end per joint (absolute groups), else empty.
    """

    kind: str
    scale: tuple[float, ...]
    high: tuple[float, ...] = ()


@dataclass(frozen=True)
class Study:
    """A parsed ``montecarlo`` section.

    Attributes:
        controller: the controller, or ``None`` for the scenario's first.
        perturb: group name -> its distribution.
        bins: error-envelope time bins.
        worst: how many of the worst samples keep their trajectories.
        compare: controllers run on the same samples (same plants, same noise) beside it.
    """

    controller: str | None
    perturb: Mapping[str, Distribution]
    bins: int = 100
    worst: int = 3
    compare: tuple[str, ...] = ()


def parse_study(
    r: Reader, value: object, n: int, controllers: tuple[str, ...], *, known: tuple[str, ...]
) -> Study:
    """Validate the ``montecarlo`` mapping for a robot of ``n`` joints.

    ``controller`` is one of the scenario's ``controllers``; ``compare`` any of ``known``.
    """
    spec = r.mapping(
        value or {}, "montecarlo", ("controller", "perturb", "bins", "worst", "compare")
    )
    controller = spec.get("controller")
    if controller is not None:
        controller = r.choice(controller, "montecarlo.controller", controllers)
    groups = r.mapping(spec.get("perturb", {}) or {}, "montecarlo.perturb", RELATIVE + ABSOLUTE)
    perturb = {g: _distribution(r, groups[g], g, n) for g in groups}
    bins = r.integer(spec.get("bins", 100), "montecarlo.bins", low=1, high=10_000)
    worst = r.integer(spec.get("worst", 3), "montecarlo.worst", low=0, high=100)
    raw = spec.get("compare", [])
    if not isinstance(raw, list):
        raise r.fail("montecarlo.compare", f"must be a list of {', '.join(known)}")
    compare = tuple(r.choice(v, f"montecarlo.compare[{k}]", known) for k, v in enumerate(raw))
    main = controller or controllers[0]
    if main in compare or len(set(compare)) != len(compare):
        raise r.fail("montecarlo.compare", f"lists a controller twice (the study's is {main})")
    return Study(controller=controller, perturb=perturb, bins=bins, worst=worst, compare=compare)


def _distribution(r: Reader, value: object, group: str, n: int) -> Distribution:
    key = f"montecarlo.perturb.{group}"
    if group in ABSOLUTE:
        spec = r.mapping(value, key, ("uniform",))
        bounds = r.require(spec, "uniform", key)
        low, high = r.vector(bounds, f"{key}.uniform", 2, limit=_LIMIT[group])
        if not 0.0 <= low <= high:
            raise r.fail(f"{key}.uniform", "must be a range [low, high] with 0 <= low <= high")
        count = 1 if group == "payload_mass" else n  # (springs: the elastic joints only)
        return Distribution(kind="uniform", scale=(low,) * count, high=(high,) * count)
    spec = r.mapping(value, key, ("normal", "uniform"))
    if len(spec) != 1:
        raise r.fail(key, "must be one of {normal: sd} or {uniform: half_width}")
    kind = next(iter(spec))
    raw: Any = spec[kind]
    scale = r.per_joint(raw, f"{key}.{kind}", n, limit=10.0)
    # the parameter stays positive: 1 - 3 sd > 0 for the truncated normal, 1 - w > 0
    bound = 1.0 / 3.0 if kind == "normal" else 1.0
    for k, v in enumerate(scale):
        if not 0.0 <= v < bound:
            where = f"{key}.{kind}" + (f"[{k}]" if isinstance(raw, list) else "")
            raise r.fail(where, f"must be in [0, {bound:.3g}) (the parameter must stay > 0)")
    return Distribution(kind=kind, scale=scale)
