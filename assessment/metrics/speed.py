"""Angular velocity and movement speed from joint angles: the signal every timing metric is read from.

Joint angles from the glove carry sensor noise and physiological tremor (8-12 Hz). Voluntary finger movements
have almost all their power below 5 Hz, so the angles are low-pass filtered (zero-phase Butterworth, so no
delay is added) before they are differentiated. One number per sample summarises how fast the hand moves:
the root mean square of the angular speeds of the joints a gesture uses,

    v(t) = sqrt( (1/J) Σ_j ω_j(t)² )      [rad/s],

which does not depend on how many joints take part (a fist uses 12 flexions, index point 9).
"""

from __future__ import annotations

import numpy as np

# Low-pass corner for the speed used in segmentation and timing, Hz: above voluntary finger movement
# (< 5 Hz) and below physiological tremor (8-12 Hz), which would otherwise mask movement onsets.
SEGMENTATION_CUTOFF_HZ = 6.0
# Low-pass corner for the speed used in smoothness (SPARC), Hz: the same as SPARC's own upper frequency bound
# (Balasubramanian et al. 2015), so the filter removes only what SPARC ignores anyway.
SMOOTHNESS_CUTOFF_HZ = 10.0


def lowpass(x: np.ndarray, rate_hz: float, cutoff_hz: float, order: int = 2) -> np.ndarray:
    """Zero-phase Butterworth low-pass of ``x`` (N, ...) along axis 0.

    ``order`` is the order of the one-way design; forward-backward filtering doubles it. The signal is
    returned unchanged when the cutoff is at or above 0.9 × Nyquist (nothing to remove) or when it is too
    short to filter without edge effects dominating (fewer than 4 × 3·order samples).
    """
    # scipy.signal is imported here, when a signal is filtered: it takes about half a second, which
    # ``history`` and the other commands that read stored figures only would pay for nothing.
    from scipy.signal import butter, sosfiltfilt

    x = np.asarray(x, dtype=float)
    if cutoff_hz >= 0.45 * rate_hz or x.shape[0] < 12 * order:
        return x.copy()
    sos = butter(order, cutoff_hz, btype="low", fs=rate_hz, output="sos")
    return sosfiltfilt(sos, x, axis=0)


