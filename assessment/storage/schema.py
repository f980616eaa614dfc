"""The database schema and its stepwise migrations, versioned with ``PRAGMA user_version``.

Version ``n`` is reached from ``n - 1`` by ``MIGRATIONS[n]``, in one transaction that also sets the new
``user_version``, so a crash in the middle of an upgrade leaves the previous version intact. A database is
upgraded one step at a time from whatever version it has; a database newer than this program is refused.

- **v1**: patients, gloves, calibrations, sessions (status, data-quality figures), raw frames and joint
  angles in batches (numpy blobs), repetitions and metrics.
- **v2**: ``session_events`` (the protocol runner's cues and events with their times, so a session can be
  reviewed and its segmentation redone) and ``sessions.calibration_id`` (the glove calibration the session
  was processed with: the joint angles depend on it).
- **v3**: ``patients.affected_hand`` (left/right/unknown: which hand the stroke affected, which a
  report needs to tell the affected from the unaffected hand's norms) and an index for the history of a
  patient's sessions by date.
- **v4**: ``patients.hand_length_mm`` (wrist crease to the tip of the middle finger, NULL when not measured;
  100-260 mm, the hand model's range): the hand model the pipeline and the 3D hand use for that patient.
- **v5**: how sure a number is and why a repetition failed. ``angle_batches.angles_sd_rad`` (the standard
  deviation of each joint angle, same shape and dtype as ``angles_rad``; NULL when the pipeline gave none),
  ``repetitions.outcome`` (``success``, ``not_successful`` or ``no_movement``: no movement detected, which
  enters no average) and ``repetitions.failure_reason`` (plain words for a therapist, '' on success),
  ``metrics.sd`` (the standard deviation of the value, same unit; NULL when unknown) and
  ``metrics.estimated`` (1 when the uncertainty exceeds the documented threshold: an estimate, not a
  measurement; NULL when unknown). Repetitions stored before v5 get the outcome their ``success`` flag
  says (they could not tell "no movement" from "not successful") and a NULL reason.
- **v6**: which hand a session measured. ``sessions.hand`` (``left``, ``right`` or ``unknown``: the hand that
  wore the glove) and ``sessions.hand_role`` (``affected``, ``unaffected`` or ``unknown``: that hand relative
  to the stroke; sessions of the unaffected hand are the patient's own norm). Sessions stored before v6 were
  measured with the right-hand model, the only one there was, so they get ``right``; their role follows the
  patient's ``affected_hand`` (``unknown`` when that is unknown). Indexed for a patient's trend per hand.
- **v7**: home programs and weekly adherence (``docs/programs.md``). ``patients.timezone`` (the IANA zone of
  the patient's calendar, e.g. ``Europe/Berlin``; NULL until a program is set: then this computer's zone),
  ``programs`` (one row per program a therapist set: a stable random ``uuid`` and an ``updated_utc``, so a
  program edited at the clinic replaces the home's copy idempotently; start and end as local dates; sessions
  per day, days per week, notes, who set it and where; ``withdrawn_utc`` when it was withdrawn, kept for the
  history), ``program_exercises`` (its exercises: protocol, repetitions and sets, optional TAM and success
  rate targets) and ``adherence_weeks`` (sessions done and prescribed per patient and local ISO week, as
  computed then; a recomputation that changes a week keeps the previous row, ``superseded_utc`` set, so past
  weeks never change without trace).
- **v8**: the clinic sync (``docs/clinic.md``). ``sessions.uuid``, a random UUID that names the session on
  the clinic server (sessions stored before v8 get one; a trigger gives every new row one), so a push can be
  repeated without duplicates; ``sync_uploads`` (which sessions the server has confirmed, and when their raw
  frames went too) and ``sync_state`` (the last attempt, success and error, for ``sync --status``).

Raw frames: one row per batch of frames (at most 250 ms: 25 frames at 100 Hz), the arrays as little-endian
bytes. At 100 Hz with 12 IMUs a frame is 8 + 2 + 12 × (3 × 3 × 2 + 1) = 238 bytes, 23.8 kB/s, 86 MB an
hour, in 4 rows a second: one row per frame would cost 100 inserts and index entries a second for nothing,
since frames are only ever read back as a whole session or a stretch of it.
"""

from __future__ import annotations

import sqlite3

