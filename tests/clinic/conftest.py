"""A real PostgreSQL server for the clinic tests, started by the suite itself (no mock stands in for it).

``pg_server`` (once per test session): :class:`assessment.clinic.local_server.LocalServer` runs ``initdb`` in
a fresh temporary folder and starts PostgreSQL on 127.0.0.1 at a free port, TLS on with a CA and a server
certificate made for it, TCP connections TLS-only; it is stopped and its folder removed at the end. As root
(CI, this machine) the server runs as the unprivileged ``postgres`` account through ``runuser``.
When PostgreSQL is not installed the tests FAIL with the command that installs it (``.ci/run`` does): a
clinic test that silently skipped would let a broken server side through.

``clinic``: a new clinic database per test (``CREATE DATABASE``, then ``init_clinic``), with an admin
connection and the address homes are given.
"""

from __future__ import annotations

import secrets
from dataclasses import dataclass, field
from pathlib import Path

import psycopg
import psycopg.sql
import pytest

from app.gui import prepare_qt
from assessment.clinic import admin
from assessment.clinic.credentials import HomeCredential
from assessment.clinic.local_server import LocalServer, ServerNotInstalled

# The clinic's patient window shows the 3D hand: OpenGL contexts shared, as in the application, set before
# pytest-qt makes the QApplication (also when these tests run alone).
prepare_qt()


@pytest.fixture(scope="session")
def pg_server():
    try:
        server = LocalServer.create()
    except ServerNotInstalled as exc:
        pytest.fail(f"the clinic tests need a PostgreSQL server: {exc}", pytrace=False)
    try:
        server.start()
        yield server
    finally:
        server.destroy()


@dataclass
class Clinic:
    server: LocalServer
    dbname: str
    admin: "psycopg.Connection"
    opened: list = field(default_factory=list)

    @property
    def address(self) -> admin.ServerAddress:
        return admin.ServerAddress(host="localhost", port=self.server.port, dbname=self.dbname,
                                   ca_pem=self.server.ca_file.read_text())

    def dsn(self, user: str = "postgres", password: str | None = None) -> str:
        return self.server.dsn(user=user, password=password, dbname=self.dbname)

    def connect(self, user: str, password: str, **kw) -> "psycopg.Connection":
        """A connection as ``user`` over TLS (closed at the end of the test)."""
        conn = psycopg.connect(self.dsn(user, password), autocommit=True, **kw)
        self.opened.append(conn)
        return conn


@pytest.fixture
def clinic(pg_server):
    dbname = f"clinic_{secrets.token_hex(4)}"
    with psycopg.connect(pg_server.dsn(), autocommit=True) as c:
        c.execute(f"CREATE DATABASE {dbname}")
    conn = psycopg.connect(pg_server.dsn(dbname=dbname), autocommit=True)
    admin.init_clinic(conn)
    made = Clinic(pg_server, dbname, conn)
    try:
        yield made
    finally:
        for c in made.opened:
            c.close()
        conn.close()
        # Login roles are the cluster's, not the database's: the test's go with its database, so that every
        # test starts from a clinic without therapists or homes (the group roles stay).
        with psycopg.connect(pg_server.dsn(dbname=dbname), autocommit=True) as c:
            roles = [r for (r,) in c.execute("SELECT role_name FROM clinic.therapists UNION "
                                             "SELECT role_name FROM clinic.homes")]
        with psycopg.connect(pg_server.dsn(), autocommit=True) as c:
            c.execute(f"DROP DATABASE {dbname} WITH (FORCE)")
            for role in roles:
                c.execute(psycopg.sql.SQL("DROP ROLE IF EXISTS {}").format(psycopg.sql.Identifier(role)))


@dataclass
class Home:
    """A home's session database with its credential set up (linked to its local patient)."""

    db_path: Path
    credential_file: Path
    credential: HomeCredential
    patient_id: int


@pytest.fixture
def make_enrolled_home(clinic, tmp_path):
    """``make_enrolled_home(n_sessions=3, code="P-A", **session_kw)``: a patient on the server, a home
    database with sessions (:mod:`tests.clinic.home_seed`), enrolled and linked."""
    from assessment.clinic import credentials
    from tests.clinic.home_seed import PATIENT, make_home

    def make(n_sessions: int = 3, code: str = "P-A", name: str = "home", **kw) -> Home:
        admin.add_patient(clinic.admin, code, PATIENT)
        db_path = tmp_path / name / "home.sqlite3"
        db_path.parent.mkdir()
        pid = make_home(db_path, n_sessions, **kw)
        cred = admin.enrol_home(clinic.admin, code, clinic.address).with_local_patient(PATIENT)
        path = credentials.save(cred, credentials.credential_path(db_path))
        return Home(db_path, path, cred, pid)

    return make