def sample_rate_hz(t_s: np.ndarray) -> float:
    """Rate of a uniformly sampled time base ``t_s`` (N,) s, from its median step (robust to one gap)."""
    t = np.asarray(t_s, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(f"need at least two sample times, got shape {t.shape}")
    dt = float(np.median(np.diff(t)))
    if not dt > 0.0:
        raise ValueError("sample times must increase")
    return 1.0 / dt


def angular_velocity(t_s: np.ndarray, angles_rad: np.ndarray, cutoff_hz: float = SEGMENTATION_CUTOFF_HZ) -> np.ndarray:
    """``(N, J)`` angular velocity, rad/s, of joint angles ``(N, J)`` rad sampled at times ``t_s`` (N,) s.

    Low-pass at ``cutoff_hz`` (zero phase), then central differences on the real time stamps.
    """
    t = np.asarray(t_s, dtype=float)
    a = np.asarray(angles_rad, dtype=float)
    if a.ndim != 2 or a.shape[0] != t.shape[0]:
        raise ValueError(f"angles must be (N, J) with N = {t.shape[0]}, got {a.shape}")
    if t.size < 2:
        return np.zeros_like(a)
    return np.gradient(lowpass(a, sample_rate_hz(t), cutoff_hz), t, axis=0)


def movement_speed(omega_rad_s: np.ndarray) -> np.ndarray:
    """``(N,)`` RMS angular speed over the joints, rad/s, of angular velocities ``(N, J)`` rad/s."""
    w = np.asarray(omega_rad_s, dtype=float)
    return np.sqrt(np.mean(w * w, axis=1))


PEAK_SPEED_ESTIMATED_FRACTION = 0.1
"""A peak speed whose SD exceeds this fraction of it is *estimated*. A tenth is a choice, not a measurement: a
change of peak speed between sessions smaller than that is not one a therapist would act on, so an
uncertainty above it would let noise pass for progress."""


def velocity_sd(t_s: np.ndarray, sd_rad: np.ndarray, index: int, cutoff_hz: float = SEGMENTATION_CUTOFF_HZ,
                half_window_s: float = 1.0) -> np.ndarray:
    """``(J,)`` 1-SD uncertainty, rad/s, of :func:`angular_velocity` at sample ``index``, from the per-frame SDs
    ``sd_rad`` (N, J) rad of the angles, taken as independent from frame to frame.

    The angular velocity at a sample is a linear combination of the angles, ``omega_j(k) = sum_m h_km
    theta_j(m)`` (the zero-phase low-pass, then central differences over the sample period), so its variance
    is ``sum_m h_km^2 sd_j(m)^2``. The weights ``h_k`` are read by passing unit impulses through the same
    filter, within ``half_window_s`` of the sample (the 6 Hz filter's response has died out well before 1 s).
    White errors are the ones the speed sees most: an error that changes only as slowly as the posture does
    moves the speed by about its change over the movement divided by the movement's duration, less than this
    for any movement longer than a fifth of a second.
    """
    t = np.asarray(t_s, dtype=float)
    sd = np.asarray(sd_rad, dtype=float)
    n = t.size
    if sd.ndim != 2 or sd.shape[0] != n or not 0 <= index < n:
        raise ValueError(f"sd_rad must be (N, J) with N = {n} and index in [0, N), got {sd.shape}, {index}")
    w = int(np.ceil(half_window_s * sample_rate_hz(t)))
    lo, hi = max(0, index - w), min(n, index + w + 1)
    impulses = np.zeros((n, hi - lo))
    impulses[np.arange(lo, hi), np.arange(hi - lo)] = 1.0
    h = angular_velocity(t, impulses, cutoff_hz)[index]  # (hi - lo,): weight of each sample on omega(index)
    return np.sqrt(np.nansum((h[:, None] * sd[lo:hi]) ** 2, axis=0))


def speed_sd(omega_rad_s: np.ndarray, omega_sd_rad_s: np.ndarray) -> float:
    """1-SD uncertainty, rad/s, of :func:`movement_speed` at one sample from its angular velocities ``(J,)``
    rad/s and their SDs ``(J,)`` rad/s (independent between joints): first order, ``dv/domega_j = omega_j /
    (J v)``; at zero speed, where the first order fails, the RMS of the errors alone, ``sqrt(mean_j sd_j^2)``."""
    w = np.asarray(omega_rad_s, dtype=float)
    s = np.asarray(omega_sd_rad_s, dtype=float)
    v = float(np.sqrt(np.mean(w * w)))
    floor = float(np.sqrt(np.mean(s * s)))
    if not v > 0.0:
        return floor
    return float(np.sqrt(np.sum((w / (w.size * v) * s) ** 2)))


def frame_jitter_rad(t_s: np.ndarray, angles_rad: np.ndarray) -> np.ndarray:
    """``(J,)`` the part of the angles' error that changes within a stretch at rest, rad: the robust SD
    (1.4826 MAD) of the residual of each joint about its least-squares line over the stretch ``(N,)`` s,
    ``(N, J)`` rad. What a stretch of frames shares, an offset or a slow drift, is left out (it moves neither
    an onset nor a speed: the onset fit takes the rest level and its drift itself); jitter and fluctuations
    faster than the stretch stay in. ``nan`` per joint with fewer than 5 finite samples."""
    t = np.asarray(t_s, dtype=float)
    a = np.asarray(angles_rad, dtype=float)
    if a.ndim != 2 or a.shape[0] != t.shape[0]:
        raise ValueError(f"angles must be (N, J) with N = {t.shape[0]}, got {a.shape}")
    out = np.full(a.shape[1], np.nan)
    for j in range(a.shape[1]):
        ok = np.isfinite(a[:, j])
        if np.count_nonzero(ok) < 5:
            continue
        x, y = t[ok] - t[ok].mean(), a[ok, j]
        slope = float(x @ (y - y.mean()) / max(float(x @ x), 1e-12))
        r = y - y.mean() - slope * x
        out[j] = 1.4826 * float(np.median(np.abs(r - np.median(r))))
    return out
