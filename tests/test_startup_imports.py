"""Start-up (issue 18): the commands that read stored figures import no heavy library, and the packages whose
``__init__`` re-exports lazily (:mod:`glove.lazy_exports`) still give every name of their ``__all__``.

Which modules a command imports is deterministic, so that is what is tested here; the wall times are a
benchmark (``glove-rehab bench startup``), not a test.
"""

from __future__ import annotations

import importlib
import json
import subprocess
import sys
from pathlib import Path

import pytest

from glove.lazy_exports import lazy_exports
from tests.assessment import report_seed as seed

ROOT = Path(__file__).resolve().parents[1]
# Each costs 0.15-0.6 s to import; none is needed to read a stored session.
HEAVY = ("scipy", "numba", "matplotlib", "PySide6", "pyqtgraph", "psycopg", "glove.simulator", "glove.orientation")
LAZY_PACKAGES = ("assessment.metrics", "glove.synergy")

# Runs the command line in this process, then prints the heavy modules it left in sys.modules.
_RUN = ("import sys\nfrom app.cli import main\nrc = main(sys.argv[1:])\n"
        f"print('LOADED', *sorted(m for m in {HEAVY!r} if m in sys.modules))\nsys.exit(rc)\n")


def _run(*argv: str) -> tuple[str, set[str]]:
    out = subprocess.run([sys.executable, "-c", _RUN, *argv], cwd=ROOT, capture_output=True, text=True, check=True)
    *lines, last = out.stdout.splitlines()
    assert last.startswith("LOADED")
    return "\n".join(lines), set(last.split()[1:])


@pytest.fixture(scope="module")
def seeded_db(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("startup") / "seed.db"
    seed.seed(path)
    return path


def test_history_json_reads_six_sessions_without_scipy_numba_qt_or_matplotlib(seeded_db):
    text, loaded = _run("history", "--patient", seed.PATIENT, "--db", str(seeded_db), "--json")
    doc = json.loads(text)
    assert len(doc["sessions"]) == len(seed.DAYS)  # the summaries were computed, not skipped
    assert all(set(s["tam"]) == {"index", "middle", "ring", "little"} for s in doc["sessions"])
    assert loaded == set()


def test_history_program_show_and_sync_status_import_no_heavy_library(seeded_db):
    text, loaded = _run("history", "--patient", seed.PATIENT, "--db", str(seeded_db))
    assert f"patient {seed.PATIENT}: {len(seed.DAYS)} session(s)" in text
    assert loaded == set()
    text, loaded = _run("program", "show", "--patient", seed.PATIENT, "--db", str(seeded_db))
    assert loaded == set()
    text, loaded = _run("sync", "--status", "--db", str(seeded_db))
    assert "no clinic server" in text
    assert loaded == set()


def test_a_repetition_analysed_still_imports_scipy():
    """The lazy imports move scipy to where it is used, they do not lose it: the filter still runs."""
    code = ("import sys, numpy as np\nfrom assessment.metrics import lowpass\nassert 'scipy' not in sys.modules\n"
            "x = np.sin(np.linspace(0, 20, 500))[:, None] + 0.1 * np.cos(np.linspace(0, 900, 500))[:, None]\n"
            "y = lowpass(x, 100.0, 6.0)\nprint('scipy.signal' in sys.modules, float(np.abs(y - x).max()))\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    imported, change = out.stdout.split()
    assert imported == "True" and float(change) > 0.05  # the 143 Hz ripple was filtered out


_ALL_NAMES = """
import importlib, json, pkgutil, sys, types
pkg = importlib.import_module(sys.argv[1])
# The hard case first: every submodule imported, so any name shared with a submodule would be bound to it.
subs = [importlib.import_module(f"{pkg.__name__}.{m.name}") for m in pkgutil.iter_modules(pkg.__path__)]
bad = []
for name in pkg.__all__:
    value = getattr(pkg, name)
    exec(f"from {pkg.__name__} import {name} as again")
    if isinstance(value, types.ModuleType) or again is not value or name not in dir(pkg):
        bad.append(name)
    elif not any(vars(s).get(name) is value for s in subs):
        bad.append(name)  # not the object its module defines
print(json.dumps({"bad": bad, "n": len(pkg.__all__)}))
"""


@pytest.mark.parametrize("package", LAZY_PACKAGES)
def test_every_name_of_a_lazy_package_imports_as_its_modules_object(package):
    out = subprocess.run([sys.executable, "-c", _ALL_NAMES, package], cwd=ROOT, capture_output=True, text=True,
                         check=True)
    result = json.loads(out.stdout)
    assert result["n"] > 5
    assert result["bad"] == []


@pytest.mark.parametrize("package", LAZY_PACKAGES)
def test_a_name_not_exported_is_an_attribute_error(package):
    pkg = importlib.import_module(package)
    assert not hasattr(pkg, "no_such_name")
    with pytest.raises(AttributeError, match="no_such_name"):
        getattr(pkg, "no_such_name")


def test_lazy_exports_refuses_a_name_twice_or_a_name_of_a_submodule():
    with pytest.raises(ValueError, match="both"):
        lazy_exports("p", {"p.a": ("x",), "p.b": ("x", "y")})
    with pytest.raises(ValueError, match="submodules"):
        lazy_exports("p", {"p.sparc": "sparc"})


def test_bench_startup_times_a_fresh_process_and_refuses_a_failed_command(tmp_path):
    from app.benchmarks.startup import ROOT as BENCH_ROOT
    from app.benchmarks.startup import best_of, run_once

    fig = best_of(["--version"], BENCH_ROOT, 2)
    assert 0.0 < fig["wall_s"] < 30.0 and 5.0 < fig["rss_mib"] < 2000.0
    with pytest.raises(RuntimeError, match="exited 1"):
        run_once(["history", "--patient", "nobody", "--db", str(tmp_path / "absent.db")], BENCH_ROOT)
