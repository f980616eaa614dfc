"""When a movement starts and ends, from its speed profile: onsets, reaction time, movement time, peak speed.

A movement is found with two thresholds on the movement speed v(t) (:mod:`~assessment.metrics.speed`,
rad/s), as is usual for reaching and finger movements (e.g. Rohrer et al. 2002, J Neurosci 22:8297-8304,
onset at a fraction of peak speed), refined so that the onset is not biased late:

1. **detection** — v rises above ``v_hi = max(rise_fraction · v_peak, min_peak_speed, μ₀ + k_hi σ₀)``,
   where v_peak is the largest speed in the window and μ₀, σ₀ the median and the robust SD
   (1.4826 × median absolute deviation) of the speed during the baseline (the rest before the cue): 10 %
   of the peak confirms a voluntary movement;
2. **onset** — walking back from that crossing to the last sample at which v was still at or below
   ``v_lo = max(start_fraction · v_peak, μ₀ + k_lo σ₀)`` (2 % of the peak, or the noise level), then on
   down the rising flank to its foot, the last local minimum of v. A fixed 10 % threshold alone would
   place the onset of a minimum-jerk movement 0.077 T late (T the movement duration), the 2 % level
   0.037 T late; the foot of the flank is where the movement's speed meets the noise;
3. **end** — the first sample after the peak at which v has fallen to v_lo and stays there for at least
   ``min_pause_s``; shorter dips belong to the same movement (sub-movements of an impaired hand).

Then the onset is refined from the shape of the movement's start (:func:`refine_onset`: a least-squares
fit of a smooth start on the excursion along the movement's own direction), which removes the lateness
of a threshold for slow, small movements. Reaction time = onset - cue, movement time = end - onset,
peak speed = max v between them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ONSET_SHAPE_ERROR_RAD = 0.0337
"""The onset method's own error, as an excursion (rad, about 1.9 deg): its SD in time is this divided by the
speed of the fitted start where the fit ends (:func:`onset_method_sd_s`).

