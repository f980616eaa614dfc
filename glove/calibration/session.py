"""A glove's calibration from one recording of the calibration session.

The session (see :mod:`glove.simulator.calibration_motion`, and the GUI's calibration wizard) is: still on
the table, six static poses, a slow figure-eight, still again. This module finds those steps in the data
itself, from when the glove is still and when it moves, so it works on a real glove's recording as on a
simulated one, and hands each step to its routine in :mod:`glove.calibration`:

- gyroscope bias from the first still period,
- accelerometer offset and scale from every still period (each a static pose),
- magnetometer hard and soft iron from all samples (the figure-eight and the poses turn the field through
  the sensor's directions).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.ndimage import uniform_filter1d

from glove.calibration import GloveCalibration, ImuCalibration, fit_accelerometer, fit_magnetometer, gyro_bias
from glove.calibration.problems import SENSOR_CODES, CalibrationError, CalibrationProblem, ProblemCode
from glove.calibration.still import (  # the still thresholds, shared with the wizard's live steps
    EDGE_S,
    MIN_STILL_S,
    STILL_ACC_M_S2,
    STILL_GYR_RAD_S,
    STILL_RATE_RAD_S,
    STILL_WINDOW_S,
)
from glove.files.private_files import write_private
from glove.files.recording import Recording
from glove.hand_model.joints import segment_display_name
from glove.hardware.device import STATUS_MISSING, GloveInfo
from glove.messages import QT_TRANSLATE_NOOP


@dataclass(frozen=True)
class CalibrationReport:
    """The calibration and how it was found: still periods (start, end) in seconds, and its problems (each a
    :class:`~glove.calibration.problems.CalibrationProblem`: a code and plain words)."""

    calibration: GloveCalibration
    still_periods_s: tuple[tuple[float, float], ...]
    issues: tuple[CalibrationProblem, ...]

    @property
    def problems(self) -> tuple[str, ...]:
        """The problems' words, each sensor named by where it sits ("index finger, middle bone magnetometer:
        ...", :func:`glove.joints.segment_display_name`)."""
        return tuple(p.text for p in self.issues)

    @property
    def ok(self) -> bool:
        return not self.issues


def _rolling_rms(x: np.ndarray, window: int) -> np.ndarray:
    """Rms deviation from the centred moving mean over ``window`` frames, per frame and IMU: (N, S)."""
    mean = uniform_filter1d(x, window, axis=0, mode="nearest")
    sq = uniform_filter1d(np.sum((x - mean) ** 2, axis=-1), window, axis=0, mode="nearest")
    return np.sqrt(sq)


def still_periods(
    gyr_rad_s: np.ndarray, acc_m_s2: np.ndarray, rate_hz: float, gyr_bias_rad_s: np.ndarray | None = None
) -> list[slice]:
    """Frames where the whole glove is still for at least :data:`MIN_STILL_S`, edges trimmed.

    Parameters
    ----------
    gyr_rad_s, acc_m_s2 : (N, S, 3) samples.
    gyr_bias_rad_s : (S, 3) known gyroscope biases; when given, still also means turning slower than
        :data:`STILL_RATE_RAD_S`.
    """
    window = max(3, int(round(STILL_WINDOW_S * rate_hz)))
    still = (_rolling_rms(gyr_rad_s, window) < STILL_GYR_RAD_S) & (_rolling_rms(acc_m_s2, window) < STILL_ACC_M_S2)
    if gyr_bias_rad_s is not None:
        still &= np.linalg.norm(gyr_rad_s - gyr_bias_rad_s, axis=-1) < STILL_RATE_RAD_S
    still = np.all(still, axis=1)
    edges = np.diff(np.concatenate(([0], still.astype(np.int8), [0])))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    edge = int(round(EDGE_S * rate_hz))
    out = []
    for a, b in zip(starts, ends):
        a, b = a + edge, b - edge
        if (b - a) / rate_hz >= MIN_STILL_S:
            out.append(slice(int(a), int(b)))
    return out


