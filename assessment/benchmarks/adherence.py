"""What counting a home program costs: ``glove-rehab bench adherence [--days N] [--json]``.

A patient with a program of two exercises, 2 sessions a day each, 5 days a week, and ``--days`` days of
stored sessions (2 a day of each exercise, 20 repetitions each, every tenth stopped early), in a temporary
database. Prints the time to compute and store every week (the first time, and again when nothing changed:
what each view pays when it reloads, in its background thread), to read today's plan, and the figures of
the last full week, which the counting rules fix (``docs/programs.md``): 5 days × 2 sessions × 2 exercises =
20 prescribed; of the week's 28 sessions those stopped early are partial, and the two extra days make up
for them up to the cap of 10 per exercise.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from datetime import date, datetime, timedelta, timezone
from pathlib import Path

from glove.cli.options import bounded_int

EXERCISES = ("fist_clench", "index_point")


def _store(db, pid: int, days: int, start: datetime) -> int:
    """Store the sessions (through the storage API); returns how many."""
    from assessment.metrics import RepetitionResult
    from glove.hardware.device import GloveInfo
    from glove.hardware.layouts import layout_segments

    glove = GloveInfo("BENCH", "bench", "full", layout_segments("full"), 100.0)
    n = 0
    for day in range(days):
        for k, (protocol, hour) in enumerate((p, h) for p in EXERCISES for h in (8, 17)):
            sid = db.start_session(pid, glove, protocol, hand="right", hand_role="affected")
            early = (day * 4 + k) % 10 == 9
            for i in range(8 if early else 20):
                db.add_repetition(sid, RepetitionResult(index=i, gesture=protocol, cue_s=1.0 + 10 * i, detected=True,
                                                        onset_s=1.5 + 10 * i, success=i % 3 != 0))
            db.set_status(sid, "incomplete" if early else "complete")
            with db.transaction() as c:
                c.execute("UPDATE sessions SET started_utc = ? WHERE id = ?",
                          ((start + timedelta(days=day, hours=hour)).isoformat(), sid))
            n += 1
    return n


def measure(days: int) -> dict:
    from assessment.programs import Exercise, Program, plan_for_today, refresh_adherence, save_program
    from assessment.storage import Database

    start = datetime(2026, 1, 5, tzinfo=timezone.utc)  # a Monday
    now = start + timedelta(days=days, hours=12)
    with tempfile.TemporaryDirectory() as tmp, Database.open(Path(tmp) / "bench.sqlite3") as db:
        pid = db.add_patient("Bench Patient")
        save_program(db, pid, Program(tuple(Exercise(p, 10, 2) for p in EXERCISES), 2, 5, date(2026, 1, 5)),
                     zone_name="UTC")
        n = _store(db, pid, days, start)
        t0 = time.perf_counter()
        weeks = refresh_adherence(db, pid, now)
        t1 = time.perf_counter()
        again = refresh_adherence(db, pid, now)
        t2 = time.perf_counter()
        plan_for_today(db, pid, now)
        t3 = time.perf_counter()
        assert again == weeks
        full = [w for w in weeks if w.final][-1]
    return {"days": days, "sessions": n, "weeks": len(weeks), "first_refresh_s": round(t1 - t0, 4),
            "refresh_unchanged_s": round(t2 - t1, 4), "todays_plan_s": round(t3 - t2, 4),
            "last_full_week": {"week_start": full.week_start.isoformat(), "done": full.sessions_done,
                               "prescribed": full.sessions_prescribed, "partial": full.sessions_partial}}


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--days", type=bounded_int(7, 1100), default=365, help="days of sessions, 7-1100 (default 365)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def run(args: argparse.Namespace) -> int:
    r = measure(args.days)
    if args.json:
        print(json.dumps(r))
        return 0
    w = r["last_full_week"]
    print(f"{r['sessions']} sessions over {r['days']} days, {r['weeks']} weeks")
    print(f"  compute and store every week: {1000 * r['first_refresh_s']:.0f} ms; again, nothing changed: "
          f"{1000 * r['refresh_unchanged_s']:.0f} ms; today's plan: {1000 * r['todays_plan_s']:.0f} ms")
    print(f"  last full week (from {w['week_start']}): {w['done']} of {w['prescribed']} done, "
          f"{w['partial']} stopped early")
    return 0
