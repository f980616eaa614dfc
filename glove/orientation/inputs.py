"""Checking and cleaning the raw IMU arrays before they reach the filter, and the per-frame status flags.

Bad samples never reach the filter as numbers: each one is replaced by zeros and flagged, and the filter skips the
step that needs it (see :class:`Status`). Wrong shapes and rates raise ``ValueError``.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from glove.orientation.settings import OrientationSettings

# Below this norm (uT) a magnetometer sample carries no direction: an absent or dead magnetometer reads zeros.
MAG_MISSING_BELOW_UT = 1e-3
# Below this norm (m/s^2) an accelerometer sample carries no direction (free fall, dead sensor).
ACC_MISSING_BELOW_M_S2 = 1e-3
# Fraction of the full-scale range at which an axis is taken as clipped.
SATURATION_FRACTION = 0.999


class Status(enum.IntFlag):
    """What the filter did with one sensor in one frame (bits of the ``(N, S)`` uint16 status array).

    Fallbacks: ``GYR_INVALID`` (NaN/inf) holds the orientation for that frame and widens its uncertainty;
    ``GYR_SATURATED`` integrates the clipped rate and widens the uncertainty so that gravity and the field pull
    the estimate back quickly; ``ACC_INVALID``/``ACC_SATURATED``/``ACC_REJECTED`` skip the gravity observation;
    ``MAG_INVALID``/``MAG_SATURATED``/``MAG_DISTURBED`` skip the heading observation; ``MAG_MISSING`` (no
    magnetometer, or an all-zero sample) runs that frame as a 6-axis filter, whose heading drifts slowly.
    ``NOT_INITIALISED``: no valid accelerometer sample yet, the output quaternion is NaN.
    """

    OK = 0
    GYR_INVALID = 1 << 0
    GYR_SATURATED = 1 << 1
    ACC_INVALID = 1 << 2
    ACC_SATURATED = 1 << 3
    ACC_REJECTED = 1 << 4
    MAG_INVALID = 1 << 5
    MAG_MISSING = 1 << 6
    MAG_SATURATED = 1 << 7
    MAG_DISTURBED = 1 << 8
    REST = 1 << 9
    NOT_INITIALISED = 1 << 10
    MAG_NEW_FIELD = 1 << 11
    #: Set by the pipeline, not the filter: this IMU's heading came from the hand model at the reference pose and
    #: its magnetometer is not used for the session (``glove.pipeline.heading_anchor``).
    HEADING_FROM_MODEL = 1 << 12
    #: Set by the pipeline: this IMU's heading relative to its parent segment is corrected by a joint's
    #: kinematic constraint (``glove.solver.heading_constraints``).
    HEADING_CONSTRAINED = 1 << 13
    #: Set by the pipeline: this IMU runs without an accelerometer calibration on the offset and scales the session
    #: itself has shown (``glove.calibration.self_acc``).
    ACC_SELF_CALIBRATED = 1 << 14


@dataclass
class Prepared:
    """Cleaned inputs of N frames of S sensors, ready for the filter loop.

    Attributes
    ----------
    gyr_rad_s, acc_g, mag_uT
        (N, S, 3) float64, bad samples replaced by zeros; the accelerometer is divided by gravity.
    gyr_ok, acc_ok, mag_ok
        (N, S) bool, the sample may be used.
    acc_dev_m_s2
        (N, S) ``| |a| - g |``, the size of the linear acceleration seen in the norm.
    mag_norm_uT
        (N, S) norm of the magnetometer sample (0 where not ``mag_ok``).
    gyr_norm_rad_s
        (N, S) norm of the angular rate (0 where not ``gyr_ok``).
    flags
        (N, S) uint16 :class:`Status` bits found in the inputs alone.
    single
        The caller gave (N, 3) arrays (one sensor); results are squeezed back.
    """

    gyr_rad_s: np.ndarray
    acc_g: np.ndarray
    mag_uT: np.ndarray
    gyr_ok: np.ndarray
    acc_ok: np.ndarray
    mag_ok: np.ndarray
    acc_dev_m_s2: np.ndarray
    mag_norm_uT: np.ndarray
    gyr_norm_rad_s: np.ndarray
    flags: np.ndarray
    single: bool


def check_rate(rate_hz: float) -> float:
    """The sample rate as a float; ``ValueError`` unless finite and positive."""
    try:
        rate = float(rate_hz)
    except (TypeError, ValueError):
        raise ValueError(f"rate_hz must be a number, got {rate_hz!r}") from None
    if not np.isfinite(rate) or rate <= 0:
        raise ValueError(f"rate_hz must be finite and positive, got {rate_hz!r}")
    return rate


def _as_frames(name: str, x: object) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.ndim not in (2, 3) or a.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (N, 3) or (N, S, 3), got {a.shape}")
    if a.shape[0] == 0 or (a.ndim == 3 and a.shape[1] == 0):
        raise ValueError(f"{name} is empty: shape {a.shape}")
    return a


def prepare(
    gyr_rad_s: object, acc_m_s2: object, mag_uT: object | None, settings: OrientationSettings,
    compiled: bool = False,
) -> Prepared:
    """Validate shapes, flag and clean bad samples.

    Parameters
    ----------
    gyr_rad_s, acc_m_s2
        (N, 3) or (N, S, 3): angular rate in rad/s and specific force in m/s^2 (+g on the up axis at rest).
    mag_uT
        Same shape in uT, or ``None`` for a 6-axis filter.
    settings
        Supplies gravity and the full-scale ranges.
    compiled
        Screen the samples in one compiled pass (:mod:`glove.orientation.inputs_numba`, the same numbers bit
        for bit) rather than in numpy; the numba backend's choice.

    Raises
    ------
    ValueError
        On wrong or mismatched shapes.
    """
    gyr = _as_frames("gyr_rad_s", gyr_rad_s)
    acc = _as_frames("acc_m_s2", acc_m_s2)
    if acc.shape != gyr.shape:
        raise ValueError(f"acc_m_s2 shape {acc.shape} differs from gyr_rad_s shape {gyr.shape}")
    if mag_uT is None:
        mag = np.zeros_like(gyr)
    else:
        mag = _as_frames("mag_uT", mag_uT)
        if mag.shape != gyr.shape:
            raise ValueError(f"mag_uT shape {mag.shape} differs from gyr_rad_s shape {gyr.shape}")
    single = gyr.ndim == 2
    if single:
        gyr, acc, mag = gyr[:, None, :], acc[:, None, :], mag[:, None, :]
    if compiled:
        return _prepare_compiled(gyr, acc, mag, settings, single)

    flags = np.zeros(gyr.shape[:2], dtype=np.uint16)

    def screen(
        x: np.ndarray, full_scale: float, invalid: Status, saturated: Status
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        finite = np.isfinite(x).all(axis=-1)
        clean = np.where(finite[..., None], x, 0.0)
        clipped = (np.abs(clean) >= SATURATION_FRACTION * full_scale).any(axis=-1)
        flags[~finite] |= np.uint16(invalid)
        flags[clipped] |= np.uint16(saturated)
        return clean, finite, clipped

    gyr, gyr_finite, gyr_clipped = screen(gyr, settings.gyr_range_rad_s, Status.GYR_INVALID, Status.GYR_SATURATED)
    acc, acc_finite, acc_clipped = screen(acc, settings.acc_range_m_s2, Status.ACC_INVALID, Status.ACC_SATURATED)
    mag, mag_finite, mag_clipped = screen(mag, settings.mag_range_uT, Status.MAG_INVALID, Status.MAG_SATURATED)

    # Norms written out per axis so that one frame and a whole recording round identically.
    acc_norm = np.sqrt(acc[..., 0] ** 2 + acc[..., 1] ** 2 + acc[..., 2] ** 2)
    mag_norm = np.sqrt(mag[..., 0] ** 2 + mag[..., 1] ** 2 + mag[..., 2] ** 2)
    gyr_norm = np.sqrt(gyr[..., 0] ** 2 + gyr[..., 1] ** 2 + gyr[..., 2] ** 2)

    acc_ok = acc_finite & ~acc_clipped & (acc_norm >= ACC_MISSING_BELOW_M_S2)
    flags[acc_finite & (acc_norm < ACC_MISSING_BELOW_M_S2)] |= np.uint16(Status.ACC_INVALID)
    mag_missing = mag_finite & (mag_norm < MAG_MISSING_BELOW_UT)
    flags[mag_missing] |= np.uint16(Status.MAG_MISSING)
    mag_ok = mag_finite & ~mag_clipped & ~mag_missing

    acc_dev = np.abs(acc_norm - settings.gravity_m_s2)
    acc_gated = acc_ok & (acc_dev > settings.acc_gate_m_s2)
    flags[acc_gated] |= np.uint16(Status.ACC_REJECTED)
    acc_ok &= ~acc_gated

    return Prepared(
        gyr_rad_s=gyr,
        acc_g=acc / settings.gravity_m_s2,
        mag_uT=mag,
        gyr_ok=gyr_finite,
        acc_ok=acc_ok,
        mag_ok=mag_ok,
        acc_dev_m_s2=np.where(acc_ok, acc_dev, 0.0),
        mag_norm_uT=np.where(mag_ok, mag_norm, 0.0),
        gyr_norm_rad_s=gyr_norm,
        flags=flags,
        single=single,
    )


_SCREEN_BITS = np.array([Status.GYR_INVALID, Status.GYR_SATURATED, Status.ACC_INVALID, Status.ACC_SATURATED,
                         Status.ACC_REJECTED, Status.MAG_INVALID, Status.MAG_MISSING, Status.MAG_SATURATED],
                        dtype=np.int64)


def _prepare_compiled(gyr: np.ndarray, acc: np.ndarray, mag: np.ndarray, settings: OrientationSettings,
                      single: bool) -> Prepared:
    """:func:`prepare`'s screening in one compiled pass over (N, S, 3) arrays."""
    from glove.orientation.inputs_numba import screen_all

    limits = np.array([SATURATION_FRACTION * settings.gyr_range_rad_s, SATURATION_FRACTION * settings.acc_range_m_s2,
                       SATURATION_FRACTION * settings.mag_range_uT, settings.gravity_m_s2, settings.acc_gate_m_s2,
                       ACC_MISSING_BELOW_M_S2, MAG_MISSING_BELOW_UT])
    shape, plane = gyr.shape, gyr.shape[:2]
    out = Prepared(
        gyr_rad_s=np.empty(shape), acc_g=np.empty(shape), mag_uT=np.empty(shape), gyr_ok=np.empty(plane, bool),
        acc_ok=np.empty(plane, bool), mag_ok=np.empty(plane, bool), acc_dev_m_s2=np.empty(plane),
        mag_norm_uT=np.empty(plane), gyr_norm_rad_s=np.empty(plane), flags=np.empty(plane, np.uint16), single=single,
    )
    screen_all(np.ascontiguousarray(gyr), np.ascontiguousarray(acc), np.ascontiguousarray(mag), limits, _SCREEN_BITS,
               out.gyr_rad_s, out.acc_g, out.mag_uT, out.gyr_ok, out.acc_ok, out.mag_ok, out.acc_dev_m_s2,
               out.mag_norm_uT, out.gyr_norm_rad_s, out.flags)
    return out
