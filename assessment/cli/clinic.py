"""``glove-rehab clinic ACTION``: administer the clinic server (PostgreSQL; ``docs/clinic.md``).

Actions: ``server start|stop|status --dir DIR`` (a PostgreSQL started for the clinic,
:mod:`assessment.clinic.local_server`), ``init`` (the clinic schema, group roles and policies),
``add-patient``, ``add-therapist``, ``assign`` (let a therapist read a patient; ``--remove`` to stop),
``set-program`` (a home program set at the clinic, on a therapist's login), ``enrol`` (a login and a
credential file for one home of one patient), ``revoke`` (a home's login), ``homes`` (the enrolled homes)
and ``overview`` (a therapist's patients); with no action, the application opens the therapist's clinic
view (``app/views/clinic_overview.py``) on ``--dsn``. Every action but ``server`` takes ``--dsn`` (or
``$GLOVE_REHAB_CLINIC_DSN``), a libpq connection string; TCP connections always verify the server
(``sslmode=verify-full``) against ``--ca``. Secrets are written to files readable by the user only, never
printed.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from glove.cli.options import bounded_int

PROG = "glove-rehab clinic"


def add_arguments(p: argparse.ArgumentParser) -> None:
    # With no ACTION the application opens the therapist's clinic view (app/cli.py: the window is the app's).
    p.add_argument("--dsn", dest="view_dsn", default=os.environ.get("GLOVE_REHAB_CLINIC_DSN"),
                   help="with no ACTION: the therapist's connection for the clinic view (default: "
                   "$GLOVE_REHAB_CLINIC_DSN)")
    p.add_argument("--ca", dest="view_ca", default=None, help="with no ACTION: the clinic CA certificate")
    sub = p.add_subparsers(dest="action", metavar="ACTION")

    def action(name: str, help_text: str) -> argparse.ArgumentParser:
        a = sub.add_parser(name, help=help_text, description=help_text)
        a.set_defaults(func=run)
        a.add_argument("--dsn", default=os.environ.get("GLOVE_REHAB_CLINIC_DSN"),
                       help="the clinic database, a libpq connection string (default: $GLOVE_REHAB_CLINIC_DSN)")
        a.add_argument("--ca", default=None, help="the clinic CA certificate (PEM) the server's certificate must "
                       "chain to (default: sslrootcert of --dsn)")
        return a

    srv = sub.add_parser("server", help="a PostgreSQL started for the clinic in a folder of its own (start, stop, "
                         "status)", description="a PostgreSQL started for the clinic in a folder of its own")
    srv.set_defaults(func=run)
    srv.add_argument("op", choices=("start", "stop", "status"))
    srv.add_argument("--dir", required=True, help="the server's folder (made on the first start)")
    srv.add_argument("--listen", default="127.0.0.1",
                     help="addresses to listen on (default 127.0.0.1; '*' for every interface)")
    srv.add_argument("--name", action="append", default=None, help="a host name or address the homes connect "
                     "to, for its certificate (repeat; default localhost and 127.0.0.1; first start only)")
    action("init", "create or update the clinic schema, its roles and row-level security policies")
    a = action("add-patient", "add a patient under the clinic's code")
    a.add_argument("--code", required=True, help="the clinic's code for the patient")
    a.add_argument("--name", required=True, help="the patient's name as the therapists see it")
    a.add_argument("--notes", default="")
    a = action("add-therapist", "create a therapist's login role")
    a.add_argument("--login", required=True, help="the login (lower-case letters, digits, _)")
    a.add_argument("--name", required=True, help="the therapist's name")
    a.add_argument("--password-file", required=True, help="where to write the new password (mode 0600)")
    a = action("assign", "let a therapist read a patient's data (or stop, with --remove)")
    a.add_argument("--therapist", required=True, help="the therapist's login")
    a.add_argument("--patient", required=True, help="the patient's code")
    a.add_argument("--remove", action="store_true")
    a = action("enrol", "a login for one home installation of one patient, and the credential file it keeps")
    a.add_argument("--patient", required=True, help="the patient's code")
    a.add_argument("--out", required=True, help="the credential file to give the home (mode 0600)")
    a.add_argument("--host", default=None, help="the server's name as the home reaches it (default: --dsn's)")
    a.add_argument("--port", type=bounded_int(1, 65535), default=None, help="its port (default: --dsn's)")
    a = action("revoke", "revoke a home's login (its open connections are ended; the server keeps its copy)")
    a.add_argument("--home", required=True, help="the home's login (see `clinic homes`)")
    a = action("homes", "list the enrolled homes")
    a.add_argument("--patient", default=None, help="one patient's code")
    a.add_argument("--json", action="store_true")
    a = action("set-program", "set or edit a patient's home program at the clinic (reaches the home at its next sync)")
    a.add_argument("--patient", required=True, help="the patient's code")
    a.add_argument("--program", required=True, help="a JSON file with one program as `program show --json` "
                   "prints it (the same uuid edits that program; withdrawn_utc withdraws it)")
    a = action("overview", "every patient assigned to the therapist of --dsn: last session, adherence, trends")
    a.add_argument("--json", action="store_true")


def run(args: argparse.Namespace) -> int:
    from assessment.clinic.errors import ClinicError

    if args.action is None:  # the application's command opens the window before this (app/cli.py)
        print(f"{PROG}: give an ACTION (see {PROG} --help)", file=sys.stderr)
        return 2
    if args.action == "server":
        try:
            return _server(args)
        except (ClinicError, OSError, RuntimeError) as exc:
            print(f"{PROG} server: {exc}", file=sys.stderr)
            return 1
    if not args.dsn:
        print(f"{PROG} {args.action}: give the clinic database with --dsn or $GLOVE_REHAB_CLINIC_DSN", file=sys.stderr)
        return 2
    try:
        return _run(args)
    except ClinicError as exc:
        print(f"{PROG} {args.action}: {exc}", file=sys.stderr)
        return 1


def _server(args: argparse.Namespace) -> int:
    """``clinic server start|stop|status``: the first start makes the cluster, its CA and a database
    ``clinic`` with the clinic schema; the administrator's connection string is written to ``DIR/admin.dsn``
    (0600)."""
    import psycopg

    from assessment.clinic import admin
    from assessment.clinic.errors import ClinicError
    from assessment.clinic.local_server import LocalServer, ServerNotInstalled

    root = Path(args.dir).resolve()
    new = not (root / "server.json").exists()
    if args.op != "start" and new:
        print(f"no clinic server in {root}")
        return 0 if args.op == "status" else 1
    if new:
        try:
            hosts = tuple(args.name or ("localhost", "127.0.0.1"))
            server = LocalServer.create(root, listen=args.listen, hosts=hosts)
        except ServerNotInstalled as exc:
            raise ClinicError(str(exc)) from None
    else:
        server = LocalServer.load(root)
    if args.op == "status":
        print(f"clinic server in {root}: {'running' if server.running else 'stopped'} on port {server.port}")
        return 0
    if args.op == "stop":
        server.stop()
        print(f"clinic server in {root} stopped")
        return 0
    if not server.running:
        server.start()
    dsn = server.dsn(dbname="clinic")
    if new:
        with psycopg.connect(server.dsn(), autocommit=True) as c:
            c.execute("CREATE DATABASE clinic")
        with psycopg.connect(dsn, autocommit=True) as c:
            admin.init_clinic(c)
    from glove.files.private_files import write_private

    write_private(root / "admin.dsn", lambda f: f.write((dsn + "\n").encode()))
    print(f"clinic server running in {root} on port {server.port}; CA certificate {server.ca_file}; "
          f"the administrator's --dsn is in {root / 'admin.dsn'}")
    return 0


def _run(args: argparse.Namespace) -> int:
    import psycopg
    from psycopg.conninfo import conninfo_to_dict

    from assessment.clinic import admin, credentials
    from assessment.clinic.connect import connect_admin, verified_dsn
    from assessment.clinic.errors import ClinicError
    from glove.files.private_files import write_private

    with connect_admin(args.dsn, args.ca) as conn:
        try:
            if args.action == "init":
                before = admin.init_clinic(conn)
                upgraded = (f" (upgraded from version {before})" if before is not None and before < admin.SCHEMA_VERSION
                            else "")
                print(f"clinic schema version {admin.SCHEMA_VERSION} ready in database {conn.info.dbname}{upgraded}")
            elif args.action == "add-patient":
                pid = admin.add_patient(conn, args.code, args.name, args.notes)
                print(f"patient {args.code} added ({pid})")
            elif args.action == "add-therapist":
                password = admin.add_therapist(conn, args.login, args.name)
                write_private(args.password_file, lambda f: f.write((password + "\n").encode()))
                print(f"therapist {args.login} added; password written to {args.password_file}")
            elif args.action == "assign":
                (admin.unassign if args.remove else admin.assign)(conn, args.therapist, args.patient)
                print(f"{args.therapist} {'no longer reads' if args.remove else 'reads'} patient {args.patient}")
            elif args.action == "enrol":
                params = conninfo_to_dict(verified_dsn(args.dsn, args.ca))
                ca_file = args.ca or params.get("sslrootcert")
                host = args.host or params.get("host") or "localhost"
                if str(host).startswith("/"):
                    raise ClinicError("--dsn names a Unix socket: give --host (and --port) as the homes reach the "
                                      "server over the network")
                if not ca_file:
                    raise ClinicError("give the clinic CA certificate with --ca: the home verifies the server with it")
                address = admin.ServerAddress(host=str(host), port=int(args.port or params.get("port") or 5432),
                                              dbname=conn.info.dbname, ca_pem=Path(ca_file).read_text())
                cred = admin.enrol_home(conn, args.patient, address)
                credentials.save(cred, args.out)
                print(f"home {cred.user} enrolled for patient {args.patient}; credential written to {args.out} "
                      "(give it to the home: `glove-rehab sync --setup FILE --patient NAME`)")
            elif args.action == "revoke":
                admin.revoke_home(conn, args.home)
                print(f"home {args.home} revoked: it can no longer log in")
            elif args.action == "homes":
                rows = admin.homes(conn, args.patient)
                if args.json:
                    print(json.dumps({"homes": rows}))
                else:
                    for r in rows:
                        state = f"revoked {r['revoked_utc'][:16]}" if r["revoked_utc"] else "active"
                        print(f"{r['login']:<20} {r['patient_code']:<12} enrolled {r['enrolled_utc'][:16]}  {state}")
            elif args.action == "set-program":
                from assessment.clinic.programs_sync import send_program
                from assessment.programs import Program

                try:
                    doc = json.loads(Path(args.program).read_text(encoding="utf-8"))
                    if "uuid" not in doc:
                        import uuid

                        doc["uuid"] = str(uuid.uuid4())
                    program = Program.from_dict(doc)
                except (OSError, ValueError) as exc:
                    raise ClinicError(f"{args.program} is not a program: {exc}") from None
                stored = send_program(conn, args.patient, program)
                print(f"program {stored.uuid} set for patient {args.patient}; the home applies it at its next sync")
            elif args.action == "overview":
                from assessment.clinic.overview import format_overview, overview

                rows = overview(conn)
                print(json.dumps({"patients": rows}) if args.json else format_overview(rows))
        except psycopg.errors.InsufficientPrivilege as exc:
            raise ClinicError(f"the server refused: {exc.diag.message_primary} (this login may not do that)") from None
    return 0
