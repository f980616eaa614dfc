"""Orientation of each IMU from its gyroscope, accelerometer and magnetometer.

``estimate(gyr_rad_s, acc_m_s2, mag_uT, rate_hz)`` runs a whole recording; :class:`OrientationFilter` runs a
glove frame by frame (``update()``) or in blocks (``run()``) with the same numbers. Quaternions are wxyz, Hamilton,
rotating sensor-frame vectors into the ENU earth frame. The default model is an error-state quaternion EKF with
the gyroscope bias in the state and the accelerometer low-passed in the estimated earth frame before it observes
gravity (:mod:`glove.orientation.vector_ekf`); the paper's Euler-angle form is :mod:`glove.orientation.euler_ekf`
(``OrientationSettings(observation="euler")``). Its settings are chosen by cross-validation on BROAD, where it
measures below VQF on the held-out figure (``glove-rehab bench orientation``, :mod:`glove.benchmarks.crossval`).

The default model's per-frame loop runs compiled by numba (:mod:`glove.orientation.kernel_numba`) when numba is
installed, else in numpy (:mod:`glove.orientation.vector_ekf`, the readable reference); both give the same numbers to
rounding. Choose with ``backend=`` (``"auto"``, ``"numba"``, ``"numpy"``) or the environment variable
``GLOVE_ORIENTATION_BACKEND``.
"""

from __future__ import annotations

import numpy as np

from glove.orientation.filter import BatchResult, OrientationFilter
from glove.orientation.inputs import Status
from glove.orientation.settings import DEFAULT_SETTINGS, OrientationSettings

__all__ = ["BatchResult", "DEFAULT_SETTINGS", "OrientationFilter", "OrientationSettings", "Status", "estimate"]


def estimate(
    gyr_rad_s: object,
    acc_m_s2: object,
    mag_uT: object | None,
    rate_hz: float,
    settings: OrientationSettings | None = None,
    backend: str | None = None,
) -> np.ndarray:
    """Orientations of a whole recording.

    Parameters
    ----------
    gyr_rad_s, acc_m_s2
        (N, 3) for one IMU or (N, S, 3) for S IMUs: angular rate (rad/s) and specific force (m/s^2, +g up at rest),
        calibrated (see :mod:`glove.calibration`).
    mag_uT
        Same shape, uT, calibrated; ``None`` for a 6-axis estimate (heading then drifts with the gyroscope).
    rate_hz
        Sample rate, Hz.
    settings
        ``None`` for the published defaults.
    backend
        ``"numba"`` (compiled loop), ``"numpy"`` (reference) or ``"auto"``; ``None`` for the default, see
        :func:`~glove.orientation.filter.resolve_backend`. Same numbers either way, to rounding.

    Returns
    -------
    (N, 4) or (N, S, 4) quaternions, wxyz sensor to ENU. Invalid samples are skipped as described in
    :class:`~glove.orientation.inputs.Status` (use :meth:`OrientationFilter.run` to get the flags); NaN only before
    a sensor's first valid accelerometer sample.

    Raises
    ------
    ValueError
        On wrong or mismatched shapes, or a rate that is not finite and positive.
    """
    ndim = np.ndim(gyr_rad_s)
    shape = np.shape(gyr_rad_s)
    n_sensors = shape[1] if ndim == 3 else 1
    if ndim not in (2, 3):
        raise ValueError(f"gyr_rad_s must have shape (N, 3) or (N, S, 3), got {shape}")
    result = OrientationFilter(n_sensors, rate_hz, settings, backend).run(gyr_rad_s, acc_m_s2, mag_uT)
    return result.quaternion[:, 0] if ndim == 2 else result.quaternion
