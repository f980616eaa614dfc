"""DIP flexion from PIP flexion: the published coupling of active motion, and a curve learnt from a database.

Neither glove layout measures the finger DIPs (no IMU sits on a distal phalanx), so their angles must come
from a model. Two live here:

- :func:`dip_from_pip` and :func:`dip_sd_rad`, the model the solvers use: the linear coupling of *active*
  (unloaded) finger motion, ``theta_DIP = 2/3 theta_PIP``, measured by Rijpkema & Girard 1991 (H. Rijpkema,
  M. Girard, "Computer animation of knowledge-based human grasping", SIGGRAPH '91, Computer Graphics
  25(4):339-348) and used since as the standard intra-finger constraint (J. Lin, Y. Wu, T. S. Huang,
  "Modeling the constraints of human hand motion", IEEE Workshop on Human Motion 2000, 121-126; the glove
  paper, Liu et al. 2019, eq. 29). Its spread is large: Roda-Sales, Sancho-Bru & Vergara 2022 ("Studying
  kinematic linkage of finger joints: estimation of kinematics of distal interphalangeal joints during
  manipulation", PeerJ 10:e14051, doi:10.7717/peerj.14051) fitted linear DIP(PIP) laws on the free motion of
  their subjects and, applied to new recordings, found a mean absolute DIP error of 9 to 17.9 deg per task
  (5.9-13.7 deg with laws fitted on manipulation itself). The SD below is the smallest of those, 9 deg, as
  the standard deviation of a Gaussian error with that mean absolute value: 9 deg x sqrt(pi/2) = 11.3 deg. It
  is the same for every finger and every PIP angle (the study gives no finger-wise or angle-wise spread);
  above :data:`glove.solver.uncertainty.ESTIMATED_SD_RAD`, so a DIP is always shown as estimated.
- :class:`DipCurve`, the synergy model's DIP(PIP) curve learnt from the CyberGlove recordings. Those
  recordings do not measure the DIPs: the glove's software writes each ``<finger>_dip`` column as a fixed
  non-linear function of the same finger's PIP (about 0 below 30 deg of PIP, 22 deg at 80 deg;
  ``docs/cyberglove-mapping.md``). The curve recovers that law (far closer than 2/3 PIP does on held-out
  subjects: figures in ``docs/cyberglove-mapping.md``), so it says only what that glove's software assumed,
  not how fingers move; the solvers no longer use it by default.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from glove.hand_model.joints import FINGERS

DIP_COUPLING = 2.0 / 3.0
"""The coupling of active motion theta_DIP = 2/3 theta_PIP (Rijpkema & Girard 1991; the paper's eq. 29)."""

DIP_COUPLING_SD_RAD = float(np.radians(9.0) * np.sqrt(np.pi / 2.0))
"""Spread of a DIP about the coupling, 1 SD in rad (11.3 deg): Roda-Sales et al. 2022's smallest per-task mean
absolute error of a linear free-motion DIP(PIP) law (9 deg), as a Gaussian SD."""


def _check_finger(finger: str) -> None:
    if finger not in FINGERS:
        raise ValueError(f"finger must be one of {FINGERS}, got {finger!r}")


def dip_from_pip(finger: str, pip_rad) -> np.ndarray:
    """DIP flexion (rad, shape of ``pip_rad``) of ``finger`` that goes with PIP flexion ``pip_rad`` (rad).

    The coupling of active motion, the same for the four fingers (see the module docstring).
    """
    _check_finger(finger)
    return DIP_COUPLING * np.asarray(pip_rad, dtype=float)


def dip_sd_rad(finger: str, pip_rad) -> np.ndarray:
    """1-SD spread (rad, shape of ``pip_rad``) of the true DIP about :func:`dip_from_pip` at a known PIP.

    A solver whose PIP is itself uncertain adds that: ``sd_DIP^2 = dip_sd_rad^2 + (2/3 sd_PIP)^2``.
    """
    _check_finger(finger)
    return np.full(np.shape(pip_rad), DIP_COUPLING_SD_RAD)


@dataclass(frozen=True)
class DipCurve:
    """Piecewise-linear, non-decreasing DIP(PIP) per finger, linear beyond its end knots.

    Attributes
    ----------
    pip_knots_rad : dict of str to np.ndarray, shape (K,)
        Increasing PIP flexion knots per finger (radians).
    dip_knots_rad : dict of str to np.ndarray, shape (K,)
        DIP flexion at each knot (radians), non-decreasing.
    """

    pip_knots_rad: dict[str, np.ndarray]
    dip_knots_rad: dict[str, np.ndarray]

    def __call__(self, finger: str, pip_rad: np.ndarray) -> np.ndarray:
        """DIP flexion (radians, shape of ``pip_rad``) of ``finger`` for PIP flexion ``pip_rad``."""
        x, y = self.pip_knots_rad[finger], self.dip_knots_rad[finger]
        p = np.asarray(pip_rad, dtype=float)
        out = np.interp(p, x, y)
        lo_slope = (y[1] - y[0]) / (x[1] - x[0])
        hi_slope = (y[-1] - y[-2]) / (x[-1] - x[-2])
        out = np.where(p < x[0], y[0] + lo_slope * (p - x[0]), out)
        return np.where(p > x[-1], y[-1] + hi_slope * (p - x[-1]), out)

    def slope(self, finger: str, pip_rad: np.ndarray) -> np.ndarray:
        """Slope d DIP / d PIP (dimensionless, shape of ``pip_rad``): the slope of the segment ``pip_rad`` lies on."""
        x, y = self.pip_knots_rad[finger], self.dip_knots_rad[finger]
        s = np.diff(y) / np.diff(x)
        k = np.clip(np.searchsorted(x, np.asarray(pip_rad, dtype=float), side="right") - 1, 0, len(s) - 1)
        return s[k]

    def to_dict(self) -> dict:
        return {
            f: {"pip_deg": np.degrees(self.pip_knots_rad[f]).round(4).tolist(),
                "dip_deg": np.degrees(self.dip_knots_rad[f]).round(4).tolist()}
            for f in FINGERS
        }  # fmt: skip

    @staticmethod
    def from_dict(d: dict) -> "DipCurve":
        return DipCurve(
            {f: np.radians(np.asarray(d[f]["pip_deg"], dtype=float)) for f in FINGERS},
            {f: np.radians(np.asarray(d[f]["dip_deg"], dtype=float)) for f in FINGERS},
        )


def fit_dip_curve(pip_rad: np.ndarray, dip_rad: np.ndarray, step_deg: float = 5.0, min_count: int = 5) -> DipCurve:
    """Fit one curve per finger: the median DIP in PIP bins of ``step_deg``, made non-decreasing.

    Parameters
    ----------
    pip_rad, dip_rad : np.ndarray, shape (N, 4)
        PIP and DIP flexion of index, middle, ring, little (radians) of the training postures.
    step_deg
        Bin width in degrees.
    min_count
        Bins with fewer samples are left out.
    """
    pip_rad = np.asarray(pip_rad, dtype=float)
    dip_rad = np.asarray(dip_rad, dtype=float)
    xs, ys = {}, {}
    for k, f in enumerate(FINGERS):
        p, d = pip_rad[:, k], dip_rad[:, k]
        edges = np.radians(np.arange(np.floor(np.degrees(p.min())), np.degrees(p.max()) + step_deg, step_deg))
        idx = np.digitize(p, edges)
        kx, ky = [], []
        for b in np.unique(idx):
            m = idx == b
            if m.sum() >= min_count:
                kx.append(np.median(p[m]))
                ky.append(np.median(d[m]))
        if len(kx) < 2:
            raise ValueError(f"too few PIP values of the {f} finger to fit a DIP curve")
        xs[f] = np.asarray(kx)
        ys[f] = np.maximum.accumulate(np.asarray(ky))
    return DipCurve(xs, ys)
