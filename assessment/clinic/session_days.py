"""Per-patient daily aggregates of the sessions, kept by the server: what the overview reads instead of every
session of the last four weeks.

``clinic.session_days`` holds one row per patient and UTC day with the sums the overview needs: the number of
sessions and of those with a data-quality warning, the last start time, and for the TAM and the AROM figures
the count, sum, and the sums of the least-squares terms over ``x``, the session's start in weeks after the
start of its UTC day (``x`` stays within [0, 1/7], so the sums keep their precision when the overview shifts
them to weeks before now, ``overview.py``). Only pairs with a figure count (as ``regr_slope`` and ``avg``
skip NULLs).

The server maintains it, never a client: statement-level triggers on ``clinic.sessions`` with transition
tables (one call per INSERT or COPY statement, however many rows) run ``SECURITY DEFINER`` functions owned by
the clinic's administrator, so a home that may only INSERT sessions updates its patient's aggregates in the
same transaction as its upload, and can write nothing else into them.

- INSERT adds the new rows' sums with ``ON CONFLICT DO UPDATE`` (``n = n + EXCLUDED.n``): two uploads of one
  patient at once (two computers) serialise on the row lock and both count.
- DELETE and UPDATE (the administrator's only: neither group may) recompute the touched patient-days from
  ``clinic.sessions`` after locking the aggregates against concurrent uploads; TRUNCATE empties them.
- :data:`REBUILD` recomputes the whole table: ``clinic init`` runs it when it upgrades a database made before
  the table existed (schema version 1), under a lock that holds uploads back until it commits.

Row-level security: a home reads its own patient's rows, a therapist the assigned patients' rows (the same
policies as the sessions); nobody but the owner writes.
"""

from __future__ import annotations

# The sums of one group of sessions ``s`` (columns patient_id, started_utc, quality_warnings, mean_tam_percent,
# mean_arom_rad) by patient and UTC day, in the column order of clinic.session_days.
_X = ("(extract(epoch FROM s.started_utc - ((s.started_utc AT TIME ZONE 'UTC')::date::timestamp "
      "AT TIME ZONE 'UTC')) / 604800.0)::double precision")


def aggregate_select(source: str) -> str:
    """``SELECT`` of the aggregate rows of the sessions in ``source`` (a table expression aliased ``s``)."""
    parts = [
        "s.patient_id", "(s.started_utc AT TIME ZONE 'UTC')::date", "count(*)",
        "count(*) FILTER (WHERE s.quality_warnings > 0)", "max(s.started_utc)",
    ]
    for col in ("mean_tam_percent", "mean_arom_rad"):
        has = f"s.{col} IS NOT NULL"
        parts += [f"count(s.{col})",
                  f"coalesce(sum({_X}) FILTER (WHERE {has}), 0)",
                  f"coalesce(sum({_X} * {_X}) FILTER (WHERE {has}), 0)",
                  f"coalesce(sum(s.{col}), 0)",
                  f"coalesce(sum({_X} * s.{col}), 0)"]
    return f"SELECT {', '.join(parts)} FROM {source} GROUP BY 1, 2"


SUM_COLUMNS = ("tam_n", "tam_sx", "tam_sxx", "tam_sy", "tam_sxy", "arom_n", "arom_sx", "arom_sxx", "arom_sy",
               "arom_sxy")
COLUMNS = ("patient_id", "day", "n", "n_poor", "last_started_utc") + SUM_COLUMNS

_INSERT = f"INSERT INTO clinic.session_days AS d ({', '.join(COLUMNS)}) "
_ADD = (_INSERT + aggregate_select("new_rows s") + " ON CONFLICT (patient_id, day) DO UPDATE SET "
        + ", ".join(f"{c} = d.{c} + EXCLUDED.{c}" for c in ("n", "n_poor") + SUM_COLUMNS)
        + ", last_started_utc = greatest(d.last_started_utc, EXCLUDED.last_started_utc)")

# The patient-days a DELETE or UPDATE touched, and the sessions now on them (by the patient's index).
_TOUCHED = "SELECT patient_id, (started_utc AT TIME ZONE 'UTC')::date AS day FROM {rows}"
_RECOMPUTE = """
    DELETE FROM clinic.session_days d USING ({touched}) t WHERE d.patient_id = t.patient_id AND d.day = t.day;
    """ + _INSERT + aggregate_select(
    "clinic.sessions s JOIN (SELECT DISTINCT * FROM ({touched}) u) t ON s.patient_id = t.patient_id "
    "AND s.started_utc >= (t.day::timestamp AT TIME ZONE 'UTC') "
    "AND s.started_utc < ((t.day + 1)::timestamp AT TIME ZONE 'UTC')") + ";"

REBUILD = ("DELETE FROM clinic.session_days", _INSERT + aggregate_select("clinic.sessions s"))

