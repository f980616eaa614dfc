"""Smoke test of the built desktop program (``make package`` -> dist/glove-rehab/); CI builds it first."""

import json
import os
import subprocess
from pathlib import Path

import pytest

from glove.version import __version__

ROOT = Path(__file__).resolve().parents[2]
PROGRAM = ROOT / "dist" / "glove-rehab" / ("glove-rehab.exe" if os.name == "nt" else "glove-rehab")

pytestmark = pytest.mark.skipif(not PROGRAM.exists(), reason="no desktop build: run `make package` first (CI does)")


def run(*args, tmp_path):
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen", "HOME": str(tmp_path)}
    return subprocess.run([str(PROGRAM), *args], capture_output=True, text=True, timeout=300, env=env, cwd=tmp_path)


def test_built_program_reports_its_version(tmp_path):
    out = run("--version", tmp_path=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == f"glove-rehab {__version__}"


@pytest.fixture(scope="module")
def built_session(tmp_path_factory):
    """One headless session of the built program (a simulated glove, one repetition): its folder and output.
    Shared by the tests that read it, since each run of the bundle costs about 25 s."""
    tmp_path = tmp_path_factory.mktemp("bundle")
    out = run("session", "--headless", "--patient", "Smoke Test", "--protocol", "fist_clench", "--reps", "1",
              "--source", "sim://?layout=reduced&seed=3", "--db", str(tmp_path / "sessions.db"), "--json",
              tmp_path=tmp_path)
    return tmp_path, out


def test_built_program_runs_a_short_headless_session_from_the_simulated_glove(built_session):
    tmp_path, out = built_session
    db = tmp_path / "sessions.db"
    assert out.returncode == 0, out.stderr[-3000:]
    result = json.loads(out.stdout.strip().splitlines()[-1])
    assert result["status"] == "complete" and len(result["repetitions"]) == 1
    assert result["repetitions"][0]["cued"] == "fist_clench"
    assert db.exists() and (db.stat().st_mode & 0o777) == 0o600


def test_built_program_reconstructs_a_simulated_recording(tmp_path):
    rec, angles = tmp_path / "rec.npz", tmp_path / "angles.npz"
    assert run("simulate", "--motion", "pinch", "--reps", "1", "--out", str(rec), tmp_path=tmp_path).returncode == 0
    out = run("reconstruct", "--in", str(rec), "--out", str(angles), tmp_path=tmp_path)
    assert out.returncode == 0, out.stderr[-3000:]
    assert angles.exists()


def test_built_program_carries_the_translations_and_writes_the_report_in_german(built_session):
    bundle = PROGRAM.parent
    for name in ("glove_rehab_de.qm", "glove_rehab_es.qm", "glove_rehab_de.ts", "glove_rehab_es.ts",
                 "qtbase_de.qm", "qtbase_es.qm"):  # ours (window and report) and Qt's own (standard buttons)
        assert any(bundle.rglob(name)), name
    tmp_path, session = built_session
    assert session.returncode == 0, session.stderr[-3000:]
    db = tmp_path / "sessions.db"
    out = run("report", "--patient", "Smoke Test", "--db", str(db), "--out", str(tmp_path / "r.pdf"), "--language",
              "de", tmp_path=tmp_path)
    assert out.returncode == 0, out.stderr[-3000:]
    assert (tmp_path / "r.pdf").stat().st_size > 10_000
