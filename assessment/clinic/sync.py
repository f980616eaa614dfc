"""Pushing a home's sessions to the clinic server: idempotent, resumable, never in a session's way. Each
pass then brings the patient's programs down and sends the weekly adherence up (:mod:`.programs_sync`).

One session is one server transaction: its row (with the home's summary of it, :mod:`assessment.summaries`),
repetitions, metrics, events and joint-angle batches, and with ``frames`` its raw frame batches; the rows go
as the home stores them (the arrays' bytes unchanged). The session's row is inserted first with ``ON CONFLICT
(uuid) DO NOTHING``: when the server has it already (a sync killed after the server's commit and before the
home noted it), nothing is inserted twice and the home only notes it. The home notes a session as uploaded
(:mod:`.local_state`) only after the server has committed it. So a sync killed at any point, or a server that
goes away in the middle, leaves each session either wholly on the server or not at all, and the next sync
sends what is missing: no duplicate, no loss. Raw frames asked for later go in a transaction of their own
(``ON CONFLICT DO NOTHING`` per batch).

:func:`sync` runs one pass; :class:`BackgroundSync` runs passes in a thread of its own, with its own database
connection, so a session being recorded is never waited for (SQLite's WAL lets it read while the recorder
writes; the notes it writes are one-row transactions).
"""

from __future__ import annotations

import json
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np

from assessment.clinic import credentials, local_state
from assessment.clinic.errors import ClinicError, CredentialRefused, ServerUnreachable
from assessment.storage.database import Database, utc_now
from assessment.summaries import session_summary

if TYPE_CHECKING:
    import psycopg

SESSION_COLUMNS = ("protocol", "layout", "rate_hz", "glove_json", "joint_names_json", "source", "started_utc",
                   "ended_utc", "status", "status_message", "lost_frames", "magnetic_disturbance_s",
                   "reconnections", "hand", "hand_role")
FRAME_COLUMNS = ("first_frame", "n_frames", "device_timestamp_us", "seq", "raw_gyr", "raw_acc", "raw_mag",
                 "imu_status")


@dataclass
class SyncResult:
    """What one pass did.

    Attributes
    ----------
    uploaded : list of str
        UUIDs of the sessions this pass sent.
    already_there : list of str
        UUIDs the server had already (a pass killed after the server's commit): noted, not sent again.
    frames_uploaded : list of str
        UUIDs whose raw frames this pass sent.
    programs_received : int
        Programs from the clinic that changed the home's copy.
    adherence_weeks_sent : int
        Weekly adherence rows sent up.
    waiting : int
        Sessions still waiting after the pass.
    error : str or None
        Why the pass stopped early (plain words), or None.
    """

    uploaded: list[str] = field(default_factory=list)
    already_there: list[str] = field(default_factory=list)
    frames_uploaded: list[str] = field(default_factory=list)
    programs_received: int = 0
    adherence_weeks_sent: int = 0
    waiting: int = 0
    error: str | None = None


def server_name(credential: credentials.HomeCredential) -> str:
    """How the home names the server in its notes: ``login@host:port/database``."""
    return f"{credential.user}@{credential.host}:{credential.port}/{credential.dbname}"


def local_patient_id(db: Database, credential: credentials.HomeCredential) -> int:
    """The home's id of the credential's patient; :class:`ClinicError` when not linked or not there."""
    if not credential.local_patient:
        raise ClinicError("the clinic credential is not linked to a patient yet: "
                          "`glove-rehab sync --setup FILE --patient NAME`")
    pid = db.patient_id(credential.local_patient)
    if pid is None:
        raise ClinicError(f"no patient {credential.local_patient!r} in this session database")
    return pid


