"""Finding the still reference pose at the start of a stream, causally.

A frame is *still* when, over the half second ending at it, every IMU's angular rate and specific force vary
little about their means (a gyroscope bias does not count). The reference window is the first run of still
frames that lasts :attr:`ReferenceSettings.min_s`; it ends at the first frame that is not still, or when it has
lasted :attr:`ReferenceSettings.max_s`. Each decision uses only frames up to the one it is about, so a stream
fed frame by frame finds the same window as the whole recording at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ReferenceSettings:
    """Still detection for the reference pose (model choices, as the calibration session's)."""

    window_s: float = 0.5
    gyr_rms_rad_s: float = 0.03
    acc_rms_m_s2: float = 0.15
    min_s: float = 1.0
    max_s: float = 3.0
    give_up_s: float = 20.0  # no reference pose by then: the session cannot be aligned


def causal_still(gyr_rad_s: np.ndarray, acc_m_s2: np.ndarray, rate_hz: float,
                 settings: ReferenceSettings) -> np.ndarray:
    """(N,) bool: the whole glove still over the window ending at each frame (False for the first frames).

    Parameters
    ----------
    gyr_rad_s, acc_m_s2 : (N, S, 3); NaN (a missing sample) makes its window not still.
    """
    w = max(2, int(round(settings.window_s * rate_hz)))
    n = gyr_rad_s.shape[0]
    out = np.zeros(n, dtype=bool)
    if n < w:
        return out

    def rms_about_mean(x: np.ndarray) -> np.ndarray:
        # Rolling sums over the last w frames from cumulative sums: var = E[x²] - E[x]², summed over axes.
        c1 = np.cumsum(np.concatenate((np.zeros((1,) + x.shape[1:]), x)), axis=0)
        c2 = np.cumsum(np.concatenate((np.zeros((1,) + x.shape[1:]), x * x)), axis=0)
        s1 = (c1[w:] - c1[:-w]) / w
        s2 = (c2[w:] - c2[:-w]) / w
        return np.sqrt(np.maximum(np.sum(s2 - s1 * s1, axis=-1), 0.0))  # (N - w + 1, S)

    with np.errstate(invalid="ignore"):
        still = ((rms_about_mean(gyr_rad_s) < settings.gyr_rms_rad_s)
                 & (rms_about_mean(acc_m_s2) < settings.acc_rms_m_s2))
    out[w - 1 :] = np.all(still, axis=1)
    return out


def find_reference(still: np.ndarray, rate_hz: float, settings: ReferenceSettings, final: bool = False) -> slice | None:
    """The reference window in frames, decided as soon as the data allow; None while undecided.

    The window starts where the first qualifying still run starts (minus the detector's window, which was
    still too) and stops at the first non-still frame after ``min_s`` or after ``max_s``. With ``final`` the
    stream has ended: a still run that reaches its end counts once it lasts ``min_s``.
    """
    min_n = int(round(settings.min_s * rate_hz))
    max_n = int(round(settings.max_s * rate_hz))
    lead = max(2, int(round(settings.window_s * rate_hz))) - 1
    n = still.size
    k = 0
    while k < n:
        if not still[k]:
            k += 1
            continue
        start = k
        while k < n and still[k] and k - start < max_n:
            k += 1
        length = k - start
        if length >= max_n or (k < n and length >= min_n):
            return slice(max(0, start - lead), k)
        if k >= n:
            if final and length >= min_n:
                return slice(max(0, start - lead), k)
            return None  # a still run in progress: wait for more frames
    return None


def first_reference(gyr_rad_s: np.ndarray, acc_m_s2: np.ndarray, rate_hz: float, settings: ReferenceSettings,
                    final: bool = False) -> slice | None:
    """``find_reference(causal_still(gyr_rad_s, acc_m_s2, ...), ...)`` without the still test of every frame.

    The reference pose comes in the first seconds; a batch reprocessing hands over the whole recording. Both
    functions are causal (the still test of a frame reads its window only, and its rolling sums are running
    sums, whose first values do not depend on what follows), so the test runs on a first stretch, then on one
    twice as long ..., until a decision falls inside the stretch: the same window as on every frame.
    """
    n = gyr_rad_s.shape[0]
    stretch = int(round(rate_hz * max(8.0, 2.0 * (settings.max_s + settings.window_s))))
    while True:
        m = min(n, stretch)
        last = m == n
        window = find_reference(causal_still(gyr_rad_s[:m], acc_m_s2[:m], rate_hz, settings), rate_hz, settings,
                                final=final and last)
        # A window is decided by frames before the stretch's end; None on a stretch that is not all: undecided.
        if window is not None or last:
            return window
        stretch *= 2
