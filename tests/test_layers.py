"""Layer rules of DESIGN.md: the engine never imports the GUI toolkit; the .importlinter contracts hold."""

import ast
import json
import pkgutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GUI_PACKAGES = {"PySide6", "pyqtgraph", "PyQt5", "PyQt6", "shiboken6", "OpenGL"}
ENGINE = ("glove", "assessment")


def imported_roots(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    roots = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            roots.add(node.module.split(".")[0])
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", "")) == "import_module":
            if node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
                roots.add(node.args[0].value.split(".")[0])
    return roots


def test_no_engine_source_file_imports_a_gui_toolkit():
    offenders = {}
    for package in ENGINE:
        for path in (ROOT / package).rglob("*.py"):
            bad = imported_roots(path) & GUI_PACKAGES
            if bad:
                offenders[str(path.relative_to(ROOT))] = sorted(bad)
    assert not offenders, f"engine modules import GUI packages: {offenders}"


def test_importing_every_engine_module_loads_no_gui_toolkit():
    modules = []
    for package in ENGINE:
        pkg_path = ROOT / package
        modules.append(package)
        modules += [m.name for m in pkgutil.walk_packages([str(pkg_path)], prefix=f"{package}.")]
    code = (
        "import importlib, json, sys\n"
        f"for m in {modules!r}: importlib.import_module(m)\n"
        f"print(json.dumps(sorted(set(k.split('.')[0] for k in sys.modules) & set({sorted(GUI_PACKAGES)!r}))))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == []


def test_the_layer_check_itself_catches_an_offender(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from PySide6 import QtCore\nimport pyqtgraph as pg\n")
    assert imported_roots(bad) >= {"PySide6", "pyqtgraph"}


# -- layer contracts (.importlinter, checked by import-linter over every import, lazy ones included) ---------

LINT_IMPORTS = Path(sys.executable).with_name("lint-imports")


def _lint_imports(cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(LINT_IMPORTS), "--no-cache", str(cwd / ".importlinter")], cwd=cwd, capture_output=True,
                          text=True, env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(cwd)})


def test_the_layer_contracts_hold():
    out = _lint_imports(ROOT)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-2000:]
    assert "BROKEN" not in out.stdout and out.stdout.count("KEPT") >= 4


def test_the_contracts_catch_an_upward_import_and_a_cycle(tmp_path):
    import shutil

    for package in ("glove", "assessment", "app", "resources"):
        shutil.copytree(ROOT / package, tmp_path / package,
                        ignore=shutil.ignore_patterns("__pycache__", "*.json", "*.png"))
    shutil.copy(ROOT / ".importlinter", tmp_path / ".importlinter")
    (tmp_path / "glove" / "upward.py").write_text("def f():\n    from assessment.storage import Database\n")
    (tmp_path / "assessment" / "metrics" / "cyclic.py").write_text("import assessment.protocols\n")
    (tmp_path / "assessment" / "protocols" / "cyclic.py").write_text("import assessment.metrics.cyclic\n")
    out = _lint_imports(tmp_path)
    assert out.returncode != 0
    assert "glove.upward -> assessment.storage" in out.stdout
    assert "No cycles are allowed in assessment." in out.stdout


def test_each_layer_lists_only_its_own_commands_and_benchmarks():
    """The tables are strings: a glove table naming an assessment module would slip past the import graph."""
    import importlib

    for layer, tables in {"glove": ("glove.cli:COMMANDS", "glove.benchmarks:BENCHMARKS"),
                          "assessment": ("assessment.cli:COMMANDS", "assessment.benchmarks:BENCHMARKS"),
                          "app": ("app.benchmarks:BENCHMARKS",)}.items():
        for table in tables:
            module, name = table.split(":")
            for command, (target, _help) in getattr(importlib.import_module(module), name).items():
                assert target.startswith(f"{layer}."), f"{table} lists {command} from {target}"


# -- the layout of glove/ (issue 12): a package a stage, only what every stage shares at the top --------------

# The loose modules the top of glove/ may hold: each is used by several stages (or by pyproject's version; messages.py:
# the marker of every stage's words for people, issue 17).
GLOVE_TOP_MODULES = {"__init__.py", "lazy_exports.py", "messages.py", "quaternion.py", "ranges.py", "version.py"}
COMMAND_PACKAGES = {"cli", "benchmarks"}  # commands sit on top of the libraries


def _glove_packages() -> set[str]:
    return {p.name for p in (ROOT / "glove").iterdir() if (p / "__init__.py").is_file()}


def test_the_top_of_glove_holds_packages_and_the_shared_modules_only():
    loose = {p.name for p in (ROOT / "glove").glob("*.py")}
    assert loose == GLOVE_TOP_MODULES, f"put it in the package of its stage: {sorted(loose - GLOVE_TOP_MODULES)}"
    strays = sorted(p.name for p in (ROOT / "glove").iterdir()
                    if p.is_dir() and p.name != "__pycache__" and not (p / "__init__.py").is_file())
    assert not strays, f"folders of glove/ that are not Python packages: {strays} (C firmware lives in firmware/)"
    assert (ROOT / "firmware" / "src" / "glove_protocol.c").is_file()


def test_every_library_package_of_glove_is_held_to_the_no_command_contract():
    """A new package of glove/ joins the contract that no library code imports a command (else it is not checked)."""
    import configparser

    config = configparser.ConfigParser()
    config.read(ROOT / ".importlinter")
    sources = set(config["importlinter:contract:no-library-imports-a-command"]["source_modules"].split())
    missing = sorted(f"glove.{p}" for p in _glove_packages() - COMMAND_PACKAGES if f"glove.{p}" not in sources)
    assert not missing, f"add to .importlinter's no-library-imports-a-command: {missing}"
