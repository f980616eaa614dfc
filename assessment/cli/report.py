"""``glove-rehab report --patient NAME --out FILE.pdf``: a progress report with tables and plots over sessions."""

from __future__ import annotations

import argparse
import sys

from assessment.cli import open_database
from assessment.translations import LANGUAGES, SOURCE_LANGUAGE


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--patient", required=True, help="the patient's name")
    p.add_argument("--out", required=True, help="the PDF file to write")
    p.add_argument("--language", default=SOURCE_LANGUAGE, choices=tuple(LANGUAGES),
                   help="the report's language (its texts, numbers and dates; default: en)")
    p.add_argument("--db", default=argparse.SUPPRESS,
                   help="session database (default: $GLOVE_REHAB_DB or the user's data folder)")


def run(args: argparse.Namespace) -> int:
    from assessment.report import write_report

    db = open_database(args, "report", create=False)
    if db is None:
        return 1
    try:
        path = write_report(db, args.patient, args.out, args.language)
    except (ValueError, OSError) as exc:
        print(f"glove-rehab report: {exc}", file=sys.stderr)
        return 1
    finally:
        db.close()
    print(f"wrote {path}")
    return 0
