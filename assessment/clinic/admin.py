"""Administering the clinic server: its schema and roles, patients, therapists, and enrolling homes.

Run by the clinic's administrator (a role that owns the clinic database and has ``CREATEROLE``; the
superuser of a server started for the clinic, :mod:`.local_server`), on a psycopg connection in autocommit
mode. Names, codes and notes travel as query parameters only; role names, which SQL cannot take as
parameters, are made by this module (``home_<hex>``) or checked against :data:`ROLE_NAME` and quoted as
identifiers. Passwords never reach the server in clear: the server gets the SCRAM-SHA-256 verifier
(:func:`scram_verifier`), so no statement log can show one.
"""

from __future__ import annotations

import base64
import hashlib
import hmac
import re
import secrets
import uuid
from dataclasses import dataclass

import psycopg
from psycopg import sql

from assessment.clinic import session_days
from assessment.clinic.credentials import HomeCredential
from assessment.clinic.errors import ClinicError
from assessment.clinic.server_schema import DDL, HOME_GROUP, SCHEMA_VERSION, THERAPIST_GROUP, role_statements

ROLE_NAME = re.compile(r"^[a-z][a-z0-9_]{2,40}$")
SCRAM_ITERATIONS = 4096  # PostgreSQL's default (scram_iterations)


def scram_verifier(password: str, *, iterations: int = SCRAM_ITERATIONS, salt: bytes | None = None) -> str:
    """The SCRAM-SHA-256 verifier PostgreSQL stores for ``password`` (RFC 5802/7677; ASCII passwords)."""
    salt = secrets.token_bytes(16) if salt is None else salt
    salted = hashlib.pbkdf2_hmac("sha256", password.encode("utf-8"), salt, iterations)
    client_key = hmac.new(salted, b"Client Key", hashlib.sha256).digest()
    stored_key = hashlib.sha256(client_key).digest()
    server_key = hmac.new(salted, b"Server Key", hashlib.sha256).digest()
    b64 = base64.b64encode
    return (f"SCRAM-SHA-256${iterations}:{b64(salt).decode()}$"
            f"{b64(stored_key).decode()}:{b64(server_key).decode()}")


def _new_password() -> str:
    return secrets.token_urlsafe(24)


def _role_exists(conn: psycopg.Connection, role: str) -> bool:
    return conn.execute("SELECT 1 FROM pg_roles WHERE rolname = %s", (role,)).fetchone() is not None


def schema_version(conn: psycopg.Connection) -> int | None:
    """The clinic schema's version in this database (None before ``clinic init``)."""
    if conn.execute("SELECT to_regclass('clinic.meta')").fetchone()[0] is None:
        return None
    row = conn.execute("SELECT value FROM clinic.meta WHERE key = 'schema_version'").fetchone()
    return None if row is None else int(row[0])


def init_clinic(conn: psycopg.Connection) -> int | None:
    """Create (or bring up to date) the clinic schema, its group roles, grants and policies; returns the schema
    version the database had before (None for a new clinic).

    Upgrading a database of schema version 1 (before ``clinic.session_days``) creates the daily aggregates and
    their triggers and fills them from the sessions already there, in the same transaction, with uploads held
    back by a lock until it commits (so no session is counted twice or missed). Data is never changed.

    A database of a newer schema than this program's is refused with :class:`ClinicError` and left as it is:
    this program would write its older version number over the newer one and drop what it does not know of
    the newer policies.
    """
    with conn.transaction():
        before = schema_version(conn)
        if before is not None and before > SCHEMA_VERSION:
            raise ClinicError(f"this clinic database has schema version {before}, newer than this program's "
                              f"{SCHEMA_VERSION}: update Glove Rehab on this computer before running `clinic init`")
        if before is not None and before < 2:
            # Sessions arriving during the upgrade wait: the triggers that count them are not there yet.
            conn.execute("LOCK TABLE clinic.sessions IN SHARE ROW EXCLUSIVE MODE")
        for group in (HOME_GROUP, THERAPIST_GROUP):
            if not _role_exists(conn, group):
                conn.execute(sql.SQL("CREATE ROLE {} NOLOGIN").format(sql.Identifier(group)))
        for statement in DDL:
            conn.execute(statement)
        for statement in role_statements():
            conn.execute(statement)
        # Only the clinic's roles may connect to its database.
        db = sql.Identifier(conn.info.dbname)
        conn.execute(sql.SQL("REVOKE ALL ON DATABASE {} FROM PUBLIC").format(db))
        conn.execute(sql.SQL("GRANT CONNECT ON DATABASE {} TO {}, {}").format(
            db, sql.Identifier(HOME_GROUP), sql.Identifier(THERAPIST_GROUP)))
        if before is not None and before < 2:
            for statement in session_days.REBUILD:
                conn.execute(statement)
        conn.execute("INSERT INTO clinic.meta (key, value) VALUES ('schema_version', %s) "
                     "ON CONFLICT (key) DO UPDATE SET value = EXCLUDED.value", (str(SCHEMA_VERSION),))
    return before


