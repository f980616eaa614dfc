"""A PostgreSQL server started for the clinic on this machine: its own data folder, TLS from its own CA.

For the test suite and ``glove-rehab bench clinic`` (and a small clinic that has no PostgreSQL of its own,
``docs/clinic.md``). The server:

- is made with ``initdb`` in a fresh folder and listens on the loopback address only (``127.0.0.1``, a port
  chosen free), with its Unix socket inside its own folder;
- accepts TCP connections with TLS only (``hostssl`` in ``pg_hba.conf``; plain ``host`` lines are rejected),
  with SCRAM-SHA-256 passwords; the certificate of a CA made for it signs its server certificate (names
  ``localhost`` and ``127.0.0.1``), so clients connect with ``sslmode=verify-full`` against ``ca.crt``;
- runs as an unprivileged user: PostgreSQL refuses to run as root, so when this process is root the folder
  is given to the ``postgres`` account (the Debian package makes it) and every server binary is run through
  ``runuser -u postgres``.

The keys are made with the ``openssl`` command (the PostgreSQL package depends on it, through ``ssl-cert``).
Nothing here is a stand-in for a server: it is PostgreSQL itself, found in ``/usr/lib/postgresql/*/bin``, on
``PATH``, or in ``$GLOVE_REHAB_PG_BIN``.
"""

from __future__ import annotations

import glob
import json
import os
import pwd
import secrets
import shutil
import socket
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

PG_BIN_ENV = "GLOVE_REHAB_PG_BIN"
SERVICE_USER = "postgres"  # the account the server runs as when this process is root
SUPERUSER = "postgres"
START_TIMEOUT_S = 30.0


class ServerNotInstalled(RuntimeError):
    """PostgreSQL's server programs are not on this machine (the message says how to install them)."""


def find_pg_bin() -> Path:
    """The folder holding ``initdb``, ``pg_ctl`` and ``postgres``: ``$GLOVE_REHAB_PG_BIN``, the newest
    ``/usr/lib/postgresql/N/bin``, or ``PATH``; :class:`ServerNotInstalled` with the fix otherwise."""
    candidates = []
    if os.environ.get(PG_BIN_ENV):
        candidates.append(Path(os.environ[PG_BIN_ENV]))
    versions = sorted(glob.glob("/usr/lib/postgresql/*/bin"), key=lambda p: int(Path(p).parent.name)
                      if Path(p).parent.name.isdigit() else 0, reverse=True)
    candidates += [Path(p) for p in versions]
    on_path = shutil.which("initdb")
    if on_path:
        candidates.append(Path(on_path).parent)
    for folder in candidates:
        if all((folder / exe).is_file() for exe in ("initdb", "pg_ctl", "postgres")):
            return folder
    raise ServerNotInstalled(
        "the PostgreSQL server is not installed on this machine (no initdb/pg_ctl/postgres in "
        f"${PG_BIN_ENV}, /usr/lib/postgresql/*/bin or PATH): install it with `apt-get install postgresql` "
        "(.ci/run does), or set $GLOVE_REHAB_PG_BIN to the folder of its programs")


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _openssl(*args: str, cwd: Path) -> None:
    if shutil.which("openssl") is None:
        raise ServerNotInstalled("the openssl command is missing: install it with `apt-get install openssl`")
    subprocess.run(["openssl", *args], cwd=cwd, check=True, capture_output=True)


def make_ca_and_server_cert(folder: Path, *, name: str = "Glove Rehab clinic",
                            hosts: tuple[str, ...] = ("localhost", "127.0.0.1")) -> tuple[Path, Path, Path]:
    """A new CA (``ca.crt``, ``ca.key``) and a server key and certificate it signs (``server.key``,
    ``server.crt``; naming ``hosts``, host names or IP addresses), in ``folder``; returns (ca.crt,
    server.crt, server.key). Keys are EC P-256, certificates valid 825 days."""
    import ipaddress

    def san(h: str) -> str:
        try:
            ipaddress.ip_address(h)
            return f"IP:{h}"
        except ValueError:
            return f"DNS:{h}"

    folder.mkdir(parents=True, exist_ok=True)
    _openssl("req", "-x509", "-new", "-nodes", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:P-256",
             "-keyout", "ca.key", "-out", "ca.crt", "-days", "825", "-subj", f"/CN={name} CA",
             "-addext", "basicConstraints=critical,CA:TRUE", "-addext", "keyUsage=critical,keyCertSign,cRLSign",
             cwd=folder)
    _openssl("req", "-new", "-nodes", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:P-256",
             "-keyout", "server.key", "-out", "server.csr", "-subj", f"/CN={hosts[0]}", cwd=folder)
    (folder / "server.ext").write_text(f"subjectAltName={','.join(san(h) for h in hosts)}\n"
                                       "extendedKeyUsage=serverAuth\nbasicConstraints=CA:FALSE\n")
    _openssl("x509", "-req", "-in", "server.csr", "-CA", "ca.crt", "-CAkey", "ca.key", "-CAcreateserial",
             "-out", "server.crt", "-days", "825", "-extfile", "server.ext", cwd=folder)
    for key in ("ca.key", "server.key"):
        os.chmod(folder / key, 0o600)
    return folder / "ca.crt", folder / "server.crt", folder / "server.key"


