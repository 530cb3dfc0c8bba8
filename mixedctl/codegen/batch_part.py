"""The library part of the batched Monte Carlo loop: lane functions and the loop.

It is compiled on its own with ``build.BATCH_FLAGS`` (``artifacts.batch_flags``): ``-O2``, at
which gcc 12 vectorizes every lane function for AVX2 and AVX-512 (``tests/test_simd_widths.py``;
``-O3`` made the 2R study 1.3 % faster, within the noise, and the 7-joint arm's part 1.24x
slower to compile, side by side), ``-march=native`` for the host's widest SIMD registers
(the build key then names the host's CPU, see ``build.cpu_signature``), no floating-point
contraction (a fused multiply-add rounds differently from the one-sample loop) and no ``errno``
from ``sqrt`` (which lets ``sqrt`` vectorize; its value is the same).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from ..control.loop_controllers import LoopController
from ..model.parametric import ParametricPlant
from ..sampled.layout import Layout
from .c_templates import jet_function
from .lanes_c import emit_lanes
from .parts import Part
from .sampled_batch_c import BatchKind, batch_header, batch_source
from .sampled_c import Sensing

__all__ = ["LANES", "BatchCode", "batch_part"]

# samples per call: two AVX-512 registers, four AVX2 ones (benchmarks/montecarlo.py measures 8-32;
# on AVX2, interleaved, 8 lanes took 1.11x and 32 lanes 0.99x the time of 16)
LANES = 16


@dataclass(frozen=True)
class BatchCode:
    """The batch part and what the manifest says of it.

    Attributes:
        part: the C part.
        header: its header block.
        interface: manifest entry ``batch`` (lanes, which functions run in SIMD lanes).
    """

    part: Part
    header: str
    interface: dict[str, Any]


def batch_part(
    index: int,
    name: str,
    dims: dict[str, int],
    *,
    plant: ParametricPlant,
    kinds: Sequence[LoopController],
    sensing: Sensing,
    preamble: str,
    declarations: str,
    layout: Layout,
) -> BatchCode:
    """The part ``index``: ``<name>_sampled_batch`` and everything it calls in lanes."""
    lanes = f"{name.upper()}_LANES"
    plant_c = emit_lanes(
        plant.f_x_dot, f"{name}_bxdp", lanes=lanes, hoisted=2, call=plant.f_x_dot.name()
    )
    functions = [plant_c.source]
    vectorized = {"plant": plant_c.vectorized}
    batch_kinds = []
    for i, k in enumerate(kinds):
        ctrl = emit_lanes(k.f, f"{name}_bk{i}", lanes=lanes, shared=(2, 3), call=k.f.name())
        functions.append(ctrl.source)
        vectorized[k.name] = ctrl.vectorized
        pred_name = None
        if k.predictor is not None:
            pred = emit_lanes(
                k.predictor, f"{name}_bp{i}", lanes=lanes, shared=(1, 2), call=k.predictor.name()
            )
            functions.append(pred.source)
            vectorized[f"{k.name} predictor"] = pred.vectorized
            pred_name = f"{name}_bp{i}"
        batch_kinds.append(
            BatchKind(
                controller=f"{name}_bk{i}", predictor=pred_name, chains=k.chains, windup=k.windup
            )
        )
    # the lanes are a double simulator: a single-precision build of the source leaves them out
    source = (
        preamble
        + "#if !MIXEDCTL_SINGLE\n#include <stdint.h>\n"
        + declarations
        + f"#ifndef {lanes}\n#define {lanes} {LANES}\n#endif\n"
        + "\n".join(functions)
        + jet_function(f"{name}_b", dims)
        + batch_source(name, dims, batch_kinds, n_pre=plant_c.n_pre, sensing=sensing, layout=layout)
        + "#endif /* !MIXEDCTL_SINGLE */\n"
    )
    return BatchCode(
        part=Part(index=index, label="batch", ops=0, source=source),
        header=batch_header(name, dims),
        interface={
            "lanes": LANES,
            "nstat": 3 * dims["N"] + 1,
            "simd": vectorized,
            "plant_hoisted": plant_c.n_pre,
        },
    )
