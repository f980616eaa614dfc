"""Comparing the server's copy of a home's sessions with the home's database, row for row and byte for byte."""

from __future__ import annotations

import json

from assessment.storage import Database


def local_sessions(db: Database) -> dict[str, int]:
    """The local id of each finished session, by its UUID of the finished sessions."""
    return {u: i for i, u in db.conn.execute(
        "SELECT id, uuid FROM sessions WHERE status IN ('complete', 'incomplete', 'failed')")}


def assert_server_consistent(admin) -> None:
    """Every session on the server is whole: as many child rows as its own row says (no half upload)."""
    bad = admin.execute(
        "SELECT s.uuid FROM clinic.sessions s WHERE "
        "s.n_repetitions <> (SELECT count(*) FROM clinic.repetitions r WHERE r.session_uuid = s.uuid) OR "
        "s.n_metrics <> (SELECT count(*) FROM clinic.metrics m WHERE m.session_uuid = s.uuid) OR "
        "s.n_events <> (SELECT count(*) FROM clinic.events e WHERE e.session_uuid = s.uuid) OR "
        "s.n_angle_samples <> (SELECT coalesce(sum(n_samples), 0) FROM clinic.angle_batches a "
        "WHERE a.session_uuid = s.uuid)").fetchall()
    assert not bad, f"sessions on the server with missing rows: {bad}"


def assert_marks_on_server(db: Database, admin) -> None:
    """Every session the home notes as uploaded is on the server (a note never runs ahead of the server)."""
    marked = [u for (u,) in db.conn.execute("SELECT s.uuid FROM sync_uploads u JOIN sessions s ON s.id = u.session_id")]
    on_server = {str(u) for (u,) in admin.execute("SELECT uuid FROM clinic.sessions")}
    assert set(marked) <= on_server, f"noted as uploaded but not on the server: {set(marked) - on_server}"


def assert_server_matches_home(db: Database, admin, *, frames: bool = False) -> None:
    """The server has each finished session of the home exactly once, with every row and byte, and no other."""
    local = local_sessions(db)
    server = [str(u) for (u,) in admin.execute("SELECT uuid FROM clinic.sessions")]
    assert sorted(server) == sorted(local), "the server's sessions are not the home's"
    assert_server_consistent(admin)
    for suuid, sid in local.items():
        rows = db.conn.execute("SELECT first_sample, n_samples, t_s, angles_rad, angles_sd_rad FROM angle_batches "
                               "WHERE session_id = ? ORDER BY first_sample", (sid,)).fetchall()
        got = admin.execute("SELECT first_sample, n_samples, t_s, angles_rad, angles_sd_rad FROM clinic.angle_batches "
                            "WHERE session_uuid = %s ORDER BY first_sample", (suuid,)).fetchall()
        assert [(a, b, bytes(c), bytes(d), None if e is None else bytes(e)) for a, b, c, d, e in got] == \
               [(a, b, c, d, e) for a, b, c, d, e in rows]
        reps = db.conn.execute("SELECT idx, gesture, cue_s, onset_s, success, outcome, failure_reason FROM repetitions "
                               "WHERE session_id = ? ORDER BY idx", (sid,)).fetchall()
        got = admin.execute("SELECT idx, gesture, cue_s, onset_s, success::int, outcome, failure_reason "
                            "FROM clinic.repetitions WHERE session_uuid = %s ORDER BY idx", (suuid,)).fetchall()
        assert [tuple(r) for r in got] == [tuple(r) for r in reps]
        mets = db.conn.execute("SELECT name, subject, value, unit, sd FROM metrics WHERE session_id = ? ORDER BY id",
                               (sid,)).fetchall()
        got = admin.execute("SELECT name, subject, value, unit, sd FROM clinic.metrics WHERE session_uuid = %s "
                            "ORDER BY seq", (suuid,)).fetchall()
        assert [tuple(r) for r in got] == [tuple(r) for r in mets]
        evs = [(t, k, json.loads(p)) for t, k, p in db.conn.execute(
            "SELECT t_s, kind, payload_json FROM session_events WHERE session_id = ? ORDER BY t_s, id", (sid,))]
        got = admin.execute("SELECT t_s, kind, payload FROM clinic.events WHERE session_uuid = %s ORDER BY seq",
                            (suuid,)).fetchall()
        assert [tuple(r) for r in got] == evs
        if frames:
            cols = "first_frame, n_frames, device_timestamp_us, seq, raw_gyr, raw_acc, raw_mag, imu_status"
            want = db.conn.execute(f"SELECT {cols} FROM frame_batches WHERE session_id = ? ORDER BY first_frame",
                                   (sid,)).fetchall()
            got = admin.execute(f"SELECT {cols} FROM clinic.frame_batches WHERE session_uuid = %s ORDER BY first_frame",
                                (suuid,)).fetchall()
            assert [tuple(bytes(x) if isinstance(x, memoryview) else x for x in r) for r in got] == \
                   [tuple(r) for r in want]
