"""The therapist's overview: every assigned patient with the last session, this week's sessions, the TAM and
AROM trends and flags, in one query on the server.

Run on a therapist's connection, the row-level security policies limit it to the patients assigned to that
therapist (an administrator sees every patient). The figures come from the summaries the homes computed
(``clinic.sessions.mean_tam_percent``: the mean over the four fingers of TAM in percent of its norm;
``mean_arom_rad``: the mean active range of the flexion joints), over the last :data:`TREND_DAYS` days:

- trend: the least-squares slope over the session start times (``regr_slope``), per week;
- ``declining``: the TAM slope is below :data:`DECLINE_PERCENT_PER_WEEK` over at least
  :data:`MIN_TREND_SESSIONS` sessions;
- ``missed sessions``: no session for :data:`MISSED_DAYS` days (or none at all);
- ``data quality``: over half of the last 14 days' sessions carry a data-quality warning.

``sessions_this_week`` counts from Monday 00:00 UTC; ``adherence_this_week`` is the home's own figure for
its current week (sessions done / prescribed, in the patient's calendar, ``docs/programs.md``), sent up by
its last sync; None without a program (or before the home's first sync of the week).
"""

from __future__ import annotations

import math
from datetime import datetime

import psycopg

TREND_DAYS = 28
MIN_TREND_SESSIONS = 4
DECLINE_PERCENT_PER_WEEK = -2.0
MISSED_DAYS = 3

# What both overview queries select after the code, the name and the last session, and the adherence week
# they read it from (the home's stored weeks: the latest not superseded, of this week or the last).
_FIGURE_COLUMNS = """\
       coalesce(r.week_sessions, 0), coalesce(r.n_trend, 0), r.tam_slope, r.arom_slope, r.tam_recent,
       coalesce(r.poor_quality, 0), coalesce(r.n_quality, 0), now(), adh.sessions_done, adh.sessions_prescribed
"""
_ADHERENCE_JOIN = """\
LEFT JOIN LATERAL (
    SELECT a.sessions_done, a.sessions_prescribed FROM clinic.adherence_weeks a
    WHERE a.patient_id = p.id AND a.superseded_utc IS NULL AND a.week_start > current_date - 7
    ORDER BY a.week_start DESC, a.computed_utc DESC LIMIT 1) adh ON true
"""


# The reference form: one pass over every session of the last TREND_DAYS days (an index on the start time),
# grouped by patient; the last session of a patient with none in that window comes from the patient's index.
# Its cost grows with the sessions read (366 ms p95 for a therapist of 1,000 patients, ``bench clinic``); the
# tests check OVERVIEW_SQL against it.
SESSIONS_OVERVIEW_SQL = f"""
WITH r AS (
    SELECT s.patient_id,
           max(s.started_utc) AS last_recent,
           count(*) FILTER (WHERE s.started_utc >= date_trunc('week', now() AT TIME ZONE 'UTC') AT TIME ZONE 'UTC')
               AS week_sessions,
           count(s.mean_tam_percent) AS n_trend,
           regr_slope(s.mean_tam_percent, extract(epoch FROM s.started_utc) / 604800.0) AS tam_slope,
           regr_slope(s.mean_arom_rad, extract(epoch FROM s.started_utc) / 604800.0) AS arom_slope,
           avg(s.mean_tam_percent) FILTER (WHERE s.started_utc >= now() - interval '7 days') AS tam_recent,
           count(*) FILTER (WHERE s.started_utc >= now() - interval '14 days' AND s.quality_warnings > 0)
               AS poor_quality,
           count(*) FILTER (WHERE s.started_utc >= now() - interval '14 days') AS n_quality
    FROM clinic.sessions s
    WHERE s.started_utc >= now() - interval '{TREND_DAYS} days'
    GROUP BY s.patient_id)
SELECT p.code, p.display_name, coalesce(r.last_recent, old.started_utc),
{_FIGURE_COLUMNS}FROM clinic.patients p
LEFT JOIN r ON r.patient_id = p.id
{_ADHERENCE_JOIN}LEFT JOIN LATERAL (
    SELECT s.started_utc FROM clinic.sessions s WHERE r.patient_id IS NULL AND s.patient_id = p.id
    ORDER BY s.started_utc DESC LIMIT 1) old ON true
ORDER BY p.code
"""