The fit of :func:`refine_onset` assumes a smooth start; an impaired hand's start is slower, smaller and less
regular (corrective strokes, :mod:`glove.motion.impairment`), and the onset errs by more than the noise accounts
for (scripted patients without noise: 4 ms RMS when healthy, 25 ms at impairment 0.85, against a propagated SD
of 3 ms). A misfit of the start's shape is an error in the excursion, which the start's own speed turns into a
time: the same misfit moves the onset of a slow, small start further than that of a quick, large one. The speed
at the end of the fitted span (``refine_fraction`` of the excursion) is what the fit sees of that: median 617
deg/s healthy, 264 at impairment 0.3, 158 at 0.5, 105 at 0.7, 66 at 0.85 (on seeds 0-9; the rise time, which the
previous law squared, only goes from 0.24 to 0.53 s, so it under-covered the most impaired starts and
over-covered healthy ones). Form and constant were chosen on simulated repetitions of seeds 0-9 (fist clench and
index point, 5 each, impairment 0, 0.3, 0.5, 0.7 and 0.85 at 0, 0.25 and 0.5 deg of frame noise, and 20 deg
over 2 s at 0.25 and 0.5 deg: 1520 repetitions) as the SD whose shares of |error| < 1 SD and < 2 SD come closest
to 68 % and 95 % in each case (each weighing the same; squared misses in units of 5 and 3 points): ``k /
speed`` 19.8 against ``k / speed**0.75`` 27.0 and ``k / speed**1.25`` 48.3 (``glove-rehab bench onset-sd --fit``,
which re-chooses the power of the speed), and, in the analysis that chose the form, ``k * rise / amplitude``
42.2 and the previous ``k * rise**2`` 47.1. Held out (seeds 20-29, the same cases): 68 % / 96 % overall (was
66 / 96), healthy 71 / 98 (was 78 / 100), impairment 0.85 70 / 96 (was 56 / 90); ``docs/metrics.md``."""

@dataclass(frozen=True)
class OnsetSettings:
    """Thresholds of movement detection (see the module docstring). Speeds in rad/s, times in s."""

    rise_fraction: float = 0.10
    start_fraction: float = 0.02
    min_peak_speed_rad_s: float = 0.1  # about 6 °/s RMS: slower "movements" are drift, not a response
    k_hi: float = 6.0
    k_lo: float = 3.0
    min_pause_s: float = 0.15
    # Fraction of the excursion up to which the onset is refined by a fit (:func:`refine_onset`; 0: none).
    # Chosen on simulated repetitions (seeds 0-9) among 0.2-0.4; held-out figures in docs/metrics.md.
    refine_fraction: float = 0.3
    # The onset method's own error as an excursion, rad (:func:`onset_method_sd_s`; 0: the noise alone).
    method_error_rad: float = ONSET_SHAPE_ERROR_RAD

    def __post_init__(self) -> None:
        if not 0.0 < self.start_fraction < self.rise_fraction < 1.0:
            raise ValueError("need 0 < start_fraction < rise_fraction < 1")
        if self.min_peak_speed_rad_s <= 0.0 or self.min_pause_s < 0.0 or self.k_lo < 0 or self.k_hi < self.k_lo:
            raise ValueError("thresholds must be positive, min_pause_s >= 0 and k_hi >= k_lo >= 0")
        if not 0.0 <= self.refine_fraction < 1.0:
            raise ValueError("refine_fraction must be in [0, 1)")
        if not self.method_error_rad >= 0.0:
            raise ValueError("method_error_rad must be >= 0")


@dataclass(frozen=True)
class Thresholds:
    """The two speed levels used in one window, rad/s."""

    high_rad_s: float
    low_rad_s: float


@dataclass(frozen=True)
class Movement:
    """One detected movement: sample indices into the window and their times, s; peak speed, rad/s."""

    onset_index: int
    peak_index: int
    end_index: int
    onset_s: float
    peak_speed_s: float
    end_s: float
    peak_speed_rad_s: float

    @property
    def duration_s(self) -> float:
        """Movement time, s: end minus onset."""
        return self.end_s - self.onset_s


def thresholds(speed: np.ndarray, baseline: np.ndarray | None = None,
               settings: OnsetSettings = OnsetSettings()) -> Thresholds:
    """The detection and onset levels for a window's ``speed`` (N,) rad/s and its ``baseline`` speeds (rad/s)."""
    v = np.asarray(speed, dtype=float)
    peak = float(np.max(v)) if v.size else 0.0
    mu = sd = 0.0
    if baseline is not None and np.size(baseline) >= 3:
        # Median and MAD: robust to a filter edge or the tail of an earlier movement in the baseline.
        b = np.asarray(baseline, dtype=float)
        mu = float(np.median(b))
        sd = 1.4826 * float(np.median(np.abs(b - mu)))
    high = max(settings.rise_fraction * peak, settings.min_peak_speed_rad_s, mu + settings.k_hi * sd)
    low = max(settings.start_fraction * peak, mu + settings.k_lo * sd)
    return Thresholds(high_rad_s=high, low_rad_s=min(low, high))


