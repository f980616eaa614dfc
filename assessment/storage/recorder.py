"""Writing a session as it happens: raw frames, joint angles and events, committed in batches by time.

A :class:`SessionRecorder` is fed chunks as they arrive (any size, down to one frame) and commits what it
holds whenever the oldest data it holds is ``batch_s`` old (0.25 s by default) by either clock: the device
clock of the data (a replay faster than real time still commits every 250 ms of recording) or the wall
clock (a live stream that stalls still gets its last frames written; the worker calls :meth:`tick` when no
data came). So a crash, ``kill -9`` or power loss loses at most the last ``batch_s`` of data: with
``synchronous = FULL`` (set while recording) each commit is on disk when it returns, and SQLite's WAL
keeps the database consistent whatever happens between commits.

Each commit is one transaction: one ``frame_batches`` row, one ``angle_batches`` row (the angles with their
standard deviations when the pipeline gives them), the events, and the
session's data-quality figures (lost frames from gaps in the sequence numbers, reconnections, time under
magnetic disturbance). When a commit fails (full disk, I/O error) the transaction is rolled back, the
session is marked ``failed`` if that can still be written, and :class:`~assessment.storage.errors.RecordingStopped`
is raised with a message that says what happened and what was kept; the recorder accepts nothing more.
"""

from __future__ import annotations

import json
import time
from typing import Callable

import numpy as np

from assessment.storage import blobs
from assessment.storage.active import active_sessions, claim, release
from assessment.storage.database import Database
from assessment.storage.errors import RecordingStopped
from assessment.translations import QT_TRANSLATE_NOOP

BATCH_S = 0.25  # the bound: commits in batches of at most 250 ms

# The words of a stopped recording are stored in English (the session's status message) and marked (context
# "sessions"): the window shows them translated (app.i18n.message, summaries.describe_status_message).
def _describe(exc: BaseException) -> str:
    text = str(exc)
    if "full" in text.lower():
        return QT_TRANSLATE_NOOP("sessions", "the disk is full")
    if "i/o" in text.lower() or "disk" in text.lower():
        return QT_TRANSLATE_NOOP("sessions", "the disk reported an input/output error")
    return QT_TRANSLATE_NOOP("sessions", "the database could not be written ({error})").format(error=text)


def _sd_of(chunks: list[tuple[np.ndarray, np.ndarray, np.ndarray | None]]) -> np.ndarray | None:
    """The SDs of the held angle chunks as one array (NaN where a chunk had none), or None if none had any."""
    if all(sd is None for _, _, sd in chunks):
        return None
    return np.concatenate([np.full(a.shape, np.nan) if sd is None else sd for _, a, sd in chunks])


