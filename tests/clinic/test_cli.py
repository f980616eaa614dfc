"""``glove-rehab clinic ...`` and ``glove-rehab sync ...`` end to end against the real server, as a clinic's
administrator and a home run them (in-process through ``app.cli.main``)."""

from __future__ import annotations

import json
import os
import shutil
import stat
from pathlib import Path

import psycopg

from app.cli import main
from assessment.storage import Database
from tests.clinic.home_seed import PATIENT, make_home
from tests.clinic.sync_checks import assert_server_matches_home


def _out(capsys) -> str:
    return capsys.readouterr().out


def test_a_clinic_enrols_a_home_that_syncs_and_then_revokes_it(clinic, tmp_path, capsys):
    dsn = clinic.dsn()
    assert main(["clinic", "init", "--dsn", dsn]) == 0  # again: brings it up to date, changes nothing
    assert main(["clinic", "add-patient", "--dsn", dsn, "--code", "P-7", "--name", "Ann O'Example"]) == 0
    pw_file = tmp_path / "t.pw"
    assert main(["clinic", "add-therapist", "--dsn", dsn, "--login", "t_lee", "--name", "Dr Lee",
                 "--password-file", str(pw_file)]) == 0
    assert stat.S_IMODE(os.stat(pw_file).st_mode) == 0o600
    assert main(["clinic", "assign", "--dsn", dsn, "--therapist", "t_lee", "--patient", "P-7"]) == 0
    cred_file = tmp_path / "ann.clinic.json"
    assert main(["clinic", "enrol", "--dsn", dsn, "--patient", "P-7", "--out", str(cred_file)]) == 0
    assert stat.S_IMODE(os.stat(cred_file).st_mode) == 0o600
    capsys.readouterr()

    db_path = tmp_path / "home" / "home.sqlite3"
    db_path.parent.mkdir()
    make_home(db_path, 2, seconds=3.0)
    assert main(["sync", "--db", str(db_path), "--status"]) == 0
    assert "no clinic server set up" in _out(capsys)
    assert main(["sync", "--db", str(db_path), "--setup", str(cred_file), "--patient", PATIENT]) == 0
    out = _out(capsys)
    assert f"uploads the sessions of {PATIENT}" in out and "sent 2 session(s)" in out
    kept = db_path.with_name("home.sqlite3.clinic.json")
    assert stat.S_IMODE(os.stat(kept).st_mode) == 0o600
    assert main(["sync", "--db", str(db_path), "--status", "--json"]) == 0
    status = json.loads(_out(capsys))
    assert status["waiting"] == 0 and status["uploaded"] == 2 and status["configured"]
    with Database.open(db_path) as db:
        assert_server_matches_home(db, clinic.admin)

    # The therapist's overview, through the policies of the therapist's own login.
    t_dsn = clinic.dsn("t_lee", pw_file.read_text().strip())
    assert main(["clinic", "overview", "--dsn", t_dsn, "--json"]) == 0
    (row,) = json.loads(_out(capsys))["patients"]
    assert row["code"] == "P-7" and row["name"] == "Ann O'Example" and row["sessions_this_week"] == 2
    assert main(["clinic", "overview", "--dsn", t_dsn]) == 0
    assert "P-7" in _out(capsys)

    assert main(["clinic", "homes", "--dsn", dsn, "--json"]) == 0
    (home,) = json.loads(_out(capsys))["homes"]
    assert main(["clinic", "revoke", "--dsn", dsn, "--home", home["login"]]) == 0
    capsys.readouterr()
    assert main(["sync", "--db", str(db_path)]) == 1
    err = capsys.readouterr().err
    assert "revoked this computer's access" in err and "Traceback" not in err
    with Database.open(db_path) as db:
        assert len(db.sessions()) == 2


def test_the_commands_refuse_an_unverified_connection_in_one_line(clinic, capsys):
    weak = clinic.dsn().replace("sslmode=verify-full", "sslmode=require")
    assert main(["clinic", "init", "--dsn", weak]) == 1
    err = capsys.readouterr().err
    assert "sslmode=require does not verify the server" in err and err.count("\n") == 1
    no_ca = " ".join(p for p in clinic.dsn().split() if not p.startswith("sslrootcert"))
    assert main(["clinic", "init", "--dsn", no_ca]) == 1
    assert "no CA certificate" in capsys.readouterr().err


def test_a_therapist_cannot_administer_the_clinic(clinic, tmp_path, capsys):
    from assessment.clinic import admin

    pw = admin.add_therapist(clinic.admin, "t_kim", "Dr Kim")
    t_dsn = clinic.dsn("t_kim", pw)
    assert main(["clinic", "add-patient", "--dsn", t_dsn, "--code", "X", "--name", "x"]) == 1
    assert "refused" in capsys.readouterr().err
    assert clinic.admin.execute("SELECT count(*) FROM clinic.patients").fetchone()[0] == 0
    with psycopg.connect(t_dsn) as conn:
        assert conn.execute("SELECT count(*) FROM clinic.patients").fetchone()[0] == 0


def test_a_server_started_for_the_clinic_keeps_its_data_across_a_stop(capsys):
    """``clinic server start|stop|status``: the first start makes the cluster, its CA and the clinic
    database; the administrator's connection string lands in a private file; a restart finds the data."""
    import tempfile

    from assessment.clinic.local_server import LocalServer

    root = Path(tempfile.mkdtemp(prefix="glove-rehab-clinic-")) / "server"
    try:
        if os.geteuid() == 0:  # the server account cannot pass through the 0700 folder: said, nothing made
            assert main(["clinic", "server", "start", "--dir", str(root)]) == 1
            assert "cannot reach" in capsys.readouterr().err and not root.exists()
        os.chmod(root.parent, 0o711)  # the server account may pass through
        assert main(["clinic", "server", "status", "--dir", str(root)]) == 0
        assert "no clinic server" in _out(capsys)
        assert main(["clinic", "server", "start", "--dir", str(root)]) == 0
        assert "clinic server running" in _out(capsys)
        dsn_file = root / "admin.dsn"
        assert stat.S_IMODE(os.stat(dsn_file).st_mode) == 0o600
        assert stat.S_IMODE(os.stat(root / "server.json").st_mode) == 0o600
        dsn = dsn_file.read_text().strip()
        assert main(["clinic", "add-patient", "--dsn", dsn, "--code", "P-1", "--name", "Ann"]) == 0
        assert main(["clinic", "server", "stop", "--dir", str(root)]) == 0
        assert main(["clinic", "server", "status", "--dir", str(root)]) == 0
        assert "stopped" in _out(capsys)
        assert main(["clinic", "server", "start", "--dir", str(root)]) == 0
        with psycopg.connect(dsn) as conn:
            assert conn.execute("SELECT code FROM clinic.patients").fetchall() == [("P-1",)]
    finally:
        if (root / "server.json").exists():
            LocalServer.load(root).destroy()
        shutil.rmtree(root.parent, ignore_errors=True)
