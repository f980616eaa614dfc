"""``glove-rehab sync``: send this computer's sessions to the clinic server, or show the sync state.

- ``sync --setup FILE --patient NAME``: keep the credential the clinic gave (``clinic enrol``) beside the
  session database, readable by the user only, linked to the patient of that name here (added when new);
  the connection is tried at once and its outcome said.
- ``sync``: one pass now: every finished session of that patient the server lacks (``--frames``: with the
  raw frames, also of sessions sent before without them). A killed or interrupted pass loses nothing and
  the next one sends the rest. An unreachable server is not an error: the sessions wait (exit 0, said so).
- ``sync --status``: how many sessions wait, how many the server has, the last attempt and its outcome.
- ``sync --forget``: remove the credential (the sessions stay; nothing more is sent).

``--json`` prints one object. Exit codes: 0 done or waiting, 1 refused (revoked credential, untrusted
server) or misconfigured.
"""

from __future__ import annotations

import argparse
import json
import sys

PROG = "glove-rehab sync"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--db", default=argparse.SUPPRESS,
                   help="session database (default: $GLOVE_REHAB_DB or the user's data folder)")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--status", action="store_true", help="show the sync state and send nothing")
    what.add_argument("--setup", metavar="FILE", help="keep the clinic's credential FILE for this computer")
    what.add_argument("--forget", action="store_true", help="remove this computer's clinic credential")
    p.add_argument("--patient", help="with --setup: the patient's name in this session database")
    p.add_argument("--frames", action="store_true", help="also send the raw glove frames (large)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def run(args: argparse.Namespace) -> int:
    from assessment.cli import open_database
    from assessment.clinic import credentials
    from assessment.clinic.errors import ClinicError
    from assessment.clinic.sync import sync, sync_status

    db = open_database(args, "sync")
    if db is None:
        return 1
    path = credentials.credential_path(db.path)
    try:
        if args.setup:
            if not args.patient:
                print(f"{PROG}: --setup needs --patient NAME (the patient this computer records)", file=sys.stderr)
                return 2
            try:
                cred = credentials.load(args.setup).with_local_patient(args.patient.strip())
            except (OSError, ValueError, TypeError) as exc:
                print(f"{PROG}: {args.setup} is not a clinic credential: {exc}", file=sys.stderr)
                return 1
            db.patient_id_or_add(cred.local_patient)
            credentials.save(cred, path)
            print(f"this computer uploads the sessions of {cred.local_patient} to {cred.host}:{cred.port} "
                  f"(patient {cred.patient_code}); credential kept in {path}")
            args.setup = None  # and try it now
        elif args.forget:
            credentials.remove(path)
            print("clinic credential removed: the sessions stay on this computer and nothing more is sent")
            return 0
        if not path.exists():
            status = sync_status(db, path)
            print(json.dumps(status.to_dict()) if args.json else status.describe())
            return 0 if args.status else 1
        if args.status:
            status = sync_status(db, path)
            print(json.dumps(status.to_dict()) if args.json else status.describe())
            return 0
        try:
            result = sync(db, credentials.load(path), path, frames=args.frames)
        except ClinicError as exc:
            print(f"{PROG}: {exc}", file=sys.stderr)
            return 1
        if args.json:
            print(json.dumps({**result.__dict__, "status": sync_status(db, path).to_dict()}))
        else:
            print(f"sent {len(result.uploaded)} session(s)" + (
                f", {len(result.already_there)} the server had already" if result.already_there else "") + (
                f", raw frames of {len(result.frames_uploaded)}" if result.frames_uploaded else ""))
            print(sync_status(db, path).describe())
        return 0
    finally:
        db.close()
