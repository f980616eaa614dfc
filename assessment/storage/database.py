"""The session database: opening it safely, and its patients, gloves, calibrations, sessions and results.

Opening a database (:meth:`Database.open`) makes its file private (0600, see :mod:`.paths`), turns foreign
keys on, puts it in WAL mode (readers never block the recorder, and a crash never corrupts committed data),
upgrades its schema step by step (:mod:`.schema`) and recovers sessions whose recorder died: a session
still marked ``recording`` whose recording process no longer runs is marked ``incomplete``, keeping every
batch it had committed.

The connection runs in autocommit mode with explicit ``BEGIN IMMEDIATE ... COMMIT`` around each unit of
work (:meth:`Database.transaction`), so what is committed when is never left to the driver.
"""

from __future__ import annotations

import json
import os
import sqlite3
import threading
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path
from typing import Iterator, Mapping
from urllib.parse import quote

import numpy as np

from assessment.storage import blobs
from assessment.storage.active import active_sessions
from assessment.storage.errors import DamagedDatabaseError, SchemaError, StorageError
from assessment.storage.paths import ensure_private_file, resolve_db_path
from assessment.storage.schema import HAND_ROLES, HANDS, LATEST_VERSION, OUTCOMES, migrate, user_version
from glove.files.recording import Recording
from glove.hand_model.joints import JOINT_NAMES
from glove.hardware.device import GloveInfo

STATUSES = ("recording", "complete", "incomplete", "failed")
BUSY_TIMEOUT_S = 5.0  # another process (the GUI and a CLI command) may hold the write lock briefly


def utc_now() -> str:
    """Now, UTC, ISO 8601 with milliseconds."""
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


HAND_LENGTH_RANGE_MM = (100.0, 260.0)  # the hand model's range (glove.hand_model.hand.hand_from_size)


def check_hand_length_mm(hand_length_mm: float | None) -> float | None:
    """``hand_length_mm`` as a float, or None; ``ValueError`` with a plain message outside 100-260 mm."""
    if hand_length_mm is None:
        return None
    value = float(hand_length_mm)
    lo, hi = HAND_LENGTH_RANGE_MM
    if not lo <= value <= hi:  # also refuses NaN
        raise ValueError(f"a hand length of {value:g} mm is outside {lo:.0f}-{hi:.0f} mm "
                         "(measured from the wrist crease to the tip of the middle finger)")
    return value


@dataclass(frozen=True)
class SessionInfo:
    """One row of ``sessions`` (times ISO 8601 UTC; quality figures: frames, seconds, count)."""

    id: int
    patient_id: int
    glove_id: int | None
    calibration_id: int | None
    protocol: str
    layout: str
    rate_hz: float
    glove: GloveInfo
    joint_names: tuple[str, ...]
    source: str
    started_utc: str
    ended_utc: str | None
    status: str
    status_message: str
    lost_frames: int
    magnetic_disturbance_s: float
    reconnections: int
    hand: str = "unknown"
    """The hand that wore the glove: ``left``, ``right`` or ``unknown``."""
    hand_role: str = "unknown"
    """That hand relative to the stroke: ``affected``, ``unaffected`` or ``unknown``."""


_CREATION_LOCK = threading.Lock()


def _may_be_in_creation(path: Path) -> bool:
    """Whether ``path`` is absent or empty: a database another thread of this process may be making."""
    try:
        return path.stat().st_size == 0
    except OSError:
        return True


def _pid_alive(pid: int | None) -> bool:
    """Whether process ``pid`` still runs on this machine (a dead or absent recorder means: recover)."""
    if not pid or pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # it exists, owned by someone else
        return True
    return True


