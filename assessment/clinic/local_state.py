"""The home's side of the sync bookkeeping, in its SQLite database (schema v8, ``docs/storage.md``).

``sessions.uuid`` names a session on the server; ``sync_uploads`` holds a row for each session the server
has confirmed (written only after the server committed it, so a sync killed in between uploads it again and
the server's ``ON CONFLICT DO NOTHING`` makes that harmless); ``sync_state`` keeps the last attempt, success
and error for ``sync --status`` and the GUI. Sessions still ``recording`` are never sent: the recorder owns
them until they end.
"""

from __future__ import annotations

from dataclasses import dataclass

from assessment.storage.database import Database, utc_now

FINISHED = ("complete", "incomplete", "failed")


@dataclass(frozen=True)
class Pending:
    """A session waiting for the server: its local id and UUID, and whether only its frames are missing."""

    session_id: int
    uuid: str
    frames_only: bool = False


def pending(db: Database, patient_id: int, *, frames: bool = False) -> list[Pending]:
    """The patient's finished sessions the server has not confirmed, oldest first; with ``frames`` also the
    confirmed ones whose raw frames were not sent."""
    rows = db.conn.execute(
        "SELECT s.id, s.uuid, u.session_id IS NOT NULL, u.frames_uploaded_utc FROM sessions s "
        "LEFT JOIN sync_uploads u ON u.session_id = s.id "
        f"WHERE s.patient_id = ? AND s.status IN {FINISHED!r} ORDER BY s.started_utc, s.id", (patient_id,)).fetchall()
    out = []
    for sid, uuid, uploaded, frames_utc in rows:
        if not uploaded:
            out.append(Pending(int(sid), str(uuid)))
        elif frames and frames_utc is None and db.frame_count(int(sid)):
            out.append(Pending(int(sid), str(uuid), frames_only=True))
    return out


def session_uuid(db: Database, session_id: int) -> str:
    """The UUID that names session ``session_id`` on the server."""
    return str(db.conn.execute("SELECT uuid FROM sessions WHERE id = ?", (session_id,)).fetchone()[0])


def mark_uploaded(db: Database, session_id: int, server: str, *, with_frames: bool) -> None:
    """Record that ``server`` has the session (and its frames, with ``with_frames``)."""
    now = utc_now()
    with db.transaction() as c:
        c.execute("INSERT INTO sync_uploads (session_id, server, uploaded_utc, frames_uploaded_utc) "
                  "VALUES (?, ?, ?, ?) ON CONFLICT (session_id) DO UPDATE SET frames_uploaded_utc = "
                  "coalesce(sync_uploads.frames_uploaded_utc, excluded.frames_uploaded_utc)",
                  (session_id, server, now, now if with_frames else None))


def set_state(db: Database, **values: str | None) -> None:
    """Set (or with None, clear) keys of ``sync_state``."""
    with db.transaction() as c:
        for key, value in values.items():
            if value is None:
                c.execute("DELETE FROM sync_state WHERE key = ?", (key,))
            else:
                c.execute("INSERT INTO sync_state (key, value) VALUES (?, ?) "
                          "ON CONFLICT (key) DO UPDATE SET value = excluded.value", (key, value))


def state(db: Database) -> dict[str, str]:
    """The ``sync_state`` keys: ``last_attempt_utc``, ``last_success_utc``, ``last_error`` (when set)."""
    return dict(db.conn.execute("SELECT key, value FROM sync_state").fetchall())


def counts(db: Database, patient_id: int | None) -> tuple[int, int]:
    """(sessions waiting to upload, sessions the server has) of the patient (all patients when None)."""
    where, args = ("s.patient_id = ? AND ", (patient_id,)) if patient_id is not None else ("", ())
    waiting, uploaded = db.conn.execute(
        "SELECT sum(u.session_id IS NULL), sum(u.session_id IS NOT NULL) FROM sessions s "
        f"LEFT JOIN sync_uploads u ON u.session_id = s.id WHERE {where}s.status IN {FINISHED!r}", args).fetchone()
    return int(waiting or 0), int(uploaded or 0)
