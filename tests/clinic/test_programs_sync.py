"""Programs set at the clinic reach the home at its next sync; the home's weekly adherence reaches the
therapist's overview; the server's policies hold for both (a therapist only for assigned patients, a home
only reads programs)."""

from __future__ import annotations

import json
import uuid
from datetime import date

import psycopg
import pytest

from app.cli import main
from assessment.clinic import admin
from assessment.clinic.errors import ClinicError
from assessment.clinic.overview import overview
from assessment.clinic.programs_sync import send_program
from assessment.clinic.sync import sync
from assessment.programs import Exercise, Program, programs
from assessment.storage import Database


def _program(**kw) -> Program:
    base = dict(exercises=(Exercise("fist_clench", 2, 1),), sessions_per_day=1, days_per_week=7,
                start=date.today(), notes="Slowly, and rest between")
    return Program(**{**base, **kw})


def test_a_program_set_at_the_clinic_reaches_the_home_and_its_edit_too(clinic, make_enrolled_home):
    home = make_enrolled_home(2)
    pw = admin.add_therapist(clinic.admin, "t_ray", "Dr Ray")
    admin.assign(clinic.admin, "t_ray", "P-A")
    therapist = clinic.connect("t_ray", pw)
    sent = send_program(therapist, "P-A", _program())
    with Database.open(home.db_path) as db:
        result = sync(db, home.credential, home.credential_file)
        assert result.programs_received == 1 and result.error is None
        (got,) = programs(db, home.patient_id)
        assert got.uuid == sent.uuid and got.origin == "clinic" and got.notes == "Slowly, and rest between"
        assert sync(db, home.credential, home.credential_file).programs_received == 0  # the same copy: nothing
        edited = send_program(therapist, "P-A", Program.from_dict({**sent.to_dict(), "days_per_week": 5}))
        assert sync(db, home.credential, home.credential_file).programs_received == 1
        (got,) = programs(db, home.patient_id)
        assert got.uuid == edited.uuid and got.days_per_week == 5
        # The home's adherence went up: the therapist's overview shows the home's own figure.
        assert result.adherence_weeks_sent >= 1
    (row,) = overview(therapist)
    assert row["code"] == "P-A" and row["program_sessions_prescribed"] >= 1
    assert 0.0 <= row["adherence_this_week"] <= 1.0


def test_programs_obey_the_policies(clinic, make_enrolled_home):
    home = make_enrolled_home(1)
    admin.add_patient(clinic.admin, "P-B", "Bob Example")
    pw = admin.add_therapist(clinic.admin, "t_ray", "Dr Ray")
    admin.assign(clinic.admin, "t_ray", "P-A")
    therapist = clinic.connect("t_ray", pw)
    with pytest.raises(ClinicError, match="may read"):
        send_program(therapist, "P-B", _program())
    other = admin.patient_id(clinic.admin, "P-B")
    with pytest.raises(psycopg.errors.InsufficientPrivilege, match="row-level security"):
        therapist.execute("INSERT INTO clinic.programs (uuid, patient_id, program, updated_utc) "
                          "VALUES (%s, %s, '{}', now())", (str(uuid.uuid4()), other))
    with pytest.raises(psycopg.errors.InsufficientPrivilege):
        therapist.execute("DELETE FROM clinic.programs")
    home_conn = clinic.connect(home.credential.user, home.credential.password)
    with pytest.raises(psycopg.errors.InsufficientPrivilege):
        home_conn.execute("INSERT INTO clinic.programs (uuid, patient_id, program, updated_utc) VALUES (%s, %s, "
                          "'{}', now())", (str(uuid.uuid4()), home.credential.patient_id))
    with pytest.raises(psycopg.errors.InsufficientPrivilege):
        home_conn.execute("UPDATE clinic.programs SET program = '{}'")
    # A home sees its own patient's programs and no other's.
    send_program(therapist, "P-A", _program())
    admin.assign(clinic.admin, "t_ray", "P-B")
    send_program(therapist, "P-B", _program())
    assert home_conn.execute("SELECT count(*) FROM clinic.programs").fetchone()[0] == 1
    # Adherence: a home writes only its own patient's rows.
    with pytest.raises(psycopg.errors.InsufficientPrivilege, match="row-level security"):
        home_conn.execute("INSERT INTO clinic.adherence_weeks (uuid, patient_id, week_start, timezone, sessions_done, "
                          "sessions_prescribed, sessions_partial, final, computed_utc) VALUES (%s, %s, current_date, "
                          "'UTC', 1, 1, 0, false, now())", (str(uuid.uuid4()), other))


def test_clinic_set_program_from_a_json_file(clinic, make_enrolled_home, tmp_path, capsys):
    home = make_enrolled_home(1)
    path = tmp_path / "program.json"
    doc = _program().to_dict()
    del doc["uuid"]
    path.write_text(json.dumps(doc))
    assert main(["clinic", "set-program", "--dsn", clinic.dsn(), "--patient", "P-A", "--program", str(path)]) == 0
    assert "applies it at its next sync" in capsys.readouterr().out
    path.write_text('{"exercises": []}')
    assert main(["clinic", "set-program", "--dsn", clinic.dsn(), "--patient", "P-A", "--program", str(path)]) == 1
    assert "is not a program" in capsys.readouterr().err
    with Database.open(home.db_path) as db:
        assert sync(db, home.credential, home.credential_file).programs_received == 1
