"""Exported functions of the host library: as built, against CasADi's own C at -O2.

The library compiles each part at its own level (``codegen/parts.py``): a part of more than
``COLD_OPS`` operations at -O1 with its large functions' bodies written as chains
(``c_export``), the others at the library's -O2. What a ``ctypes`` or ``casadi.external``
caller gets is measured here: each exported function of a chained part, called in a C loop
through the built library, against the same function generated alone by CasADi's
``CodeGenerator`` and compiled at -O2 (the "every exported function at -O2" of the issue), the
same driver and inputs, the two interleaved over rounds; the ratio is as built / CasADi -O2
(below 1: the library's function is the faster). Inputs: the matched state and the
reference's jet halfway through the move (gains from the poles), so every value is finite.

A third library is the same source with its chained parts at -O2 instead of -O1 (what the
letter of "every exported function at -O2" would build), compiled by the library build's own
``compile_shared``; its compile time and its functions' times, interleaved with the other two,
say what -O2 would buy on the chains.

Run: ``python benchmarks/exported.py`` (writes ``results/exported.json``; part of make bench).
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "benchmarks")]
from large import seven_description  # noqa: E402
from run import RESULTS, WORK, machine  # noqa: E402
from summary import host_text  # noqa: E402

from mixedctl.codegen.artifacts import batch_flags, generate_and_build, part_levels  # noqa: E402
from mixedctl.codegen.build import compile_shared, compiler_config  # noqa: E402
from mixedctl.codegen.c_export import CHAINS_MACRO  # noqa: E402
from mixedctl.codegen.generate import GeneratedCode, generate_code  # noqa: E402
from mixedctl.control.prepare import prepare  # noqa: E402
from mixedctl.model.linalg import count_operations  # noqa: E402

ROBOTS = ["ur5_mixed", "ur5_elastic", "panda_elastic", "planar_EEEEEEE"]
SHIPPED = sorted(p.stem for p in (ROOT / "robots").glob("*.yaml"))
ROUNDS = 7

# one function called in a loop; its inputs read from a binary file (the same for both builds)
DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
typedef long long casadi_int;
int FN(const double** arg, double** res, casadi_int* iw, double* w, int mem);
static const int sizes_in[] = {SIZES_IN};
static const int sizes_out[] = {SIZES_OUT};
int main(int argc, char** argv) {
  static double in[N_IN][MAX_IN], out[N_OUT][MAX_OUT], w[SZ_W + 1];
  static casadi_int iw[SZ_IW + 1];
  const double* arg[SZ_ARG + N_IN];
  double* res[SZ_RES + N_OUT];
  FILE* f = fopen(argv[1], "rb");
  long reps = atol(argv[2]), r;
  int i;
  struct timespec t0, t1;
  double sink = 0;
  for (i = 0; i < N_IN; ++i) {
    if (fread(in[i], sizeof(double), sizes_in[i], f) != (size_t)sizes_in[i]) return 2;
    arg[i] = in[i];
  }
  fclose(f);
  for (i = 0; i < N_OUT; ++i) res[i] = out[i];
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (r = 0; r < reps; ++r) {
    FN(arg, res, iw, w, 0);
    sink += out[0][0];
    in[0][0] += 1e-300 * sink; /* a dependence: no call can be hoisted */
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  printf("%.1f %d\n", 1e9 * ((t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec)) / reps,
         sizes_out[0] > 0 && sink == sink);
  return 0;
}
"""


