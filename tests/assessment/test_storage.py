"""Session database: paths, privacy, schema migrations, recording, crash recovery, full disk, export, backup."""

from __future__ import annotations

import csv
import dataclasses
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from assessment.metrics import RepetitionResult
from assessment.storage import (
    LATEST_VERSION,
    Database,
    RecordingStopped,
    SchemaError,
    SessionRecorder,
    backup,
    export_session,
    resolve_db_path,
)
from assessment.storage.paths import default_data_dir
from assessment.storage.schema import MIGRATIONS, migrate
from glove.files import recording as recording_io
from glove.hand_model.joints import JOINT_NAMES
from tests.assessment import recording_child as child

ROOT = Path(__file__).resolve().parents[2]


def feed(rec: SessionRecorder, first: int, n: int, chunk: int = 1) -> None:
    for i in range(first, first + n, chunk):
        k = min(chunk, first + n - i)
        rec.add_frames(**child.frames(i, k, rec.n_imus))
        rec.add_angles(*child.angles(i, k), sd_rad=child.sds(i, k))


def assert_frames_are(db: Database, sid: int, n: int) -> None:
    got = db.recording(sid)
    want = child.frames(0, n, got.glove.n_imus)
    assert got.n_frames == n
    for key, arr in want.items():
        assert np.array_equal(getattr(got, key), arr), key


def assert_angles_and_sds_are(db: Database, sid: int) -> int:
    """The stored angles and their SDs are those fed (to float32 rounding), row for row; returns their count."""
    t, a, _ = db.angles(sid)
    sd = db.angles_sd(sid)
    assert sd is not None and sd.shape == a.shape
    assert np.allclose(a, child.angles(0, t.size)[1], atol=1e-6)
    assert np.allclose(sd, child.sds(0, t.size), rtol=1e-6, atol=0)
    return t.size


# --- where and how private ------------------------------------------------------------------------------

def test_db_path_precedence_and_data_directories(tmp_path):
    env = {"HOME": "/home/p", "XDG_DATA_HOME": "/x/data", "GLOVE_REHAB_DB": "/env/db.sqlite3"}
    assert resolve_db_path("/cli/db.sqlite3", env) == (Path("/cli/db.sqlite3"), False)
    assert resolve_db_path(None, env) == (Path("/env/db.sqlite3"), False)
    del env["GLOVE_REHAB_DB"]
    assert resolve_db_path(None, env, "linux") == (Path("/x/data/glove-rehab/glove-rehab.sqlite3"), True)
    assert default_data_dir({"HOME": "/home/p", "XDG_DATA_HOME": "relative"}, "linux") == Path(
        "/home/p/.local/share/glove-rehab")
    assert default_data_dir({"HOME": "/Users/p"}, "darwin") == Path("/Users/p/Library/Application Support/Glove Rehab")
    assert default_data_dir({"LOCALAPPDATA": "C:/Users/p/AppData/Local"}, "win32").name == "Glove Rehab"


def test_database_file_and_directory_are_private(tmp_path):
    env = {"HOME": str(tmp_path), "XDG_DATA_HOME": str(tmp_path / "share")}
    old_umask = os.umask(0o022)  # the usual umask, which would leave new files world-readable
    try:
        db = Database.open(env=env)
    finally:
        os.umask(old_umask)
    with db:
        db.add_patient("P")
        path = db.path
        assert path == tmp_path / "share" / "glove-rehab" / "glove-rehab.sqlite3"
        for p in (path, Path(f"{path}-wal"), Path(f"{path}-shm")):
            assert p.stat().st_mode & 0o777 == 0o600, p
        assert path.parent.stat().st_mode & 0o777 == 0o700
    with Database.open(env=dict(env, GLOVE_REHAB_DB=str(tmp_path / "env.sqlite3"))) as db:
        assert db.path == tmp_path / "env.sqlite3"


