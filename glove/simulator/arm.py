"""Where the palm is in the room: a forearm resting on a table, the wrist, and their small natural motion.

The fingers are not the only thing that moves: the forearm sways a little and the wrist flexes and
deviates, so every IMU, the palm's included, sees rotation and linear acceleration. While the session's
reference pose is held the arm is nearly still (physiological micro-motion only); the sway fades in after.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from glove import quaternion as quat
from glove.hand_model.handedness import F

# The left arm's mirror plane in the room: the vertical plane through north (keeps gravity and the field).
_EARTH_MIRROR = np.diag([-1.0, 1.0, 1.0])


@dataclass(frozen=True)
class ArmMotionSettings:
    """Magnitudes of the arm's own motion (model choices, sized for a forearm resting on a table)."""

    sway_rotation_deg: float = 3.0  # peak of each axis's slow rotation
    sway_translation_mm: float = 8.0  # peak of each axis's slow displacement
    sway_band_hz: tuple[float, float] = (0.05, 0.5)
    still_fraction: float = 0.02  # sway left while the reference pose is held
    fade_in_s: float = 1.5
    table_height_m: float = 0.75


def _smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x))  # C2-continuous: keeps acceleration continuous


class ArmMotion:
    """Palm pose in the earth frame (ENU) as a smooth function of time.

    Parameters
    ----------
    rng : random source for the heading and the sway.
    still_until_s : the sway stays at ``still_fraction`` until then (the reference pose).
    wrist_t_s, wrist_rad : (M,), (M, 2) wrist flexion (palmar positive) and radial deviation, or None.
    palm_path : optional function of time ``t (M,) -> (M, 4)`` giving a large, deliberate rotation of the
        forearm (for example a calibration figure-eight), applied after the heading and before the sway.
    side : ``'right'`` or ``'left'``, the hand's side. A left arm moves as the mirror image of the right
        arm of the same random draws across the vertical plane through north (earth x -> -x, which keeps
        gravity and the earth's field), with the palm frame of a left hand (x distal, y ulnar, z dorsal,
        ``glove.hand_model.handedness``): ``R_left = F_e R_right F``. Its wrist flexes about +y as the right's does and
        deviates radially about -z. A random heading is mirrored with it (``pi - heading``); a given
        ``heading_rad`` is where the left forearm points.
    """

    def __init__(
        self,
        rng: np.random.Generator,
        still_until_s: float,
        wrist_t_s: np.ndarray | None = None,
        wrist_rad: np.ndarray | None = None,
        settings: ArmMotionSettings = ArmMotionSettings(),
        heading_rad: float | None = None,
        palm_path=None,
        side: str = "right",
    ) -> None:
        self.settings = settings
        self._left = side == "left"
        if heading_rad is not None:
            heading = float(heading_rad)
        else:
            drawn = float(rng.uniform(0, 2 * np.pi))
            heading = float(np.mod(np.pi - drawn, 2 * np.pi)) if self._left else drawn
        self.heading_rad = heading  # where this forearm points, radians from east towards north
        self.still_until_s = float(still_until_s)
        lo, hi = settings.sway_band_hz
        k = 3  # components per axis: a sum of incommensurate sines looks irregular
        self._freq = rng.uniform(lo, hi, (2, 3, k))
        self._phase = rng.uniform(0, 2 * np.pi, (2, 3, k))
        weights = rng.uniform(0.5, 1.0, (2, 3, k))
        weights /= weights.sum(axis=-1, keepdims=True)
        self._amp = weights * np.array(
            [np.radians(settings.sway_rotation_deg), settings.sway_translation_mm * 1e-3]
        )[:, None, None]
        self._origin = np.array([0.0, 0.0, settings.table_height_m + 0.05])
        self._palm_path = palm_path
        self._wrist = None
        if wrist_rad is not None:
            self._wrist = CubicSpline(np.asarray(wrist_t_s, float), np.asarray(wrist_rad, float), axis=0)

    def with_wrist(self, wrist_t_s, wrist_rad) -> "ArmMotion":
        """The same arm (heading, sway, path) moving the wrist along ``wrist_rad`` (M, 2) at ``wrist_t_s`` (M,),
        or with the wrist at rest when ``wrist_rad`` is None."""
        other = copy.copy(self)
        other._wrist = None
        if wrist_rad is not None:
            other._wrist = CubicSpline(np.asarray(wrist_t_s, float), np.asarray(wrist_rad, float), axis=0)
        return other

    def _envelope(self, t: np.ndarray) -> np.ndarray:
        s = self.settings
        return s.still_fraction + (1 - s.still_fraction) * _smoothstep((t - self.still_until_s) / s.fade_in_s)

    def _sway(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        arg = 2 * np.pi * self._freq[None] * t[:, None, None, None] + self._phase[None]
        s = np.sum(self._amp[None] * np.sin(arg), axis=-1) * self._envelope(t)[:, None, None]
        return s[:, 0], s[:, 1]  # rotation vectors (M, 3) rad, displacements (M, 3) m

    def palm_pose(self, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Palm orientation (M, 3, 3) earth <- palm and wrist centre position (M, 3) in metres at ``t_s``."""
        t = np.asarray(t_s, dtype=float)
        rotvec, disp = self._sway(t)
        # A left arm: the mirror image (earth x -> -x, palm y -> -y) of the right arm pointing at pi - heading.
        psi = np.pi - self.heading_rad if self._left else self.heading_rad
        heading = quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), np.full(t.shape, psi))
        if self._palm_path is not None:
            heading = quat.multiply(heading, self._palm_path(t))
        q = quat.multiply(heading, quat.from_rotation_vector(rotvec))
        if self._wrist is not None:
            w = self._wrist(t)
            flex = quat.from_axis_angle(np.array([0.0, 1.0, 0.0]), w[:, 0])
            dev = quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), w[:, 1])
            q = quat.multiply(q, quat.multiply(flex, dev))
        r, p = quat.to_matrix(q), self._origin + disp
        if self._left:
            r = _EARTH_MIRROR @ r @ F
            p = p @ _EARTH_MIRROR
        return r, p
