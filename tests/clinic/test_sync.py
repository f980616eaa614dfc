"""The sync against the real server: every row arrives once, byte for byte; repeated passes add nothing;
raw frames on request; the state a person sees; offline, revoked and a server that goes away mid-sync."""

from __future__ import annotations

import time

import numpy as np
import psycopg
import pytest

from assessment.clinic import admin, credentials
from assessment.clinic.errors import CredentialRefused
from assessment.clinic.sync import BackgroundSync, sync, sync_status
from assessment.storage import Database
from tests.clinic.home_seed import add_session
from tests.clinic.sync_checks import assert_server_consistent, assert_server_matches_home


def test_a_sync_sends_every_row_once_and_a_second_pass_sends_nothing(clinic, make_enrolled_home):
    home = make_enrolled_home(3)
    with Database.open(home.db_path) as db:
        assert sync_status(db).describe() == "3 sessions waiting to upload"
        first = sync(db, home.credential, home.credential_file)
        assert len(first.uploaded) == 3 and first.error is None and first.waiting == 0
        assert_server_matches_home(db, clinic.admin)
        again = sync(db, home.credential, home.credential_file)
        assert again.uploaded == [] and again.already_there == []
        assert_server_matches_home(db, clinic.admin)
        # A session recorded later goes on the next pass, alone.
        add_session(db, home.patient_id, seed=7)
        assert sync_status(db).waiting == 1
        third = sync(db, home.credential, home.credential_file)
        assert len(third.uploaded) == 1
        assert_server_matches_home(db, clinic.admin)
        status = sync_status(db)
        assert status.waiting == 0 and status.uploaded == 4 and status.last_error is None
        assert status.describe().startswith("nothing waiting to upload; last upload ")
        # The summary the home computed travels with the session, for the clinic's overview.
        summary, tam = clinic.admin.execute("SELECT summary, mean_tam_percent FROM clinic.sessions LIMIT 1").fetchone()
        assert summary["protocol"] == "fist_clench" and 50 < tam < 100


def test_a_session_the_server_has_but_the_home_did_not_note_is_noted_not_sent_again(clinic, make_enrolled_home):
    home = make_enrolled_home(2)
    with Database.open(home.db_path) as db:
        sync(db, home.credential, home.credential_file)
        db.conn.execute("DELETE FROM sync_uploads")  # as if killed between the server's commit and the note
        result = sync(db, home.credential, home.credential_file)
        assert result.uploaded == [] and len(result.already_there) == 2 and result.waiting == 0
        assert_server_matches_home(db, clinic.admin)


def test_raw_frames_go_only_on_request_and_later_too(clinic, make_enrolled_home):
    home = make_enrolled_home(2)
    with Database.open(home.db_path) as db:
        sync(db, home.credential, home.credential_file)
        assert clinic.admin.execute("SELECT count(*) FROM clinic.frame_batches").fetchone()[0] == 0
        result = sync(db, home.credential, home.credential_file, frames=True)
        assert len(result.frames_uploaded) == 2
        assert_server_matches_home(db, clinic.admin, frames=True)
        assert sync(db, home.credential, home.credential_file, frames=True).frames_uploaded == []


def test_sessions_still_recording_and_other_patients_stay_home(clinic, make_enrolled_home):
    home = make_enrolled_home(1)
    with Database.open(home.db_path) as db:
        other = db.add_patient("Someone Else")
        add_session(db, other, seed=3)
        info = db.session(1)
        db.start_session(home.patient_id, info.glove, "fist_clench")  # recording now
        result = sync(db, home.credential, home.credential_file)
        assert len(result.uploaded) == 1
    assert clinic.admin.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0] == 1


def test_an_unreachable_server_is_a_note_not_an_error_and_the_home_keeps_everything(clinic, make_enrolled_home,
                                                                                        tmp_path):
    from assessment.clinic.local_server import free_port

    home = make_enrolled_home(2)
    gone = credentials.HomeCredential(**{**home.credential.__dict__, "port": free_port()})
    with Database.open(home.db_path) as db:
        t0 = time.monotonic()
        result = sync(db, gone, home.credential_file)
        assert time.monotonic() - t0 < 5.0
        assert result.uploaded == [] and result.waiting == 2
        assert "cannot be reached now" in result.error and "stay on this computer" in result.error
        status = sync_status(db)
        assert status.waiting == 2 and "cannot be reached" in status.describe()
        assert len(db.sessions()) == 2


def test_a_revoked_home_is_told_plainly_and_keeps_its_data(clinic, make_enrolled_home):
    home = make_enrolled_home(2)
    with Database.open(home.db_path) as db:
        sync(db, home.credential, home.credential_file)
        add_session(db, home.patient_id, seed=5)
        admin.revoke_home(clinic.admin, home.credential.user)
        with pytest.raises(CredentialRefused, match="revoked this computer's access"):
            sync(db, home.credential, home.credential_file)
        status = sync_status(db)
        assert status.waiting == 1 and "revoked" in status.last_error
        assert len(db.sessions()) == 3 and db.angles(3)[0].size > 0