def _driver(work: Path, f: ca.Function, symbol: str, library: Path, tag: str) -> Path:
    sizes_in = [max(1, f.numel_in(i)) for i in range(f.n_in())]
    sizes_out = [max(1, f.numel_out(o)) for o in range(f.n_out())]
    macros = {"FN": symbol, "N_IN": f.n_in(), "MAX_IN": max(sizes_in), "N_OUT": f.n_out(),
              "MAX_OUT": max(sizes_out), "SZ_W": f.sz_w(), "SZ_IW": f.sz_iw(),
              "SZ_ARG": f.sz_arg(), "SZ_RES": f.sz_res(),
              "SIZES_IN": ",".join(map(str, sizes_in)),
              "SIZES_OUT": ",".join(map(str, sizes_out))}  # fmt: skip
    src = work / "driver.c"
    src.write_text(DRIVER)
    exe = work / f"driver_{symbol}_{tag}"
    subprocess.run(["cc", "-std=c99", "-O2", "-D_POSIX_C_SOURCE=199309L",
                    *(f"-D{k}={v}" for k, v in macros.items()), str(src), str(library),
                    f"-Wl,-rpath,{library.parent}", "-lm", "-o", str(exe)], check=True)  # fmt: skip
    return exe


def _casadi_o2(work: Path, f: ca.Function) -> Path:
    """``f`` generated alone by CasADi and compiled at -O2 (the library's other flags)."""
    gen = ca.CodeGenerator(f"{f.name()}_alone.c", {"with_header": False})
    gen.add(f)
    gen.generate(str(work) + "/")
    library = work / f"lib{f.name()}_alone.so"
    subprocess.run(["cc", "-std=c99", "-O2", "-fPIC", "-shared", "-ffp-contract=off",
                    str(work / f"{f.name()}_alone.c"), "-o", str(library), "-lm"],
                   check=True)  # fmt: skip
    return library


def _inputs(prep: Any, f: ca.Function) -> list[np.ndarray]:
    c = prep.controller
    t = 0.5 * float(prep.reference.knots[-1])
    ref = np.asarray(prep.reference.jet(t, c.chain_length))
    x, xi = (np.asarray(v, dtype=float).ravel() for v in c.f_matched(ref[:, :-1]))
    by_name = {"x": x, "xi": xi, "X": np.concatenate([x, xi]), "ref": ref,
               "gains": prep.gains, "h": np.array([1e-4]), "t": np.array([t])}  # fmt: skip
    out = []
    for i in range(f.n_in()):
        value = by_name.get(f.name_in(i))
        shape = (f.size1_in(i), f.size2_in(i))
        if value is None or np.size(value) < f.numel_in(i):
            value = np.zeros(shape)
        value = np.resize(np.asarray(value, dtype=float), shape) if np.size(value) else value
        out.append(np.asarray(value).ravel(order="F"))
    return out


def _description(robot: str, work: Path) -> Path:
    """A shipped robot's description, or the 7-joint planar arm of ``large.py``."""
    if robot.startswith("planar_"):
        return seven_description(robot.removeprefix("planar_"), work)
    return ROOT / "robots" / f"{robot}.yaml"


def _part_of(source: str, symbol: str) -> int:
    """The ``MIXEDCTL_PART`` that defines the exported ``symbol``."""
    definition = source.index(f"CASADI_SYMBOL_EXPORT int {symbol}(")
    guard = source.rindex("MIXEDCTL_PART == ", 0, definition) + len("MIXEDCTL_PART == ")
    return int(source[guard : source.index(" ", guard)])


# rounds of the two builds' compile times, interleaved (the machine's load drifts)
COMPILE_ROUNDS = 3


def _compile(source: str, name: str, levels: list[tuple[int, str]], code: GeneratedCode,
             library: Path) -> float:  # fmt: skip
    """Seconds to compile ``source``'s parts at ``levels`` into ``library`` (the library
    build's own ``compile_shared``: both cores, the chains defined).
    """
    compiler = compiler_config()
    with tempfile.TemporaryDirectory(dir=library.parent) as tmp:
        private = Path(tmp) / f"{name}.c"
        private.write_text(source)
        start = time.perf_counter()
        compile_shared(private, library, compiler, defines={CHAINS_MACRO: "1"}, parts=levels,
                       part_flags=batch_flags(code, compiler))  # fmt: skip
        return time.perf_counter() - start