V1 = (
    """CREATE TABLE patients (
        id INTEGER PRIMARY KEY,
        name TEXT NOT NULL UNIQUE,
        created_utc TEXT NOT NULL,
        notes TEXT NOT NULL DEFAULT ''
    )""",
    """CREATE TABLE gloves (
        id INTEGER PRIMARY KEY,
        serial_number TEXT NOT NULL UNIQUE,
        firmware_version TEXT NOT NULL,
        layout TEXT NOT NULL,
        info_json TEXT NOT NULL,
        first_seen_utc TEXT NOT NULL
    )""",
    """CREATE TABLE calibrations (
        id INTEGER PRIMARY KEY,
        glove_id INTEGER NOT NULL REFERENCES gloves(id) ON DELETE CASCADE,
        created_utc TEXT NOT NULL,
        kind TEXT NOT NULL,
        params_json TEXT NOT NULL
    )""",
    """CREATE TABLE sessions (
        id INTEGER PRIMARY KEY,
        patient_id INTEGER NOT NULL REFERENCES patients(id) ON DELETE RESTRICT,
        glove_id INTEGER REFERENCES gloves(id) ON DELETE SET NULL,
        protocol TEXT NOT NULL,
        layout TEXT NOT NULL,
        rate_hz REAL NOT NULL,
        glove_json TEXT NOT NULL,
        joint_names_json TEXT NOT NULL,
        source TEXT NOT NULL DEFAULT '',
        started_utc TEXT NOT NULL,
        ended_utc TEXT,
        status TEXT NOT NULL CHECK (status IN ('recording', 'complete', 'incomplete', 'failed')),
        status_message TEXT NOT NULL DEFAULT '',
        recorder_pid INTEGER,
        lost_frames INTEGER NOT NULL DEFAULT 0,
        magnetic_disturbance_s REAL NOT NULL DEFAULT 0,
        reconnections INTEGER NOT NULL DEFAULT 0
    )""",
    """CREATE TABLE frame_batches (
        id INTEGER PRIMARY KEY,
        session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
        first_frame INTEGER NOT NULL,
        n_frames INTEGER NOT NULL CHECK (n_frames > 0),
        device_timestamp_us BLOB NOT NULL,
        seq BLOB NOT NULL,
        raw_gyr BLOB NOT NULL,
        raw_acc BLOB NOT NULL,
        raw_mag BLOB NOT NULL,
        imu_status BLOB NOT NULL,
        UNIQUE (session_id, first_frame)
    )""",
    """CREATE TABLE angle_batches (
        id INTEGER PRIMARY KEY,
        session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
        first_sample INTEGER NOT NULL,
        n_samples INTEGER NOT NULL CHECK (n_samples > 0),
        t_s BLOB NOT NULL,
        angles_rad BLOB NOT NULL,
        UNIQUE (session_id, first_sample)
    )""",
    """CREATE TABLE repetitions (
        id INTEGER PRIMARY KEY,
        session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
        idx INTEGER NOT NULL,
        gesture TEXT NOT NULL,
        cue_s REAL NOT NULL,
        onset_s REAL,
        peak_s REAL,
        release_s REAL,
        end_s REAL,
        success INTEGER NOT NULL CHECK (success IN (0, 1)),
        UNIQUE (session_id, idx)
    )""",
    """CREATE TABLE metrics (
        id INTEGER PRIMARY KEY,
        session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
        repetition_id INTEGER REFERENCES repetitions(id) ON DELETE CASCADE,
        name TEXT NOT NULL,
        subject TEXT NOT NULL DEFAULT '',
        value REAL NOT NULL,
        unit TEXT NOT NULL
    )""",
    "CREATE INDEX calibrations_by_glove ON calibrations (glove_id, created_utc)",
    "CREATE INDEX sessions_by_status ON sessions (status)",
    "CREATE INDEX metrics_by_session ON metrics (session_id, repetition_id)",
)

V2 = (
    """CREATE TABLE session_events (
        id INTEGER PRIMARY KEY,
        session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
        t_s REAL NOT NULL,
        kind TEXT NOT NULL,
        payload_json TEXT NOT NULL DEFAULT '{}'
    )""",
    "CREATE INDEX session_events_by_time ON session_events (session_id, t_s)",
    "ALTER TABLE sessions ADD COLUMN calibration_id INTEGER REFERENCES calibrations(id) ON DELETE SET NULL",
)

V3 = (
    "ALTER TABLE patients ADD COLUMN affected_hand TEXT NOT NULL DEFAULT 'unknown' "
    "CHECK (affected_hand IN ('left', 'right', 'unknown'))",
    "CREATE INDEX sessions_by_patient ON sessions (patient_id, started_utc)",
)

V4 = (
    "ALTER TABLE patients ADD COLUMN hand_length_mm REAL "
    "CHECK (hand_length_mm IS NULL OR hand_length_mm BETWEEN 100 AND 260)",
)