class Database:
    """An open session database. Use :meth:`open`; close it (or use it as a context manager)."""

    def __init__(self, conn: sqlite3.Connection, path: Path):
        self.conn = conn
        self.path = path
        self.read_only = False
        self.read_only_reason = "it is read-only"
        self.recovered_sessions: list[int] = []
        self.recovery_deferred: list[int] = []  # left 'recording': the disk was full when they were to be marked

    # --- opening -------------------------------------------------------------------------------------

    @classmethod
    def open(cls, path: str | os.PathLike | None = None, *, env: Mapping[str, str] | None = None,
             schema_version: int = LATEST_VERSION, recover: bool = True, create: bool = True) -> "Database":
        """Open the database at ``path``, or at ``$GLOVE_REHAB_DB``, or the default; create it if ``create``.

        What each kind of file costs (``docs/storage.md``, "Faults"):

        - a new path: with ``create`` the folder (0700) and the database (0600) are made; without (the
          commands that only read), :class:`StorageError` says nothing is recorded there, and nothing is made;
        - an existing file is checked before anything is written to it or its mode is touched: an empty file,
          or one that is not an SQLite database, is refused unchanged; one SQLite finds damaged
          (``PRAGMA quick_check``) raises :class:`DamagedDatabaseError`, unchanged, with the way to recover;
        - a file without the owner's write permission (0444) is opened read-only: reading works, and any
          write raises :class:`StorageError` ("read-only"); its mode is never changed;
        - a full disk: sessions left ``recording`` by a killed process cannot be marked interrupted now; the
          database still opens (``recovery_deferred`` lists them) and the next open marks them.

        ``schema_version`` below the latest is for tests of the migrations only.
        """
        db_path, is_default = resolve_db_path(path, env)
        # A new database is made by one thread of this process at a time, and a thread that finds the file
        # still empty waits for the one making it: the window opens the database from several threads at
        # once, and each must see one whole schema, never a half-made file.
        with _CREATION_LOCK if _may_be_in_creation(db_path) else nullcontext():
            return cls._open(db_path, is_default, schema_version, recover, create)

    @classmethod
    def _open(cls, db_path: Path, is_default: bool, schema_version: int, recover: bool,
              create: bool) -> "Database":
        existed = db_path.exists()
        if not existed and not create:
            raise StorageError(f"no session database at {db_path}: nothing has been recorded there yet")
        if existed:
            _check_existing_file(db_path)
        read_only = existed and not _owner_may_write(db_path)
        if not existed:
            try:
                ensure_private_file(db_path, private_dir=is_default)
            except OSError as exc:
                raise StorageError(f"cannot create the session database {db_path}: {exc.strerror or exc}") from exc
        try:
            return cls._connect(db_path, existed, read_only, schema_version, recover)
        except StorageError as exc:
            if read_only or not existed or not _disk_full(db_path, exc):
                raise
        # The disk is full: SQLite cannot even create the WAL index a normal open needs. Reading must still
        # work (history, report): open the file immutable and read-only; any write says the disk is full.
        db = cls._connect(db_path, existed, True, schema_version, recover, immutable=True)
        db.read_only_reason = "the disk holding it is full"
        db.recovery_deferred = [r[0] for r in db.conn.execute("SELECT id FROM sessions WHERE status = 'recording'")]
        return db

    @classmethod
    def _connect(cls, db_path: Path, existed: bool, read_only: bool, schema_version: int, recover: bool,
                 immutable: bool = False) -> "Database":
        try:
            flags = "mode=ro&immutable=1" if immutable else "mode=ro"
            target = f"file:{quote(str(db_path))}?{flags}" if read_only else str(db_path)
            conn = sqlite3.connect(target, isolation_level=None, timeout=BUSY_TIMEOUT_S, uri=read_only)
        except sqlite3.Error as exc:
            raise StorageError(f"cannot open the session database {db_path}: {exc}") from exc
        db = cls(conn, db_path)
        db.read_only = read_only
        try:
            conn.execute("PRAGMA foreign_keys = ON")
            if existed:
                _check_integrity(conn, db_path)
                # The file has shown itself a session database: only now is it made private (never a file
                # that was refused, nor one the user made read-only).
                if not read_only:
                    os.chmod(db_path, 0o600)
            if not read_only:
                mode = conn.execute("PRAGMA journal_mode = WAL").fetchone()[0]
                if str(mode).lower() != "wal":
                    raise StorageError(f"{db_path}: the file system does not support SQLite's WAL mode ({mode})")
                conn.execute("PRAGMA synchronous = NORMAL")  # FULL while recording (SessionRecorder)
            if user_version(conn) > LATEST_VERSION:
                raise SchemaError(f"{db_path} has schema version {user_version(conn)}, newer than this "
                                  f"program's {LATEST_VERSION}: update Glove Rehab to open it")
            if read_only and user_version(conn) < schema_version:
                raise SchemaError(f"{db_path} is read-only and of an older version ({user_version(conn)}): "
                                  "make it writable once so that Glove Rehab can update it")
            if not read_only:
                migrate(conn, schema_version)
            if recover and not read_only and schema_version == LATEST_VERSION:
                try:
                    db.recovered_sessions = db.recover_interrupted()
                except StorageError as exc:
                    if not _is_full(exc):
                        raise
                    # A full disk must not lock the user out of reading (history, report): the sessions stay
                    # 'recording' on disk, are read as interrupted, and the next open with space marks them.
                    db.recovery_deferred = [r[0] for r in conn.execute(
                        "SELECT id FROM sessions WHERE status = 'recording'")]
        except sqlite3.OperationalError as exc:
            conn.close()
            raise StorageError(f"cannot read the session database {db_path}: {exc}") from exc
        except sqlite3.DatabaseError as exc:
            conn.close()
            raise StorageError(f"{db_path} is not a readable session database: {exc}") from exc
        except OSError as exc:
            conn.close()
            raise StorageError(f"cannot make {db_path} private: {exc.strerror or exc}") from exc
        except BaseException:
            conn.close()
            raise
        return db

    def close(self) -> None:
        self.conn.close()

    def __enter__(self) -> "Database":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @contextmanager
    def transaction(self) -> Iterator[sqlite3.Connection]:
        """``BEGIN IMMEDIATE`` ... ``COMMIT``, rolled back on any exception."""
        try:
            self.conn.execute("BEGIN IMMEDIATE")
            try:
                yield self.conn
            except BaseException:
                if self.conn.in_transaction:
                    self.conn.execute("ROLLBACK")
                raise
            self.conn.execute("COMMIT")
        except sqlite3.OperationalError as exc:
            # A full disk, a read-only file, an I/O error: one message a person can act on, never a traceback.
            raise StorageError(_write_failure(self.path, exc, self.read_only_reason if self.read_only else "")) from exc
        except sqlite3.DatabaseError as exc:
            raise StorageError(f"the session database {self.path} is damaged ({exc}): nothing more was written. "
                               f"{RECOVERY_ADVICE}") from exc

    @property
    def schema_version(self) -> int:
        return user_version(self.conn)

    def integrity_check(self) -> list[str]:
        """``PRAGMA integrity_check`` and ``foreign_key_check``: empty when the database is sound."""
        problems = [r[0] for r in self.conn.execute("PRAGMA integrity_check") if r[0] != "ok"]
        problems += [f"foreign key: {r}" for r in self.conn.execute("PRAGMA foreign_key_check")]
        return problems

    def recover_interrupted(self) -> list[int]:
        """Mark ``incomplete`` the sessions left ``recording`` by a process that no longer runs.

        Their end time becomes the start plus the duration of the frames they committed. Returns their ids.
        """
        rows = self.conn.execute("SELECT id, recorder_pid FROM sessions WHERE status = 'recording'").fetchall()
        dead = [sid for sid, pid in rows if not _pid_alive(pid) or pid == os.getpid() and not _owned_here(sid)]
        for sid in dead:
            span = self.conn.execute(
                "SELECT MIN(first_frame), SUM(n_frames) FROM frame_batches WHERE session_id = ?", (sid,)).fetchone()
            n = int(span[1] or 0)
            with self.transaction() as c:
                started = c.execute("SELECT started_utc FROM sessions WHERE id = ?", (sid,)).fetchone()[0]
                ended = started
                if n:
                    t0, t1 = self._timestamp_range(sid)
                    ended = (datetime.fromisoformat(started) + timedelta(microseconds=t1 - t0)).isoformat(
                        timespec="milliseconds")
                c.execute("UPDATE sessions SET status = 'incomplete', ended_utc = ?, recorder_pid = NULL, "
                          "status_message = ? WHERE id = ? AND status = 'recording'",
                          (ended, f"recording interrupted; {n} frames recovered", sid))
        return dead

    def _timestamp_range(self, session_id: int) -> tuple[int, int]:
        first = self.conn.execute("SELECT device_timestamp_us, n_frames FROM frame_batches WHERE session_id = ? "
                                  "ORDER BY first_frame LIMIT 1", (session_id,)).fetchone()
        last = self.conn.execute("SELECT device_timestamp_us, n_frames FROM frame_batches WHERE session_id = ? "
                                 "ORDER BY first_frame DESC LIMIT 1", (session_id,)).fetchone()
        t_first = blobs.decode("device_timestamp_us", first[0], (first[1],))
        t_last = blobs.decode("device_timestamp_us", last[0], (last[1],))
        return int(t_first[0]), int(t_last[-1])

    # --- patients, gloves, calibrations --------------------------------------------------------------

    def add_patient(self, name: str, notes: str = "", affected_hand: str = "unknown",
                    hand_length_mm: float | None = None) -> int:
        """Add a patient; ``hand_length_mm`` (wrist crease to middle fingertip) may be unknown (None)."""
        name = name.strip()
        if not name:
            raise ValueError("a patient needs a name")
        hand_length_mm = check_hand_length_mm(hand_length_mm)
        try:
            with self.transaction() as c:
                return int(c.execute("INSERT INTO patients (name, created_utc, notes, affected_hand, hand_length_mm) "
                                     "VALUES (?, ?, ?, ?, ?)",
                                     (name, utc_now(), notes, affected_hand, hand_length_mm)).lastrowid)
        except sqlite3.IntegrityError as exc:
            raise ValueError(f"cannot add patient {name!r}: {exc}") from exc

    def hand_length_mm(self, patient_id: int) -> float | None:
        """The patient's hand length in mm, or None when it was never measured."""
        row = self.conn.execute("SELECT hand_length_mm FROM patients WHERE id = ?", (patient_id,)).fetchone()
        if row is None:
            raise ValueError(f"no patient with id {patient_id}")
        return None if row[0] is None else float(row[0])

    def set_hand_length_mm(self, patient_id: int, hand_length_mm: float | None) -> None:
        hand_length_mm = check_hand_length_mm(hand_length_mm)
        with self.transaction() as c:
            if c.execute("UPDATE patients SET hand_length_mm = ? WHERE id = ?",
                         (hand_length_mm, patient_id)).rowcount != 1:
                raise ValueError(f"no patient with id {patient_id}")

    def affected_hand(self, patient_id: int) -> str:
        """The hand the stroke affected: ``left``, ``right`` or ``unknown`` (never recorded)."""
        row = self.conn.execute("SELECT affected_hand FROM patients WHERE id = ?", (patient_id,)).fetchone()
        if row is None:
            raise ValueError(f"no patient with id {patient_id}")
        return str(row[0])

    def set_affected_hand(self, patient_id: int, side: str) -> None:
        """Record the hand the stroke affected (``left``, ``right`` or ``unknown``)."""
        if side not in HANDS:
            raise ValueError(f"unknown hand {side!r}; known: {', '.join(HANDS)}")
        with self.transaction() as c:
            if c.execute("UPDATE patients SET affected_hand = ? WHERE id = ?", (side, patient_id)).rowcount != 1:
                raise ValueError(f"no patient with id {patient_id}")

    def patient_id(self, name: str) -> int | None:
        row = self.conn.execute("SELECT id FROM patients WHERE name = ?", (name.strip(),)).fetchone()
        return None if row is None else int(row[0])

    def patient_id_or_add(self, name: str) -> int:
        pid = self.patient_id(name)
        return self.add_patient(name) if pid is None else pid

    def register_glove(self, info: GloveInfo) -> int:
        """The id of the glove with ``info.serial_number``, added or its description brought up to date."""
        with self.transaction() as c:
            c.execute("INSERT INTO gloves (serial_number, firmware_version, layout, info_json, first_seen_utc) "
                      "VALUES (?, ?, ?, ?, ?) ON CONFLICT (serial_number) DO UPDATE SET "
                      "firmware_version = excluded.firmware_version, layout = excluded.layout, "
                      "info_json = excluded.info_json",
                      (info.serial_number, info.firmware_version, info.layout, info.to_json(), utc_now()))
            return int(c.execute("SELECT id FROM gloves WHERE serial_number = ?", (info.serial_number,)).fetchone()[0])

    def add_calibration(self, glove_id: int, kind: str, params: dict) -> int:
        """Store a calibration of a glove (``kind`` e.g. ``'imu'``); ``params`` must be JSON-able."""
        with self.transaction() as c:
            return int(c.execute("INSERT INTO calibrations (glove_id, created_utc, kind, params_json) "
                                 "VALUES (?, ?, ?, ?)",
                                 (glove_id, utc_now(), kind, json.dumps(params, allow_nan=False))).lastrowid)

    def latest_calibration(self, glove_id: int, kind: str) -> tuple[int, dict] | None:
        row = self.conn.execute("SELECT id, params_json FROM calibrations WHERE glove_id = ? AND kind = ? "
                                "ORDER BY created_utc DESC, id DESC LIMIT 1", (glove_id, kind)).fetchone()
        return None if row is None else (int(row[0]), json.loads(row[1]))

    # --- sessions ------------------------------------------------------------------------------------

    def start_session(self, patient_id: int, glove: GloveInfo, protocol: str, *, joint_names=JOINT_NAMES,
                      source: str = "", glove_id: int | None = None, calibration_id: int | None = None,
                      hand: str = "unknown", hand_role: str = "unknown") -> int:
        """A new session in status ``recording``, owned by this process.

        ``hand`` is the hand that wears the glove (``left``, ``right``, ``unknown``), ``hand_role`` that hand
        relative to the stroke (``affected``, ``unaffected``, ``unknown``).
        """
        if hand not in HANDS:
            raise ValueError(f"unknown hand {hand!r}; known: {', '.join(HANDS)}")
        if hand_role not in HAND_ROLES:
            raise ValueError(f"unknown hand role {hand_role!r}; known: {', '.join(HAND_ROLES)}")
        with self.transaction() as c:
            return int(c.execute(
                "INSERT INTO sessions (patient_id, glove_id, calibration_id, protocol, layout, rate_hz, glove_json, "
                "joint_names_json, source, started_utc, status, recorder_pid, hand, hand_role) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'recording', ?, ?, ?)",
                (patient_id, glove_id, calibration_id, protocol, glove.layout, glove.rate_hz, glove.to_json(),
                 json.dumps(list(joint_names)), source, utc_now(), os.getpid(), hand, hand_role)).lastrowid)

    def set_status(self, session_id: int, status: str, message: str = "") -> None:
        if status not in STATUSES:
            raise ValueError(f"unknown session status {status!r}; known: {', '.join(STATUSES)}")
        ended = None if status == "recording" else utc_now()
        with self.transaction() as c:
            c.execute("UPDATE sessions SET status = ?, status_message = ?, ended_utc = COALESCE(ended_utc, ?), "
                      "recorder_pid = CASE WHEN ? = 'recording' THEN recorder_pid END WHERE id = ?",
                      (status, message, ended, status, session_id))

    def session(self, session_id: int) -> SessionInfo:
        rows = self._sessions("WHERE s.id = ?", (session_id,))
        if not rows:
            raise KeyError(f"no session {session_id}")
        return rows[0]

    def sessions(self, patient_id: int | None = None) -> list[SessionInfo]:
        """Sessions in start order, of one patient or all."""
        if patient_id is None:
            return self._sessions("", ())
        return self._sessions("WHERE s.patient_id = ?", (patient_id,))

    def _sessions(self, where: str, args: tuple) -> list[SessionInfo]:
        rows = self.conn.execute(
            "SELECT id, patient_id, glove_id, calibration_id, protocol, layout, rate_hz, glove_json, joint_names_json, "
            "source, started_utc, ended_utc, status, status_message, lost_frames, magnetic_disturbance_s, "
            f"reconnections, hand, hand_role FROM sessions s {where} ORDER BY started_utc, id", args).fetchall()
        return [SessionInfo(id=r[0], patient_id=r[1], glove_id=r[2], calibration_id=r[3], protocol=r[4], layout=r[5],
                            rate_hz=r[6], glove=GloveInfo.from_json(r[7]), joint_names=tuple(json.loads(r[8])),
                            source=r[9], started_utc=r[10], ended_utc=r[11], status=r[12], status_message=r[13],
                            lost_frames=r[14], magnetic_disturbance_s=r[15], reconnections=r[16], hand=r[17],
                            hand_role=r[18]) for r in rows]

    # --- results -------------------------------------------------------------------------------------

    def add_repetition(self, session_id: int, result) -> int:
        """Store a repetition (an :class:`~assessment.metrics.RepetitionResult`) and its metrics.

        Its ``outcome`` and ``failure_reason`` are stored when the result has them; otherwise the outcome
        follows ``success`` and the reason is unknown (NULL). A metric's ``sd`` and ``estimated`` are stored
        where the result's ``uncertainty()`` gives them (NULL otherwise).
        """
        def num(x):
            return float(x) if np.isfinite(x) else None

        success = bool(result.success)
        outcome = getattr(result, "outcome", None) or ("success" if success else "not_successful")
        if outcome not in OUTCOMES:
            raise ValueError(f"unknown repetition outcome {outcome!r}; known: {', '.join(OUTCOMES)}")
        reason = getattr(result, "failure_reason", None)
        with self.transaction() as c:
            rid = int(c.execute(
                "INSERT INTO repetitions (session_id, idx, gesture, cue_s, onset_s, peak_s, release_s, end_s, success, "
                "outcome, failure_reason) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (session_id, int(result.index), result.gesture, float(result.cue_s), num(result.onset_s),
                 num(result.peak_s), num(result.release_s), num(result.release_end_s), int(success), outcome,
                 None if reason is None else str(reason))).lastrowid)
            # A metric's SD and whether it is an estimate, where the result knows them (RepetitionResult.uncertainty).
            unc = result.uncertainty() if hasattr(result, "uncertainty") else {}
            c.executemany("INSERT INTO metrics (session_id, repetition_id, name, value, unit, sd, estimated) "
                          "VALUES (?, ?, ?, ?, ?, ?, ?)",
                          [(session_id, rid, name, v, unit, *((float(unc[name][0]), int(unc[name][1]))
                                                              if name in unc else (None, None)))
                           for name, (v, unit) in result.metrics().items()])
        return rid

    def add_metric(self, session_id: int, name: str, value: float, unit: str, subject: str = "",
                   repetition_id: int | None = None, *, sd: float | None = None,
                   estimated: bool | None = None) -> None:
        """Store one session-level (or repetition-level) metric, e.g. a finger's TAM (``subject='index'``).

        ``sd``: the standard deviation of ``value`` in the same unit (None: unknown); ``estimated``: whether
        its uncertainty makes it an estimate rather than a measurement (None: unknown).
        """
        if not np.isfinite(value):
            raise ValueError(f"metric {name} must be finite, got {value}")
        if sd is not None and not (np.isfinite(sd) and sd >= 0):
            raise ValueError(f"the SD of metric {name} must be finite and not negative, got {sd}")
        with self.transaction() as c:
            c.execute("INSERT INTO metrics (session_id, repetition_id, name, subject, value, unit, sd, estimated) "
                      "VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                      (session_id, repetition_id, name, subject, float(value), unit,
                       None if sd is None else float(sd), None if estimated is None else int(bool(estimated))))

    def repetitions(self, session_id: int) -> list[dict]:
        """A session's repetitions in order: ``id``, ``idx``, ``gesture``, times (s; None when not found),
        ``success`` (0/1), ``outcome`` (``success``/``not_successful``/``no_movement``) and
        ``failure_reason`` (plain words; '' on success; None when stored before schema v5)."""
        cur = self.conn.execute("SELECT id, idx, gesture, cue_s, onset_s, peak_s, release_s, end_s, success, outcome, "
                                "failure_reason FROM repetitions WHERE session_id = ? ORDER BY idx", (session_id,))
        cols = [d[0] for d in cur.description]
        return [dict(zip(cols, r)) for r in cur.fetchall()]

    def metrics(self, session_id: int) -> list[dict]:
        """Every metric of a session: ``repetition`` (index or ``None``), ``name``, ``subject``, ``value``,
        ``unit``, ``sd`` (same unit, or None) and ``estimated`` (0/1, or None when unknown)."""
        cur = self.conn.execute(
            "SELECT r.idx AS repetition, m.name, m.subject, m.value, m.unit, m.sd, m.estimated FROM metrics m "
            "LEFT JOIN repetitions r ON r.id = m.repetition_id WHERE m.session_id = ? "
            "ORDER BY r.idx IS NOT NULL, r.idx, m.id", (session_id,))
        cols = [d[0] for d in cur.description]
        return [dict(zip(cols, r)) for r in cur.fetchall()]

    def events(self, session_id: int) -> list[tuple[float, str, dict]]:
        rows = self.conn.execute("SELECT t_s, kind, payload_json FROM session_events WHERE session_id = ? "
                                 "ORDER BY t_s, id", (session_id,)).fetchall()
        return [(float(t), kind, json.loads(p)) for t, kind, p in rows]

    # --- recorded data -------------------------------------------------------------------------------

    def frame_count(self, session_id: int) -> int:
        return int(self.conn.execute("SELECT COALESCE(SUM(n_frames), 0) FROM frame_batches WHERE session_id = ?",
                                     (session_id,)).fetchone()[0])

    def recording(self, session_id: int) -> Recording:
        """The session's raw frames as a :class:`glove.files.recording.Recording` (no ground truth)."""
        info = self.session(session_id)
        s = info.glove.n_imus
        cols = ("device_timestamp_us", "seq", "raw_gyr", "raw_acc", "raw_mag", "imu_status")
        parts: dict[str, list[np.ndarray]] = {c: [] for c in cols}
        expected = 0
        for row in self.conn.execute(f"SELECT first_frame, n_frames, {', '.join(cols)} FROM frame_batches "
                                     "WHERE session_id = ? ORDER BY first_frame", (session_id,)):
            first, n = row[0], row[1]
            if first != expected:
                raise StorageError(f"session {session_id}: frames {expected}-{first - 1} are missing")
            expected = first + n
            shapes = ((n,), (n,), (n, s, 3), (n, s, 3), (n, s, 3), (n, s))
            for c, blob, shape in zip(cols, row[2:], shapes):
                parts[c].append(blobs.decode(c, blob, shape))
        empty = {"device_timestamp_us": (0,), "seq": (0,), "raw_gyr": (0, s, 3), "raw_acc": (0, s, 3),
                 "raw_mag": (0, s, 3), "imu_status": (0, s)}
        arrays = {c: np.concatenate(parts[c]) if parts[c] else np.zeros(empty[c], blobs.DTYPES[c].newbyteorder("="))
                  for c in cols}
        return Recording(glove=info.glove, source=info.source, **arrays)

    def angles(self, session_id: int) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
        """The session's joint angles: times ``(N,)`` s, angles ``(N, J)`` rad (float64), joint names ``(J,)``."""
        names = self.session(session_id).joint_names
        t_parts, a_parts = [], []
        for n, t_blob, a_blob in self.conn.execute(
                "SELECT n_samples, t_s, angles_rad FROM angle_batches WHERE session_id = ? ORDER BY first_sample",
                (session_id,)):
            t_parts.append(blobs.decode("t_s", t_blob, (n,)))
            a_parts.append(blobs.decode("angles_rad", a_blob, (n, len(names))).astype(np.float64))
        if not t_parts:
            return np.zeros(0), np.zeros((0, len(names))), names
        return np.concatenate(t_parts), np.concatenate(a_parts), names

    def angles_sd(self, session_id: int) -> np.ndarray | None:
        """The standard deviations of the session's joint angles, ``(N, J)`` rad (float64), row for row with
        :meth:`angles`; None when none were stored; NaN in batches stored without them."""
        n_joints = len(self.session(session_id).joint_names)
        parts, any_sd = [], False
        for n, blob in self.conn.execute("SELECT n_samples, angles_sd_rad FROM angle_batches WHERE session_id = ? "
                                         "ORDER BY first_sample", (session_id,)):
            if blob is None:
                parts.append(np.full((n, n_joints), np.nan))
            else:
                any_sd = True
                parts.append(blobs.decode("angles_sd_rad", blob, (n, n_joints)).astype(np.float64))
        return np.concatenate(parts) if any_sd else None