# The windows: the trend's (TREND_DAYS), the quality's (14 days), the recent TAM's (7 days), all ending now,
# and the UTC week. Each window's figures are the sums of the server's daily aggregates (clinic.session_days,
# :mod:`.session_days`) of the whole UTC days inside it, plus those of the sessions of its first, partial day
# read one by one (an index range of one day on the start time: the bounds are written out, not joined from
# a CTE, so that the planner can use the index). So the figures are those of SESSIONS_OVERVIEW_SQL: the same
# sessions, with the least-squares slope from its sums. Each piece's sums are over x, weeks after the start
# of its day; shifted by dw, the weeks from today's UTC date to that day (x + dw within [-4.2, 0.2]; a slope
# does not change with a shift common to all x), they keep their precision. A slope needs 2 pairs and an x
# spread: start times with an SD of at least MIN_START_SD_WEEKS (one minute; the variance from these sums is
# good to ~1e-14 week^2, far below), as regr_slope returns NULL for one pair or equal start times. Sessions
# started within a minute of each other are never a real series (a session lasts minutes): regr_slope gives
# an arbitrary figure for them (millions of % a week), this no slope.
MIN_START_SD_WEEKS = 60.0 / 604800.0
_WINDOW_DAYS = {"w28": TREND_DAYS, "w14": 14, "w7": 7}


# Each bound is a scalar sub-select, evaluated once per query (an init plan), not once per row as a bare
# stable expression would be.
def _start(w: str) -> str:
    return f"(SELECT now() - interval '{_WINDOW_DAYS[w]} days')"


def _first_day(w: str) -> str:
    """The UTC date of window ``w``'s first, partial day."""
    return f"(SELECT ((now() - interval '{_WINDOW_DAYS[w]} days') AT TIME ZONE 'UTC')::date)"


_WEEK_DAY = "(SELECT (date_trunc('week', now() AT TIME ZONE 'UTC'))::date)"
_TODAY = "(SELECT (now() AT TIME ZONE 'UTC')::date)"
_DAY_START = "((s.started_utc AT TIME ZONE 'UTC')::date::timestamp AT TIME ZONE 'UTC')"
_X = f"(extract(epoch FROM s.started_utc - {_DAY_START}) / 604800.0)::double precision"


def _one_session_sums(col: str) -> str:
    has = f"(s.{col} IS NOT NULL)"
    return (f"{has}::int, CASE WHEN {has} THEN {_X} ELSE 0 END, CASE WHEN {has} THEN {_X} * {_X} ELSE 0 END, "
            f"coalesce(s.{col}, 0), coalesce({_X} * s.{col}, 0)")


def _edge(w: str) -> str:
    """The sessions of window ``w``'s first, partial UTC day, one piece each (flags: in that window only)."""
    flags = ", ".join("true" if k == w else "false" for k in _WINDOW_DAYS)
    return (f"SELECT s.patient_id, (s.started_utc AT TIME ZONE 'UTC')::date, {flags}, false, 1, "
            f"(s.quality_warnings > 0)::int, s.started_utc, "
            f"{_one_session_sums('mean_tam_percent')}, {_one_session_sums('mean_arom_rad')} "
            f"FROM clinic.sessions s WHERE s.started_utc >= {_start(w)} "
            f"AND s.started_utc < (({_first_day(w)} + 1)::timestamp AT TIME ZONE 'UTC')")


def _slope(p: str) -> str:
    n, sx, sxx, sy, sxy = (f"{p}_{k}" for k in ("n", "sx", "sxx", "sy", "sxy"))
    return (f"CASE WHEN {n} >= 2 AND {n} * {sxx} - {sx} * {sx} >= {MIN_START_SD_WEEKS ** 2!r} * {n} * {n} "
            f"THEN ({n} * {sxy} - {sx} * {sy}) / ({n} * {sxx} - {sx} * {sx}) END")


def _shifted(p: str) -> str:
    """The trend window's sums of ``p`` (tam, arom) over the pieces, x shifted by each piece's dw."""
    return (f"sum({p}_n) FILTER (WHERE f28) AS {p}_n, "
            f"sum({p}_sx + {p}_n * dw) FILTER (WHERE f28) AS {p}_sx, "
            f"sum({p}_sxx + 2 * dw * {p}_sx + {p}_n * dw * dw) FILTER (WHERE f28) AS {p}_sxx, "
            f"sum({p}_sy) FILTER (WHERE f28) AS {p}_sy, "
            f"sum({p}_sxy + dw * {p}_sy) FILTER (WHERE f28) AS {p}_sxy")