def _chained_at_o2(source: str, code: GeneratedCode, name: str,
                   work: Path) -> tuple[Path, list[float], list[float]]:  # fmt: skip
    """The source with its chained parts at -O2 (the rest as built), and the compile times
    of that build and of the library's own levels, interleaved.
    """
    levels = part_levels(code, compiler_config())
    parts = {int(p["index"]): p for p in code.interface["parts"]}
    o2 = [(k, "-O2" if parts[k]["chained"] and level == "-O1" else level) for k, level in levels]
    library = work / f"lib{name}_chained_o2.so"
    built: list[float] = []
    chained_o2: list[float] = []
    for _ in range(COMPILE_ROUNDS):
        built.append(_compile(source, name, levels, code, work / "as_built_again.so"))
        chained_o2.append(_compile(source, name, o2, code, library))
    return library, built, chained_o2


def bench_robot(robot: str) -> dict[str, Any]:
    work = WORK / "exported" / robot
    work.mkdir(parents=True, exist_ok=True)
    prep = prepare(_description(robot, work))
    report = generate_and_build(prep, out_root=work, stem="lib")
    name = prep.desc.name
    # the build's own source and parts (generated once, by the build)
    source = (report.directory / f"{name}.c").read_text()
    code = GeneratedCode(name=name, files={}, interface={"parts": report.manifest["parts"]})
    levels = dict(part_levels(code, compiler_config()))
    o2_library, built_s, o2_s = _chained_at_o2(source, code, name, work)
    parts = {int(p["index"]): p for p in report.manifest["parts"]}
    c = prep.controller
    graphs = {f"{name}_controller": c.f_controller, f"{name}_jet": c.f_jet,
              f"{name}_matched": c.f_matched}  # fmt: skip
    rows = []
    for symbol, f in graphs.items():
        part = parts[_part_of(source, symbol)]
        inputs = _inputs(prep, f)
        blob = work / f"{symbol}.bin"
        blob.write_bytes(b"".join(a.astype("<f8").tobytes() for a in inputs))
        exes = {"lib": _driver(work, f, symbol, report.library, "lib"),
                "alone": _driver(work, f, symbol, _casadi_o2(work, f), "alone")}  # fmt: skip
        if part["chained"]:
            exes["o2"] = _driver(work, f, symbol, o2_library, "o2")
        reps = max(200, int(4e6 / max(1, count_operations(f))))
        ns: dict[str, list[float]] = {tag: [] for tag in exes}
        for _ in range(ROUNDS):
            for tag, exe in exes.items():
                out = subprocess.run([str(exe), str(blob), str(reps)], capture_output=True,
                                     text=True, check=True).stdout.split()  # fmt: skip
                ns[tag].append(float(out[0]))
        ratios = [a / b for a, b in zip(ns["lib"], ns["alone"], strict=True)]
        rows.append({"function": symbol, "ops": count_operations(f), "part": part["label"],
                     "level": levels[int(part["index"])], "chained": bool(part["chained"]),
                     "library_ns": statistics.median(ns["lib"]),
                     "casadi_o2_ns": statistics.median(ns["alone"]),
                     "ratio": statistics.median(ratios)})  # fmt: skip
        if "o2" in ns:
            rows[-1]["chained_o2_ns"] = statistics.median(ns["o2"])
            rows[-1]["o2_ratio"] = statistics.median(
                [a / b for a, b in zip(ns["o2"], ns["lib"], strict=True)]
            )
    return {"robot": robot, "rows": rows, "parts": report.manifest["parts"],
            "levels": {str(k): v for k, v in levels.items()},
            "compile_s": statistics.median(built_s), "chained_o2_compile_s": statistics.median(o2_s),
            "compile_ratio": statistics.median([a / b for a, b in zip(o2_s, built_s, strict=True)]),
            "cores": os.cpu_count()}  # fmt: skip


