"""Recordings on disk: a glove's raw frames, its description and (for simulations) the ground truth.

One ``.npz`` file (format in ``docs/recording-format.md``). Saving is atomic and private: the file is written
beside its destination, flushed to disk, made readable by the user only, then renamed over the destination,
so a crash never leaves half a file. Loading checks every key, dtype and shape and says what is wrong.
"""

from __future__ import annotations

import json
import os
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from glove.files.private_files import write_private
from glove.hand_model.joints import JOINT_NAMES
from glove.hardware.device import GloveInfo
from glove.messages import QT_TRANSLATE_NOOP

FORMAT = "glove-rehab-recording"
FORMAT_VERSION = 1


class RecordingError(ValueError):
    """A recording file is missing, malformed, or of a format this program does not read."""


@dataclass(frozen=True)
class GroundTruth:
    """What really happened in a simulated recording, sample for sample with the frames.

    Attributes
    ----------
    joint_names : (20,)
    angles_rad : (N, 20) true joint angles.
    sensor_quat_wxyz : (N, S, 4) true orientation of each IMU (earth ENU <- sensor).
    palm_quat_wxyz : (N, 4) true orientation of the palm segment (earth <- palm).
    gyr_rad_s, acc_m_s2, mag_uT : (N, S, 3) error-free readings in each sensor frame.
    gesture_labels, phase_labels : (N,) str, the gesture cued and the movement phase ("" where unknown).
    rep_index : (N,) int, repetition number, -1 outside repetitions.
    details : dict, JSON-able: the hand, the simulation settings and each IMU's drawn errors.
    """

    joint_names: tuple[str, ...]
    angles_rad: np.ndarray
    sensor_quat_wxyz: np.ndarray
    palm_quat_wxyz: np.ndarray
    gyr_rad_s: np.ndarray
    acc_m_s2: np.ndarray
    mag_uT: np.ndarray
    gesture_labels: np.ndarray
    phase_labels: np.ndarray
    rep_index: np.ndarray
    details: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Recording:
    """Raw frames from a glove (real or simulated).

    Attributes
    ----------
    glove : the glove's description (layout, rate, full-scale ranges).
    device_timestamp_us : (N,) int64, the device clock of each frame; time comes from here, never from arrival.
    seq : (N,) uint16, the frame sequence number (wraps at 65536); gaps are lost frames.
    raw_gyr, raw_acc, raw_mag : (N, S, 3) int16 counts in each IMU's axes.
    imu_status : (N, S) uint8, status bits of :mod:`glove.hardware.device`.
    truth : the ground truth, for simulated recordings only.
    source : where the recording came from (a URL or a command line).
    """

    glove: GloveInfo
    device_timestamp_us: np.ndarray
    seq: np.ndarray
    raw_gyr: np.ndarray
    raw_acc: np.ndarray
    raw_mag: np.ndarray
    imu_status: np.ndarray
    truth: GroundTruth | None = None
    source: str = ""

    def __post_init__(self) -> None:
        n = self.device_timestamp_us.shape[0]
        s = self.glove.n_imus
        _check(self.device_timestamp_us, (n,), np.int64, "device_timestamp_us")
        _check(self.seq, (n,), np.uint16, "seq")
        for name in ("raw_gyr", "raw_acc", "raw_mag"):
            _check(getattr(self, name), (n, s, 3), np.int16, name)
        _check(self.imu_status, (n, s), np.uint8, "imu_status")
        if n > 1 and np.any(np.diff(self.device_timestamp_us) <= 0):
            raise RecordingError("device_timestamp_us must increase strictly from frame to frame")
        if self.truth is not None:
            t = self.truth
            if tuple(t.joint_names) != JOINT_NAMES:
                raise RecordingError("ground truth joint_names differ from the model's 20 joints")
            _check(t.angles_rad, (n, len(JOINT_NAMES)), np.float64, "true_angles_rad")
            _check(t.sensor_quat_wxyz, (n, s, 4), np.float64, "true_sensor_quat_wxyz")
            _check(t.palm_quat_wxyz, (n, 4), np.float64, "true_palm_quat_wxyz")
            for name in ("gyr_rad_s", "acc_m_s2", "mag_uT"):
                _check(getattr(t, name), (n, s, 3), np.float64, f"true_{name}")
            for name in ("gesture_labels", "phase_labels"):
                arr = getattr(t, name)
                if arr.shape != (n,) or arr.dtype.kind != "U":
                    raise RecordingError(f"{name} must be (N,) strings, got {arr.shape} {arr.dtype}")
            _check(t.rep_index, (n,), np.int64, "rep_index")

    @property
    def n_frames(self) -> int:
        return int(self.device_timestamp_us.shape[0])

    @property
    def t_s(self) -> np.ndarray:
        """(N,) seconds since the first frame, from the device clock."""
        ts = self.device_timestamp_us
        return (ts - ts[0]) * 1e-6 if ts.size else np.zeros(0)

    def si(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Raw counts in SI units: gyroscope rad/s, accelerometer m/s², magnetometer µT, each (N, S, 3)."""
        return self.glove.to_si(self.raw_gyr, self.raw_acc, self.raw_mag)


def _check(arr, shape, dtype, name) -> None:
    if not isinstance(arr, np.ndarray):
        raise RecordingError(f"{name} must be a numpy array")
    if arr.shape != shape:
        raise RecordingError(f"{name} has shape {arr.shape}, expected {shape}")
    if arr.dtype != dtype:
        raise RecordingError(f"{name} has dtype {arr.dtype}, expected {np.dtype(dtype)}")


def _arrays(rec: Recording) -> dict[str, np.ndarray]:
    out = {
        "format": np.array(FORMAT),
        "format_version": np.array(FORMAT_VERSION),
        "glove_json": np.array(rec.glove.to_json()),
        "source": np.array(rec.source),
        "t_s": rec.t_s,
        "device_timestamp_us": rec.device_timestamp_us,
        "seq": rec.seq,
        "raw_gyr": rec.raw_gyr,
        "raw_acc": rec.raw_acc,
        "raw_mag": rec.raw_mag,
        "imu_status": rec.imu_status,
    }
    t = rec.truth
    if t is not None:
        out.update(
            {
                "joint_names": np.array(t.joint_names),
                "true_angles_rad": t.angles_rad,
                "true_sensor_quat_wxyz": t.sensor_quat_wxyz,
                "true_palm_quat_wxyz": t.palm_quat_wxyz,
                "true_gyr_rad_s": t.gyr_rad_s,
                "true_acc_m_s2": t.acc_m_s2,
                "true_mag_uT": t.mag_uT,
                "gesture_labels": t.gesture_labels,
                "phase_labels": t.phase_labels,
                "rep_index": t.rep_index,
                "truth_json": np.array(json.dumps(t.details)),
            }
        )
    return out


def save(rec: Recording, path: str | os.PathLike) -> Path:
    """Write ``rec`` to ``path`` atomically, readable by the user only (mode 0600). Returns the path.

    Raises ``OSError`` (for example a full disk) with the destination untouched.
    """
    arrays = _arrays(rec)
    return write_private(path, lambda f: _write_npz(f, arrays))


def _write_npz(f, arrays: dict[str, np.ndarray]) -> None:
    """``np.savez_compressed`` with fixed zip timestamps, so the same recording gives the same bytes."""
    with zipfile.ZipFile(f, mode="w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name, arr in arrays.items():
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            with zf.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, np.asanyarray(arr), allow_pickle=False)


_TRUTH_KEYS = (
    "joint_names", "true_angles_rad", "true_sensor_quat_wxyz", "true_palm_quat_wxyz", "true_gyr_rad_s",
    "true_acc_m_s2", "true_mag_uT", "gesture_labels", "phase_labels", "rep_index", "truth_json",
)  # fmt: skip


def load(path: str | os.PathLike) -> Recording:
    """Read a recording written by :func:`save`; raises :class:`RecordingError` saying what is wrong."""
    p = Path(path)
    if not p.is_file():
        raise RecordingError(QT_TRANSLATE_NOOP("glove", "{path}: no such recording").format(path=p))
    if not zipfile.is_zipfile(p):
        # np.load would try it as a pickle and suggest loading it "unsafely": never, and say what it is.
        raise RecordingError(QT_TRANSLATE_NOOP("glove", "{path}: not a glove-rehab recording (not an .npz "
                                                         "archive: damaged, cut short, or another kind of "
                                                         "file)").format(path=p))
    try:
        # Open the file ourselves: np.load leaves its own handle open when the zip is damaged.
        with p.open("rb") as fh, np.load(fh, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error) as exc:
        raise RecordingError(QT_TRANSLATE_NOOP("glove", "{path}: not a readable recording, damaged or not .npz "
                                                         "({error})").format(
            path=p, error=f"{type(exc).__name__}: {exc}")) from exc
    if str(data.get("format", "")) != FORMAT:
        raise RecordingError(f"{p}: not a glove-rehab recording (no 'format' = {FORMAT!r})")
    version = int(data.get("format_version", -1))
    if version != FORMAT_VERSION:
        raise RecordingError(QT_TRANSLATE_NOOP("glove", "{path}: recording format version {version}; this "
                                                         "program reads {reads}").format(
            path=p, version=version, reads=FORMAT_VERSION))
    required = ("glove_json", "device_timestamp_us", "seq", "raw_gyr", "raw_acc", "raw_mag", "imu_status")
    missing = [k for k in required if k not in data]
    if missing:
        raise RecordingError(f"{p}: missing {', '.join(missing)}")
    try:
        glove = GloveInfo.from_json(str(data["glove_json"]))
    except (ValueError, KeyError, TypeError) as exc:
        raise RecordingError(f"{p}: bad glove description: {exc}") from exc
    truth = None
    present = [k for k in _TRUTH_KEYS if k in data]
    if present:
        if len(present) != len(_TRUTH_KEYS):
            absent = sorted(set(_TRUTH_KEYS) - set(present))
            raise RecordingError(f"{p}: ground truth incomplete, missing {', '.join(absent)}")
        truth = GroundTruth(
            joint_names=tuple(str(n) for n in data["joint_names"]),
            angles_rad=data["true_angles_rad"],
            sensor_quat_wxyz=data["true_sensor_quat_wxyz"],
            palm_quat_wxyz=data["true_palm_quat_wxyz"],
            gyr_rad_s=data["true_gyr_rad_s"],
            acc_m_s2=data["true_acc_m_s2"],
            mag_uT=data["true_mag_uT"],
            gesture_labels=data["gesture_labels"],
            phase_labels=data["phase_labels"],
            rep_index=data["rep_index"],
            details=_truth_details(data["truth_json"], p),
        )
    try:
        rec = Recording(
            glove=glove,
            device_timestamp_us=data["device_timestamp_us"],
            seq=data["seq"],
            raw_gyr=data["raw_gyr"],
            raw_acc=data["raw_acc"],
            raw_mag=data["raw_mag"],
            imu_status=data["imu_status"],
            truth=truth,
            source=str(data.get("source", "")),
        )
    except RecordingError as exc:
        raise RecordingError(f"{p}: {exc}") from exc
    if "t_s" in data:
        _check_stored_time(rec, data["t_s"], p)
    if truth is not None:
        for name in ("angles_rad", "sensor_quat_wxyz", "palm_quat_wxyz", "gyr_rad_s", "acc_m_s2", "mag_uT"):
            if not np.all(np.isfinite(getattr(truth, name))):
                raise RecordingError(f"{p}: ground truth true_{name} holds NaN or infinity")
    return rec


def _truth_details(text: np.ndarray, p: Path) -> dict:
    try:
        details = json.loads(str(text))
    except json.JSONDecodeError as exc:
        raise RecordingError(f"{p}: truth_json is not valid JSON ({exc})") from None
    if not isinstance(details, dict):
        raise RecordingError(f"{p}: truth_json must be a JSON object")
    return details


def _check_stored_time(rec: Recording, t_s: np.ndarray, p: Path) -> None:
    """The file's ``t_s`` is derived from the device clock when it is written; one that disagrees (NaN, edited,
    another recording's) means the file was altered, and which of the two is right cannot be told."""
    if t_s.shape != (rec.n_frames,) or t_s.dtype.kind != "f":
        raise RecordingError(f"{p}: t_s has shape {t_s.shape} {t_s.dtype}, expected ({rec.n_frames},) float")
    bad = ~np.isfinite(t_s)
    if bad.any():
        raise RecordingError(f"{p}: t_s holds {int(bad.sum())} NaN or infinite value(s), first at frame "
                             f"{int(np.argmax(bad))}: the file is damaged")
    if rec.n_frames and np.max(np.abs(t_s - rec.t_s)) > 1e-6:
        k = int(np.argmax(np.abs(t_s - rec.t_s)))
        raise RecordingError(f"{p}: t_s disagrees with device_timestamp_us at frame {k} ({t_s[k]:.6f} s against "
                             f"{rec.t_s[k]:.6f} s): the file was altered")