OVERVIEW_SQL = f"""
WITH pieces AS (
    SELECT d.patient_id, d.day, true AS f28, d.day > {_first_day("w14")} AS f14,
           d.day > {_first_day("w7")} AS f7, d.day >= {_WEEK_DAY} AS fwk, d.n, d.n_poor, d.last_started_utc,
           d.tam_n, d.tam_sx, d.tam_sxx, d.tam_sy, d.tam_sxy, d.arom_n, d.arom_sx, d.arom_sxx, d.arom_sy, d.arom_sxy
    FROM clinic.session_days d WHERE d.day > {_first_day("w28")}
    UNION ALL {_edge("w28")}
    UNION ALL {_edge("w14")}
    UNION ALL {_edge("w7")}),
sums AS (
    SELECT patient_id,
           max(last_started_utc) FILTER (WHERE f28) AS last_recent,
           sum(n) FILTER (WHERE fwk) AS week_sessions,
           {_shifted("tam")}, {_shifted("arom")},
           sum(tam_sy) FILTER (WHERE f7) / nullif(sum(tam_n) FILTER (WHERE f7), 0) AS tam_recent,
           sum(n_poor) FILTER (WHERE f14) AS poor_quality,
           sum(n) FILTER (WHERE f14) AS n_quality
    FROM (SELECT pieces.*, (day - {_TODAY})::double precision / 7.0 AS dw FROM pieces) q
    GROUP BY patient_id),
r AS (
    SELECT patient_id, last_recent, week_sessions, tam_n AS n_trend, {_slope("tam")} AS tam_slope,
           {_slope("arom")} AS arom_slope, tam_recent, poor_quality, n_quality
    FROM sums WHERE last_recent IS NOT NULL)
SELECT p.code, p.display_name, coalesce(r.last_recent, old.last_started_utc),
{_FIGURE_COLUMNS}FROM clinic.patients p
LEFT JOIN r ON r.patient_id = p.id
{_ADHERENCE_JOIN}LEFT JOIN LATERAL (
    SELECT d.last_started_utc FROM clinic.session_days d WHERE r.patient_id IS NULL AND d.patient_id = p.id
    ORDER BY d.day DESC LIMIT 1) old ON true
ORDER BY p.code
"""


def flags(row: dict) -> list[str]:
    """The flags of one overview row (see the module docstring)."""
    out = []
    slope = row["tam_trend_percent_per_week"]
    if slope is not None and row["trend_sessions"] >= MIN_TREND_SESSIONS and slope < DECLINE_PERCENT_PER_WEEK:
        out.append("declining")
    last = row["last_session_utc"]
    if last is None or (datetime.fromisoformat(row["as_of_utc"]) - datetime.fromisoformat(last)).days >= MISSED_DAYS:
        out.append("missed sessions")
    if row["quality_sessions"] and row["poor_quality_sessions"] * 2 > row["quality_sessions"]:
        out.append("data quality")
    return out


def overview(conn: psycopg.Connection, query: str = OVERVIEW_SQL) -> list[dict]:
    """One dict per patient the connection may read: ``code``, ``name``, ``last_session_utc``,
    ``sessions_this_week``, ``adherence_this_week`` (0-1, None without a program), ``program_sessions_done``,
    ``program_sessions_prescribed``,
    ``trend_sessions``, ``tam_trend_percent_per_week``, ``arom_trend_rad_per_week``, ``tam_recent_percent``,
    ``poor_quality_sessions``, ``quality_sessions``, ``as_of_utc`` and ``flags``.

    ``query``: :data:`OVERVIEW_SQL` (the server's daily aggregates), or :data:`SESSIONS_OVERVIEW_SQL` (every
    session of the window; the reference the tests compare it with)."""
    rows = []
    for (code, name, last, week, n_trend, tam_slope, arom_slope, tam_recent, poor, n_quality, now, done,
         prescribed) in conn.execute(query):
        row = {"code": code, "name": name, "last_session_utc": None if last is None else last.isoformat(),
               "sessions_this_week": int(week),
               "adherence_this_week": None if not prescribed else done / prescribed,
               "program_sessions_done": done, "program_sessions_prescribed": prescribed,
               "trend_sessions": int(n_trend), "tam_trend_percent_per_week": _num(tam_slope),
               "arom_trend_rad_per_week": _num(arom_slope), "tam_recent_percent": _num(tam_recent),
               "poor_quality_sessions": int(poor), "quality_sessions": int(n_quality), "as_of_utc": now.isoformat()}
        row["flags"] = flags(row)
        rows.append(row)
    return rows


def _num(x) -> float | None:
    return None if x is None or not math.isfinite(float(x)) else float(x)


def format_overview(rows: list[dict]) -> str:
    """The overview as a table (degrees and percent at this edge)."""
    lines = [f"{len(rows)} patient(s)",
             f"{'code':<10} {'name':<22} {'last session':<16} {'week':>4} {'adh.':>5} {'TAM %':>6} {'TAM/wk':>7} "
             f"{'AROM deg/wk':>11}  flags"]

    def f(v, fmt):
        return "-" if v is None else fmt.format(v)

    for r in rows:
        arom = None if r["arom_trend_rad_per_week"] is None else math.degrees(r["arom_trend_rad_per_week"])
        last = (r["last_session_utc"] or "-")[:16].replace("T", " ")
        adh = "-" if r["adherence_this_week"] is None else f"{100 * r['adherence_this_week']:.0f}%"
        lines.append(f"{r['code']:<10} {r['name'][:22]:<22} {last:<16} {r['sessions_this_week']:>4} {adh:>5} "
                     f"{f(r['tam_recent_percent'], '{:.0f}'):>6} {f(r['tam_trend_percent_per_week'], '{:+.1f}'):>7} "
                     f"{f(arom, '{:+.1f}'):>11}  {', '.join(r['flags']) or '-'}")
    return "\n".join(lines)