def levels_of_every_robot() -> list[dict[str, Any]]:
    """Each part's operations and level, for every shipped robot and the 7-joint planar arm."""
    rows = []
    for robot in [*SHIPPED, "planar_EEEEEEE"]:
        work = WORK / "exported" / robot
        work.mkdir(parents=True, exist_ok=True)
        code = generate_code(prepare(_description(robot, work)).controller)
        parts = {int(p["index"]): p for p in code.interface["parts"]}
        levels = sorted(part_levels(code, compiler_config()))
        lanes = batch_flags(code, compiler_config())  # the Monte Carlo lanes' own flags
        rows.append({"robot": robot, "parts": [
            {"label": parts[k]["label"], "ops": parts[k]["ops"],
             "level": " ".join(lanes[k]) if k in lanes else level,
             "chained": parts[k]["chained"]} for k, level in levels]})  # fmt: skip
    return rows


def markdown(results: dict[str, Any]) -> list[str]:
    m = results["machine"]  # where the run was measured
    lines = [
        "## 10. Exported functions of the host library (issue 27)", "",
        f"`benchmarks/exported.py` (host {host_text(m)}, {m['cores']} cores). "
        "Each function called in a C loop through the library as `mixedctl codegen` builds it, "
        "against the same function generated alone by CasADi and compiled at `-O2 "
        "-ffp-contract=off` (what every exported function at -O2 would give), one driver, "
        "the same inputs (the matched state and jet halfway through the move), the two "
        f"interleaved over {results['rounds']} rounds; medians, ratio as built / CasADi -O2 "
        "(below 1: the library's is faster). A part of more than 20,000 operations is "
        "compiled at -O1 with its large functions written as chains of small ones "
        "(`c_export`; the library's build defines `MIXEDCTL_CHAINS`, and a firmware build of "
        "the same file, without it, runs CasADi's bodies); the others at -O2.", "",
        "| robot | function | ops | part (level) | as built | CasADi -O2 | ratio | chain at -O2 "
        "| chain -O2 / as built |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]  # fmt: skip
    for entry in results["robots"]:
        for row in entry["rows"]:
            level = row["level"] + (", chained" if row["chained"] else "")
            o2 = (f"{row['chained_o2_ns'] / 1e3:.2f} us | {row['o2_ratio']:.2f}"
                  if "chained_o2_ns" in row else "- | -")  # fmt: skip
            lines.append(f"| {entry['robot']} | `{row['function']}` | {row['ops']:,} | "
                         f"{row['part']} ({level}) | {row['library_ns'] / 1e3:.2f} us | "
                         f"{row['casadi_o2_ns'] / 1e3:.2f} us | {row['ratio']:.2f} | {o2} |")  # fmt: skip
    if all("compile_s" in e for e in results["robots"]):
        lines += ["", f"Compiling the library's parts (the same source, every core, "
                  f"{COMPILE_ROUNDS} interleaved rounds, medians and the median of the pairs' "
                  "ratios): as built, and with the chained parts at -O2:", "",
                  "| robot | as built | chained parts at -O2 | ratio |",
                  "| --- | --- | --- | --- |"]  # fmt: skip
        for e in results["robots"]:
            lines.append(f"| {e['robot']} | {e['compile_s']:.1f} s | "
                         f"{e['chained_o2_compile_s']:.1f} s | "
                         f"{e['compile_ratio']:.2f}x |")  # fmt: skip
    lines += ["", "Every part's level (operations; `-O0` would mark a part too large to chain):",
              "", "| robot | parts |", "| --- | --- |"]  # fmt: skip
    for entry in results["levels"]:
        parts = ", ".join(f"{p['label']} {p['ops']:,} `{p['level']}`" for p in entry["parts"])
        lines.append(f"| {entry['robot']} | {parts} |")
    return lines


def main() -> None:
    results = {"machine": machine(), "rounds": ROUNDS, "robots": [bench_robot(r) for r in ROBOTS],
               "levels": levels_of_every_robot()}  # fmt: skip
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "exported.json").write_text(json.dumps(results, indent=1))
    lines = markdown(results)
    (RESULTS / "exported.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