OUTCOMES = ("success", "not_successful", "no_movement")

V5 = (
    "ALTER TABLE angle_batches ADD COLUMN angles_sd_rad BLOB",
    "ALTER TABLE repetitions ADD COLUMN outcome TEXT "
    f"CHECK (outcome IS NULL OR outcome IN {OUTCOMES!r})",
    "ALTER TABLE repetitions ADD COLUMN failure_reason TEXT",
    "UPDATE repetitions SET outcome = CASE success WHEN 1 THEN 'success' ELSE 'not_successful' END, "
    "failure_reason = CASE success WHEN 1 THEN '' END",
    "ALTER TABLE metrics ADD COLUMN sd REAL CHECK (sd IS NULL OR sd >= 0)",
    "ALTER TABLE metrics ADD COLUMN estimated INTEGER CHECK (estimated IS NULL OR estimated IN (0, 1))",
)

HANDS = ("left", "right", "unknown")
HAND_ROLES = ("affected", "unaffected", "unknown")

V6 = (
    f"ALTER TABLE sessions ADD COLUMN hand TEXT NOT NULL DEFAULT 'unknown' CHECK (hand IN {HANDS!r})",
    "ALTER TABLE sessions ADD COLUMN hand_role TEXT NOT NULL DEFAULT 'unknown' "
    f"CHECK (hand_role IN {HAND_ROLES!r})",
    # Before v6 the whole chain was a right hand, so every stored session measured a right hand.
    "UPDATE sessions SET hand = 'right', hand_role = CASE "
    "(SELECT affected_hand FROM patients p WHERE p.id = sessions.patient_id) "
    "WHEN 'right' THEN 'affected' WHEN 'left' THEN 'unaffected' ELSE 'unknown' END",
    "CREATE INDEX sessions_by_patient_hand ON sessions (patient_id, hand, started_utc)",
)

PROGRAM_ORIGINS = ("home", "clinic")

# Dates are local calendar dates 'YYYY-MM-DD': date(x, '+0 days') gives the same text back only for a valid one
# (a bare date(x) passes 2026-02-30).
V7 = (
    "ALTER TABLE patients ADD COLUMN timezone TEXT CHECK (timezone IS NULL OR length(timezone) BETWEEN 1 AND 64)",
    f"""CREATE TABLE programs (
        id INTEGER PRIMARY KEY,
        uuid TEXT NOT NULL UNIQUE CHECK (length(uuid) = 36),
        patient_id INTEGER NOT NULL REFERENCES patients(id) ON DELETE RESTRICT,
        start_date TEXT NOT NULL CHECK (date(start_date, '+0 days') IS start_date),
        end_date TEXT CHECK (end_date IS NULL OR (date(end_date, '+0 days') IS end_date AND end_date >= start_date)),
        sessions_per_day INTEGER NOT NULL CHECK (sessions_per_day BETWEEN 1 AND 6),
        days_per_week INTEGER NOT NULL CHECK (days_per_week BETWEEN 1 AND 7),
        notes TEXT NOT NULL DEFAULT '',
        author TEXT NOT NULL DEFAULT '',
        origin TEXT NOT NULL DEFAULT 'home' CHECK (origin IN {PROGRAM_ORIGINS!r}),
        created_utc TEXT NOT NULL,
        updated_utc TEXT NOT NULL,
        withdrawn_utc TEXT
    )""",
    """CREATE TABLE program_exercises (
        id INTEGER PRIMARY KEY,
        program_id INTEGER NOT NULL REFERENCES programs(id) ON DELETE CASCADE,
        position INTEGER NOT NULL CHECK (position >= 0),
        protocol TEXT NOT NULL,
        repetitions INTEGER NOT NULL CHECK (repetitions BETWEEN 1 AND 100),
        sets INTEGER NOT NULL CHECK (sets BETWEEN 1 AND 10),
        target_tam_rad REAL CHECK (target_tam_rad IS NULL OR target_tam_rad > 0),
        target_success_rate REAL CHECK (target_success_rate IS NULL OR target_success_rate BETWEEN 0 AND 1),
        UNIQUE (program_id, position),
        UNIQUE (program_id, protocol)
    )""",
    """CREATE TABLE adherence_weeks (
        id INTEGER PRIMARY KEY,
        uuid TEXT NOT NULL UNIQUE CHECK (length(uuid) = 36),
        patient_id INTEGER NOT NULL REFERENCES patients(id) ON DELETE RESTRICT,
        week_start TEXT NOT NULL CHECK (date(week_start, '+0 days') IS week_start AND strftime('%w', week_start) = '1'),
        timezone TEXT NOT NULL,
        sessions_done INTEGER NOT NULL CHECK (sessions_done >= 0),
        sessions_prescribed INTEGER NOT NULL CHECK (sessions_prescribed >= 0),
        sessions_partial INTEGER NOT NULL CHECK (sessions_partial >= 0),
        final INTEGER NOT NULL CHECK (final IN (0, 1)),
        programs_json TEXT NOT NULL,
        days_json TEXT NOT NULL,
        rule_version INTEGER NOT NULL,
        computed_utc TEXT NOT NULL,
        superseded_utc TEXT,
        CHECK (sessions_done <= sessions_prescribed)
    )""",
    "CREATE INDEX programs_by_patient ON programs (patient_id, start_date)",
    "CREATE INDEX program_exercises_by_program ON program_exercises (program_id, position)",
    # At most one current (not superseded) figure per patient and week.
    "CREATE UNIQUE INDEX adherence_current ON adherence_weeks (patient_id, week_start) WHERE superseded_utc IS NULL",
)

