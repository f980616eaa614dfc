"""A recording process for the crash test: records synthetic frames in real time until it is killed.

Run as ``python -m tests.assessment.recording_child DB_PATH`` from the repository root. Prints
``start <session id> <monotonic s>`` once, then ``committed <frames saved>`` after every commit, flushed, so
the test knows what had reached the disk before it sends SIGKILL.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from glove.hand_model.joints import N_JOINTS
from glove.hardware.device import GloveInfo
from glove.hardware.layouts import layout_segments

RATE_HZ = 100.0
LIMIT_S = 30.0  # never outlive a test that forgot to kill us


def glove() -> GloveInfo:
    return GloveInfo("CRASH-TEST", "test", "full", layout_segments("full"), RATE_HZ)


def frames(first: int, n: int, n_imus: int) -> dict[str, np.ndarray]:
    """Deterministic frames ``first .. first + n - 1``: any frame can be checked bit for bit afterwards."""
    i = np.arange(first, first + n, dtype=np.int64)
    base = (i[:, None, None] * 7 + np.arange(n_imus)[None, :, None] * 13 + np.arange(3)[None, None, :] * 5)
    return {
        "device_timestamp_us": 1_000_000 + i * 10_000,
        "seq": (i % 65536).astype(np.uint16),
        "raw_gyr": (base % 30000 - 15000).astype(np.int16),
        "raw_acc": ((base * 3) % 30000 - 15000).astype(np.int16),
        "raw_mag": ((base * 11) % 30000 - 15000).astype(np.int16),
        "imu_status": (i[:, None] % 2 * np.ones(n_imus, dtype=np.int64)).astype(np.uint8),
    }


def angles(first: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    i = np.arange(first, first + n)
    return i / RATE_HZ, np.sin(i[:, None] * 0.01 + np.arange(N_JOINTS)[None, :])


def sds(first: int, n: int) -> np.ndarray:
    """Deterministic standard deviations of the angles ``first .. first + n - 1``, (n, J) rad."""
    i = np.arange(first, first + n)
    return 0.01 + 0.005 * np.cos(i[:, None] * 0.03 + np.arange(N_JOINTS)[None, :]) ** 2


def main(db_path: str) -> None:
    from assessment.storage import Database, SessionRecorder

    db = Database.open(db_path)
    info = glove()
    sid = db.start_session(db.patient_id_or_add("Crash Test"), info, "fist_clench", source="test://crash")
    rec = SessionRecorder(db, sid)
    start = time.monotonic()
    print(f"start {sid} {start:.6f}", flush=True)
    commits = 0
    i = 0
    while time.monotonic() - start < LIMIT_S:
        # Real time: frame i is due at start + i / rate.
        delay = start + i / RATE_HZ - time.monotonic()
        if delay > 0:
            time.sleep(delay)
        rec.add_frames(**frames(i, 1, info.n_imus))
        rec.add_angles(*angles(i, 1), sd_rad=sds(i, 1))
        i += 1
        if rec.commits != commits:
            commits = rec.commits
            print(f"committed {rec.frames_saved}", flush=True)
    rec.finish()
    db.close()


if __name__ == "__main__":
    main(sys.argv[1])
