"""The per-frame recurrence of :class:`~glove.orientation.mag_screen.MagScreen` compiled with numba.

On the live path the screen sees a few frames at a time, and its numpy version (about thirty small numpy calls and
two ``scipy.signal.lfilter`` per block, whatever the block's size) cost about 200 us of CPU per frame of the
reduced layout's ~1 ms. :func:`screen_frames` runs the same tests as one compiled loop over frames and sensors, on
state arrays it updates in place, so a block of any size (one frame, or a whole recording) costs a few
microseconds of call overhead plus the arithmetic.

It follows the numpy path term by term (the same formulas in the same order: ``|m|`` as ``sqrt((x^2 + y^2) +
z^2)``, each first-order low-pass as ``y = b x + lam y_prev`` the way ``lfilter`` evaluates it), so the features
agree to rounding and the flags exactly (``tests/glove/test_mag_screen_numba.py`` checks both on real BROAD trials
and a simulated disturbed session, in blocks of random sizes). :mod:`glove.orientation.mag_screen` stays the
readable reference: the comments there explain the tests, this file only follows them.

State, per sensor (S,), carried between calls:

- ``rate_z``: the rate filter's delayed term; ``prev_norm``: the previous frame's norm (NaN where it was missing,
  so the step after a gap counts as no change, as in one block);
- ``acc_z`` (S, 3): the accelerometer running mean's delayed term, ``acc_started`` (1,) whether it has begun
  (it starts at the first frame, ``z = lam a_0``);
- ``since_bad``, ``since_dip_bad``: frames since the last failed norm/rate and dip test.

``cache=True`` keeps the machine code in ``__pycache__``; :func:`load_compiled_code` loads it before a session
needs it (the pipeline's constructor, through :class:`MagScreen`'s).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: Indices into the kernel's ``params`` vector.
P_DT, P_RATE_LAM, P_ACC_LAM, P_GRAVITY, P_STILL_ACC, P_STILL_GYR, P_RATE_MAX, P_DIP_REF, P_DIP_TOL, P_HOLD, \
    P_DIP_HOLD = range(11)
N_PARAMS = 11


@njit(cache=True, nogil=True)
def _norm3(x: float, y: float, z: float) -> float:
    return math.sqrt(x * x + y * y + z * z)


@njit(cache=True, nogil=True)
def screen_frames(  # noqa: PLR0913, PLR0912, PLR0915 - one flat signature keeps the call cheap and the types fixed
    gyr: np.ndarray,
    acc: np.ndarray,
    mag: np.ndarray,
    field: np.ndarray,
    calibrated: np.ndarray,
    norm_band: np.ndarray,
    params: np.ndarray,
    rate_z: np.ndarray,
    prev_norm: np.ndarray,
    acc_z: np.ndarray,
    acc_started: np.ndarray,
    since_bad: np.ndarray,
    since_dip_bad: np.ndarray,
    ok: np.ndarray,
    norm_dev: np.ndarray,
    dip: np.ndarray,
    rate: np.ndarray,
    flags: np.ndarray,
    do_features: bool,
    do_classify: bool,
) -> None:
    """Features and/or flags of N frames of S sensors, in place.

    Parameters
    ----------
    gyr, acc, mag : (N, S, 3) rad/s, m/s^2, uT (read only with ``do_features``).
    field : (S,) calibrated norm, uT; calibrated : (S,) bool; norm_band : (S,) the norm test's band, fraction.
    params : (N_PARAMS,) the settings (``P_*``); ``P_DIP_REF`` NaN: no dip test.
    rate_z, prev_norm, acc_z, acc_started, since_bad, since_dip_bad : the state (module docstring), updated.
    ok, norm_dev, dip, rate : (N, S) the features: written with ``do_features``, else read by the tests.
    flags : (N, S) bool, written with ``do_classify``.
    """
    n = ok.shape[0]
    n_sensors = ok.shape[1]
    dt = params[P_DT]
    rate_lam = params[P_RATE_LAM]
    rate_b = 1.0 - rate_lam
    acc_lam = params[P_ACC_LAM]
    acc_b = 1.0 - acc_lam
    gravity = params[P_GRAVITY]
    still_acc = params[P_STILL_ACC]
    still_gyr = params[P_STILL_GYR]
    rate_max = params[P_RATE_MAX]
    dip_ref = params[P_DIP_REF]
    dip_tol = params[P_DIP_TOL]
    hold = params[P_HOLD]
    dip_hold = params[P_DIP_HOLD]
    test_dip = math.isfinite(dip_ref)
    if do_features and n > 0 and not acc_started[0]:
        for s in range(n_sensors):
            for i in range(3):
                a = acc[0, s, i]
                acc_z[s, i] = acc_lam * (a if math.isfinite(a) else 0.0)
        acc_started[0] = True
    for k in range(n):
        for s in range(n_sensors):
            if do_features:
                m0, m1, m2 = mag[k, s, 0], mag[k, s, 1], mag[k, s, 2]
                norm = _norm3(m0, m1, m2)
                good = math.isfinite(norm) and norm > 0.0
                f = field[s] if calibrated[s] else 1.0
                ok[k, s] = good
                norm_dev[k, s] = norm / f - 1.0 if good else 0.0
                filled = norm if good else math.nan
                step = abs(filled - prev_norm[s]) / dt
                if not math.isfinite(step):
                    step = 0.0
                r = rate_b * step + rate_z[s]
                rate_z[s] = rate_lam * r
                rate[k, s] = r
                prev_norm[s] = filled
                a0, a1, a2 = acc[k, s, 0], acc[k, s, 1], acc[k, s, 2]
                d0 = a0 - (acc_b * (a0 if math.isfinite(a0) else 0.0) + acc_z[s, 0])
                d1 = a1 - (acc_b * (a1 if math.isfinite(a1) else 0.0) + acc_z[s, 1])
                d2 = a2 - (acc_b * (a2 if math.isfinite(a2) else 0.0) + acc_z[s, 2])
                for i in range(3):
                    a = acc[k, s, i]
                    acc_z[s, i] = acc_lam * (acc_b * (a if math.isfinite(a) else 0.0) + acc_z[s, i])
                acc_norm = _norm3(a0, a1, a2)
                quiet = (abs(acc_norm - gravity) < still_acc and _norm3(d0, d1, d2) < still_acc
                         and _norm3(gyr[k, s, 0], gyr[k, s, 1], gyr[k, s, 2]) < still_gyr)
                if good and quiet:
                    num = -(m0 * a0 + m1 * a1 + m2 * a2)
                    c = num / (norm * acc_norm)
                    # np.clip passes NaN through; arcsin then gives NaN, as in field_dip.
                    if c < -1.0:
                        c = -1.0
                    elif c > 1.0:
                        c = 1.0
                    dip[k, s] = math.asin(c) if math.isfinite(c) else math.nan
                else:
                    dip[k, s] = math.nan
            if do_classify:
                good = ok[k, s]
                bad = (not calibrated[s]) or (good and (abs(norm_dev[k, s]) > norm_band[s] or rate[k, s] > rate_max))
                since_bad[s] = 0 if bad else since_bad[s] + 1
                dip_bad = test_dip and good and abs(dip[k, s] - dip_ref) > dip_tol
                since_dip_bad[s] = 0 if dip_bad else since_dip_bad[s] + 1
                flags[k, s] = since_bad[s] <= hold or since_dip_bad[s] <= dip_hold


def load_compiled_code() -> None:
    """Load :func:`screen_frames` from numba's cache now (compiling it on a machine's first run), on throwaway
    state, so a live session does not pay it on its first block."""
    z1 = np.zeros(1)
    zf = np.zeros((1, 1))
    x = np.zeros((1, 1, 3))
    params = np.zeros(N_PARAMS)
    params[P_DT] = 1.0
    params[P_DIP_REF] = math.nan
    screen_frames(x, x, x, np.ones(1), np.ones(1, dtype=np.bool_), z1, params, z1.copy(), z1.copy(), np.zeros((1, 3)),
                  np.zeros(1, dtype=np.bool_), np.zeros(1, dtype=np.int64), np.zeros(1, dtype=np.int64),
                  np.zeros((1, 1), dtype=np.bool_), zf.copy(), zf.copy(), zf.copy(), np.zeros((1, 1), dtype=np.bool_),
                  True, True)
