"""A home's clinic credential: where the server is, the login it was given, the CA that signs the server.

The clinic writes it at enrolment (``glove-rehab clinic enrol --out FILE``) and the home keeps it beside its
session database (``<database>.clinic.json`` and ``<database>.clinic-ca.crt``), both readable by the user
only (0600, written atomically through :func:`glove.files.private_files.write_private`). The OS keyring is not
used: the program has no keyring dependency, and a file with the database's own protection keeps the
credential exactly as private as the health data it unlocks.

Connections always use ``sslmode=verify-full``: the server's certificate must chain to the clinic's CA and
name the host connected to; a server that cannot prove it is the clinic's is refused before the password
is sent.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path

from glove.files.private_files import write_private

FORMAT = "glove-rehab clinic credential 1"


@dataclass(frozen=True)
class HomeCredential:
    """One home's login to the clinic server, for one patient.

    Attributes
    ----------
    host, port, dbname : str, int, str
        The server as the home reaches it.
    user, password : str
        The home's login role (``home_<hex>``) and its password.
    ca_pem : str
        The clinic CA's certificate (PEM): the server's certificate must be signed by it.
    patient_id : str
        The patient's UUID on the server (the policies admit only this patient's rows).
    patient_code : str
        The clinic's code for the patient (shown, never used for access).
    local_patient : str
        The patient's name in the home's database ('' until the home links it: ``sync --setup``).
    """

    host: str
    port: int
    dbname: str
    user: str
    password: str
    ca_pem: str
    patient_id: str
    patient_code: str
    local_patient: str = ""

    def with_local_patient(self, name: str) -> "HomeCredential":
        return HomeCredential(**{**asdict(self), "local_patient": name})

    def to_json(self) -> str:
        return json.dumps({"format": FORMAT, **asdict(self)}, indent=1)

    @classmethod
    def from_json(cls, text: str) -> "HomeCredential":
        data = json.loads(text)
        if data.pop("format", None) != FORMAT:
            raise ValueError("not a Glove Rehab clinic credential")
        return cls(**data)


def credential_path(db_path: str | os.PathLike) -> Path:
    """Where the home whose session database is ``db_path`` keeps its credential."""
    p = Path(db_path)
    return p.with_name(p.name + ".clinic.json")


def ca_path(credential_file: str | os.PathLike) -> Path:
    """The CA certificate file written beside ``credential_file`` (libpq reads the CA from a file)."""
    p = Path(credential_file)
    return p.with_name(p.name.removesuffix(".json") + "-ca.crt")


def save(credential: HomeCredential, path: str | os.PathLike) -> Path:
    """Write ``credential`` (0600, atomically) and its CA file beside it; returns the path."""
    path = Path(path)
    write_private(ca_path(path), lambda f: f.write(credential.ca_pem.encode()))
    return write_private(path, lambda f: f.write(credential.to_json().encode()))


def load(path: str | os.PathLike) -> HomeCredential:
    """The credential at ``path``; ``FileNotFoundError`` when there is none, ``ValueError`` when unreadable.

    Its CA file is written again if it went missing.
    """
    path = Path(path)
    credential = HomeCredential.from_json(path.read_text(encoding="utf-8"))
    if not ca_path(path).exists():
        write_private(ca_path(path), lambda f: f.write(credential.ca_pem.encode()))
    return credential


def remove(path: str | os.PathLike) -> None:
    """Forget the credential at ``path`` (and its CA file)."""
    for p in (Path(path), ca_path(path)):
        p.unlink(missing_ok=True)


def conninfo(credential: HomeCredential, credential_file: str | os.PathLike, *, connect_timeout_s: int = 5) -> dict:
    """The psycopg connection keywords for ``credential`` (TLS with full verification against its CA)."""
    return {"host": credential.host, "port": credential.port, "dbname": credential.dbname,
            "user": credential.user, "password": credential.password, "sslmode": "verify-full",
            "sslrootcert": str(ca_path(credential_file)), "connect_timeout": connect_timeout_s,
            "application_name": "glove-rehab sync",
            # A network that vanishes mid-upload must end the pass within seconds, not TCP's minutes: the
            # sync then notes it and tries again later.
            "keepalives": 1, "keepalives_idle": 5, "keepalives_interval": 2, "keepalives_count": 3,
            "tcp_user_timeout": 15000}
