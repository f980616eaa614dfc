"""Least privilege, enforced by the server: each test connects directly as a home or a therapist role and is
refused what that role must not read or write (row-level security and grants, not the client)."""

from __future__ import annotations

import uuid

import psycopg
import pytest

from assessment.clinic import admin
from assessment.clinic.credentials import HomeCredential, conninfo, save
from assessment.clinic.errors import CertificateRefused, CredentialRefused, explain_connect_error
from assessment.clinic.local_server import make_ca_and_server_cert

INSERT_SESSION = (
    "INSERT INTO clinic.sessions (uuid, patient_id, protocol, layout, rate_hz, glove_json, joint_names, "
    "started_utc, status, summary, n_repetitions, n_metrics, n_events, n_angle_samples) "
    "VALUES (%s, %s, 'fist_clench', 'full', 100, '{}', '{}', now(), 'complete', '{}', 0, 0, 0, 0)")


def _home(clinic, code: str) -> tuple[HomeCredential, psycopg.Connection]:
    cred = admin.enrol_home(clinic.admin, code, clinic.address)
    return cred, clinic.connect(cred.user, cred.password)


@pytest.fixture
def two_patients(clinic):
    a = admin.add_patient(clinic.admin, "P-A", "Ann Example")
    b = admin.add_patient(clinic.admin, "P-B", "Bob Example")
    return a, b


def test_a_home_inserts_and_reads_only_its_own_patients_rows(clinic, two_patients):
    a, b = two_patients
    cred_a, home_a = _home(clinic, "P-A")
    cred_b, home_b = _home(clinic, "P-B")
    sa, sb = str(uuid.uuid4()), str(uuid.uuid4())
    home_a.execute(INSERT_SESSION, (sa, a))
    home_b.execute(INSERT_SESSION, (sb, b))
    assert [str(r[0]) for r in home_a.execute("SELECT uuid FROM clinic.sessions")] == [sa]
    assert [str(r[0]) for r in home_b.execute("SELECT uuid FROM clinic.sessions")] == [sb]
    # Another patient's rows: refused by the policy, whatever the client sends.
    with pytest.raises(psycopg.errors.InsufficientPrivilege, match="row-level security"):
        home_a.execute(INSERT_SESSION, (str(uuid.uuid4()), b))
    with pytest.raises(psycopg.errors.InsufficientPrivilege, match="row-level security"):
        home_a.execute("INSERT INTO clinic.repetitions (session_uuid, patient_id, idx, gesture, cue_s, success) "
                       "VALUES (%s, %s, 0, 'fist', 0, true)", (sb, b))
    # A child row of its own patient cannot hang under another patient's session (composite foreign key).
    with pytest.raises(psycopg.errors.ForeignKeyViolation):
        home_a.execute("INSERT INTO clinic.repetitions (session_uuid, patient_id, idx, gesture, cue_s, success) "
                       "VALUES (%s, %s, 0, 'fist', 0, true)", (sb, a))
    # The patient list: its own patient only.
    assert [str(r[0]) for r in home_a.execute("SELECT id FROM clinic.patients")] == [a]
    # Nothing can be changed or removed, not even its own rows.
    for statement in ("UPDATE clinic.sessions SET status = 'failed'", "DELETE FROM clinic.sessions",
                      "UPDATE clinic.patients SET display_name = 'x'", "SELECT * FROM clinic.homes",
                      "SELECT * FROM clinic.assignments", "SELECT * FROM clinic.therapists",
                      "INSERT INTO clinic.patients (id, code, display_name) VALUES (gen_random_uuid(), 'X', 'x')",
                      "CREATE TABLE clinic.mine (x int)"):
        with pytest.raises(psycopg.errors.InsufficientPrivilege):
            home_a.execute(statement)
    # Roles are what they are: a home cannot become the therapist group or another home.
    with pytest.raises(psycopg.errors.InsufficientPrivilege):
        home_a.execute("SET ROLE clinic_therapist")
    with pytest.raises(psycopg.errors.InsufficientPrivilege):
        home_a.execute(f'SET ROLE "{cred_b.user}"')
    assert home_a.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0] == 1
    home_a.close()
    home_b.close()


