"""The layout keeps its layers: what each package may import (as its ``__init__`` says), that
nothing in ``driveirl/`` imports SUMO, and the size limits of the house (issue 17)."""
from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SUMO = ("libsumo", "traci", "sumolib")
TOP = ("driveirl.api", "driveirl.geometry", "driveirl.runlog", "driveirl.argtypes", "driveirl.yamlfile")

# package -> the module prefixes it may import (its own always allowed)
DRIVEIRL_RULES = {
    "driveirl.planning": TOP,
    "driveirl.baselines": TOP + ("driveirl.planning",),
    "driveirl.learning": TOP + ("driveirl.planning",),
    "driveirl.evaluation": ("driveirl",),
}
# DAgger rounds roll the policy out with eval-cf's replay, the planner built by name
LEARNING_EXCEPTIONS = {("driveirl.learning.augment", "driveirl.evaluation.carfollow"),
                       ("driveirl.learning.cache", "driveirl.registry")}
COSIM_FORBIDDEN = {
    "cosim.sumo": ("cosim.closed_loop", "cosim.reports", "cosim.metrics", "cosim.run", "cosim.suite"),
    "cosim.scenarios": ("cosim.closed_loop", "cosim.reports", "cosim.metrics", "cosim.run", "cosim.suite"),
    "cosim.closed_loop": ("cosim.reports", "cosim.run", "cosim.suite", "cosim.cli"),
    "cosim.reports": ("cosim.closed_loop", "cosim.run", "cosim.suite", "cosim.cli"),
    "cosim.metrics": ("cosim.closed_loop", "cosim.reports", "cosim.sumo", "cosim.scenarios"),
}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports_of(path: Path) -> set[str]:
    """Every module a file imports, at the top or inside functions (``from a import b`` gives
    ``a.b`` when that is a module, else ``a``)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for a in node.names:
                sub = f"{node.module}.{a.name}"
                as_path = ROOT / sub.replace(".", "/")
                out.add(sub if as_path.with_suffix(".py").is_file() or as_path.is_dir() else node.module)
    return out


def modules(pkg: str) -> dict[str, set[str]]:
    return {module_name(p): imports_of(p) for p in sorted((ROOT / pkg).rglob("*.py"))}


def within(name: str, prefixes) -> bool:
    return any(name == p or name.startswith(p + ".") for p in prefixes)


def test_imports_follow_the_layers():
    bad = []
    for mod, imps in modules("driveirl").items():
        for imp in imps:
            if within(imp, SUMO) or within(imp, ("cosim",)):
                bad.append(f"{mod} imports {imp}")
        rule = next((r for pkg, r in DRIVEIRL_RULES.items() if within(mod, (pkg,))), None)
        if mod in TOP:
            rule = TOP
        if rule is None:
            continue
        own = ".".join(mod.split(".")[:2])
        for imp in imps:
            if within(imp, ("driveirl",)) and not within(imp, rule + (own,)) \
                    and (mod, imp) not in LEARNING_EXCEPTIONS:
                bad.append(f"{mod} imports {imp}")
    for mod, imps in modules("cosim").items():
        for pkg, forbidden in COSIM_FORBIDDEN.items():
            if within(mod, (pkg,)):
                bad += [f"{mod} imports {imp}" for imp in imps if within(imp, forbidden)]
    assert not bad, "\n".join(bad)


def test_layer_checker_sees_a_violation(tmp_path):
    """The checker itself: a lazy import inside a function is found."""
    p = tmp_path / "m.py"
    p.write_text("def f():\n    from driveirl.learning.train import train\n    import libsumo\n")
    assert {"driveirl.learning.train", "libsumo"} <= imports_of(p)


def test_planner_runs_without_learning_evaluation_or_sumo():
    """Building the shipped DriveIRL planner by name loads no learning, evaluation or SUMO module."""
    code = ("import sys\n"
            "from driveirl.registry import make_planner\n"
            "make_planner('driveirl', {})\n"
            "bad = [m for m in sys.modules if m.split('.')[0] in ('libsumo', 'traci', 'sumolib', 'cosim')\n"
            "       or m.startswith(('driveirl.learning', 'driveirl.evaluation', 'driveirl.baselines'))]\n"
            "print(bad)\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr


def test_house_sizes():
    top = sorted(p.name for p in (ROOT / "driveirl").glob("*.py"))
    assert len(top) <= 8, top
    long = [f"{p.relative_to(ROOT)}: {n}" for pkg in ("driveirl", "cosim") for p in (ROOT / pkg).rglob("*.py")
            if (n := len(p.read_text().splitlines())) > 600]
    assert not long, long


@pytest.mark.parametrize("pkg", sorted(module_name(p.parent) for top in ("driveirl", "cosim")
                                       for p in (ROOT / top).rglob("__init__.py")))
def test_every_package_says_what_lives_there(pkg):
    doc = ast.get_docstring(ast.parse((ROOT / pkg.replace(".", "/") / "__init__.py").read_text()))
    assert doc and "import" in doc.lower(), f"{pkg}/__init__.py: no docstring saying what it may import"