class SessionRecorder:
    """Records one session of ``db`` (started with :meth:`Database.start_session`).

    Parameters
    ----------
    db
        The open database; the recorder writes through its connection (one writer per session).
    session_id
        The session, in status ``recording``.
    batch_s
        Longest time data waits before it is committed, s.
    clock
        Wall clock, s (monotonic); replaceable in tests.
    """

    def __init__(self, db: Database, session_id: int, *, batch_s: float = BATCH_S,
                 clock: Callable[[], float] = time.monotonic):
        if not 0.0 < batch_s <= BATCH_S:
            raise ValueError(f"batch_s must be in (0, {BATCH_S}] s, got {batch_s}")
        self.db = db
        self.session_id = session_id
        self.batch_s = float(batch_s)
        self._clock = clock
        info = db.session(session_id)
        if info.status != "recording":
            raise ValueError(f"session {session_id} is {info.status}, not recording")
        self.n_imus = info.glove.n_imus
        self.rate_hz = float(info.rate_hz)
        self.n_joints = len(info.joint_names)
        self.frames_saved = db.frame_count(session_id)
        self.samples_saved = int(db.conn.execute(
            "SELECT COALESCE(SUM(n_samples), 0) FROM angle_batches WHERE session_id = ?", (session_id,)).fetchone()[0])
        self.lost_frames = info.lost_frames
        self.reconnections = info.reconnections
        self.magnetic_disturbance_s = info.magnetic_disturbance_s
        self.commits = 0
        self.stopped: RecordingStopped | None = None
        self._frames: list[tuple[np.ndarray, ...]] = []
        self._angles: list[tuple[np.ndarray, np.ndarray]] = []
        self._events: list[tuple[float, str, str]] = []
        self._last_seq: int | None = None
        self._last_ts: int | None = None
        self._wall_first: float | None = None  # wall time of the oldest data held
        # Per stream (frames on the device's microsecond clock, angles and events on the session's seconds):
        # first and last device time held, s.
        self._spans: dict[str, list[float]] = {}
        db.conn.execute("PRAGMA synchronous = FULL")
        claim(session_id)

    # --- feeding -------------------------------------------------------------------------------------

    def add_frames(self, device_timestamp_us, seq, raw_gyr, raw_acc, raw_mag, imu_status) -> None:
        """A chunk of ``N`` raw frames (the arrays of :class:`glove.files.recording.Recording`, ``(N, ...)``)."""
        self._check_running()
        ts = np.asarray(device_timestamp_us, dtype=np.int64).reshape(-1)
        n, s = ts.size, self.n_imus
        seq = np.asarray(seq, dtype=np.uint16).reshape(n)
        arrays = (ts, seq) + tuple(np.asarray(a, dtype=np.int16).reshape(n, s, 3) for a in (raw_gyr, raw_acc, raw_mag))
        arrays += (np.asarray(imu_status, dtype=np.uint8).reshape(n, s),)
        if n == 0:
            return
        if (self._last_ts is not None and ts[0] <= self._last_ts) or np.any(np.diff(ts) <= 0):
            raise ValueError("device timestamps must increase strictly from frame to frame")
        # Lost frames: gaps in the 16-bit sequence numbers, across chunks too.
        chain = seq if self._last_seq is None else np.concatenate(([self._last_seq], seq))
        chain = chain.astype(np.int64)
        self.lost_frames += int(np.sum((np.diff(chain) - 1) % 65536))
        self._last_seq, self._last_ts = int(seq[-1]), int(ts[-1])
        self._frames.append(arrays)
        self._hold("frames", ts[0] * 1e-6, ts[-1] * 1e-6)

    def add_angles(self, t_s, angles_rad, sd_rad=None) -> None:
        """A chunk of joint angles: times ``(N,)`` s and angles ``(N, J)`` rad in the session's joint order.

        ``sd_rad`` ``(N, J)`` rad: the standard deviation of each angle, when the pipeline gives one (stored
        beside the angles; a batch mixing chunks with and without it stores NaN where there was none).
        """
        self._check_running()
        t = np.asarray(t_s, dtype=float).reshape(-1)
        a = np.asarray(angles_rad, dtype=float)
        if a.shape != (t.size, self.n_joints):
            raise ValueError(f"angles must be ({t.size}, {self.n_joints}), got {a.shape}")
        sd = None
        if sd_rad is not None:
            sd = np.asarray(sd_rad, dtype=float)
            if sd.shape != a.shape:
                raise ValueError(f"angle SDs must be {a.shape}, like the angles, got {sd.shape}")
            if np.any(sd < 0):
                raise ValueError("angle SDs must not be negative")
        if t.size:
            self._angles.append((t, a, sd))
            self._hold("session", float(t[0]), float(t[-1]))

    def add_event(self, t_s: float, kind: str, payload: dict | None = None) -> None:
        """A protocol event (a cue, a repetition segmented, ...) at device time ``t_s`` s."""
        self._check_running()
        self._events.append((float(t_s), str(kind), json.dumps(payload or {}, allow_nan=False)))
        self._hold("session", float(t_s), float(t_s))

    def note_reconnection(self) -> None:
        self.reconnections += 1

    def add_magnetic_disturbance(self, seconds: float) -> None:
        """Add ``seconds`` of magnetic disturbance (as the orientation filter flags it)."""
        self.magnetic_disturbance_s += max(0.0, float(seconds))

    def tick(self) -> None:
        """Commit if the oldest data held is ``batch_s`` old; call it when no data came for a while."""
        if self._wall_first is not None and self._clock() - self._wall_first >= self.batch_s:
            self.flush()

    # --- committing ----------------------------------------------------------------------------------

    def _hold(self, stream: str, dev_first_s: float, dev_last_s: float) -> None:
        if self._wall_first is None:
            self._wall_first = self._clock()
        span = self._spans.setdefault(stream, [dev_first_s, dev_last_s])
        span[0], span[1] = min(span[0], dev_first_s), max(span[1], dev_last_s)
        if (self._clock() - self._wall_first >= self.batch_s
                or any(last - first >= self.batch_s for first, last in self._spans.values())):
            self.flush()

    def _check_running(self) -> None:
        if self.stopped is not None:
            raise self.stopped
        if self.session_id not in active_sessions():
            raise RuntimeError(f"the recorder of session {self.session_id} is finished")

    def flush(self) -> None:
        """Commit everything held now, in one transaction; raises :class:`RecordingStopped` on failure."""
        if self.stopped is not None:
            raise self.stopped
        if not (self._frames or self._angles or self._events):
            self._wall_first, self._spans = None, {}
            return
        frames = [np.concatenate(parts) for parts in zip(*self._frames)] if self._frames else None
        angles = (np.concatenate([t for t, _, _ in self._angles]), np.concatenate([a for _, a, _ in self._angles]),
                  _sd_of(self._angles)) if self._angles else None
        c = self.db.conn
        try:
            c.execute("BEGIN IMMEDIATE")
            if frames is not None:
                c.execute("INSERT INTO frame_batches (session_id, first_frame, n_frames, device_timestamp_us, seq, "
                          "raw_gyr, raw_acc, raw_mag, imu_status) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                          (self.session_id, self.frames_saved, frames[0].size,
                           *(blobs.encode(col, arr) for col, arr in zip(
                               ("device_timestamp_us", "seq", "raw_gyr", "raw_acc", "raw_mag", "imu_status"), frames))))
            if angles is not None:
                c.execute("INSERT INTO angle_batches (session_id, first_sample, n_samples, t_s, angles_rad, "
                          "angles_sd_rad) VALUES (?, ?, ?, ?, ?, ?)",
                          (self.session_id, self.samples_saved, angles[0].size, blobs.encode("t_s", angles[0]),
                           blobs.encode("angles_rad", angles[1]),
                           None if angles[2] is None else blobs.encode("angles_sd_rad", angles[2])))
            c.executemany("INSERT INTO session_events (session_id, t_s, kind, payload_json) VALUES (?, ?, ?, ?)",
                          [(self.session_id, *e) for e in self._events])
            c.execute("UPDATE sessions SET lost_frames = ?, reconnections = ?, magnetic_disturbance_s = ? WHERE id = ?",
                      (self.lost_frames, self.reconnections, self.magnetic_disturbance_s, self.session_id))
            c.execute("COMMIT")
        except Exception as exc:  # sqlite3.Error, and MemoryError-free errors of the same kind
            self._fail(exc)
        if frames is not None:
            self.frames_saved += int(frames[0].size)
        if angles is not None:
            self.samples_saved += int(angles[0].size)
        self.commits += 1
        self._frames, self._angles, self._events = [], [], []
        self._wall_first, self._spans = None, {}

    def _fail(self, exc: BaseException) -> None:
        """Roll back, mark the session failed if possible, stop, and raise a message that can be acted on."""
        try:
            if self.db.conn.in_transaction:
                self.db.conn.execute("ROLLBACK")
        except Exception:  # noqa: BLE001 - the connection may be unusable; the next open recovers
            pass
        reason = _describe(exc)
        held = sum(parts[0].size for parts in self._frames)
        held_s = held / self.rate_hz  # frames at the glove's rate (25 at 100 Hz are 0.25 s)
        message = QT_TRANSLATE_NOOP("sessions", "Recording stopped: {message} ({path}). {saved} frames were saved; "
                                                "the last {held} frames ({seconds} s) were not. Free some space or "
                                                "check the disk, then start a new session.").format(
            message=reason, path=self.db.path, saved=self.frames_saved, held=held, seconds=f"{held_s:.2f}")
        try:
            self.db.set_status(self.session_id, "failed", message)
        except Exception:  # noqa: BLE001 - could not even write that: the session reopens as incomplete
            pass
        self._release()
        self.stopped = RecordingStopped(message, self.session_id, self.frames_saved, str(exc))
        raise self.stopped from exc

    # --- ending --------------------------------------------------------------------------------------

    def finish(self, status: str = "complete", message: str = "") -> None:
        """Commit what is held and end the session with ``status`` (``complete``, ``incomplete``, ``failed``)."""
        if self.stopped is not None:
            raise self.stopped
        self.flush()
        self.db.set_status(self.session_id, status, message)
        self._release()

    def _release(self) -> None:
        release(self.session_id)
        try:
            self.db.conn.execute("PRAGMA synchronous = NORMAL")
        except Exception:  # noqa: BLE001
            pass

    def __enter__(self) -> "SessionRecorder":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        """Complete on a normal exit; on an exception keep the data and mark the session incomplete."""
        if self.session_id not in active_sessions() or self.stopped is not None:
            return
        if exc_type is None:
            self.finish("complete")
        else:
            try:
                self.finish("incomplete", f"recording ended by {exc_type.__name__}: {exc}")
            except Exception:  # noqa: BLE001 - the original exception matters more
                self._release()