# A random (version 4) UUID in SQL: 8-4-4-4-12 lower-case hex digits, '4' and a variant digit in place.
_UUID4_SQL = ("lower(hex(randomblob(4))) || '-' || lower(hex(randomblob(2))) || '-4' || "
              "substr(lower(hex(randomblob(2))), 2) || '-' || substr('89ab', 1 + abs(random()) % 4, 1) || "
              "substr(lower(hex(randomblob(2))), 2) || '-' || lower(hex(randomblob(6)))")

V8 = (
    "ALTER TABLE sessions ADD COLUMN uuid TEXT CHECK (uuid IS NULL OR length(uuid) = 36)",
    f"UPDATE sessions SET uuid = {_UUID4_SQL} WHERE uuid IS NULL",
    "CREATE UNIQUE INDEX sessions_by_uuid ON sessions (uuid)",
    # Every way a session row is made (the recorder, recover, an older program) gets its identifier here.
    f"""CREATE TRIGGER sessions_uuid AFTER INSERT ON sessions WHEN NEW.uuid IS NULL BEGIN
        UPDATE sessions SET uuid = {_UUID4_SQL} WHERE id = NEW.id;
    END""",
    """CREATE TABLE sync_uploads (
        session_id INTEGER PRIMARY KEY REFERENCES sessions(id) ON DELETE CASCADE,
        server TEXT NOT NULL,
        uploaded_utc TEXT NOT NULL,
        frames_uploaded_utc TEXT
    )""",
    """CREATE TABLE sync_state (
        key TEXT PRIMARY KEY,
        value TEXT NOT NULL
    )""",
)

# MIGRATIONS[n] takes a database from version n - 1 to n.
MIGRATIONS: dict[int, tuple[str, ...]] = {1: V1, 2: V2, 3: V3, 4: V4, 5: V5, 6: V6, 7: V7, 8: V8}
LATEST_VERSION = max(MIGRATIONS)


def user_version(conn: sqlite3.Connection) -> int:
    """The schema version stored in the database (SQLite's ``user_version``; 0 for a new file)."""
    return int(conn.execute("PRAGMA user_version").fetchone()[0])


def migrate(conn: sqlite3.Connection, target: int = LATEST_VERSION) -> list[int]:
    """Upgrade ``conn`` (autocommit mode) step by step to ``target``; returns the versions applied.

    Raises :class:`~assessment.storage.errors.SchemaError` for a database newer than ``target`` allows or
    a target this program does not know.
    """
    from assessment.storage.errors import SchemaError

    if not 0 <= target <= LATEST_VERSION:
        raise SchemaError(f"unknown schema version {target}; this program knows 0-{LATEST_VERSION}")
    current = user_version(conn)
    if current > LATEST_VERSION:
        raise SchemaError(f"the database has schema version {current}, newer than this program "
                          f"(version {LATEST_VERSION}): update Glove Rehab to open it")
    applied = []
    for version in range(current + 1, target + 1):
        conn.execute("BEGIN IMMEDIATE")
        try:
            # Another connection (the window opens the database from several threads) may have applied this
            # step between our reading the version and taking the write lock: read it again under the lock.
            if user_version(conn) >= version:
                conn.execute("COMMIT")
                continue
            for statement in MIGRATIONS[version]:
                conn.execute(statement)
            conn.execute(f"PRAGMA user_version = {version:d}")
            conn.execute("COMMIT")
        except BaseException:
            conn.execute("ROLLBACK")
            raise
        applied.append(version)
    return applied
