r"""Where the session database lives, and keeping it private.

The database path is, first match wins: the ``--db`` option, the ``GLOVE_REHAB_DB`` environment variable,
then ``glove-rehab.sqlite3`` in the user's data directory: ``$XDG_DATA_HOME/glove-rehab`` (default
``~/.local/share/glove-rehab``) on Linux and other Unix systems, ``~/Library/Application Support/Glove Rehab``
on macOS, ``%LOCALAPPDATA%\Glove Rehab`` on Windows. (These are the locations platformdirs would choose;
writing them out keeps the engine's dependencies at numpy and scipy.)

Health data: the database file is created readable and writable by its owner only (0600) and the data
directory it is put in is created 0700 (an existing default data directory is tightened to 0700; a
folder the user chose with ``--db`` is theirs and left as it is). SQLite gives its ``-wal`` and ``-shm``
files the permissions of the database file.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Mapping

from glove.files.private_files import make_private_dirs

ENV_VAR = "GLOVE_REHAB_DB"
DB_FILENAME = "glove-rehab.sqlite3"
APP_DIR_UNIX = "glove-rehab"
APP_DIR_DESKTOP = "Glove Rehab"


def default_data_dir(env: Mapping[str, str] | None = None, platform: str | None = None) -> Path:
    """The user's data directory for this program (not created)."""
    env = os.environ if env is None else env
    platform = sys.platform if platform is None else platform
    home = Path(env.get("HOME") or Path.home())
    if platform.startswith("win"):
        base = env.get("LOCALAPPDATA") or str(home / "AppData" / "Local")
        return Path(base) / APP_DIR_DESKTOP
    if platform == "darwin":
        return home / "Library" / "Application Support" / APP_DIR_DESKTOP
    xdg = env.get("XDG_DATA_HOME", "")
    # The XDG spec: a relative XDG_DATA_HOME is invalid and must be ignored.
    base = Path(xdg) if xdg and os.path.isabs(xdg) else home / ".local" / "share"
    return base / APP_DIR_UNIX


def resolve_db_path(cli_path: str | os.PathLike | None = None, env: Mapping[str, str] | None = None,
                    platform: str | None = None) -> tuple[Path, bool]:
    """The database path, and whether it is the default location (whose folder is made private).

    ``cli_path`` (the ``--db`` option) wins over ``$GLOVE_REHAB_DB``, which wins over the default.
    """
    env = os.environ if env is None else env
    if cli_path:
        return Path(cli_path).expanduser(), False
    if env.get(ENV_VAR):
        return Path(env[ENV_VAR]).expanduser(), False
    return default_data_dir(env, platform) / DB_FILENAME, True


def ensure_private_file(path: Path, *, private_dir: bool) -> None:
    """Create ``path``'s folder (0700 where created) and the empty file (0600) if missing; tighten both.

    ``private_dir`` also tightens an existing folder to 0700 (for the default data directory).
    """
    parent = path.parent
    if not parent.exists():
        make_private_dirs(parent)
    elif private_dir:
        os.chmod(parent, 0o700)
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o600)
    try:
        os.fchmod(fd, 0o600)
    finally:
        os.close(fd)
