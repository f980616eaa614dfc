"""The clinic server's schema (PostgreSQL): tables, group roles, grants and the row-level security policies.

Everything lives in the schema ``clinic`` of the clinic's database, owned by the administrator who ran
``glove-rehab clinic init``. Two group roles carry the privileges; every login role is a member of one:

- ``clinic_home``: one login role per enrolled home installation (``home_<hex>``), bound to one patient in
  ``clinic.homes``. It may INSERT and SELECT the data tables, and the policies admit only rows whose
  ``patient_id`` is its own patient's (:func:`clinic.home_patient`); it can neither UPDATE nor DELETE, nor
  read the patient list, the homes or the therapists.
- ``clinic_therapist``: one login role per therapist. It may SELECT the patients assigned to it in
  ``clinic.assignments`` (:func:`clinic.my_patients`) and their sessions, and nothing of anyone else.

The policies are the database's, so they hold whatever client connects with the credential. The two
functions are ``SECURITY DEFINER`` (they read ``homes`` and ``assignments``, which neither group may read)
with a fixed ``search_path``, and key on ``session_user`` (the login role, which ``SET ROLE`` cannot change).
A revoked home (``homes.revoked_utc`` set, its role ``NOLOGIN``) matches no patient even on a connection
opened before the revocation. The policies call them in a sub-select, evaluated once per statement, where a
bare call in a policy may run for every row (a therapist of 1,000 patients would rebuild the array 50,000
times per overview); a therapist's is ``patient_id IN (SELECT unnest(clinic.my_patients()))`` (:data:`ASSIGNED`),
a hashed set with one probe per row.

Every child row carries its session's ``patient_id`` and a foreign key on ``(session_uuid, patient_id)``, so
a policy needs no join and a child row can never point at another patient's session. Rows are keyed by the
home's stable identifiers (the session's UUID, a repetition's index, a batch's first sample), so a repeated
push inserts nothing twice (``ON CONFLICT DO NOTHING``).
"""

from __future__ import annotations

from assessment.clinic import session_days

# 1: the first schema; 2: clinic.session_days, the daily aggregates the overview reads (:mod:`.session_days`).
SCHEMA_VERSION = 2
HOME_GROUP = "clinic_home"
THERAPIST_GROUP = "clinic_therapist"

# A therapist's rows: those of the patients assigned. The set is a sub-select evaluated once per statement and
# hashed, so each row costs one hash probe; ``= ANY (array)`` of the same set scanned the whole array for every
# row (and every index probe), 1,000 comparisons a row for a therapist of 1,000 patients.
ASSIGNED = "IN (SELECT unnest(clinic.my_patients()))"

# The data a home pushes: each table's name and key (beside patient_id).
DATA_TABLES = ("sessions", "repetitions", "metrics", "events", "angle_batches", "frame_batches")

