"""Getting data out: a session as files a therapist or another program can open, and a database backup.

:func:`export_session` writes, for session ``n``:

- ``session-n-angles.csv``: ``t_s`` then one column per joint in degrees (``index_mcp_flex_deg``, ...),
  degrees because these files are read by people (DESIGN.md: degrees at the edges);
- ``session-n-metrics.csv``: ``repetition, gesture, name, subject, value, unit``, with angles and angular
  speeds converted to degrees (``deg``, ``deg/s``) and every other value as stored;
- ``session-n-raw.npz``: the raw frames as a :mod:`glove.files.recording` file, readable by
  ``glove.files.recording.load`` and replayable.

:func:`backup` copies the database with SQLite's online backup API, which gives a consistent snapshot even
while a recording is writing. Every file is written beside its destination, flushed, made 0600 and renamed
into place, so no reader ever sees half a file and no health data is left readable by others.
"""

from __future__ import annotations

import csv
import io
import os
import sqlite3
import tempfile
from pathlib import Path

import numpy as np

from assessment.storage.database import Database
from glove.files import recording as recording_io
from glove.files.private_files import make_private_dirs, write_private

_TO_DEGREES = {"rad": "deg", "rad/s": "deg/s"}


def _atomic_write(dest: Path, write) -> Path:
    """Run ``write(binary_file)`` into a private temporary file beside ``dest``, then rename it over ``dest``."""
    return write_private(dest, write)


def _csv_bytes(header: list[str], rows) -> bytes:
    buf = io.StringIO(newline="")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
    return buf.getvalue().encode("utf-8")


def export_angles_csv(db: Database, session_id: int, dest: str | os.PathLike) -> Path:
    """Joint angles of a session as CSV, degrees (``t_s`` in seconds from the session's first sample); when the
    session stored their standard deviations, a ``<joint>_sd_deg`` column follows the angles' columns (empty
    where a batch had none)."""
    t, a, names = db.angles(session_id)
    sd = db.angles_sd(session_id)
    header = ["t_s"] + [f"{n}_deg" for n in names]
    deg = np.degrees(a) if sd is None else np.hstack((np.degrees(a), np.degrees(sd)))
    if sd is not None:
        header += [f"{n}_sd_deg" for n in names]
    rows = ([f"{ti:.4f}"] + ["" if np.isnan(x) else f"{x:.3f}" for x in row] for ti, row in zip(t, deg))
    data = _csv_bytes(header, rows)
    return _atomic_write(Path(dest), lambda f: f.write(data))


def export_metrics_csv(db: Database, session_id: int, dest: str | os.PathLike) -> Path:
    """Every metric of a session as CSV (one metric a row; angles in degrees; ``sd`` in the value's unit and
    ``estimated`` 0/1, both empty when unknown)."""
    gestures = {r["idx"]: r["gesture"] for r in db.repetitions(session_id)}
    rows = []
    for m in db.metrics(session_id):
        value, unit, sd = m["value"], m["unit"], m["sd"]
        if unit in _TO_DEGREES:
            value, unit = float(np.degrees(value)), _TO_DEGREES[unit]
            sd = None if sd is None else float(np.degrees(sd))
        rep = "" if m["repetition"] is None else m["repetition"]
        rows.append([rep, gestures.get(m["repetition"], ""), m["name"], m["subject"], f"{value:.6g}", unit,
                     "" if sd is None else f"{sd:.6g}", "" if m["estimated"] is None else m["estimated"]])
    data = _csv_bytes(["repetition", "gesture", "name", "subject", "value", "unit", "sd", "estimated"], rows)
    return _atomic_write(Path(dest), lambda f: f.write(data))


def export_session(db: Database, session_id: int, out_dir: str | os.PathLike) -> dict[str, Path]:
    """Write the angles CSV, the metrics CSV and the raw recording of a session into ``out_dir``."""
    out = Path(out_dir)
    stem = f"session-{session_id}"
    paths = {
        "angles": export_angles_csv(db, session_id, out / f"{stem}-angles.csv"),
        "metrics": export_metrics_csv(db, session_id, out / f"{stem}-metrics.csv"),
    }
    rec = db.recording(session_id)
    if rec.n_frames:
        paths["raw"] = recording_io.save(rec, out / f"{stem}-raw.npz")
    return paths


def backup(db: Database, dest: str | os.PathLike) -> Path:
    """A consistent copy of the whole database at ``dest`` (0600), made with the SQLite backup API."""
    dest = Path(dest)
    make_private_dirs(dest.parent)
    fd, tmp = tempfile.mkstemp(prefix=f".{dest.name}.", suffix=".tmp", dir=dest.parent)
    os.close(fd)
    try:
        os.chmod(tmp, 0o600)
        target = sqlite3.connect(tmp)
        try:
            db.conn.backup(target)
            # A self-contained single file: no -wal beside the copy.
            target.execute("PRAGMA journal_mode = DELETE")
        finally:
            target.close()
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, dest)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return dest
