"""Gyroscope bias from a still period, with a stillness check."""

from __future__ import annotations

import numpy as np

from glove.calibration.result import GyroCalibration
from glove.messages import QT_TRANSLATE_NOOP

#: Rms rate about the mean above which the sensor was not still, rad/s (MPU9250 noise is about 0.002 rad/s
#: rms at 100 Hz; a hand resting on a table adds little; a held hand trembles at 0.02 and more).
MAX_NOISE_RAD_S = 0.01
#: Largest change of the mean between the two halves of the period, rad/s (a slow turn passes the noise test).
MAX_DRIFT_RAD_S = 0.003
#: Shortest useful still period, s.
MIN_DURATION_S = 2.0


def gyro_bias(gyr_rad_s: np.ndarray, rate_hz: float) -> GyroCalibration:
    """Bias of a gyroscope lying still: the mean rate, with quality figures.

    Parameters
    ----------
    gyr_rad_s
        (N, 3) rates recorded while the IMU lay still, rad/s.
    rate_hz
        Sample rate, Hz.

    Returns
    -------
    A :class:`GyroCalibration`; its ``problems`` say why it should be repeated (moved, too short).
    """
    g = np.asarray(gyr_rad_s, dtype=float)
    if g.ndim != 2 or g.shape[1] != 3 or len(g) < 2:
        raise ValueError(f"gyr_rad_s must have shape (N, 3) with N >= 2, got {g.shape}")
    if not np.all(np.isfinite(g)):
        raise ValueError("gyr_rad_s holds NaN or inf samples: record the still period again")
    if not rate_hz > 0:
        raise ValueError(f"rate_hz must be positive, got {rate_hz!r}")
    bias = g.mean(axis=0)
    noise = float(np.sqrt(np.mean((g - bias) ** 2)))
    half = len(g) // 2
    drift = float(np.max(np.abs(g[:half].mean(axis=0) - g[half:].mean(axis=0))))
    duration = len(g) / rate_hz
    problems = []
    if duration < MIN_DURATION_S:
        problems.append(QT_TRANSLATE_NOOP("glove", "still period {duration} s is shorter than {needed} s").format(
            duration=f"{duration:.1f}", needed=f"{MIN_DURATION_S:.0f}"))
    if noise > MAX_NOISE_RAD_S:
        problems.append(QT_TRANSLATE_NOOP("glove", "the sensor moved: rms rate {noise} rad/s exceeds {limit} "
                                                   "rad/s").format(
            noise=f"{noise:.4f}", limit=f"{MAX_NOISE_RAD_S}"))
    if drift > MAX_DRIFT_RAD_S:
        problems.append(QT_TRANSLATE_NOOP("glove", "the rate drifted by {drift} rad/s during the period "
                                                   "(slow turn?)").format(
            drift=f"{drift:.4f}"))
    return GyroCalibration(bias_rad_s=bias, noise_rad_s=noise, drift_rad_s=drift, duration_s=duration,
                           problems=tuple(problems))