def sync(db: Database, credential: credentials.HomeCredential, credential_file: str | Path, *,
         frames: bool = False, stop: threading.Event | None = None,
         before_session: Callable[[local_state.Pending], None] | None = None) -> SyncResult:
    """One pass: send every finished session of the credential's patient that the server lacks.

    ``frames``: also the raw frames (of the sessions sent now and of those sent before without them).
    ``stop``: checked between sessions. ``before_session``: called before each session (for tests).
    Raises :class:`ClinicError` subclasses for a refused credential or certificate; an unreachable server or
    one lost in the middle ends the pass with ``error`` set (the next pass goes on), as the sync state notes.
    """
    # psycopg (0.15 s to import) and the modules that talk to the server are imported when a pass runs:
    # ``sync --status`` and the GUI's status line read the local database alone.
    import psycopg

    from assessment.clinic.connect import connect_home
    from assessment.clinic.programs_sync import pull_programs, push_adherence

    patient_id = local_patient_id(db, credential)
    result = SyncResult()
    local_state.set_state(db, last_attempt_utc=utc_now())
    try:
        todo = local_state.pending(db, patient_id, frames=frames)
        # Connect even with nothing to send: the pass checks the credential (a revoked one is said at once).
        with connect_home(credential, credential_file) as conn:
            server = server_name(credential)
            for item in todo:
                if stop is not None and stop.is_set():
                    break
                if before_session is not None:
                    before_session(item)
                if item.frames_only:
                    _upload_frames(conn, db, item, credential.patient_id)
                    result.frames_uploaded.append(item.uuid)
                else:
                    sent = _upload_session(conn, db, item, credential.patient_id, frames=frames)
                    (result.uploaded if sent else result.already_there).append(item.uuid)
                    if frames:
                        result.frames_uploaded.append(item.uuid)
                local_state.mark_uploaded(db, item.session_id, server, with_frames=frames)
            if stop is None or not stop.is_set():
                try:
                    result.programs_received = pull_programs(conn, db, patient_id)
                    result.adherence_weeks_sent = push_adherence(conn, db, patient_id, credential.patient_id)
                except ClinicError as exc:  # a program the home cannot use: said, the sessions went all the same
                    result.error = str(exc)
    except (ServerUnreachable, psycopg.OperationalError) as exc:
        result.error = str(exc) if isinstance(exc, ClinicError) else (
            f"the connection to the clinic server was lost ({str(exc).strip().splitlines()[0] if str(exc) else exc}); "
            "the sessions stay on this computer and are uploaded later")
    except ClinicError as exc:  # refused credential or certificate, a session under another patient
        local_state.set_state(db, last_error=str(exc))
        raise
    result.waiting = len(local_state.pending(db, patient_id))
    if result.error is None:
        local_state.set_state(db, last_success_utc=utc_now(), last_error=None)
    else:
        local_state.set_state(db, last_error=result.error)
    return result


def _finite_or_none(x) -> float | None:
    return float(x) if x is not None and np.isfinite(x) else None


def _summary_figures(summary) -> dict:
    """The overview's per-session figures from the home's :class:`~assessment.summaries.SessionSummary`."""
    flex = [j.arom.value for name, j in summary.joints.items() if name.endswith("_flex") and np.isfinite(j.arom.value)]
    return {"mean_tam_percent": _finite_or_none(summary.mean_tam_percent),
            "mean_arom_rad": float(np.mean(flex)) if flex else None,
            "success_rate": _finite_or_none(summary.success.rate) if summary.success.attempts else None,
            "quality_warnings": len(summary.quality.warnings)}


