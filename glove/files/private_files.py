"""Writing patient files safely: atomically (never half a file) and readable by the user only."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import BinaryIO, Callable


def make_private_dirs(folder: str | os.PathLike) -> Path:
    """Create ``folder`` and any missing parents readable by the user only (0700, whatever the umask).

    Folders that exist already are left as they are: they may be the user's own (a home directory, a USB
    stick), and this program has no business changing them.
    """
    folder = Path(folder)
    missing = []
    for p in (folder, *folder.parents):
        if p.exists():
            break
        missing.append(p)
    for p in reversed(missing):
        try:
            p.mkdir(mode=0o700)
        except FileExistsError:  # made meanwhile by someone else: theirs, left alone
            continue
        os.chmod(p, 0o700)  # mkdir's mode is filtered by the umask
    return folder


def write_private(path: str | os.PathLike, write: Callable[[BinaryIO], None]) -> Path:
    """Write a file with mode 0600 through ``write(f)``: into a temporary file beside it, fsync, rename.

    A crash or a full disk leaves the destination as it was; ``OSError`` propagates with the temporary
    file removed.
    """
    dest = Path(path)
    make_private_dirs(dest.parent)
    fd, tmp = tempfile.mkstemp(prefix=f".{dest.name}.", suffix=".tmp", dir=dest.parent)
    try:
        os.fchmod(fd, 0o600)
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, dest)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return dest