RECOVERY_ADVICE = ("Restore your latest backup, or copy what can still be read into a new database with "
                   "`glove-rehab recover --db DAMAGED --out NEW` (the damaged file is left as it is).")


def _check_existing_file(path: Path) -> None:
    """Refuse, unchanged, what cannot be a session database: a folder, an empty file, another kind of file."""
    if not path.is_file():
        raise StorageError(f"{path} is not a file")
    try:
        with path.open("rb") as f:
            header = f.read(16)
    except OSError as exc:
        raise StorageError(f"cannot read {path}: {exc.strerror or exc}") from exc
    if not header:
        raise StorageError(f"{path} is an empty file, not a session database (nothing was written to it)")
    if header != b"SQLite format 3\x00":
        raise StorageError(f"{path} is not a session database (not an SQLite file; nothing was written to it)")


def _owner_may_write(path: Path) -> bool:
    """The file's own write bit: ``os.access`` is always true for root, who must not write a 0444 file either."""
    return bool(path.stat().st_mode & 0o200) and os.access(path, os.W_OK)


def _check_integrity(conn: sqlite3.Connection, path: Path) -> None:
    """``PRAGMA quick_check`` (every page read once: about 0.1 s per 100 MB): a damaged file is reported by
    every command that opens it, before anything is written to it."""
    try:
        problems = [r[0] for r in conn.execute("PRAGMA quick_check(5)") if r[0] != "ok"]
    except sqlite3.OperationalError:
        raise  # not damage: the disk (full, I/O error) or a lock; the caller says so
    except sqlite3.DatabaseError as exc:
        if "not a database" in str(exc):
            raise
        problems = [str(exc)]
    problems = [" ".join(p.replace("*** in database main ***", "").split()) for p in problems]
    if problems:
        raise DamagedDatabaseError(f"the session database {path} is damaged ({problems[0]}); nothing was "
                                   f"written to it. {RECOVERY_ADVICE}", path, problems)


def _is_full(exc: BaseException) -> bool:
    return "full" in str(exc).lower()


def _disk_full(path: Path, exc: BaseException) -> bool:
    """The open failed because the disk holding ``path`` has no space (SQLite often says only "I/O error")."""
    if _is_full(exc):
        return True
    try:
        st = os.statvfs(path.parent)
    except OSError:
        return False
    return st.f_bavail * st.f_frsize < 64 * 1024


def _write_failure(path: Path, exc: sqlite3.OperationalError, read_only_reason: str = "") -> str:
    text = str(exc)
    if read_only_reason == "the disk holding it is full":
        return (f"the disk holding the session database {path} is full: nothing was written. Free some space, "
                "then try again")
    if "readonly" in text.replace("-", "").replace(" ", "") or "read-only" in text:
        return f"the session database {path} is read-only: nothing was written (make it writable to record)"
    if _is_full(exc):
        return (f"the disk holding the session database {path} is full: nothing was written. Free some space, "
                "then try again")
    return f"cannot write to the session database {path}: {text}"


def _owned_here(session_id: int) -> bool:
    """Whether a recorder of this process is recording ``session_id`` (see :mod:`.active`)."""
    return session_id in active_sessions()