def detect_movements(t_s: np.ndarray, speed: np.ndarray, baseline: np.ndarray | None = None,
                     settings: OnsetSettings = OnsetSettings()) -> list[Movement]:
    """Every movement in a window, in time order.

    Parameters
    ----------
    t_s
        ``(N,)`` sample times, s.
    speed
        ``(N,)`` movement speed, rad/s.
    baseline
        Speeds during rest before the window's cue (sets the noise level), rad/s; ``None`` for none.
    settings
        The thresholds.
    """
    t = np.asarray(t_s, dtype=float)
    v = np.asarray(speed, dtype=float)
    if t.shape != v.shape or t.ndim != 1:
        raise ValueError(f"t_s and speed must be (N,) alike, got {t.shape} and {v.shape}")
    if v.size < 3:
        return []
    th = thresholds(v, baseline, settings)
    quiet = v <= th.low_rad_s
    above = v > th.high_rad_s
    dt = float(np.median(np.diff(t)))
    min_pause = max(1, int(round(settings.min_pause_s / dt)))
    out: list[Movement] = []
    i = 0
    n = v.size
    while True:
        rising = np.flatnonzero(above[i:])
        if rising.size == 0:
            break
        k = i + int(rising[0])
        # Walk back to the last quiet sample before the crossing: the start of the rise.
        quiet_before = np.flatnonzero(quiet[i:k])
        onset = i + int(quiet_before[-1]) if quiet_before.size else i
        # Then down the rising flank to its foot (the local minimum of the speed): the noise level can be a
        # good part of a slow, impaired movement's peak, and the flank keeps rising below it.
        while onset > i and v[onset - 1] < v[onset]:
            onset -= 1
        # The end: the first run of at least min_pause quiet samples after the crossing.
        end = _first_quiet_run(quiet, k, min_pause)
        seg = slice(onset, end + 1)
        peak = onset + int(np.argmax(v[seg]))
        out.append(Movement(onset_index=onset, peak_index=peak, end_index=end, onset_s=float(t[onset]),
                            peak_speed_s=float(t[peak]), end_s=float(t[end]), peak_speed_rad_s=float(v[peak])))
        if end >= n - 1:
            break
        i = end + 1
    return out


def _first_quiet_run(quiet: np.ndarray, start: int, length: int) -> int:
    """Index of the first sample, at or after ``start``, that begins ``length`` quiet samples in a row.

    Returns the last index when there is none (the movement runs to the end of the window).
    """
    n = quiet.size
    run = 0
    for j in range(start, n):
        run = run + 1 if quiet[j] else 0
        if run >= length:
            return j - length + 1
    # A window that ends while the hand is settling: the start of its final quiet stretch, else its end.
    return n - run if run > 0 else n - 1


def reaction_time_s(cue_s: float, movement: Movement | None) -> float:
    """Reaction time, s: movement onset minus the "go" cue; ``nan`` when no movement was detected."""
    return float("nan") if movement is None else movement.onset_s - float(cue_s)


def refine_onset(t_s: np.ndarray, angles_rad: np.ndarray, baseline: np.ndarray, movement: Movement,
                 first_index: int, settings: OnsetSettings = OnsetSettings()) -> int:
    """A movement's onset re-read from the shape of its start, on its own direction of motion.

    A threshold on the speed is late by the time the movement spends below the noise floor: for a slow,
    small movement (20° over 2 s) at 0.5° of frame noise that is about a quarter of a second. Here, with
    ``θ_r`` the median posture at rest (``baseline``) and ``u`` the unit vector from it to the posture at the
    end of the detected movement, the excursion ``p(t) = (θ(t) - θ_r)·u`` (rad) sums the movement of the J
    joints coherently while their noise does not add up (about sqrt(J) more signal to noise than one joint).
    Its raw samples, from the start of the rest to the first time ``p`` (low-passed at 6 Hz) reaches
    ``refine_fraction`` of its value at the end of the movement, are fitted by least squares with

        p(t) = b₀ + b₁ (t - t_first) + c₃ (t - t₀)₊³ + c₄ (t - t₀)₊⁴,

    over every candidate onset ``t₀`` from the cue on; the onset is the ``t₀`` of least squared residual.
    A smooth voluntary movement leaves rest with zero speed and zero acceleration, so its excursion starts
    as a cubic (the minimum-jerk stroke is 10 τ³ - 15 τ⁴ + 6 τ⁵: the quartic term takes its bend); the
    linear term takes the slow drift of a posture at rest. Fits whose movement part is not rising over the
    whole fitted span (``c₃ < 0`` or a negative slope at its end) are not movements and are skipped. Using
    every sample, not a crossing, is what makes it precise.

    Parameters
    ----------
    t_s, angles_rad
        ``(N,)`` s and ``(N, J)`` rad: the window.
    baseline
        ``(N,)`` bool, the samples at rest before the cue.
    movement
        The movement as :func:`detect_movements` found it (indices into the window).
    first_index
        The onset is not placed before this sample (the cue).

    Returns the onset's index into the window (the detected one when there is nothing to refine: no rest,
    a movement of less than 1°, or no admissible fit).
    """
    fit = _onset_fit(t_s, angles_rad, baseline, movement, first_index, settings)
    return movement.onset_index if fit is None else fit.onset_index


