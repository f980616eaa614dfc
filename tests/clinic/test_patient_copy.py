"""The clinic's copy of a patient (assessment.clinic.patient_copy): the progress a therapist sees at the clinic
is the progress computed at home, from the server's rows; the copy obeys the server's policies and is private."""

from __future__ import annotations

import stat
from datetime import date

import numpy as np
import pytest

from assessment.clinic import admin
from assessment.clinic.errors import ClinicError
from assessment.clinic.patient_copy import copy_patient, private_copy_dir, remove_copy
from assessment.clinic.programs_sync import send_program
from assessment.clinic.sync import sync
from assessment.programs import Exercise, Program, programs
from assessment.storage import Database
from assessment.summaries import session_summary


def _summaries(db: Database, patient_id: int) -> dict[str, dict]:
    """Every session's summary by its uuid, without the database's own row ids."""
    out = {}
    for info in db.sessions(patient_id):
        d = session_summary(db, info).to_dict()
        d.pop("session_id", None)
        uuid = db.conn.execute("SELECT uuid FROM sessions WHERE id = ?", (info.id,)).fetchone()[0]
        out[uuid] = d
    return out


def _strip_ids(value):
    """``value`` without keys naming a row id of one database (``session_id``, ``id``)."""
    if isinstance(value, dict):
        return {k: _strip_ids(v) for k, v in value.items() if k not in ("session_id", "id", "patient_id")}
    if isinstance(value, list):
        return [_strip_ids(v) for v in value]
    return value


def _therapist(clinic, login: str = "t_ray", codes=("P-A",)):
    pw = admin.add_therapist(clinic.admin, login, "Dr Ray")
    for code in codes:
        admin.assign(clinic.admin, login, code)
    return clinic.connect(login, pw)


def test_the_copy_gives_the_homes_summaries_angles_and_program(clinic, make_enrolled_home, tmp_path):
    home = make_enrolled_home(3)
    therapist = _therapist(clinic)
    sent = send_program(therapist, "P-A", Program((Exercise("fist_clench", 10, 2),), sessions_per_day=1,
                                                  days_per_week=5, start=date.today(), notes="Slowly"))
    with Database.open(home.db_path) as db:
        # Sessions (with their raw frames) up, the program down.
        assert sync(db, home.credential, home.credential_file, frames=True).error is None
        at_home = _summaries(db, home.patient_id)
        home_angles = {u: db.angles(db.conn.execute("SELECT id FROM sessions WHERE uuid = ?", (u,)).fetchone()[0])
                       for u in at_home}
    copy = copy_patient(therapist, "P-A", tmp_path / "copy.sqlite3")
    assert copy.sessions == 3 and copy.programs == 1 and copy.name.startswith("P-A ")
    with Database.open(copy.db_path) as db:
        at_clinic = _summaries(db, copy.patient_id)
        assert set(at_clinic) == set(at_home)
        for uuid, d in at_home.items():
            assert _strip_ids(at_clinic[uuid]) == _strip_ids(d), uuid
            sid = db.conn.execute("SELECT id FROM sessions WHERE uuid = ?", (uuid,)).fetchone()[0]
            t, a, names = db.angles(sid)
            np.testing.assert_array_equal(t, home_angles[uuid][0])
            np.testing.assert_array_equal(a, home_angles[uuid][1])
            assert db.angles_sd(sid) is not None
        (program,) = programs(db, copy.patient_id)
        assert program.uuid == sent.uuid and program.notes == "Slowly"
        assert db.affected_hand(copy.patient_id) == "right"  # the home's sessions are of the affected right hand


def test_a_therapist_cannot_copy_a_patient_not_assigned(clinic, make_enrolled_home, tmp_path):
    make_enrolled_home(1)
    admin.add_patient(clinic.admin, "P-B", "Bob Example")
    therapist = _therapist(clinic, codes=("P-B",))
    with pytest.raises(ClinicError, match="may read"):
        copy_patient(therapist, "P-A", tmp_path / "x.sqlite3")
    assert not (tmp_path / "x.sqlite3").exists()


def test_the_copy_never_writes_into_an_existing_database(clinic, make_enrolled_home):
    home = make_enrolled_home(1)
    therapist = _therapist(clinic)
    before = home.db_path.read_bytes()
    with pytest.raises(ClinicError, match="exists already"):
        copy_patient(therapist, "P-A", home.db_path)
    assert home.db_path.read_bytes() == before


def test_the_copy_is_readable_by_the_user_only_and_removed(clinic, make_enrolled_home):
    home = make_enrolled_home(1)
    with Database.open(home.db_path) as db:
        sync(db, home.credential, home.credential_file)
    folder = private_copy_dir()
    copy = copy_patient(_therapist(clinic), "P-A", folder / "patient.sqlite3")
    assert stat.S_IMODE(folder.stat().st_mode) == 0o700
    assert stat.S_IMODE(copy.db_path.stat().st_mode) == 0o600
    remove_copy(copy)
    assert not folder.exists()


def test_without_raw_frames_on_the_server_only_the_frame_count_differs(clinic, make_enrolled_home, tmp_path):
    home = make_enrolled_home(2)
    with Database.open(home.db_path) as db:
        sync(db, home.credential, home.credential_file)  # no --frames: the raw frames stay at home
        at_home = _summaries(db, home.patient_id)
    copy = copy_patient(_therapist(clinic), "P-A", tmp_path / "copy.sqlite3")
    with Database.open(copy.db_path) as db:
        at_clinic = _summaries(db, copy.patient_id)
    for uuid, d in at_home.items():
        assert d["quality"]["frames"] > 0 and at_clinic[uuid]["quality"]["frames"] == 0
        d["quality"].pop("frames"), at_clinic[uuid]["quality"].pop("frames")
        assert _strip_ids(at_clinic[uuid]) == _strip_ids(d)
