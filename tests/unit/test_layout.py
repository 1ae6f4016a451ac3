"""The package's data flows one way: every module imports only its own or earlier stages.

The stages in order, as the README's stage table lists them. A module may import within its own
stage (a package's modules) and from any earlier one, at module level or inside a function;
``if TYPE_CHECKING:`` imports (annotations only) are exempt.
"""

import ast
import itertools
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src" / "uavflight"

#: stage -> the modules (dotted, under uavflight) or packages (ending in '.', the package and all
#: its modules) in it; the README's stage table says the same (test_readme_stage_table_is_stages)
STAGES: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("foundations", ("units", "errors", "fields", "yamlfile", "outputs", "parallel")),
    ("spec", ("spec.",)),
    ("book", ("atmosphere", "book")),
    ("models", ("geometry", "aero", "propulsion.", "predict")),
    ("JSBSim files", ("jsbsim_xml.", "autopilot", "generate")),
    ("aircraft", ("model",)),
    ("boundary", ("properties", "fdm")),
    ("plans", ("plan",)),
    ("results", ("results", "figures")),
    ("executor", ("executor", "export")),
    ("maneuvers", ("maneuvers",)),
    ("identification", ("identify",)),
    ("comparison", ("compare", "table")),
    ("flight tests", ("flighttest.",)),
    ("main job", ("mission",)),
    ("validation", ("validate.",)),
    ("reports", ("plots", "report")),
    ("sweeps", ("sweep.",)),
    ("command line", ("pytest_plugin", "progress", "cli", "__main__")),
)


def _stage_of(module: str) -> int | None:
    for i, (_, members) in enumerate(STAGES):
        for m in members:
            if module == m or (m.endswith(".") and (module.startswith(m) or module == m[:-1])):
                return i
    return None


def _modules() -> list[str]:
    out = []
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        if parts:
            out.append(".".join(parts))
    return out


def _imports(module: str) -> list[tuple[int, str]]:
    """(line, imported uavflight module) for every import outside ``if TYPE_CHECKING:``."""
    path = SRC / (module.replace(".", "/") + ".py")
    if not path.exists():
        path = SRC / module.replace(".", "/") / "__init__.py"
    tree = ast.parse(path.read_text())
    package = module.split(".")[:-1] if path.name != "__init__.py" else module.split(".")
    skip: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            skip |= {id(n) for n in ast.walk(node)}
    found = []
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - (node.level - 1)] if node.level > 1 else package
                target = ".".join([*base, *([node.module] if node.module else [])])
                names = [target] if node.module else [".".join([*base, a.name]) for a in node.names]
            elif node.module and node.module.startswith("uavflight"):
                names = [node.module.removeprefix("uavflight").lstrip(".")]
            else:
                continue
            # "from .x import y" where y is itself a module of the package
            for a in node.names:
                sub = f"{names[0]}.{a.name}" if names[0] else a.name
                if sub in MODULES:
                    names.append(sub)
            found += [(node.lineno, n) for n in names if n]
        elif isinstance(node, ast.Import):
            found += [(node.lineno, a.name.removeprefix("uavflight.")) for a in node.names
                      if a.name.startswith("uavflight.")]
    return found


MODULES = _modules()


def test_every_module_has_a_stage():
    assert [m for m in MODULES if _stage_of(m) is None] == []


@pytest.mark.parametrize("module", MODULES)
def test_a_module_imports_only_its_own_and_earlier_stages(module):
    own = _stage_of(module)
    later = [(line, name, STAGES[_stage_of(name)][0]) for line, name in _imports(module)
             if _stage_of(name) is not None and _stage_of(name) > own]
    assert later == [], f"{module} ({STAGES[own][0]}) imports later stages: {later}"


def _readme_stages() -> list[tuple[str, frozenset[str]]]:
    """The README's stage table, each row's stage and its modules spelt as in :data:`STAGES`
    (``x.py`` is ``x``, a package ``x/`` is ``x.``; a directory that is no package, as package
    data, is not a module)."""
    lines = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    start = lines.index("| stage | module | what |") + 2  # past the header and its rule
    rows = []
    for line in itertools.takewhile(lambda s: s.startswith("|"), lines[start:]):
        stage, modules, _ = (cell.strip() for cell in line.strip("|").split("|", 2))
        names = set()
        for entry in re.findall(r"`([^`]+)`", modules):
            if entry.endswith(".py"):
                names.add(entry.removesuffix(".py").replace("/", "."))
            elif (SRC / entry / "__init__.py").exists():
                names.add(entry.rstrip("/").replace("/", ".") + ".")
        rows.append((stage, frozenset(names)))
    return rows


def test_readme_stage_table_is_stages():
    """The README's table states the order this file enforces: the same stages in the same order,
    each with the same modules."""
    def shown(row):
        return "no row" if row is None else f"{row[0]}: {', '.join(sorted(row[1]))}"

    stages = [(stage, frozenset(members)) for stage, members in STAGES]
    differ = [f"row {i + 1}: README {shown(r)} | STAGES {shown(s)}"
              for i, (r, s) in enumerate(itertools.zip_longest(_readme_stages(), stages)) if r != s]
    assert differ == [], "the README's stage table and STAGES disagree:\n" + "\n".join(differ)


def test_reports_and_comparison_import_no_simulator():
    """Reports, plots and the comparison read results; they never pull in jsbsim or the flying."""
    flying = {"fdm", "executor", "maneuvers", "export"}
    for module in ("results", "figures", "compare", "plots", "report"):
        assert flying.isdisjoint(n for _, n in _imports(module)), module