def _upload_session(conn: psycopg.Connection, db: Database, item: local_state.Pending, server_patient: str, *,
                    frames: bool) -> bool:
    """Send one session in one transaction; False when the server had it already."""
    sid, suuid = item.session_id, item.uuid
    c = db.conn
    row = c.execute(f"SELECT {', '.join(SESSION_COLUMNS)} FROM sessions WHERE id = ?", (sid,)).fetchone()
    s = dict(zip(SESSION_COLUMNS, row))
    summary = session_summary(db, db.session(sid))
    reps = c.execute("SELECT idx, gesture, cue_s, onset_s, peak_s, release_s, end_s, success, outcome, failure_reason "
                     "FROM repetitions WHERE session_id = ? ORDER BY idx", (sid,)).fetchall()
    metrics = c.execute("SELECT r.idx, m.name, m.subject, m.value, m.unit, m.sd, m.estimated FROM metrics m "
                        "LEFT JOIN repetitions r ON r.id = m.repetition_id WHERE m.session_id = ? ORDER BY m.id",
                        (sid,)).fetchall()
    events = c.execute("SELECT t_s, kind, payload_json FROM session_events WHERE session_id = ? ORDER BY t_s, id",
                       (sid,)).fetchall()
    angles = c.execute("SELECT first_sample, n_samples, t_s, angles_rad, angles_sd_rad FROM angle_batches "
                       "WHERE session_id = ? ORDER BY first_sample", (sid,)).fetchall()
    n_samples = sum(int(a[1]) for a in angles)
    fig = _summary_figures(summary)
    with conn.transaction():
        inserted = conn.execute(
            "INSERT INTO clinic.sessions (uuid, patient_id, protocol, layout, rate_hz, glove_json, joint_names, "
            "source, started_utc, ended_utc, status, status_message, lost_frames, magnetic_disturbance_s, "
            "reconnections, hand, hand_role, summary, mean_tam_percent, mean_arom_rad, success_rate, quality_warnings, "
            "n_repetitions, n_metrics, n_events, n_angle_samples) "
            f"VALUES ({', '.join(['%s'] * 26)}) ON CONFLICT (uuid) DO NOTHING RETURNING uuid",
            (suuid, server_patient, s["protocol"], s["layout"], s["rate_hz"], s["glove_json"],
             json.loads(s["joint_names_json"]), s["source"], s["started_utc"], s["ended_utc"], s["status"],
             s["status_message"], s["lost_frames"], s["magnetic_disturbance_s"], s["reconnections"], s["hand"],
             s["hand_role"], json.dumps(summary.to_dict()), fig["mean_tam_percent"], fig["mean_arom_rad"],
             fig["success_rate"], fig["quality_warnings"], len(reps), len(metrics), len(events),
             n_samples)).fetchone()
        if inserted is None:
            if conn.execute("SELECT 1 FROM clinic.sessions WHERE uuid = %s", (suuid,)).fetchone() is None:
                raise ClinicError(f"session {suuid} exists on the server under another patient")
            return False
        cur = conn.cursor()
        cur.executemany(
            "INSERT INTO clinic.repetitions (session_uuid, patient_id, idx, gesture, cue_s, onset_s, peak_s, "
            "release_s, end_s, success, outcome, failure_reason) "
            "VALUES (%s, %s, %s, %s, %s, %s, %s, %s, %s, %s, %s, %s)",
            [(suuid, server_patient, r[0], r[1], r[2], r[3], r[4], r[5], r[6], bool(r[7]), r[8], r[9]) for r in reps])
        cur.executemany(
            "INSERT INTO clinic.metrics (session_uuid, patient_id, seq, repetition_idx, name, subject, value, unit, "
            "sd, estimated) VALUES (%s, %s, %s, %s, %s, %s, %s, %s, %s, %s)",
            [(suuid, server_patient, i, m[0], m[1], m[2], m[3], m[4], m[5], None if m[6] is None else bool(m[6]))
             for i, m in enumerate(metrics)])
        cur.executemany(
            "INSERT INTO clinic.events (session_uuid, patient_id, seq, t_s, kind, payload) "
            "VALUES (%s, %s, %s, %s, %s, %s)",
            [(suuid, server_patient, i, e[0], e[1], e[2]) for i, e in enumerate(events)])
        cur.executemany(
            "INSERT INTO clinic.angle_batches (session_uuid, patient_id, first_sample, n_samples, t_s, angles_rad, "
            "angles_sd_rad) VALUES (%s, %s, %s, %s, %s, %s, %s)",
            [(suuid, server_patient, a[0], a[1], a[2], a[3], a[4]) for a in angles])
        if frames:
            _insert_frames(cur, db, sid, suuid, server_patient)
    return True


def _insert_frames(cur: psycopg.Cursor, db: Database, sid: int, suuid: str, server_patient: str) -> None:
    rows = db.conn.execute(f"SELECT {', '.join(FRAME_COLUMNS)} FROM frame_batches WHERE session_id = ? "
                           "ORDER BY first_frame", (sid,))
    cur.executemany(
        f"INSERT INTO clinic.frame_batches (session_uuid, patient_id, {', '.join(FRAME_COLUMNS)}) "
        f"VALUES (%s, %s, {', '.join(['%s'] * len(FRAME_COLUMNS))}) ON CONFLICT DO NOTHING",
        [(suuid, server_patient, *r) for r in rows])


def _upload_frames(conn: psycopg.Connection, db: Database, item: local_state.Pending, server_patient: str) -> None:
    with conn.transaction():
        _insert_frames(conn.cursor(), db, item.session_id, item.uuid, server_patient)


@dataclass(frozen=True)
class SyncStatus:
    """The sync state a person sees: configured or not, sessions waiting and uploaded, the last outcome."""

    configured: bool
    waiting: int
    uploaded: int
    last_attempt_utc: str | None
    last_success_utc: str | None
    last_error: str | None
    running: bool = False

    def describe(self) -> str:
        """One line for the status bar and ``sync --status``."""
        if not self.configured:
            return "no clinic server set up: sessions stay on this computer"
        waiting = ("nothing waiting to upload" if self.waiting == 0 else
                   f"{self.waiting} session{'s' if self.waiting != 1 else ''} waiting to upload")
        if self.running:
            return f"uploading: {waiting}"
        if self.last_error:
            return f"{waiting} (last attempt: {self.last_error})"
        when = f"; last upload {self.last_success_utc[:16].replace('T', ' ')} UTC" if self.last_success_utc else ""
        return f"{waiting}{when}"

    def to_dict(self) -> dict:
        return dict(self.__dict__, description=self.describe())


