"""The calibration session's steps followed live from the samples, as the GUI wizard shows them, free of Qt.

The steps (:data:`~glove.calibration.problems.STEPS`, the order of :mod:`glove.simulator.calibration_motion`):

1. ``still``: the hand still on the table (gyroscope bias), for :data:`STILL_TARGET_S`;
2. ``poses``: six static poses, each axis of the hand up and down (accelerometer), counted as still periods
   whose gravity direction differs by :data:`NEW_POSE_DEG` from every pose before;
3. ``figure_eight``: a slow figure-eight (magnetometer), progress as the fraction of directions the palm
   sensor's field has covered, against the calibration's own coverage threshold (only field vectors at least
   :data:`MIN_FIELD_UT` from the samples' centre count: a hand held still covers nothing);
4. ``reference``: flat and still again, for :data:`REFERENCE_TARGET_S`.

Still means what :mod:`glove.calibration.session` means (the thresholds of :mod:`glove.calibration.still`),
judged on a window ending at each sample instead of a centred one, cheaply: running figures, a coverage check
twice a second. The calibration itself is computed afterwards from the whole recording
(:func:`glove.calibration.session.calibrate_session`).
"""

from __future__ import annotations

from collections import deque

import numpy as np

from glove.calibration.coverage import sphere_coverage
from glove.calibration.magnetometer import MIN_COVERAGE
from glove.calibration.problems import STEPS
from glove.calibration.still import MIN_STILL_S, STILL_GYR_RAD_S, STILL_RATE_RAD_S, STILL_WINDOW_S

STILL_TARGET_S = 4.0
REFERENCE_TARGET_S = 2.5
N_POSES = 6
NEW_POSE_DEG = 45.0
# A pose counts once it has been still this long: what calibrate_session keeps of a still period (its
# MIN_STILL_S) plus some of the edges it trims.
POSE_HELD_S = MIN_STILL_S + 0.6
# Half the weakest geomagnetic field at the earth's surface (about 22 uT): a field vector closer than this to
# the centre of the samples is noise or a turn too small to count as a direction of the figure-eight.
MIN_FIELD_UT = 11.0


class WizardSteps:
    """Which step of the calibration session the hand is in, and how far along each step is.

    Parameters
    ----------
    rate_hz : the glove's frame rate, Hz.
    palm : index of the palm sensor (its gravity direction counts the poses, its field the figure-eight).

    Attributes
    ----------
    step : index into :data:`STEPS` of the current step.
    progress : (4,) fraction done of each step, 0..1.
    done : the final step is complete.
    reference_start : frame (counted from the first fed) where the final flat-and-still step began.
    """

    def __init__(self, rate_hz: float, palm: int):
        self.rate_hz = float(rate_hz)
        self.palm = int(palm)
        self.window = max(3, int(round(STILL_WINDOW_S * self.rate_hz)))
        self.step = 0
        self.progress = [0.0] * len(STEPS)
        self.done = False
        self.reference_start = 0
        self.poses: list[np.ndarray] = []
        self._gyr_window: deque = deque()
        self._bias: np.ndarray | None = None
        self._run_gyr = None
        self._still_run_s = 0.0
        self._still_start_frame = 0
        self._run_counted = False
        self._run_acc = np.zeros(3)
        self._run_n = 0
        self._mag: list[np.ndarray] = []
        self._mag_since_check = 0
        self._n = 0

    @property
    def poses_found(self) -> int:
        return len(self.poses)

    def feed(self, gyr_rad_s: np.ndarray, acc_m_s2: np.ndarray, mag_uT: np.ndarray) -> list[int]:
        """Follow ``n`` more samples, each (n, S, 3) in SI units; returns the indices of the steps begun.

        Once :attr:`done`, the rest of the chunk is not followed.
        """
        begun: list[int] = []
        dt = 1.0 / self.rate_hz
        for i in range(len(gyr_rad_s)):
            self._gyr_window.append(gyr_rad_s[i])
            if len(self._gyr_window) > self.window:
                self._gyr_window.popleft()
            still = self._is_still()
            if still:
                if self._still_run_s == 0.0:
                    self._still_start_frame = self._n
                    self._run_acc[:] = 0.0
                    self._run_gyr = np.zeros_like(gyr_rad_s[i])
                    self._run_n = 0
                    self._run_counted = False
                self._still_run_s += dt
                self._run_acc += acc_m_s2[i, self.palm]
                self._run_gyr += gyr_rad_s[i]
                self._run_n += 1
            else:
                self._still_run_s = 0.0
            self._n += 1
            before = self.step
            self._advance(still)
            if self.step != before and self.step < len(STEPS):
                begun.append(self.step)
            if self.done:
                break
        if self.step == 2:
            self._mag.append(mag_uT[:, self.palm])
            self._mag_since_check += len(mag_uT)
            if self._mag_since_check >= self.rate_hz / 2:
                self._mag_since_check = 0
                self.progress[2] = min(1.0, self._coverage() / MIN_COVERAGE)
        return begun

    def _is_still(self) -> bool:
        if len(self._gyr_window) < self.window:
            return False
        w = np.asarray(self._gyr_window)  # (window, S, 3)
        rms = np.sqrt(np.sum(np.var(w, axis=0), axis=-1))  # (S,)
        if not np.all(rms < STILL_GYR_RAD_S):
            return False
        if self._bias is not None:
            return bool(np.all(np.linalg.norm(w[-1] - self._bias, axis=-1) < STILL_RATE_RAD_S))
        return True

    def _coverage(self) -> float:
        m = np.concatenate(self._mag)[:: 5]
        centre = (m.max(axis=0) + m.min(axis=0)) / 2.0  # a rough hard-iron centre, enough to follow progress
        d = m - centre
        # Only field vectors well away from that centre are directions: a hand held still gives a small ball of
        # noise around its own middle, which points everywhere and once counted as a full figure-eight (the
        # wizard then took the last static pose for the final flat pose).
        d = d[np.linalg.norm(d, axis=1) >= MIN_FIELD_UT]
        return sphere_coverage(d) if len(d) else 0.0

    def _advance(self, still: bool) -> None:
        if self.step == 0:
            self.progress[0] = min(1.0, self._still_run_s / STILL_TARGET_S)
            if self.progress[0] >= 1.0:
                self.poses.append(self._run_acc / max(self._run_n, 1))  # the flat pose is the first one
                self._bias = self._run_gyr / max(self._run_n, 1)
                self._run_counted = True
                self.progress[1] = len(self.poses) / N_POSES
                self.step = 1
        elif self.step == 1:
            if still and not self._run_counted and self._still_run_s >= POSE_HELD_S:
                g = self._run_acc / max(self._run_n, 1)
                self._run_counted = True
                if all(_angle_deg(g, p) > NEW_POSE_DEG for p in self.poses):
                    self.poses.append(g)
                    self.progress[1] = len(self.poses) / N_POSES
                    if len(self.poses) >= N_POSES:
                        self.step = 2
        elif self.step == 2:
            if self.progress[2] >= 1.0 and still and self._still_run_s >= 0.5:
                self.step = 3
                self.reference_start = self._still_start_frame
        elif self.step == 3:
            if still:
                self.progress[3] = min(1.0, self._still_run_s / REFERENCE_TARGET_S)
                if self.progress[3] >= 1.0:
                    self.reference_start = self._still_start_frame
                    self.done = True
            else:
                self.progress[3] = 0.0


def _angle_deg(a: np.ndarray, b: np.ndarray) -> float:
    c = float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b) + 1e-12))
    return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))