def calibrate_session(rec: Recording) -> CalibrationReport:
    """Calibrate every IMU of a glove from its calibration-session recording.

    Raises :class:`~glove.calibration.problems.CalibrationError` (a ``ValueError``) when the recording has no
    still period at all or too few poses to fit (its problem's code says which step to repeat);
    weaker problems (a pose not held still, poor coverage) come back in ``problems`` with the calibration.
    """
    gyr, acc, mag = rec.si()
    missing = (rec.imu_status & STATUS_MISSING) != 0
    if missing.any():
        # Frames where an IMU did not answer carry no data for it; drop those frames from every step.
        keep = ~missing.any(axis=1)
        gyr, acc, mag = gyr[keep], acc[keep], mag[keep]
    rate = rec.glove.rate_hz
    first = still_periods(gyr, acc, rate)
    if not first:
        raise CalibrationError(CalibrationProblem(
            ProblemCode.NO_STILL_PERIOD,
            QT_TRANSLATE_NOOP("glove", "no still period found: start the calibration with the hand still on the "
                                       "table")))
    gyr_cals = [gyro_bias(gyr[first[0], s], rate) for s in range(rec.glove.n_imus)]
    periods = still_periods(gyr, acc, rate, np.stack([g.bias_rad_s for g in gyr_cals]))
    imus = []
    problems: list[CalibrationProblem] = []
    for s, segment in enumerate(rec.glove.sensor_segments):
        gyr_cal = gyr_cals[s]
        poses = [acc[p, s] for p in periods]
        if len(poses) < 6:
            raise CalibrationError(CalibrationProblem(
                ProblemCode.TOO_FEW_POSES,
                QT_TRANSLATE_NOOP("glove", "found {found} still poses, need 6: hold each pose still for {seconds} s")
                .format(found=len(poses), seconds=f"{MIN_STILL_S + 2 * EDGE_S:.1f}")))
        acc_cal = _fit(fit_accelerometer, poses, segment, "accelerometer")
        mag_cal = _fit(fit_magnetometer, mag[:, s], segment, "magnetometer")
        for step, result in (("gyroscope", gyr_cal), ("accelerometer", acc_cal), ("magnetometer", mag_cal)):
            problems += [CalibrationProblem(SENSOR_CODES[step], sensor_problem(segment, step, p), segment)
                         for p in result.problems]
        imus.append(ImuCalibration(gyr_cal, acc_cal, mag_cal))
    spans = tuple((p.start / rate, p.stop / rate) for p in periods)
    return CalibrationReport(GloveCalibration(tuple(imus)), spans, tuple(problems))


def _fit(fit, samples, segment: str, sensor: str):
    """``fit(samples)``; a sensor whose samples cannot be fitted at all is a :class:`CalibrationError` with the
    sensor's code (its step is the one to repeat)."""
    try:
        return fit(samples)
    except CalibrationError:
        raise
    except ValueError as exc:
        raise CalibrationError(CalibrationProblem(SENSOR_CODES[sensor], sensor_problem(segment, sensor, str(exc)),
                                                  segment)) from exc


# One template per sensor (glove.messages): "{segment} {sensor}: ..." alone would read back any "a b: c".
_SENSOR_PROBLEM = {
    "gyroscope": QT_TRANSLATE_NOOP("glove", "{segment} gyroscope: {problem}"),
    "accelerometer": QT_TRANSLATE_NOOP("glove", "{segment} accelerometer: {problem}"),
    "magnetometer": QT_TRANSLATE_NOOP("glove", "{segment} magnetometer: {problem}"),
}


def sensor_problem(segment: str, sensor: str, problem: str) -> str:
    """One sensor's fit problem, the sensor named by where it sits: "index finger, middle bone magnetometer:
    residual 3.20 uT is large: ..."."""
    return _SENSOR_PROBLEM[sensor].format(segment=segment_display_name(segment), problem=problem)


def save_calibration(path: str | os.PathLike, glove: GloveInfo, calibration: GloveCalibration) -> Path:
    """Store a glove's calibration as JSON beside its description (mode 0600, atomic)."""
    doc = {"glove": json.loads(glove.to_json()), "calibration": calibration.to_dict()}
    data = json.dumps(doc, indent=1).encode("utf-8")
    return write_private(path, lambda f: f.write(data))


def load_calibration(path: str | os.PathLike) -> tuple[GloveCalibration, GloveInfo]:
    """Read a file written by :func:`save_calibration`; ``ValueError`` says what is wrong with it."""
    try:
        text = Path(path).read_bytes().decode("utf-8")
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the calibration file ({exc.strerror or exc})") from exc
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a glove calibration file (not text: a calibration is a JSON file "
                         "written by `glove-rehab calibrate`)") from None
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not a glove calibration file (not valid JSON: {exc})") from None
    missing = [k for k in ("glove", "calibration") if not isinstance(doc, dict) or k not in doc]
    if missing:
        raise ValueError(f"{path}: not a glove calibration file (no {' and no '.join(repr(k) for k in missing)} "
                         "section; it is written by `glove-rehab calibrate`)")
    try:
        return GloveCalibration.from_dict(doc["calibration"]), GloveInfo.from_json(json.dumps(doc["glove"]))
    except (KeyError, TypeError, ValueError) as exc:
        what = f"missing {exc}" if isinstance(exc, KeyError) else str(exc)
        raise ValueError(f"{path}: damaged glove calibration file ({what})") from None
