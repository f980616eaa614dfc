"""``glove-rehab history --patient NAME``: a patient's sessions with their key figures.

The sessions are listed per hand (the affected hand first: a left and a right hand are two progress
lines, never one), each hand's block headed by its role and the norm its TAMs were taken against ("norm:
the unaffected right hand, session 12" or "published norm (260 deg)"; a session whose norm differs from its
block's says so on its line). One line per session, oldest first: id, date, protocol, glove layout, status,
successful repetitions of those with a movement and the 95 % Wilson interval of the rate, repetitions with no
movement detected, repetitions recognised as the gesture cued, mean reaction time, mean peak speed, the mean
Total Active Motion of the four fingers (percent of each finger's norm, ``~`` when any is estimated) and
data-quality warnings, and for a game (``game_notes``) its score ("game: score 640, 6 of 10 notes caught").
``--json`` gives every figure of :class:`assessment.summaries.SessionSummary` as one object
(SI units). The figures come from :mod:`assessment.summaries`, as the report's and the progress view's do.
A patient with a home program also gets the adherence per week (``docs/programs.md``; ``--json``:
``adherence``, the stored weeks, and ``program``, the one in force today).
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from assessment.cli import open_database
from assessment.cli.program import print_adherence
from assessment.programs import patient_adherence
from assessment.storage import StorageError
from assessment.summaries import describe_game, hands_of, patient_history


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--patient", required=True, help="the patient's name")
    p.add_argument("--db", default=argparse.SUPPRESS,
                   help="session database (default: $GLOVE_REHAB_DB or the user's data folder)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _f(v, fmt: str) -> str:
    return "-" if v is None or not np.isfinite(v) else fmt.format(v)


def run(args: argparse.Namespace) -> int:
    db = open_database(args, "history", create=False)
    if db is None:
        return 1
    try:
        rows = patient_history(db, args.patient)
        weeks, program = patient_adherence(db, args.patient)
    except (ValueError, StorageError) as exc:
        print(f"glove-rehab history: {exc}", file=sys.stderr)
        return 1
    finally:
        db.close()
    if args.json:
        print(json.dumps({"patient": args.patient, "sessions": [r.to_dict() for r in rows],
                          "adherence": [w.to_dict() for w in weeks],
                          "program": None if program is None else program.to_dict()}))
        return 0
    print(f"patient {args.patient}: {len(rows)} session(s)")
    for hand in hands_of(rows):
        _print_hand(args, [r for r in rows if r.hand == hand])
    if any(f.tam.estimated for r in rows for f in r.fingers.values()):
        print("~: about, estimated (the uncertainty of at least one finger's TAM exceeds the threshold), "
              "not a measurement")
    print_adherence(weeks)
    return 0


def _print_hand(args, rows) -> None:
    """One hand's sessions: a heading with the hand, its role and its norm, then a line per session."""
    roles = sorted({r.hand_role for r in rows if r.hand_role != "unknown"})
    norms = [r.norm for r in rows if r.fingers]
    latest = norms[-1] if norms else None
    words = rows[0].hand_words if len(roles) <= 1 else f"{rows[0].hand} hand ({', '.join(roles)})"
    print(f"\n{words}: {len(rows)} session(s)" + (f"; norm: {latest}" if latest else ""))
    print(f"{'id':>4}  {'date (UTC)':<16} {'protocol':<16} {'layout':<7} {'status':<10} {'ok/with mvt':>11} "
          f"{'95% CI':>9} {'no mvt':>6} {'recog':>5} {'react s':>7} {'peak deg/s':>10} {'TAM %':>6}  data quality")
    for r in rows:
        s = r.success
        ci = f"{100 * s.low:.0f}-{100 * s.high:.0f}%" if s.attempts else "-"
        tam = _f(r.mean_tam_percent, "{:.0f}")
        if r.fingers and any(f.tam.estimated for f in r.fingers.values()):
            tam = "~" + tam  # at least one finger's TAM is an estimate
        peak = r.rep_means.get("peak_speed_rad_s")
        print(f"{r.session_id:>4}  {r.info.started_utc[:16].replace('T', ' '):<16} {r.info.protocol:<16} "
              f"{r.layout:<7} {r.info.status:<10} {f'{s.successes}/{s.attempts}':>11} {ci:>9} {s.no_movement:>6} "
              f"{r.recognised_as_cued:>5} {_f(r.rep_means.get('reaction_time_s'), '{:.2f}'):>7} "
              f"{_f(None if peak is None else np.degrees(peak), '{:.0f}'):>10} {tam:>6}  "
              f"{'; '.join(r.quality.warnings) or 'good'}"
              + (f"; norm: {r.norm}" if r.fingers and r.norm != latest else "")
              + (f"; game: {describe_game(r)}" if r.game is not None else ""))