@dataclass
class LocalServer:
    """A running (or stopped) PostgreSQL server in ``root``; make one with :meth:`create`.

    Attributes
    ----------
    root : Path
        Its folder: ``data/`` (the cluster), ``tls/`` (CA and server keys), ``socket/``, ``server.log``.
    port : int
        The TCP port on 127.0.0.1.
    password : str
        The superuser's password (``postgres``), for TLS connections as the clinic's administrator.
    """

    root: Path
    port: int
    password: str
    bin_dir: Path
    run_as: str | None = None

    @property
    def data_dir(self) -> Path:
        return self.root / "data"

    @property
    def ca_file(self) -> Path:
        """The CA certificate clients verify the server against (``sslrootcert``)."""
        return self.root / "tls" / "ca.crt"

    @property
    def socket_dir(self) -> Path:
        return self.root / "socket"

    @property
    def log_file(self) -> Path:
        return self.root / "server.log"

    def dsn(self, user: str = SUPERUSER, password: str | None = None, dbname: str = "postgres",
            sslrootcert: Path | None = None) -> str:
        """A libpq connection string over TLS with certificate and host-name verification."""
        pw = self.password if password is None and user == SUPERUSER else password
        parts = {"host": "localhost", "port": str(self.port), "dbname": dbname, "user": user,
                 "sslmode": "verify-full", "sslrootcert": str(sslrootcert or self.ca_file), "connect_timeout": "5"}
        if pw is not None:
            parts["password"] = pw
        return " ".join(f"{k}={_quote(v)}" for k, v in parts.items())

    @classmethod
    def create(cls, root: str | os.PathLike | None = None, *, port: int | None = None, listen: str = "127.0.0.1",
               hosts: tuple[str, ...] = ("localhost", "127.0.0.1")) -> "LocalServer":
        """A new cluster (``initdb``) in ``root`` (a new temporary folder when None; as root, every folder above
        it must be open to the server account), with TLS and a superuser
        password; not started (call :meth:`start`). ``listen``: the addresses it listens on (``127.0.0.1``;
        ``*`` for every interface of a clinic's server), ``hosts``: the names its certificate carries (the
        names the homes connect to). Its settings are kept in ``server.json`` (0600) for :meth:`load`.
        Raises :class:`ServerNotInstalled`."""
        bin_dir = find_pg_bin()
        run_as = None
        if os.geteuid() == 0:
            try:
                pwd.getpwnam(SERVICE_USER)
            except KeyError:
                raise ServerNotInstalled(f"running as root, the server needs the unprivileged account "
                                         f"{SERVICE_USER!r} (PostgreSQL refuses to run as root); the Debian "
                                         "package postgresql makes it") from None
            run_as = SERVICE_USER
        # A world-traversable parent: the server's account must reach the folder (pytest's own tmp dirs
        # are 0700 root).
        root = Path(root) if root is not None else Path(tempfile.mkdtemp(prefix="glove-rehab-pg-"))
        if run_as:
            closed = [p for p in root.resolve().parents if p.exists() and not p.stat().st_mode & 0o001]
            if closed:
                raise RuntimeError(f"the server runs as the {run_as!r} account, which cannot reach {root}: "
                                   f"{closed[0]} is closed to other users (choose a folder under one it can enter)")
        root.mkdir(parents=True, exist_ok=True)
        os.chmod(root, 0o700)
        password = secrets.token_hex(16)
        server = cls(root=root, port=port or free_port(), password=password, bin_dir=bin_dir, run_as=run_as)
        tls = root / "tls"
        make_ca_and_server_cert(tls, hosts=tuple(hosts))
        (root / "pwfile").write_text(password + "\n")
        os.chmod(root / "pwfile", 0o600)
        server.socket_dir.mkdir(exist_ok=True)
        if run_as:
            _chown_tree(root, run_as)
        server._run("initdb", "-D", str(server.data_dir), "-U", SUPERUSER, "--pwfile", str(root / "pwfile"),
                    "--auth-local=peer" if run_as else "--auth-local=trust", "--auth-host=scram-sha-256",
                    "-E", "UTF8", "--locale=C", "--no-sync")
        (root / "pwfile").unlink()
        conf = [
            f"listen_addresses = '{listen}'",
            f"port = {server.port}",
            f"unix_socket_directories = '{server.socket_dir}'",
            "ssl = on",
            f"ssl_cert_file = '{tls / 'server.crt'}'",
            f"ssl_key_file = '{tls / 'server.key'}'",
            "ssl_min_protocol_version = 'TLSv1.2'",
            "password_encryption = 'scram-sha-256'",
            "max_connections = 100",
            # A throw-away server: losing it in a power cut costs nothing, and fsync would slow every test.
            "fsync = off",
            "full_page_writes = off",
            "log_connections = off",
        ]
        with open(server.data_dir / "postgresql.conf", "a") as f:
            f.write("\n# Glove Rehab local clinic server\n" + "\n".join(conf) + "\n")
        hba = [
            "# TYPE  DATABASE USER ADDRESS METHOD",
            "local   all      all          " + ("peer" if run_as else "trust"),
            "hostssl all      all  127.0.0.1/32 scram-sha-256" if listen == "127.0.0.1" else
            "hostssl all      all  all          scram-sha-256",
            "host    all      all  0.0.0.0/0    reject",
            "host    all      all  ::/0         reject",
        ]
        (server.data_dir / "pg_hba.conf").write_text("\n".join(hba) + "\n")
        state = {"port": server.port, "password": password, "bin_dir": str(bin_dir), "run_as": run_as}
        (root / "server.json").write_text(json.dumps(state))
        os.chmod(root / "server.json", 0o600)
        if run_as:
            _chown_tree(root, run_as)
            os.chown(root / "server.json", 0, 0)  # the superuser's password: readable by this user only
        return server

    @classmethod
    def load(cls, root: str | os.PathLike) -> "LocalServer":
        """The server made in ``root`` by :meth:`create` (started or not)."""
        root = Path(root)
        try:
            state = json.loads((root / "server.json").read_text())
        except FileNotFoundError:
            raise FileNotFoundError(f"no clinic server in {root} (make one with `glove-rehab clinic server "
                                    f"--dir {root} start`)") from None
        return cls(root=root, port=int(state["port"]), password=state["password"], bin_dir=Path(state["bin_dir"]),
                   run_as=state.get("run_as"))

    @property
    def running(self) -> bool:
        """Whether its postmaster runs (``pg_ctl status``)."""
        cmd = [str(self.bin_dir / "pg_ctl"), "status", "-D", str(self.data_dir)]
        if self.run_as:
            cmd = ["runuser", "-u", self.run_as, "--", *cmd]
        return subprocess.run(cmd, capture_output=True, cwd=self.root).returncode == 0

    def _run(self, exe: str, *args: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
        cmd = [str(self.bin_dir / exe), *args]
        if self.run_as:
            cmd = ["runuser", "-u", self.run_as, "--", *cmd]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=self.root)
        if proc.returncode != 0:
            log = self.log_file.read_text(errors="replace")[-2000:] if self.log_file.exists() else ""
            raise RuntimeError(f"{exe} failed ({proc.returncode}): {proc.stderr.strip() or proc.stdout.strip()}\n"
                               f"{log}")
        return proc

    def start(self) -> None:
        """Start the server and wait until it accepts connections (at most 30 s)."""
        self._run("pg_ctl", "start", "-D", str(self.data_dir), "-l", str(self.log_file), "-w",
                  "-t", str(int(START_TIMEOUT_S)), timeout=START_TIMEOUT_S + 5)

    def stop(self, mode: str = "fast") -> None:
        """Stop the server (``fast``: roll back open transactions and disconnect; ``immediate``: abort)."""
        if (self.data_dir / "postmaster.pid").exists():
            self._run("pg_ctl", "stop", "-D", str(self.data_dir), "-m", mode, "-w")

    def restart(self) -> None:
        self.stop()
        self.start()

    def destroy(self) -> None:
        """Stop the server and remove its folder."""
        try:
            self.stop("immediate")
        finally:
            shutil.rmtree(self.root, ignore_errors=True)

    def __enter__(self) -> "LocalServer":
        return self

    def __exit__(self, *exc) -> None:
        self.destroy()


def _chown_tree(root: Path, user: str) -> None:
    entry = pwd.getpwnam(user)
    for dirpath, dirnames, filenames in os.walk(root):
        os.chown(dirpath, entry.pw_uid, entry.pw_gid)
        for name in filenames:
            os.chown(os.path.join(dirpath, name), entry.pw_uid, entry.pw_gid)


def _quote(value: str) -> str:
    """A libpq connection-string value, quoted when it needs to be."""
    if value and all(c.isalnum() or c in "._-/:" for c in value):
        return value
    return "'" + value.replace("\\", "\\\\").replace("'", "\\'") + "'"
