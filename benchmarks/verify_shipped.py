"""``mixedctl verify`` with its defaults on every shipped robot, side by side.

Each robot's command as a user runs it (``mixedctl verify robots/X.yaml --json``: both paths,
the description's step and a quarter of it, 1 s), its worst deviation from the linear error
dynamics against the 1e-8 tolerance, its exit code and wall time: the table of ``make bench``.
The same runs are a test (``tests/test_verify_shipped.py``, in ``make test-long``, which CI
runs after ``make test``).

Run: ``.venv/bin/python benchmarks/verify_shipped.py`` (writes ``results/verify_shipped.*``).
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from run import machine  # noqa: E402
from summary import host_text  # noqa: E402


def main() -> None:
    """Verify every shipped robot with the defaults and write the table."""
    rows = []
    with tempfile.TemporaryDirectory(prefix="mixedctl-verify-") as out:
        for path in sorted((ROOT / "robots").glob("*.yaml")):
            start = time.perf_counter()
            proc = subprocess.run([sys.executable, "-m", "mixedctl", "verify", str(path), "--json",
                                   "--out", out], capture_output=True, text=True)  # fmt: skip
            wall = time.perf_counter() - start
            data = json.loads(proc.stdout) if proc.stdout.strip() else {}
            rows.append({"robot": path.stem, "exit": proc.returncode, "wall_s": wall,
                         "worst": data.get("max_linearity_error"),
                         "checks": data.get("checks", [])})  # fmt: skip
            worst = rows[-1]["worst"]
            print(f"{path.stem:16s} exit {proc.returncode} worst {worst} {wall:.0f} s", flush=True)
    record = {"machine": machine(), "rows": rows}
    results = ROOT / "benchmarks" / "results"
    (results / "verify_shipped.json").write_text(json.dumps(record, indent=2) + "\n")
    lines = [f"`mixedctl verify` with its defaults on every shipped robot "
             f"({host_text(record['machine'])}, {record['machine']['cores']} cores); "
             "deviation from the linear error dynamics relative to the initial error, tolerance "
             "1e-8.", "", "| robot | exit | python h / h/4 | compiled h / h/4 | wall [s] |",
             "| --- | --- | --- | --- | --- |"]  # fmt: skip
    for row in rows:
        cells = {c["path"]: [] for c in row["checks"]}
        for c in row["checks"]:
            cells[c["path"]].append(f"{c['max_linearity_error']:.2e}")
        lines.append(
            f"| {row['robot']} | {row['exit']} | {' / '.join(cells.get('python', []))} | "
            f"{' / '.join(cells.get('compiled', []))} | {row['wall_s']:.0f} |"
        )
    (results / "verify_shipped.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