DDL = (
    "CREATE SCHEMA IF NOT EXISTS clinic",
    """CREATE TABLE IF NOT EXISTS clinic.meta (
        key text PRIMARY KEY,
        value text NOT NULL
    )""",
    """CREATE TABLE IF NOT EXISTS clinic.patients (
        id uuid PRIMARY KEY,
        code text NOT NULL UNIQUE CHECK (code <> ''),
        display_name text NOT NULL,
        notes text NOT NULL DEFAULT '',
        created_utc timestamptz NOT NULL DEFAULT now()
    )""",
    """CREATE TABLE IF NOT EXISTS clinic.therapists (
        role_name name PRIMARY KEY,
        display_name text NOT NULL,
        created_utc timestamptz NOT NULL DEFAULT now()
    )""",
    """CREATE TABLE IF NOT EXISTS clinic.assignments (
        therapist_role name NOT NULL REFERENCES clinic.therapists ON DELETE CASCADE,
        patient_id uuid NOT NULL REFERENCES clinic.patients ON DELETE CASCADE,
        PRIMARY KEY (therapist_role, patient_id)
    )""",
    """CREATE TABLE IF NOT EXISTS clinic.homes (
        role_name name PRIMARY KEY,
        patient_id uuid NOT NULL REFERENCES clinic.patients ON DELETE CASCADE,
        enrolled_utc timestamptz NOT NULL DEFAULT now(),
        revoked_utc timestamptz
    )""",
    "CREATE INDEX IF NOT EXISTS homes_by_patient ON clinic.homes (patient_id)",
    """CREATE TABLE IF NOT EXISTS clinic.sessions (
        uuid uuid PRIMARY KEY,
        patient_id uuid NOT NULL REFERENCES clinic.patients ON DELETE CASCADE,
        protocol text NOT NULL,
        layout text NOT NULL,
        rate_hz double precision NOT NULL,
        glove_json text NOT NULL,
        joint_names text[] NOT NULL,
        source text NOT NULL DEFAULT '',
        started_utc timestamptz NOT NULL,
        ended_utc timestamptz,
        status text NOT NULL CHECK (status IN ('complete', 'incomplete', 'failed')),
        status_message text NOT NULL DEFAULT '',
        lost_frames integer NOT NULL DEFAULT 0,
        magnetic_disturbance_s double precision NOT NULL DEFAULT 0,
        reconnections integer NOT NULL DEFAULT 0,
        hand text NOT NULL DEFAULT 'unknown',
        hand_role text NOT NULL DEFAULT 'unknown',
        -- The home's summary (assessment.summaries.SessionSummary.to_dict) and the overview's figures from it.
        summary jsonb NOT NULL,
        mean_tam_percent double precision,
        mean_arom_rad double precision,
        success_rate double precision,
        quality_warnings integer NOT NULL DEFAULT 0,
        -- What the home sent, so that a copy can be checked complete.
        n_repetitions integer NOT NULL,
        n_metrics integer NOT NULL,
        n_events integer NOT NULL,
        n_angle_samples integer NOT NULL,
        uploaded_by name NOT NULL DEFAULT session_user,
        uploaded_utc timestamptz NOT NULL DEFAULT now(),
        UNIQUE (uuid, patient_id)
    )""",
    "CREATE INDEX IF NOT EXISTS sessions_by_patient ON clinic.sessions (patient_id, started_utc)",
    "CREATE INDEX IF NOT EXISTS sessions_by_time ON clinic.sessions (started_utc)",  # the overview's window
    """CREATE TABLE IF NOT EXISTS clinic.repetitions (
        session_uuid uuid NOT NULL,
        patient_id uuid NOT NULL,
        idx integer NOT NULL,
        gesture text NOT NULL,
        cue_s double precision NOT NULL,
        onset_s double precision,
        peak_s double precision,
        release_s double precision,
        end_s double precision,
        success boolean NOT NULL,
        outcome text,
        failure_reason text,
        PRIMARY KEY (session_uuid, idx),
        FOREIGN KEY (session_uuid, patient_id) REFERENCES clinic.sessions (uuid, patient_id) ON DELETE CASCADE
    )""",
    """CREATE TABLE IF NOT EXISTS clinic.metrics (
        session_uuid uuid NOT NULL,
        patient_id uuid NOT NULL,
        seq integer NOT NULL,
        repetition_idx integer,
        name text NOT NULL,
        subject text NOT NULL DEFAULT '',
        value double precision NOT NULL,
        unit text NOT NULL,
        sd double precision,
        estimated boolean,
        PRIMARY KEY (session_uuid, seq),
        FOREIGN KEY (session_uuid, patient_id) REFERENCES clinic.sessions (uuid, patient_id) ON DELETE CASCADE
    )""",
    """CREATE TABLE IF NOT EXISTS clinic.events (
        session_uuid uuid NOT NULL,
        patient_id uuid NOT NULL,
        seq integer NOT NULL,
        t_s double precision NOT NULL,
        kind text NOT NULL,
        payload jsonb NOT NULL,
        PRIMARY KEY (session_uuid, seq),
        FOREIGN KEY (session_uuid, patient_id) REFERENCES clinic.sessions (uuid, patient_id) ON DELETE CASCADE
    )""",
    # Batches as the home stores them: little-endian arrays (assessment.storage.blobs), angles float32.
    """CREATE TABLE IF NOT EXISTS clinic.angle_batches (
        session_uuid uuid NOT NULL,
        patient_id uuid NOT NULL,
        first_sample integer NOT NULL,
        n_samples integer NOT NULL CHECK (n_samples > 0),
        t_s bytea NOT NULL,
        angles_rad bytea NOT NULL,
        angles_sd_rad bytea,
        PRIMARY KEY (session_uuid, first_sample),
        FOREIGN KEY (session_uuid, patient_id) REFERENCES clinic.sessions (uuid, patient_id) ON DELETE CASCADE
    )""",
    """CREATE TABLE IF NOT EXISTS clinic.frame_batches (
        session_uuid uuid NOT NULL,
        patient_id uuid NOT NULL,
        first_frame integer NOT NULL,
        n_frames integer NOT NULL CHECK (n_frames > 0),
        device_timestamp_us bytea NOT NULL,
        seq bytea NOT NULL,
        raw_gyr bytea NOT NULL,
        raw_acc bytea NOT NULL,
        raw_mag bytea NOT NULL,
        imu_status bytea NOT NULL,
        PRIMARY KEY (session_uuid, first_frame),
        FOREIGN KEY (session_uuid, patient_id) REFERENCES clinic.sessions (uuid, patient_id) ON DELETE CASCADE
    )""",
    # Programs a therapist sets at the clinic (assessment.programs.Program.to_dict()), sent down to the home,
    # which applies a copy when it is newer than its own (by uuid and updated_utc).
    """CREATE TABLE IF NOT EXISTS clinic.programs (
        uuid uuid PRIMARY KEY,
        patient_id uuid NOT NULL REFERENCES clinic.patients ON DELETE CASCADE,
        program jsonb NOT NULL,
        updated_utc timestamptz NOT NULL,
        set_by name NOT NULL DEFAULT session_user
    )""",
    "CREATE INDEX IF NOT EXISTS programs_by_patient ON clinic.programs (patient_id)",
    # The weekly adherence the home computed (its adherence_weeks rows, by their uuid): the running week's
    # row changes in place as sessions come, and a revised week's old row gets its superseded_utc.
    """CREATE TABLE IF NOT EXISTS clinic.adherence_weeks (
        uuid uuid PRIMARY KEY,
        patient_id uuid NOT NULL REFERENCES clinic.patients ON DELETE CASCADE,
        week_start date NOT NULL,
        timezone text NOT NULL,
        sessions_done integer NOT NULL,
        sessions_prescribed integer NOT NULL,
        sessions_partial integer NOT NULL,
        final boolean NOT NULL,
        computed_utc timestamptz NOT NULL,
        superseded_utc timestamptz
    )""",
    "CREATE INDEX IF NOT EXISTS adherence_by_patient ON clinic.adherence_weeks (patient_id, week_start)",
    # session_user: the login role (current_user is the definer inside these functions).
    """CREATE OR REPLACE FUNCTION clinic.home_patient() RETURNS uuid
        LANGUAGE sql STABLE SECURITY DEFINER SET search_path = pg_catalog, clinic AS $$
        SELECT patient_id FROM clinic.homes WHERE role_name = session_user AND revoked_utc IS NULL
    $$""",
    """CREATE OR REPLACE FUNCTION clinic.my_patients() RETURNS uuid[]
        LANGUAGE sql STABLE SECURITY DEFINER SET search_path = pg_catalog, clinic AS $$
        SELECT coalesce(array_agg(patient_id), '{}') FROM clinic.assignments WHERE therapist_role = session_user
    $$""",
) + session_days.DDL