def test_a_server_stopped_in_the_middle_of_a_sync_recovers_by_itself(clinic, make_enrolled_home, pg_server):
    home = make_enrolled_home(4)
    seen = []

    def stop_server_at_the_third(item):
        seen.append(item.uuid)
        if len(seen) == 3:
            pg_server.stop("fast")

    with Database.open(home.db_path) as db:
        result = sync(db, home.credential, home.credential_file, before_session=stop_server_at_the_third)
        assert len(result.uploaded) == 2 and result.waiting == 2
        assert "lost" in result.error or "cannot be reached" in result.error
    pg_server.start()
    statuses = []
    bg = BackgroundSync(home.db_path, interval_s=0.2, on_status=statuses.append)
    bg.start()
    try:
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and not (statuses and statuses[-1].waiting == 0):
            time.sleep(0.05)
    finally:
        assert bg.stop(10.0)
    assert statuses and statuses[-1].waiting == 0 and statuses[-1].last_error is None
    with psycopg.connect(clinic.dsn(), autocommit=True) as conn, Database.open(home.db_path) as db:
        assert_server_matches_home(db, conn)


def test_a_server_restarted_while_a_session_is_being_sent_loses_nothing(clinic, make_enrolled_home, pg_server):
    import threading

    home = make_enrolled_home(3, seconds=60.0)
    with Database.open(home.db_path) as db:
        stopper = threading.Timer(0.05, lambda: pg_server.stop("immediate"))

        def stop_soon(item):
            if not stopper.is_alive() and not stopper.finished.is_set():
                stopper.start()  # the server goes away while the first session is being sent

        result = sync(db, home.credential, home.credential_file, before_session=stop_soon)
        stopper.join(30)  # the server is down (pg_ctl waits for it) before it is started again
        assert result.error is not None and result.waiting > 0
        pg_server.start()
        with psycopg.connect(clinic.dsn(), autocommit=True) as conn:
            assert_server_consistent(conn)
            again = sync(db, home.credential, home.credential_file)
            assert again.error is None and again.waiting == 0
            assert_server_matches_home(db, conn)


def test_a_session_recorded_while_the_server_is_unreachable_is_never_held_up_and_goes_when_it_is_back(
        clinic, make_enrolled_home):
    from assessment.clinic.local_server import free_port
    from assessment.storage import SessionRecorder

    home = make_enrolled_home(2)
    # The network gone: the credential names a port nothing listens on.
    reachable = home.credential
    credentials.save(credentials.HomeCredential(**{**reachable.__dict__, "port": free_port()}), home.credential_file)
    statuses = []
    bg = BackgroundSync(home.db_path, interval_s=0.05, on_status=statuses.append)
    bg.start()
    try:
        # A session recorded meanwhile, as the window's recorder writes it: its commits never wait for the sync.
        with Database.open(home.db_path) as db:
            info = db.session(1)
            sid = db.start_session(home.patient_id, info.glove, "fist_clench")
            rec = SessionRecorder(db, sid)
            worst = 0.0
            for k in range(40):
                t = np.arange(k * 25, (k + 1) * 25) / 100.0
                rec.add_angles(t, np.zeros((25, 20)))
                t0 = time.monotonic()
                rec.flush()
                worst = max(worst, time.monotonic() - t0)
            rec.finish("complete")
        assert worst < 0.5, f"a recorder commit waited {worst:.2f} s"
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and bg.passes < 3:
            time.sleep(0.02)
        assert statuses and statuses[-1].waiting == 3 and "cannot be reached" in statuses[-1].last_error
        # The network is back (the credential names the server again): the next passes send everything.
        credentials.save(reachable, home.credential_file)
        bg.wake()
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and not (statuses[-1].waiting == 0 and statuses[-1].last_error is None):
            time.sleep(0.05)
    finally:
        assert bg.stop(10.0)
    assert statuses[-1].waiting == 0 and statuses[-1].last_error is None
    with Database.open(home.db_path) as db:
        assert_server_matches_home(db, clinic.admin)


def test_a_server_that_cannot_prove_it_is_the_clinics_gets_nothing(clinic, make_enrolled_home, tmp_path):
    from assessment.clinic.errors import CertificateRefused
    from assessment.clinic.local_server import make_ca_and_server_cert

    home = make_enrolled_home(2)
    other_ca, _, _ = make_ca_and_server_cert(tmp_path / "other", name="Not the clinic")
    forged = credentials.HomeCredential(**{**home.credential.__dict__, "ca_pem": other_ca.read_text()})
    credentials.save(forged, home.credential_file)
    with Database.open(home.db_path) as db:
        with pytest.raises(CertificateRefused, match="did not prove it is the clinic's"):
            sync(db, forged, home.credential_file)
        status = sync_status(db)
        assert status.waiting == 2 and "did not prove" in status.last_error
    assert clinic.admin.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0] == 0