DDL = (
    """CREATE TABLE IF NOT EXISTS clinic.session_days (
        patient_id uuid NOT NULL REFERENCES clinic.patients ON DELETE CASCADE,
        day date NOT NULL,
        n integer NOT NULL,
        n_poor integer NOT NULL,
        last_started_utc timestamptz NOT NULL,
        tam_n integer NOT NULL,
        tam_sx double precision NOT NULL,
        tam_sxx double precision NOT NULL,
        tam_sy double precision NOT NULL,
        tam_sxy double precision NOT NULL,
        arom_n integer NOT NULL,
        arom_sx double precision NOT NULL,
        arom_sxx double precision NOT NULL,
        arom_sy double precision NOT NULL,
        arom_sxy double precision NOT NULL,
        PRIMARY KEY (patient_id, day)
    )""",
    "CREATE INDEX IF NOT EXISTS session_days_by_day ON clinic.session_days (day)",
    f"""CREATE OR REPLACE FUNCTION clinic.session_days_add() RETURNS trigger
        LANGUAGE plpgsql SECURITY DEFINER SET search_path = pg_catalog, clinic AS $$
        BEGIN
            {_ADD};
            RETURN NULL;
        END $$""",
    f"""CREATE OR REPLACE FUNCTION clinic.session_days_recompute() RETURNS trigger
        LANGUAGE plpgsql SECURITY DEFINER SET search_path = pg_catalog, clinic AS $$
        BEGIN
            -- Uploads wait until this commits: a recount must not miss a session committed meanwhile.
            LOCK TABLE clinic.session_days IN SHARE ROW EXCLUSIVE MODE;
            IF TG_OP = 'DELETE' THEN
                {_RECOMPUTE.format(touched=_TOUCHED.format(rows="old_rows"))}
            ELSE
                {_RECOMPUTE.format(touched=_TOUCHED.format(rows="old_rows") + " UNION "
                                   + _TOUCHED.format(rows="new_rows"))}
            END IF;
            RETURN NULL;
        END $$""",
    """CREATE OR REPLACE FUNCTION clinic.session_days_truncate() RETURNS trigger
        LANGUAGE plpgsql SECURITY DEFINER SET search_path = pg_catalog, clinic AS $$
        BEGIN
            DELETE FROM clinic.session_days;
            RETURN NULL;
        END $$""",
    "DROP TRIGGER IF EXISTS session_days_insert ON clinic.sessions",
    "CREATE TRIGGER session_days_insert AFTER INSERT ON clinic.sessions REFERENCING NEW TABLE AS new_rows "
    "FOR EACH STATEMENT EXECUTE FUNCTION clinic.session_days_add()",
    "DROP TRIGGER IF EXISTS session_days_delete ON clinic.sessions",
    "CREATE TRIGGER session_days_delete AFTER DELETE ON clinic.sessions REFERENCING OLD TABLE AS old_rows "
    "FOR EACH STATEMENT EXECUTE FUNCTION clinic.session_days_recompute()",
    "DROP TRIGGER IF EXISTS session_days_update ON clinic.sessions",
    "CREATE TRIGGER session_days_update AFTER UPDATE ON clinic.sessions "
    "REFERENCING OLD TABLE AS old_rows NEW TABLE AS new_rows "
    "FOR EACH STATEMENT EXECUTE FUNCTION clinic.session_days_recompute()",
    "DROP TRIGGER IF EXISTS session_days_truncate ON clinic.sessions",
    "CREATE TRIGGER session_days_truncate AFTER TRUNCATE ON clinic.sessions "
    "FOR EACH STATEMENT EXECUTE FUNCTION clinic.session_days_truncate()",
)


def role_statements(home_group: str, therapist_group: str, assigned: str) -> list[str]:
    """Grants and policies of ``clinic.session_days`` (read only; each statement may be run again);
    ``assigned``: the therapist policy's test of a patient id (``server_schema.ASSIGNED``)."""
    return [
        "REVOKE ALL ON FUNCTION clinic.session_days_add() FROM PUBLIC",
        "REVOKE ALL ON FUNCTION clinic.session_days_recompute() FROM PUBLIC",
        "REVOKE ALL ON FUNCTION clinic.session_days_truncate() FROM PUBLIC",
        f"GRANT SELECT ON clinic.session_days TO {home_group}, {therapist_group}",
        "ALTER TABLE clinic.session_days ENABLE ROW LEVEL SECURITY",
        "DROP POLICY IF EXISTS home_reads_own ON clinic.session_days",
        f"CREATE POLICY home_reads_own ON clinic.session_days FOR SELECT TO {home_group} "
        "USING (patient_id = (SELECT clinic.home_patient()))",
        "DROP POLICY IF EXISTS therapist_reads_assigned ON clinic.session_days",
        f"CREATE POLICY therapist_reads_assigned ON clinic.session_days FOR SELECT TO {therapist_group} "
        f"USING (patient_id {assigned})",
    ]