def sync_status(db: Database, credential_file: str | Path | None = None, *, running: bool = False) -> SyncStatus:
    """The sync state of ``db`` (``credential_file``: default beside the database)."""
    path = Path(credential_file) if credential_file else credentials.credential_path(db.path)
    patient_id = None
    configured = path.exists()
    if configured:
        try:
            cred = credentials.load(path)
            patient_id = db.patient_id(cred.local_patient) if cred.local_patient else None
        except (OSError, ValueError):
            configured = False
    waiting, uploaded = local_state.counts(db, patient_id) if configured and patient_id is not None else (0, 0)
    st = local_state.state(db)
    return SyncStatus(configured=configured, waiting=waiting, uploaded=uploaded,
                      last_attempt_utc=st.get("last_attempt_utc"), last_success_utc=st.get("last_success_utc"),
                      last_error=st.get("last_error"), running=running)


class BackgroundSync:
    """Sync passes in a thread of its own, every ``interval_s`` and when :meth:`wake` is called.

    It opens its own connection to the session database at ``db_path`` for each pass (SQLite connections
    belong to one thread), so nothing it does waits for, or makes wait, a session being recorded. Offline is
    normal: a pass that cannot reach the server notes why and the next one tries again. A refused credential
    stops the passes (retrying cannot help) until :meth:`start` is called again. ``on_status`` (optional) is
    called from the thread with a :class:`SyncStatus` after every pass; a GUI forwards it through a signal.

    Parameters
    ----------
    db_path : path
        The session database.
    credential_file : path, optional
        The home's credential (default: beside the database).
    interval_s : float
        Seconds between passes.
    frames : bool
        Also send raw frames.
    """

    def __init__(self, db_path: str | Path, credential_file: str | Path | None = None, *, interval_s: float = 300.0,
                 frames: bool = False, on_status: Callable[[SyncStatus], None] | None = None):
        self.db_path = Path(db_path)
        self.credential_file = Path(credential_file) if credential_file else credentials.credential_path(db_path)
        self.interval_s = float(interval_s)
        self.frames = frames
        self.on_status = on_status
        self._stop = threading.Event()
        self._wake = threading.Event()
        self._thread: threading.Thread | None = None
        self._lock = threading.Lock()
        self._status: SyncStatus | None = None
        self.passes = 0

    @property
    def status(self) -> SyncStatus | None:
        """The status after the last pass (None before the first)."""
        with self._lock:
            return self._status

    def start(self) -> None:
        if self._thread is not None and self._thread.is_alive():
            return
        self._stop.clear()
        self._thread = threading.Thread(target=self._run, name="clinic-sync", daemon=True)
        self._thread.start()

    def wake(self) -> None:
        """Run a pass now (e.g. when a session has just ended)."""
        self._wake.set()

    def stop(self, timeout_s: float = 10.0) -> bool:
        """Stop after the session being sent (if any); True when the thread ended within ``timeout_s``."""
        self._stop.set()
        self._wake.set()
        if self._thread is None:
            return True
        self._thread.join(timeout_s)
        return not self._thread.is_alive()

    def _run(self) -> None:
        while not self._stop.is_set():
            keep_going = self._one_pass()
            self.passes += 1
            if not keep_going:
                return
            self._wake.wait(self.interval_s)
            self._wake.clear()

    def _one_pass(self) -> bool:
        try:
            db = Database.open(self.db_path, recover=False)
        except Exception:  # noqa: BLE001 - the database is the session's: never fail it from here
            return True
        keep_going = True
        try:
            if self.credential_file.exists():
                try:
                    cred = credentials.load(self.credential_file)
                    sync(db, cred, self.credential_file, frames=self.frames, stop=self._stop)
                except CredentialRefused:
                    keep_going = False
                except (ClinicError, ValueError, OSError) as exc:
                    local_state.set_state(db, last_error=str(exc))
            status = sync_status(db, self.credential_file)
        finally:
            db.close()
        with self._lock:
            self._status = status
        if self.on_status is not None:
            self.on_status(status)
        return keep_going