@dataclass(frozen=True)
class _OnsetFit:
    """The least-squares fit of :func:`refine_onset` at its best onset: the fitted samples ``tt`` (s) and
    ``sel`` (their indices into the window), the direction ``u`` (J,), the onset ``t0_s`` and its index, and
    the coefficients ``(b0, b1, c3, c4)``."""

    onset_index: int
    t0_s: float
    tt: np.ndarray
    sel: np.ndarray
    u: np.ndarray
    coef: np.ndarray


def _onset_fit(t_s, angles_rad, baseline, movement: Movement, first_index: int,
               settings: OnsetSettings) -> _OnsetFit | None:
    """:func:`refine_onset`'s fit, or None when there is nothing to refine."""
    from assessment.metrics.speed import SEGMENTATION_CUTOFF_HZ, lowpass, sample_rate_hz

    t = np.asarray(t_s, dtype=float)
    a = np.asarray(angles_rad, dtype=float)
    base = np.asarray(baseline, dtype=bool)
    if np.count_nonzero(base) < 5 or not settings.refine_fraction > 0.0:
        return None
    rest = np.median(a[base], axis=0)
    d = a[movement.end_index] - rest
    norm = float(np.linalg.norm(d))
    if not norm >= np.radians(1.0):
        return None
    u = d / norm
    p = (a - rest) @ u
    lo = max(int(first_index), 0)
    smooth = lowpass(p, sample_rate_hz(t), SEGMENTATION_CUTOFF_HZ)
    reached = np.flatnonzero(smooth[lo:movement.end_index + 1] >= settings.refine_fraction * smooth[movement.end_index])
    if reached.size == 0:
        return None
    top = lo + int(reached[0])
    first = int(np.flatnonzero(base)[0])
    sel = np.arange(first, top + 1)
    sel = sel[np.isfinite(p[sel])]
    tt, pp = t[sel], p[sel]
    best, best_t0, best_coef = np.inf, float("nan"), None
    for t0 in t[lo:top + 1]:
        x = np.clip(tt - t0, 0.0, None)
        design = np.column_stack((np.ones_like(x), tt - tt[0], x ** 3, x ** 4))
        coef, *_ = np.linalg.lstsq(design, pp, rcond=None)
        span = float(tt[-1] - t0)
        if not (coef[2] >= 0.0 and 3.0 * coef[2] + 4.0 * coef[3] * span >= 0.0):
            continue  # not a movement that only rises from t0 (e.g. a dip of drift, then the rise)
        r = float(np.sum((design @ coef - pp) ** 2))
        if r < best:
            best, best_t0, best_coef = r, float(t0), coef
    if not np.isfinite(best_t0):
        return None
    return _OnsetFit(int(np.searchsorted(t, best_t0)), best_t0, tt, sel, u, best_coef)


ONSET_ESTIMATED_SD_S = 0.1
"""A reaction time whose SD exceeds this (s) is *estimated*: 100 ms is the accuracy the onset is held to
(issue 11: onset within 100 ms for a slow, small movement), so a larger uncertainty is not a measurement."""


