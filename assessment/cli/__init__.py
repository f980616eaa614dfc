"""Headless commands of the assessment layer: ``session``, ``game``, ``history``, ``report``, ``program``,
``train-gestures``, ``recover``, ``clinic``, ``sync``.

Each module listed in :data:`COMMANDS` exposes ``add_arguments(parser)`` and ``run(args) -> int``, as in
:mod:`glove.cli`.
"""

from __future__ import annotations

import argparse
import sys

# name -> (module of the command, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "session": ("assessment.cli.session", "run a guided session (--headless: in the terminal) and store it"),
    "game": ("assessment.cli.game", "play the notes game (the window's Game view) in the terminal and store it"),
    "history": ("assessment.cli.history", "list a patient's sessions with their key metrics"),
    "report": ("assessment.cli.report", "write a patient's progress report (PDF: tables and plots over sessions)"),
    "train-gestures": ("assessment.cli.train_gestures", "train the gesture recogniser on simulated patients"),
    "program": ("assessment.cli.program", "set or show a patient's home program, today's plan and adherence per week"),
    "recover": ("assessment.cli.recover", "copy what can still be read from a damaged session database into a new one"),
    "clinic": ("assessment.cli.clinic", "administer the clinic server: schema and roles, patients, therapists, homes"),
    "sync": ("assessment.cli.sync", "send this computer's sessions to the clinic server (--status: what waits)"),
}


def open_database(args: argparse.Namespace, command: str, *, create: bool = True):
    """The session database of ``--db`` (or the default), or None after printing why it cannot be opened.

    ``create=False`` for the commands that only read (``history``, ``report``): they never make a folder or
    a database where there was none.
    """
    from assessment.storage import Database, StorageError

    try:
        db = Database.open(getattr(args, "db", None), create=create)
    except StorageError as exc:
        print(f"glove-rehab {command}: {exc}", file=sys.stderr)
        return None
    if db.recovery_deferred:
        print(f"glove-rehab {command}: the disk is full: {len(db.recovery_deferred)} interrupted session(s) could "
              "not be marked as such yet; they are shown as interrupted", file=sys.stderr)
    return db
