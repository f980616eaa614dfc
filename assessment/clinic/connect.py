"""Opening connections to the clinic server, always verified: TLS with the server's certificate checked
against the clinic's CA and its host name (``sslmode=verify-full``), or the server's own Unix socket."""

from __future__ import annotations

import os

import psycopg
from psycopg.conninfo import conninfo_to_dict, make_conninfo

from assessment.clinic import credentials
from assessment.clinic.errors import ClinicError, explain_connect_error

DSN_ENV = "GLOVE_REHAB_CLINIC_DSN"


def verified_dsn(dsn: str, ca_file: str | os.PathLike | None = None) -> str:
    """``dsn`` with ``sslmode=verify-full`` (and ``sslrootcert=ca_file`` when given).

    A weaker ``sslmode`` is refused with :class:`ClinicError`; a Unix-socket host (a path) needs no TLS.
    """
    try:
        params = conninfo_to_dict(dsn)
    except psycopg.ProgrammingError as exc:
        raise ClinicError(f"not a PostgreSQL connection string: {exc}") from None
    host = str(params.get("host", ""))
    if host.startswith("/"):
        return make_conninfo(**params)
    mode = params.get("sslmode", "verify-full")
    if mode != "verify-full":
        raise ClinicError(f"sslmode={mode} does not verify the server: the clinic's connections use "
                          "sslmode=verify-full (give the clinic CA with --ca or sslrootcert=)")
    params["sslmode"] = "verify-full"
    if ca_file is not None:
        params["sslrootcert"] = str(ca_file)
    if not params.get("sslrootcert"):
        raise ClinicError("no CA certificate to verify the server with: give the clinic CA with --ca "
                          "(or sslrootcert= in the connection string)")
    params.setdefault("connect_timeout", 10)
    return make_conninfo(**params)


def connect_admin(dsn: str, ca_file: str | os.PathLike | None = None) -> psycopg.Connection:
    """An autocommit connection for administering the clinic (``clinic init``, ``enrol``, ...)."""
    conninfo = verified_dsn(dsn, ca_file)
    params = conninfo_to_dict(conninfo)
    try:
        return psycopg.connect(conninfo, autocommit=True)
    except psycopg.OperationalError as exc:
        raise explain_connect_error(exc, str(params.get("host", "")), int(params.get("port", 5432) or 5432),
                                    str(params.get("user", "")), home=False) from None


def connect_home(credential: credentials.HomeCredential, credential_file: str | os.PathLike,
                 *, connect_timeout_s: int = 5) -> psycopg.Connection:
    """A connection as the home's login role (not autocommit: each upload is one transaction)."""
    try:
        return psycopg.connect(**credentials.conninfo(credential, credential_file, connect_timeout_s=connect_timeout_s))
    except psycopg.OperationalError as exc:
        raise explain_connect_error(exc, credential.host, credential.port, credential.user) from None
