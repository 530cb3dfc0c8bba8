"""The package reads as the pipeline: each stage imports only the stages above it."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "mixedctl"
STAGES = [
    "model",
    "control",
    "sampled",
    "codegen",
    "identify",
    "sim",
    "embedded",
    "mujoco",
]  # the data flow, in order
TOP = {"errors", "files", "progress"}  # imported by every stage


def _internal_imports(path: Path) -> set[str]:
    """First component (below ``mixedctl``) of every internal module ``path`` imports."""
    rel = path.relative_to(PACKAGE).with_suffix("").parts
    here = list(rel[:-1])  # the package the module sits in
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[: len(here) - (node.level - 1)] if node.level > 1 else here
                parts = [*base, *(node.module.split(".") if node.module else [])]
                if not parts:  # `from .. import __version__`
                    continue
                found.add(parts[0])
            elif node.module and node.module.startswith("mixedctl."):
                found.add(node.module.split(".")[1])
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("mixedctl."):
                    found.add(alias.name.split(".")[1])
    return found


@pytest.mark.parametrize("stage", STAGES)
def test_stage_imports_only_earlier_stages(stage: str) -> None:
    allowed = set(STAGES[: STAGES.index(stage) + 1]) | TOP
    for path in sorted((PACKAGE / stage).glob("*.py")):
        bad = _internal_imports(path) - allowed
        assert not bad, f"{path.name} imports {sorted(bad)}, which come after {stage}"


def test_modules_stay_small() -> None:
    for path in PACKAGE.rglob("*.py"):
        n = len(path.read_text().splitlines())
        assert n <= 500, f"{path.relative_to(PACKAGE)} has {n} lines"


def test_codegen_does_not_import_a_simulator() -> None:
    for path in (PACKAGE / "codegen").glob("*.py"):
        assert "sim" not in _internal_imports(path), path.name


def test_no_stage_imports_the_command_layer() -> None:
    for stage in [*STAGES, *sorted(TOP)]:
        paths = [PACKAGE / f"{stage}.py"] if stage in TOP else (PACKAGE / stage).glob("*.py")
        for path in paths:
            assert "cli" not in _internal_imports(path), path.relative_to(PACKAGE)


def test_the_top_level_holds_only_the_stages() -> None:
    """Commands, reports and figures live in ``cli/``: the package's top level is the stages,
    the shared helpers and the entry point."""
    modules = {p.stem for p in PACKAGE.glob("*.py")} - {"__init__", "__main__"}
    packages = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").exists()}
    assert modules == TOP, sorted(modules - TOP)
    assert packages == {*STAGES, "cli"}, sorted(packages)