def role_statements() -> list[str]:
    """Group roles, grants and policies (run after :data:`DDL`; each statement may be run again)."""
    out = [
        "REVOKE ALL ON SCHEMA clinic FROM PUBLIC",
        "REVOKE ALL ON ALL TABLES IN SCHEMA clinic FROM PUBLIC",
        "REVOKE ALL ON FUNCTION clinic.home_patient() FROM PUBLIC",
        "REVOKE ALL ON FUNCTION clinic.my_patients() FROM PUBLIC",
        f"GRANT USAGE ON SCHEMA clinic TO {HOME_GROUP}, {THERAPIST_GROUP}",
        f"GRANT EXECUTE ON FUNCTION clinic.home_patient() TO {HOME_GROUP}",
        f"GRANT EXECUTE ON FUNCTION clinic.my_patients() TO {THERAPIST_GROUP}",
        f"GRANT SELECT ON clinic.patients TO {HOME_GROUP}, {THERAPIST_GROUP}",
        f"GRANT SELECT ON clinic.therapists TO {THERAPIST_GROUP}",
        "ALTER TABLE clinic.patients ENABLE ROW LEVEL SECURITY",
        "ALTER TABLE clinic.therapists ENABLE ROW LEVEL SECURITY",
        "DROP POLICY IF EXISTS home_reads_own ON clinic.patients",
        f"CREATE POLICY home_reads_own ON clinic.patients FOR SELECT TO {HOME_GROUP} "
        "USING (id = (SELECT clinic.home_patient()))",
        "DROP POLICY IF EXISTS therapist_reads_assigned ON clinic.patients",
        f"CREATE POLICY therapist_reads_assigned ON clinic.patients FOR SELECT TO {THERAPIST_GROUP} "
        f"USING (id {ASSIGNED})",
        "DROP POLICY IF EXISTS therapist_reads_self ON clinic.therapists",
        f"CREATE POLICY therapist_reads_self ON clinic.therapists FOR SELECT TO {THERAPIST_GROUP} "
        "USING (role_name = session_user)",
    ]
    for table in DATA_TABLES:
        out += [
            f"GRANT SELECT, INSERT ON clinic.{table} TO {HOME_GROUP}",
            f"GRANT SELECT ON clinic.{table} TO {THERAPIST_GROUP}",
            f"ALTER TABLE clinic.{table} ENABLE ROW LEVEL SECURITY",
            f"DROP POLICY IF EXISTS home_reads_own ON clinic.{table}",
            f"CREATE POLICY home_reads_own ON clinic.{table} FOR SELECT TO {HOME_GROUP} "
            "USING (patient_id = (SELECT clinic.home_patient()))",
            f"DROP POLICY IF EXISTS home_inserts_own ON clinic.{table}",
            f"CREATE POLICY home_inserts_own ON clinic.{table} FOR INSERT TO {HOME_GROUP} "
            "WITH CHECK (patient_id = (SELECT clinic.home_patient()))",
            f"DROP POLICY IF EXISTS therapist_reads_assigned ON clinic.{table}",
            f"CREATE POLICY therapist_reads_assigned ON clinic.{table} FOR SELECT TO {THERAPIST_GROUP} "
            f"USING (patient_id {ASSIGNED})",
        ]
    out += [
        f"GRANT SELECT ON clinic.programs TO {HOME_GROUP}",
        f"GRANT SELECT, INSERT ON clinic.programs TO {THERAPIST_GROUP}",
        f"GRANT UPDATE (program, updated_utc, set_by) ON clinic.programs TO {THERAPIST_GROUP}",
        "ALTER TABLE clinic.programs ENABLE ROW LEVEL SECURITY",
        "DROP POLICY IF EXISTS home_reads_own ON clinic.programs",
        f"CREATE POLICY home_reads_own ON clinic.programs FOR SELECT TO {HOME_GROUP} "
        "USING (patient_id = (SELECT clinic.home_patient()))",
        "DROP POLICY IF EXISTS therapist_reads_assigned ON clinic.programs",
        f"CREATE POLICY therapist_reads_assigned ON clinic.programs FOR SELECT TO {THERAPIST_GROUP} "
        f"USING (patient_id {ASSIGNED})",
        "DROP POLICY IF EXISTS therapist_sets_assigned ON clinic.programs",
        f"CREATE POLICY therapist_sets_assigned ON clinic.programs FOR INSERT TO {THERAPIST_GROUP} "
        f"WITH CHECK (patient_id {ASSIGNED})",
        "DROP POLICY IF EXISTS therapist_edits_assigned ON clinic.programs",
        f"CREATE POLICY therapist_edits_assigned ON clinic.programs FOR UPDATE TO {THERAPIST_GROUP} "
        f"USING (patient_id {ASSIGNED}) "
        f"WITH CHECK (patient_id {ASSIGNED})",
        f"GRANT SELECT, INSERT ON clinic.adherence_weeks TO {HOME_GROUP}",
        f"GRANT UPDATE (sessions_done, sessions_prescribed, sessions_partial, final, computed_utc, superseded_utc) "
        f"ON clinic.adherence_weeks TO {HOME_GROUP}",
        f"GRANT SELECT ON clinic.adherence_weeks TO {THERAPIST_GROUP}",
        "ALTER TABLE clinic.adherence_weeks ENABLE ROW LEVEL SECURITY",
        "DROP POLICY IF EXISTS home_reads_own ON clinic.adherence_weeks",
        f"CREATE POLICY home_reads_own ON clinic.adherence_weeks FOR SELECT TO {HOME_GROUP} "
        "USING (patient_id = (SELECT clinic.home_patient()))",
        "DROP POLICY IF EXISTS home_inserts_own ON clinic.adherence_weeks",
        f"CREATE POLICY home_inserts_own ON clinic.adherence_weeks FOR INSERT TO {HOME_GROUP} "
        "WITH CHECK (patient_id = (SELECT clinic.home_patient()))",
        "DROP POLICY IF EXISTS home_updates_own ON clinic.adherence_weeks",
        f"CREATE POLICY home_updates_own ON clinic.adherence_weeks FOR UPDATE TO {HOME_GROUP} "
        "USING (patient_id = (SELECT clinic.home_patient())) WITH CHECK (patient_id = (SELECT clinic.home_patient()))",
        "DROP POLICY IF EXISTS therapist_reads_assigned ON clinic.adherence_weeks",
        f"CREATE POLICY therapist_reads_assigned ON clinic.adherence_weeks FOR SELECT TO {THERAPIST_GROUP} "
        f"USING (patient_id {ASSIGNED})",
    ]
    return out + session_days.role_statements(HOME_GROUP, THERAPIST_GROUP, ASSIGNED)