def add_patient(conn: psycopg.Connection, code: str, display_name: str, notes: str = "") -> str:
    """Add a patient under the clinic's ``code``; returns the patient's UUID (as text)."""
    code = code.strip()
    if not code:
        raise ClinicError("a patient needs a code")
    pid = str(uuid.uuid4())
    try:
        conn.execute("INSERT INTO clinic.patients (id, code, display_name, notes) VALUES (%s, %s, %s, %s)",
                     (pid, code, display_name, notes))
    except psycopg.errors.UniqueViolation:
        raise ClinicError(f"a patient with code {code!r} exists already") from None
    return pid


def patient_id(conn: psycopg.Connection, code: str) -> str:
    """The UUID (text) of the patient the clinic calls ``code``; :class:`ClinicError` when there is none."""
    row = conn.execute("SELECT id FROM clinic.patients WHERE code = %s", (code,)).fetchone()
    if row is None:
        raise ClinicError(f"no patient with code {code!r} on this server")
    return str(row[0])


def add_therapist(conn: psycopg.Connection, login: str, display_name: str, password: str | None = None) -> str:
    """Create the therapist's login role ``login`` (member of ``clinic_therapist``); returns its password."""
    if not ROLE_NAME.match(login):
        raise ClinicError(f"a therapist login must be 3-41 lower-case letters, digits or _, starting with a letter; "
                          f"got {login!r}")
    password = password or _new_password()
    with conn.transaction():
        if _role_exists(conn, login):
            raise ClinicError(f"the login {login!r} exists already on this server")
        conn.execute(sql.SQL("CREATE ROLE {} LOGIN PASSWORD {} IN ROLE {}").format(
            sql.Identifier(login), sql.Literal(scram_verifier(password)), sql.Identifier(THERAPIST_GROUP)))
        conn.execute("INSERT INTO clinic.therapists (role_name, display_name) VALUES (%s, %s)", (login, display_name))
    return password


def assign(conn: psycopg.Connection, therapist: str, code: str) -> None:
    """Let ``therapist`` read patient ``code`` (repeating it changes nothing)."""
    pid = patient_id(conn, code)
    if conn.execute("SELECT 1 FROM clinic.therapists WHERE role_name = %s", (therapist,)).fetchone() is None:
        raise ClinicError(f"no therapist with login {therapist!r}")
    conn.execute("INSERT INTO clinic.assignments (therapist_role, patient_id) VALUES (%s, %s) ON CONFLICT DO NOTHING",
                 (therapist, pid))


def unassign(conn: psycopg.Connection, therapist: str, code: str) -> None:
    """Stop ``therapist`` reading patient ``code`` (the next query already sees it)."""
    conn.execute("DELETE FROM clinic.assignments WHERE therapist_role = %s AND patient_id = %s",
                 (therapist, patient_id(conn, code)))


@dataclass(frozen=True)
class ServerAddress:
    """The server as the homes reach it, and the CA certificate (PEM) that signs its certificate."""

    host: str
    port: int
    dbname: str
    ca_pem: str


def enrol_home(conn: psycopg.Connection, code: str, address: ServerAddress) -> HomeCredential:
    """A new login role for one home installation of patient ``code``, and the credential the home keeps."""
    pid = patient_id(conn, code)
    role = f"home_{secrets.token_hex(6)}"
    password = _new_password()
    with conn.transaction():
        conn.execute(sql.SQL("CREATE ROLE {} LOGIN PASSWORD {} IN ROLE {} CONNECTION LIMIT 4").format(
            sql.Identifier(role), sql.Literal(scram_verifier(password)), sql.Identifier(HOME_GROUP)))
        conn.execute("INSERT INTO clinic.homes (role_name, patient_id) VALUES (%s, %s)", (role, pid))
    return HomeCredential(host=address.host, port=address.port, dbname=address.dbname, user=role, password=password,
                          ca_pem=address.ca_pem, patient_id=pid, patient_code=code)


def revoke_home(conn: psycopg.Connection, role: str) -> None:
    """Revoke a home's login: it can no longer log in, and its open connections are ended.

    Its rows on the server stay (they are the clinic's copy); the home keeps its own data.
    """
    with conn.transaction():
        row = conn.execute("UPDATE clinic.homes SET revoked_utc = coalesce(revoked_utc, now()) WHERE role_name = %s "
                           "RETURNING role_name", (role,)).fetchone()
        if row is None:
            raise ClinicError(f"no enrolled home with login {role!r}")
        conn.execute(sql.SQL("ALTER ROLE {} NOLOGIN").format(sql.Identifier(role)))
    conn.execute("SELECT pg_terminate_backend(pid) FROM pg_stat_activity WHERE usename = %s", (role,))


def homes(conn: psycopg.Connection, code: str | None = None) -> list[dict]:
    """The enrolled homes (of one patient, or all): ``login``, ``patient_code``, ``enrolled_utc``, ``revoked_utc``."""
    rows = conn.execute(
        "SELECT h.role_name, p.code, h.enrolled_utc, h.revoked_utc FROM clinic.homes h "
        "JOIN clinic.patients p ON p.id = h.patient_id WHERE %s::text IS NULL OR p.code = %s "
        "ORDER BY h.enrolled_utc", (code, code)).fetchall()
    return [{"login": r[0], "patient_code": r[1], "enrolled_utc": r[2].isoformat(),
             "revoked_utc": None if r[3] is None else r[3].isoformat()} for r in rows]