def test_a_therapist_reads_only_the_patients_assigned_and_writes_nothing(clinic, two_patients):
    a, b = two_patients
    _, home_a = _home(clinic, "P-A")
    _, home_b = _home(clinic, "P-B")
    sa, sb = str(uuid.uuid4()), str(uuid.uuid4())
    home_a.execute(INSERT_SESSION, (sa, a))
    home_b.execute(INSERT_SESSION, (sb, b))
    pw = admin.add_therapist(clinic.admin, "t_jones", "Dr Jones")
    admin.assign(clinic.admin, "t_jones", "P-A")
    with clinic.connect("t_jones", pw) as t:
        assert [str(r[0]) for r in t.execute("SELECT uuid FROM clinic.sessions")] == [sa]
        assert [r[0] for r in t.execute("SELECT code FROM clinic.patients")] == ["P-A"]
        for statement in ("SELECT * FROM clinic.homes", "SELECT * FROM clinic.assignments",
                          "UPDATE clinic.sessions SET status = 'failed'", "DELETE FROM clinic.sessions"):
            with pytest.raises(psycopg.errors.InsufficientPrivilege):
                t.execute(statement)
        with pytest.raises(psycopg.errors.InsufficientPrivilege):
            t.execute(INSERT_SESSION, (str(uuid.uuid4()), a))
        admin.assign(clinic.admin, "t_jones", "P-B")
        assert {str(r[0]) for r in t.execute("SELECT uuid FROM clinic.sessions")} == {sa, sb}
        admin.unassign(clinic.admin, "t_jones", "P-A")
        assert [str(r[0]) for r in t.execute("SELECT uuid FROM clinic.sessions")] == [sb]


def test_names_and_notes_travel_as_parameters(clinic):
    nasty = "Robert'); DROP TABLE clinic.sessions; --"
    pid = admin.add_patient(clinic.admin, "P-'x", nasty, notes="50% better; \\ 'quoted'")
    row = clinic.admin.execute("SELECT display_name, notes, code FROM clinic.patients WHERE id = %s", (pid,)).fetchone()
    assert row == (nasty, "50% better; \\ 'quoted'", "P-'x")
    assert clinic.admin.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0] == 0
    with pytest.raises(admin.ClinicError, match="lower-case"):
        admin.add_therapist(clinic.admin, 'x"; DROP ROLE postgres; --', "x")


def test_the_server_never_receives_a_password_in_clear(clinic):
    pw = admin.add_therapist(clinic.admin, "t_smith", "Dr Smith")
    stored = clinic.admin.execute("SELECT rolpassword FROM pg_authid WHERE rolname = 't_smith'").fetchone()[0]
    assert stored.startswith("SCRAM-SHA-256$4096:") and pw not in stored
    clinic.connect("t_smith", pw).close()  # the verifier made on the client authenticates
    with pytest.raises(psycopg.OperationalError, match="password authentication failed"):
        clinic.connect("t_smith", pw + "x")


def test_a_server_certificate_from_another_ca_is_refused(clinic, tmp_path):
    admin.add_patient(clinic.admin, "P-A", "Ann Example")
    cred = admin.enrol_home(clinic.admin, "P-A", clinic.address)
    other_ca, _, _ = make_ca_and_server_cert(tmp_path / "other", name="Not the clinic")
    forged = HomeCredential(**{**cred.__dict__, "ca_pem": other_ca.read_text()})
    path = save(forged, tmp_path / "home.clinic.json")
    with pytest.raises(psycopg.OperationalError) as info:
        psycopg.connect(**conninfo(forged, path))
    err = explain_connect_error(info.value, forged.host, forged.port, forged.user)
    assert isinstance(err, CertificateRefused) and "not signed by the clinic's CA" in str(err)
    # The genuine CA connects; and no connection without TLS is accepted at all.
    genuine = save(cred, tmp_path / "genuine.clinic.json")
    psycopg.connect(**conninfo(cred, genuine)).close()
    with pytest.raises(psycopg.OperationalError, match="no encryption"):
        psycopg.connect(**{**conninfo(cred, genuine), "sslmode": "disable"})


def test_a_revoked_home_is_refused_with_a_plain_message_even_on_an_open_connection(clinic, tmp_path):
    a = admin.add_patient(clinic.admin, "P-A", "Ann Example")
    cred, home = _home(clinic, "P-A")
    home.execute(INSERT_SESSION, (str(uuid.uuid4()), a))
    admin.revoke_home(clinic.admin, cred.user)
    assert admin.homes(clinic.admin, "P-A")[0]["revoked_utc"] is not None
    with pytest.raises(psycopg.OperationalError):  # its open connection was ended
        home.execute("SELECT 1")
    path = save(cred, tmp_path / "home.clinic.json")
    with pytest.raises(psycopg.OperationalError) as info:
        psycopg.connect(**conninfo(cred, path))
    err = explain_connect_error(info.value, cred.host, cred.port, cred.user)
    assert isinstance(err, CredentialRefused)
    assert "revoked this computer's access" in str(err) and "stay on this computer" in str(err)
    # The clinic keeps the copy it had.
    assert clinic.admin.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0] == 1