def onset_sd_s(t_s: np.ndarray, angles_rad: np.ndarray, sd_rad: np.ndarray, baseline: np.ndarray,
               movement: Movement, first_index: int, settings: OnsetSettings = OnsetSettings()) -> float:
    """1-SD uncertainty (s) of the onset :func:`refine_onset` gives, from the per-frame SDs of the angles.

    First-order propagation through the least-squares fit: with the fit's model ``p(t; b0, b1, c3, c4, t0)``
    and its Jacobian ``A`` (n, 5) at the solution over the ``n`` fitted samples (``dp/dt0 = -(3 c3 x^2 +
    4 c4 x^3)``, ``x = (t - t0)+``), the covariance of the parameters is ``s^2 (A^T A)^-1`` with ``s`` the RMS
    over the fitted samples of the excursion's per-frame SD, ``sqrt(sum_j u_j^2 sd_j^2)`` (``u`` the fit's
    direction); to its ``t0`` variance is added the grid's, ``dt^2 / 12`` (the onset is one of the sample
    times, ``dt`` the sample period). The errors are taken as independent from frame to frame; an error that
    a whole stretch of frames shares moves the rest level and its drift (``b0``, ``b1``), not the onset, so
    the per-frame SD, which includes such errors, errs on the wide side. Last, the method's own error on the
    shape of the start is added (:func:`onset_method_sd_s`, :data:`ONSET_SHAPE_ERROR_RAD`).

    Parameters
    ----------
    t_s, angles_rad, baseline, movement, first_index, settings
        As :func:`refine_onset`.
    sd_rad
        ``(N, J)`` per-frame SD of the angles, rad.

    Returns ``nan`` when the onset was not refined (a threshold crossing: no fit to propagate through) or
    the fit is degenerate.
    """
    fit = _onset_fit(t_s, angles_rad, baseline, movement, first_index, settings)
    if fit is None:
        return float("nan")
    sd = np.asarray(sd_rad, dtype=float)[fit.sel]
    s_frame = np.sqrt(np.sum((fit.u * sd) ** 2, axis=1))
    s = float(np.sqrt(np.nanmean(s_frame**2)))
    b0, b1, c3, c4 = fit.coef
    x = np.clip(fit.tt - fit.t0_s, 0.0, None)
    jac = np.column_stack((np.ones_like(x), fit.tt - fit.tt[0], x**3, x**4, -(3.0 * c3 * x**2 + 4.0 * c4 * x**3)))
    info = jac.T @ jac
    if not (np.isfinite(s) and np.linalg.cond(info) < 1e14):
        return float("nan")
    dt = float(np.median(np.diff(np.asarray(t_s, dtype=float))))
    method = onset_method_sd_s(start_speed_rad_s(fit), settings.method_error_rad)
    return float(np.sqrt(s**2 * np.linalg.inv(info)[4, 4] + dt**2 / 12.0 + method**2))


def start_speed_rad_s(fit: _OnsetFit) -> float:
    """Speed (rad/s) of the fitted start where the fit ends: ``d/dt (c3 x^3 + c4 x^4)`` at ``x`` = the time
    from the fitted onset to the last fitted sample (``refine_fraction`` of the excursion)."""
    _, _, c3, c4 = fit.coef
    x = float(fit.tt[-1] - fit.t0_s)
    return float(3.0 * c3 * x**2 + 4.0 * c4 * x**3)


def onset_method_sd_s(speed_rad_s: float, error_rad: float = ONSET_SHAPE_ERROR_RAD) -> float:
    """SD (s) of the onset method's own error for a start whose fitted excursion moves at ``speed_rad_s``
    (rad/s, :func:`start_speed_rad_s`) where the fit ends: ``error_rad / speed_rad_s`` (``error_rad``: the
    misfit of the start's shape as an excursion, rad, :data:`ONSET_SHAPE_ERROR_RAD`). Infinite for a start
    that does not move (an onset no fit can place)."""
    error, speed = float(error_rad), float(speed_rad_s)
    if error == 0.0:
        return 0.0
    return error / speed if speed > 0.0 else float("inf")
