"""What can go wrong between a home and the clinic server, in words a person can act on."""

from __future__ import annotations


class ClinicError(Exception):
    """A clinic operation failed; ``str()`` is a plain message."""


class ServerUnreachable(ClinicError):
    """The server did not answer (offline, stopped, wrong address): the sync simply tries again later."""


class CredentialRefused(ClinicError):
    """The server refused this home's credential (revoked, or not the one the clinic issued)."""


class CertificateRefused(ClinicError):
    """The server's certificate is not signed by the clinic's CA or does not name the host."""


KEEP = "the sessions stay on this computer"


def explain_connect_error(exc: Exception, host: str, port: int, user: str, *, home: bool = True) -> ClinicError:
    """The :class:`ClinicError` for a failed ``psycopg.connect`` (``exc``: its ``OperationalError``); ``home``:
    a home's connection (the message says what becomes of its sessions), else an administrator's."""
    text = str(exc)
    low = text.lower()
    if not home:
        if "certificate" in low or "ssl" in low and ("verify" in low or "match" in low):
            return CertificateRefused(f"the server at {host}:{port} did not prove it is the clinic's (its TLS "
                                      f"certificate is not signed by the CA given or does not name {host})")
        if "password authentication failed" in low or "not permitted to log in" in low:
            return CredentialRefused(f"the server refused the login {user} ({_first_line(text)})")
        return ServerUnreachable(f"cannot connect to the clinic server at {host}:{port} ({_first_line(text)})")
    if "not permitted to log in" in low:
        return CredentialRefused(f"the clinic has revoked this computer's access ({user}); {KEEP}. Ask the clinic "
                                 "to enrol it again if it should still upload")
    if "password authentication failed" in low or ("role" in low and "does not exist" in low):
        return CredentialRefused(f"the clinic server refused this computer's credential ({user}): it was revoked "
                                 f"or is not the one the clinic issued; {KEEP}. Ask the clinic to enrol it again")
    if "certificate" in low or "ssl" in low and ("verify" in low or "match" in low):
        return CertificateRefused(f"the server at {host}:{port} did not prove it is the clinic's (its TLS "
                                  f"certificate is not signed by the clinic's CA or does not name {host}); nothing "
                                  f"was sent and {KEEP}")
    return ServerUnreachable(f"the clinic server at {host}:{port} cannot be reached now ({_first_line(text)}); "
                             f"{KEEP} and are uploaded later")


def _first_line(text: str) -> str:
    lines = [ln.strip() for ln in text.strip().splitlines() if ln.strip()]
    return lines[-1] if lines else "no answer"
