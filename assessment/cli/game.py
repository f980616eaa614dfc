"""``glove-rehab game --patient NAME``: the notes game in the terminal, stored as a session with its score.

    glove-rehab game --patient NAME [--targets N] [--source URL] [--hand left|right]
                     [--affected-hand left|right|unknown] [--db PATH] [--json]

The game the window's Game view plays (:mod:`assessment.games`, ``docs/games.md``): its difficulty from the
patient's last sessions of that hand (printed: "Targets set from your last 5 sessions ..."), each note
judged from the measured joint angles, the session stored as ``game_notes`` with the usual metrics and the
score. The glove and the hand are handled as ``session --headless`` handles them (its options mean the
same); ``sim://`` gives the simulated patient, who follows the notes. Exit status 0 when the game ran to its
end. ``--json``: the ``session --headless --json`` object with ``game`` (score, notes caught, counts per
grade, best run, the difficulty).
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from assessment.cli import open_database
from glove.cli.options import bounded_int

TARGETS_RANGE = (3, 30)  # as the window's Game view offers


def add_arguments(p: argparse.ArgumentParser) -> None:
    from assessment.cli.session import _hand_length

    p.add_argument("--patient", required=True, help="the patient's name (added if new)")
    p.add_argument("--targets", type=bounded_int(*TARGETS_RANGE), default=10,
                   help=f"notes, {TARGETS_RANGE[0]}-{TARGETS_RANGE[1]} (default 10)")
    p.add_argument("--source", default="serial://auto",
                   help="glove source URL (default: serial://auto; sim://?speed=max: the simulated patient)")
    p.add_argument("--db", default=argparse.SUPPRESS,
                   help="session database (default: $GLOVE_REHAB_DB or the user's data folder)")
    p.add_argument("--hand-length-mm", type=_hand_length, default=None, metavar="MM",
                   help="the patient's hand length, 100-260 (as for session --headless)")
    p.add_argument("--hand", choices=("left", "right"), default=None,
                   help="the hand wearing the glove (default: the hand the glove says it is for)")
    p.add_argument("--affected-hand", choices=("left", "right", "unknown"), default=None,
                   help="the hand the stroke affected, recorded on the patient (default: as recorded before)")
    p.add_argument("--json", action="store_true", help="print the results as one JSON object")


def run(args: argparse.Namespace) -> int:
    from assessment.cli.session import _log, run_session
    from assessment.games import GameSession, patient_difficulty
    from assessment.session import SessionError
    from assessment.storage import StorageError

    db = open_database(args, "game")
    if db is None:
        return 1

    def log(text: str) -> None:
        _log(args, text)

    def make_session(patient_id: int, **options) -> GameSession:
        # The hand whose sessions set the targets: the one asked for, else the one recorded as affected.
        side = args.hand or (db.affected_hand(patient_id) if db.affected_hand(patient_id) != "unknown" else None)
        difficulty = patient_difficulty(db, patient_id, side)
        log(f"{difficulty.basis}: close your hand by {np.degrees(difficulty.required_flexion_rad):.0f} deg within "
            f"{difficulty.move_s:.1f} s of each note")
        return GameSession(db, patient_id, difficulty, args.source, targets=args.targets, **options)

    try:
        result = run_session(db, args.patient, None, args.source, args.hand_length_mm, log=log, hand=args.hand,
                             affected_hand=args.affected_hand, make_session=make_session)
    except (SessionError, StorageError) as exc:
        print(f"glove-rehab game: {exc}", file=sys.stderr)
        return 1
    finally:
        db.close()
    if args.json:
        print(json.dumps(result))
    else:
        g = result["game"]
        c = g["counts"]
        why = f": {result['message']}" if result["message"] else ""
        print(f"\nsession {result['session_id']} ({result['status']}{why}): {result['title']}, "
              f"patient {result['patient']}")
        print(f"Score {g['score']}: {g['caught']} of {g['targets']} notes caught ({c['hit']} in time, "
              f"{c['late']} late, {c['close']} almost, {c['miss']} missed); best run {g['best_combo']}")
    return 0 if result["status"] == "complete" else 1