def test_pragmas(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        c = db.conn
        assert c.execute("PRAGMA foreign_keys").fetchone()[0] == 1
        assert c.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        assert db.schema_version == LATEST_VERSION
        sid = db.start_session(db.add_patient("P"), child.glove(), "fist_clench")
        rec = SessionRecorder(db, sid)
        assert c.execute("PRAGMA synchronous").fetchone()[0] == 2  # FULL while recording
        rec.finish()
        assert c.execute("PRAGMA synchronous").fetchone()[0] == 1  # NORMAL
        with pytest.raises(sqlite3.IntegrityError):  # foreign keys are enforced
            c.execute("INSERT INTO sessions (patient_id, protocol, layout, rate_hz, glove_json, joint_names_json, "
                      "started_utc, status) VALUES (999, 'x', 'full', 100, '{}', '[]', 'now', 'complete')")


# --- migrations -----------------------------------------------------------------------------------------

def populate_v1(path: Path) -> None:
    """A database at schema v1 holding a patient, a glove, a calibration and a session with frames."""
    conn = sqlite3.connect(path, isolation_level=None)
    try:
        migrate(conn, 1)
        conn.execute("INSERT INTO patients (id, name, created_utc) VALUES (1, 'Old Patient', "
                     "'2025-01-01T00:00:00+00:00')")
        conn.execute("INSERT INTO gloves (id, serial_number, firmware_version, layout, info_json, first_seen_utc) "
                     "VALUES (1, 'CRASH-TEST', 'test', 'full', ?, 'then')", (child.glove().to_json(),))
        conn.execute("INSERT INTO calibrations (glove_id, created_utc, kind, params_json) VALUES (1, 'then', 'imu', "
                     "'{\"b\": 1}')")
        conn.execute("INSERT INTO sessions (id, patient_id, glove_id, protocol, layout, rate_hz, glove_json, "
                     "joint_names_json, started_utc, ended_utc, status) VALUES (1, 1, 1, 'fist_clench', 'full', 100, "
                     "?, ?, "
                     "'2025-01-01T00:00:00+00:00', '2025-01-01T00:01:00+00:00', 'complete')",
                     (child.glove().to_json(), __import__("json").dumps(JOINT_NAMES)))
    finally:
        conn.close()


@pytest.mark.parametrize("start_version", range(0, LATEST_VERSION))
def test_migration_from_every_earlier_version(tmp_path, start_version):
    path = tmp_path / "db.sqlite3"
    if start_version >= 1:
        populate_v1(path)
        conn = sqlite3.connect(path, isolation_level=None)
        try:
            migrate(conn, start_version)
        finally:
            conn.close()
    with Database.open(path) as db:
        assert db.schema_version == LATEST_VERSION and db.integrity_check() == []
        pid = db.patient_id_or_add("Old Patient")
        # v3: the affected hand, defaulted for old patients.
        assert db.conn.execute("SELECT affected_hand FROM patients WHERE id = ?", (pid,)).fetchone()[0] == "unknown"
        # v4: the hand length, unknown for old patients, stored for new ones, range-checked by the schema too.
        assert db.hand_length_mm(pid) is None
        db.set_hand_length_mm(pid, 172.5)
        assert db.hand_length_mm(pid) == 172.5
        new = db.add_patient("New Patient", hand_length_mm=190)
        assert db.hand_length_mm(new) == 190.0
        with pytest.raises(sqlite3.IntegrityError):
            db.conn.execute("UPDATE patients SET hand_length_mm = 300 WHERE id = ?", (new,))
        if start_version >= 1:
            old = db.session(1)
            assert (old.protocol, old.status, old.calibration_id) == ("fist_clench", "complete", None)
            assert db.latest_calibration(1, "imu")[1] == {"b": 1}
        # v2: events and the calibration link work on the upgraded database.
        gid = db.register_glove(child.glove())
        cal = db.add_calibration(gid, "imu", {"gyr_bias": [0.1, 0.2, 0.3]})
        sid = db.start_session(pid, child.glove(), "index_point", glove_id=gid, calibration_id=cal)
        with SessionRecorder(db, sid) as rec:
            feed(rec, 0, 30)
            rec.add_event(0.1, "cue", {"gesture": "index_point"})
        assert db.events(sid) == [(0.1, "cue", {"gesture": "index_point"})]
        assert db.session(sid).calibration_id == cal
        assert_frames_are(db, sid, 30)


def test_v5_keeps_v4_results_and_stores_uncertainty_and_outcomes(tmp_path):
    """From a v4 database holding angles, repetitions and metrics: old rows read with the new columns
    (outcome from the success flag, no SDs), new rows store SDs, outcomes and reasons."""
    path = tmp_path / "db.sqlite3"
    populate_v1(path)
    conn = sqlite3.connect(path, isolation_level=None)
    try:
        migrate(conn, 4)
        t, a = child.angles(0, 5)
        conn.execute("INSERT INTO angle_batches (session_id, first_sample, n_samples, t_s, angles_rad) "
                     "VALUES (1, 0, 5, ?, ?)", (t.astype("<f8").tobytes(), a.astype("<f4").tobytes()))
        for idx, success in ((0, 1), (1, 0)):
            conn.execute("INSERT INTO repetitions (session_id, idx, gesture, cue_s, success) "
                         "VALUES (1, ?, 'fist_clench', 1.0, ?)", (idx, success))
        conn.execute("INSERT INTO metrics (session_id, name, subject, value, unit) VALUES (1, 'tam_rad', 'index', 4, "
                     "'rad')")
    finally:
        conn.close()
    with Database.open(path) as db:
        assert db.schema_version == LATEST_VERSION and db.integrity_check() == []
        assert db.angles(1)[1].shape == (5, len(JOINT_NAMES)) and db.angles_sd(1) is None
        old = db.repetitions(1)
        assert [(r["outcome"], r["failure_reason"]) for r in old] == [("success", ""), ("not_successful", None)]
        assert db.metrics(1) == [{"repetition": None, "name": "tam_rad", "subject": "index", "value": 4.0,
                                  "unit": "rad", "sd": None, "estimated": None}]

        sid = db.start_session(db.patient_id_or_add("Old Patient"), child.glove(), "fist_clench")
        with SessionRecorder(db, sid) as rec:
            rec.add_angles(*child.angles(0, 3))  # a chunk without SDs, then chunks with them, one batch
            rec.add_angles(*child.angles(3, 4), sd_rad=child.sds(3, 4))
        sd = db.angles_sd(sid)
        assert sd.shape == (7, len(JOINT_NAMES)) and np.isnan(sd[:3]).all()
        assert np.allclose(sd[3:], child.sds(3, 4), rtol=1e-6)
        with pytest.raises(ValueError, match="SDs must be"):
            SessionRecorder(db, db.start_session(1, child.glove(), "x")).add_angles(
                *child.angles(0, 2), sd_rad=np.ones((2, 3)))

        rep = RepetitionResult(index=0, gesture="fist_clench", cue_s=0.2, detected=False, success=False)
        failed = RepetitionResult(index=1, gesture="fist_clench", cue_s=9.2, detected=True, onset_s=9.6, success=False,
                                  failure_reason="closed only half-way")
        db.add_repetition(sid, rep)
        db.add_repetition(sid, failed)
        got = [(r["outcome"], r["failure_reason"]) for r in db.repetitions(sid)]
        assert got == [("no_movement", rep.failure_reason), ("not_successful", "closed only half-way")]
        assert rep.failure_reason  # no movement says so in words too
        # Any result object with another outcome is refused (the schema checks it too, below).
        kept = {f.name: getattr(rep, f.name) for f in dataclasses.fields(rep) if f.name != "outcome"}
        wrong = SimpleNamespace(**kept, outcome="wrong", metrics=rep.metrics)
        wrong.index = 2
        with pytest.raises(ValueError, match="unknown repetition outcome"):
            db.add_repetition(sid, wrong)
        db.add_metric(sid, "tam_rad", 4.2, "rad", subject="little", sd=0.3, estimated=True)
        db.add_metric(sid, "arom_rad", 1.2, "rad", subject="index_pip_flex", sd=0.02, estimated=False)
        got = {m["subject"]: (m["sd"], m["estimated"]) for m in db.metrics(sid) if m["repetition"] is None}
        assert got == {"little": (0.3, 1), "index_pip_flex": (0.02, 0)}
        with pytest.raises(ValueError, match="SD of metric"):
            db.add_metric(sid, "tam_rad", 4.2, "rad", sd=-1.0)
        with pytest.raises(sqlite3.IntegrityError):  # the schema checks too
            db.conn.execute("UPDATE repetitions SET outcome = 'maybe' WHERE session_id = ?", (sid,))


def test_every_migration_step_is_its_own_transaction(tmp_path):
    """A failing step leaves the database at the previous version, not half-way."""
    path = tmp_path / "db.sqlite3"
    populate_v1(path)
    conn = sqlite3.connect(path, isolation_level=None)
    try:
        conn.execute("CREATE TABLE session_events (x)")  # makes step 2 fail
        with pytest.raises(sqlite3.OperationalError):
            migrate(conn)
        assert conn.execute("PRAGMA user_version").fetchone()[0] == 1
        assert "calibration_id" not in [r[1] for r in conn.execute("PRAGMA table_info(sessions)")]
    finally:
        conn.close()
    assert sorted(MIGRATIONS) == list(range(1, LATEST_VERSION + 1))


def test_a_hand_length_outside_the_hand_models_range_is_refused_plainly(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        for bad in (99.0, 261.0, float("nan")):
            with pytest.raises(ValueError, match="outside 100-260 mm"):
                db.add_patient(f"Patient {bad}", hand_length_mm=bad)
        assert db.patient_id("Patient 99.0") is None  # nothing half-added
        pid = db.add_patient("Unmeasured")
        with pytest.raises(ValueError, match="outside 100-260 mm"):
            db.set_hand_length_mm(pid, 50)
        assert db.hand_length_mm(pid) is None
        db.set_hand_length_mm(pid, 100)
        assert db.hand_length_mm(pid) == 100.0


def test_a_newer_database_is_refused(tmp_path):
    path = tmp_path / "db.sqlite3"
    conn = sqlite3.connect(path)
    conn.execute(f"PRAGMA user_version = {LATEST_VERSION + 1}")
    conn.close()
    with pytest.raises(SchemaError, match="newer than this program"):
        Database.open(path)
    path.write_bytes(b"not a database at all" * 100)
    with pytest.raises(Exception, match="is not a session database .not an SQLite file; nothing was written to it"):
        Database.open(path)


# --- recording ------------------------------------------------------------------------------------------

class FakeClock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def test_recorder_commits_by_time_and_counts_lost_frames(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        sid = db.start_session(db.add_patient("P"), child.glove(), "fist_clench")
        clock = FakeClock()
        rec = SessionRecorder(db, sid, clock=clock)
        feed(rec, 0, 25)  # 0.24 s of device time, no wall time: held
        assert rec.commits == 0 and db.frame_count(sid) == 0
        feed(rec, 25, 1)  # 0.25 s of device time: committed
        assert rec.commits == 1 and db.frame_count(sid) == 26
        feed(rec, 26, 3)
        clock.t += 0.25  # a stalled stream: the wall clock commits what is held
        rec.tick()
        assert db.frame_count(sid) == 29
        # A gap of 4 frames in the sequence numbers, across chunks.
        f = child.frames(33, 10, rec.n_imus)
        rec.add_frames(**f)
        rec.note_reconnection()
        rec.add_magnetic_disturbance(1.5)
        rec.finish()
        s = db.session(sid)
        assert (s.status, s.lost_frames, s.reconnections, s.magnetic_disturbance_s) == ("complete", 4, 1, 1.5)
        assert s.ended_utc is not None
        with pytest.raises(RuntimeError, match="finished"):
            feed(rec, 43, 1)
        # Batches never span more than 250 ms of device time.
        spans = [n for (n,) in db.conn.execute("SELECT n_frames FROM frame_batches WHERE session_id = ?", (sid,))]
        assert max(spans) <= 26


def test_an_exception_inside_the_recorder_keeps_the_data_as_incomplete(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        sid = db.start_session(db.add_patient("P"), child.glove(), "fist_clench")
        with pytest.raises(KeyboardInterrupt):
            with SessionRecorder(db, sid) as rec:
                feed(rec, 0, 40)
                raise KeyboardInterrupt
        assert db.session(sid).status == "incomplete"
        assert_frames_are(db, sid, 40)


def test_kill_9_during_a_recording_loses_at_most_the_last_batch(tmp_path):
    path = tmp_path / "db.sqlite3"
    proc = subprocess.Popen([sys.executable, "-m", "tests.assessment.recording_child", str(path)], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        first = proc.stdout.readline().split()
        assert first[0] == "start", (first, proc.stderr.read() if proc.poll() is not None else "")
        sid, start = int(first[1]), float(first[2])
        committed = 0
        while committed < 100:  # about a second of recording, several commits
            committed = int(proc.stdout.readline().split()[1])
        time.sleep(0.13)  # land somewhere inside a batch
        killed_at = time.monotonic()
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()
    assert proc.returncode == -signal.SIGKILL
    fed_at_most = int((killed_at - start) * child.RATE_HZ) + 1

    with Database.open(path) as db:
        assert db.integrity_check() == []
        assert db.recovered_sessions == [sid]
        s = db.session(sid)
        assert s.status == "incomplete" and "interrupted" in s.status_message and s.ended_utc
        n = db.frame_count(sid)
        assert n >= committed
        # At most one batch (250 ms = 25 frames, +1 for the batch's closing frame) and a little scheduling
        # slack (the child may run late) is lost.
        assert fed_at_most - n <= 26 + 5, (fed_at_most, n)
        assert_frames_are(db, sid, n)
        assert assert_angles_and_sds_are(db, sid) >= n - 1
    with Database.open(path) as db:  # recovery is done once
        assert db.recovered_sessions == []


# --- full disk ------------------------------------------------------------------------------------------

def record_until_stopped(db: Database, sid: int, limit: int = 200_000) -> tuple[RecordingStopped, int]:
    rec = SessionRecorder(db, sid)
    i = 0
    with pytest.raises(RecordingStopped) as err:
        while i < limit:
            feed(rec, i, 10, chunk=10)
            i += 10
    with pytest.raises(RecordingStopped):  # and it stays stopped
        feed(rec, i, 1)
    return err.value, i


def test_a_full_database_stops_the_recording_cleanly(tmp_path):
    """SQLITE_FULL forced with PRAGMA max_page_count (SQLite's own "database or disk is full")."""
    path = tmp_path / "db.sqlite3"
    with Database.open(path) as db:
        sid = db.start_session(db.add_patient("P"), child.glove(), "fist_clench")
        pages = db.conn.execute("PRAGMA page_count").fetchone()[0]
        db.conn.execute(f"PRAGMA max_page_count = {pages + 40}")
        err, fed = record_until_stopped(db, sid)
        assert "disk is full" in str(err) and "frames were saved" in str(err)
        assert 0 < err.frames_saved < fed
        # The frames not saved, and the time they cover at the glove's rate (was a span over angles and events).
        lost = re.search(r"the last (\d+) frames \(([\d.]+) s\) were not", str(err))
        assert lost and float(lost.group(2)) == pytest.approx(int(lost.group(1)) / child.glove().rate_hz, abs=0.006)
        s = db.session(sid)
        assert s.status == "failed" and "disk is full" in s.status_message
    with Database.open(path) as db:
        assert db.integrity_check() == []
        assert_frames_are(db, sid, err.frames_saved)
        # angles of a chunk follow its frames: a commit triggered by the frames leaves them for the next one
        assert err.frames_saved - 10 <= assert_angles_and_sds_are(db, sid) <= err.frames_saved


def tmpfs(mountpoint: Path, size: str) -> bool:
    if os.geteuid() != 0 or shutil.which("mount") is None:
        return False
    mountpoint.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size},mode=0700", "tmpfs", str(mountpoint)],
                       capture_output=True)
    return r.returncode == 0


def test_a_real_full_disk_stops_the_recording_cleanly(tmp_path):
    """A small tmpfs that really runs out of space (ENOSPC from the kernel); needs root to mount."""
    mnt = tmp_path / "small"
    if not tmpfs(mnt, "1m"):
        pytest.skip("cannot mount a tmpfs here (needs root and mount permission)")
    try:
        path = mnt / "db.sqlite3"
        with Database.open(path) as db:
            sid = db.start_session(db.add_patient("P"), child.glove(), "fist_clench")
            err, fed = record_until_stopped(db, sid)
            assert "disk is full" in str(err) or "input/output" in str(err)
            assert 0 < err.frames_saved < fed
        # The user frees space (here: a larger tmpfs would be the same) and opens the database again.
        with Database.open(path) as db:
            assert db.integrity_check() == []
            assert db.session(sid).status in ("failed", "incomplete")
            assert_frames_are(db, sid, err.frames_saved)
            # angles of a chunk follow its frames: a commit triggered by the frames leaves them for the next one
            assert err.frames_saved - 10 <= assert_angles_and_sds_are(db, sid) <= err.frames_saved
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False)


class FailingConnection:
    """A connection whose writes of frames fail with SQLite's I/O error after ``ok`` successful ones."""

    def __init__(self, conn: sqlite3.Connection, ok: int):
        self._conn, self._ok = conn, ok

    def execute(self, sql, *args):
        if sql.startswith("INSERT INTO frame_batches"):
            if self._ok == 0:
                raise sqlite3.OperationalError("disk I/O error")
            self._ok -= 1
        return self._conn.execute(sql, *args)

    def __getattr__(self, name):
        return getattr(self._conn, name)


def test_an_io_error_stops_the_recording_cleanly(tmp_path):
    """SQLITE_IOERR injected at the fourth batch (a failing disk cannot be had on demand)."""
    with Database.open(tmp_path / "db.sqlite3") as db:
        sid = db.start_session(db.add_patient("P"), child.glove(), "fist_clench")
        real = db.conn
        db.conn = FailingConnection(real, ok=3)
        try:
            err, _ = record_until_stopped(db, sid)
        finally:
            db.conn = real
        assert "input/output error" in str(err)
        assert db.conn.execute("SELECT COUNT(*) FROM frame_batches").fetchone()[0] == 3
        assert db.session(sid).status == "failed"
        assert not db.conn.in_transaction and db.integrity_check() == []
        assert_frames_are(db, sid, err.frames_saved)
        # angles of a chunk follow its frames: a commit triggered by the frames leaves them for the next one
        assert err.frames_saved - 10 <= assert_angles_and_sds_are(db, sid) <= err.frames_saved


# --- export and backup ----------------------------------------------------------------------------------

def test_export_and_backup(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        sid = db.start_session(db.add_patient("P"), child.glove(), "fist_clench", source="test://export")
        with SessionRecorder(db, sid) as rec:
            feed(rec, 0, 120, chunk=7)
        db.add_repetition(sid, RepetitionResult(index=0, gesture="fist_clench", cue_s=0.2, detected=True,
                                                onset_s=0.5, peak_s=0.8, reaction_time_s=0.3,
                                                peak_speed_rad_s=np.radians(200.0), sparc=-1.5, success=True))
        db.add_metric(sid, "tam", np.radians(230.0), "rad", subject="index", sd=np.radians(4.0), estimated=False)
        paths = export_session(db, sid, tmp_path / "out")
        assert all(p.stat().st_mode & 0o777 == 0o600 for p in paths.values())

        with paths["angles"].open() as f:
            rows = list(csv.reader(f))
        n = len(JOINT_NAMES)
        assert rows[0] == ["t_s"] + [f"{j}_deg" for j in JOINT_NAMES] + [f"{j}_sd_deg" for j in JOINT_NAMES]
        assert len(rows) == 121
        assert float(rows[5][3]) == pytest.approx(np.degrees(child.angles(4, 1)[1][0, 2]), abs=1e-3)
        assert float(rows[5][1 + n + 2]) == pytest.approx(np.degrees(child.sds(4, 1)[0, 2]), abs=1e-3)
        with paths["metrics"].open() as f:
            metrics = {(r["repetition"], r["name"], r["subject"]): r for r in csv.DictReader(f)}
        assert float(metrics[("", "tam", "index")]["value"]) == pytest.approx(230.0)
        assert (float(metrics[("", "tam", "index")]["sd"]), metrics[("", "tam", "index")]["estimated"]) == (
            pytest.approx(4.0), "0")
        speed = metrics[("0", "peak_speed_rad_s", "")]
        got = (float(speed["value"]), speed["unit"], speed["gesture"])
        assert got == (pytest.approx(200.0), "deg/s", "fist_clench")
        raw = recording_io.load(paths["raw"])
        assert raw.n_frames == 120 and np.array_equal(raw.raw_mag, child.frames(0, 120, 12)["raw_mag"])

        copy = backup(db, tmp_path / "backup" / "copy.sqlite3")
    assert copy.stat().st_mode & 0o777 == 0o600
    with Database.open(copy) as db:
        assert db.integrity_check() == [] and db.frame_count(sid) == 120
        assert len(db.metrics(sid)) == 4  # reaction time, peak speed, SPARC, TAM


@pytest.mark.parametrize("affected, role", [("right", "affected"), ("left", "unaffected"), ("unknown", "unknown")])
def test_v6_marks_old_sessions_as_right_hand_with_the_role_the_patient_says(tmp_path, affected, role):
    """Before v6 only a right hand could be measured; the role follows the patient's affected hand."""
    path = tmp_path / "db.sqlite3"
    populate_v1(path)
    conn = sqlite3.connect(path, isolation_level=None)
    try:
        migrate(conn, 5)
        conn.execute("UPDATE patients SET affected_hand = ?", (affected,))
    finally:
        conn.close()
    with Database.open(path) as db:
        old = db.session(1)
        assert (old.hand, old.hand_role) == ("right", role)
        pid = db.patient_id_or_add("Left Patient")
        sid = db.start_session(pid, old.glove, "fist_clench", hand="left", hand_role="affected")
        assert (db.session(sid).hand, db.session(sid).hand_role) == ("left", "affected")
        with pytest.raises(ValueError, match="unknown hand"):
            db.start_session(pid, old.glove, "fist_clench", hand="both")
        with pytest.raises(ValueError, match="unknown hand role"):
            db.start_session(pid, old.glove, "fist_clench", hand_role="other")
        with pytest.raises(sqlite3.IntegrityError):
            db.conn.execute("UPDATE sessions SET hand = 'middle' WHERE id = ?", (sid,))


def test_a_new_database_opened_by_several_threads_at_once_is_created_once(tmp_path):
    """The window opens a new database from several background threads at once (the patient list, today's
    plan, the hand choice): each must see one schema, never "table ... already exists"."""
    import threading

    path = tmp_path / "new.sqlite3"
    barrier = threading.Barrier(6)
    errors: list[BaseException] = []

    def open_it() -> None:
        barrier.wait()
        try:
            with Database.open(path) as db:
                assert db.schema_version == LATEST_VERSION
        except BaseException as exc:  # noqa: BLE001 - collected and reported below
            errors.append(exc)

    for _round in range(5):
        path.unlink(missing_ok=True)
        threads = [threading.Thread(target=open_it) for _ in range(6)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        barrier.reset()
    assert errors == []
    with Database.open(path) as db:
        assert db.integrity_check() == []
