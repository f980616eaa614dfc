"""Which magnetometers are disturbed, per IMU and per frame, before the orientation filter sees them.

The filter's own test (:mod:`glove.orientation.magnetic`) compares each sensor's field with the field *it*
saw first, so a phone or a steel table that is there from the start becomes that sensor's reference. Here
the reference is the local field the glove's calibration measured (``MagCalibration.field_uT``, the norm of
the earth's field where the glove was calibrated), which no later source can fake:

- **norm**: ``| |m| - F | > max(norm_tolerance * F, residual_factor * r)``, ``F`` the calibrated norm of that
  IMU and ``r`` its calibration's residual (the RMS of ``|m| - F`` over the calibration's own samples: a
  magnetometer whose correction left the norm varying with orientation by a few per cent needs a wider band);
- **dip**: the angle of the field below the horizontal, against the dip of the glove's undisturbed IMUs at
  the reference pose (the calibration stores no dip). The up direction is the accelerometer's, so the dip
  is tested only in frames where the sensor is nearly still: turning slowly, its acceleration's norm near g
  and the acceleration itself near its running mean (a horizontal acceleration hardly changes the norm but
  tilts the apparent up: 2 m/s^2 by 12 deg); a failure counts for ``dip_hold_s``, which carries it over the
  moving frames in between;
- **rate of change**: the norm of the field is the same in every orientation in a uniform field, so a norm
  that *changes* (smoothed over ``rate_tau_s``) faster than ``rate_uT_s`` is a field gradient the sensor is
  moving through, even while it is still within the tolerance.

A sensor failing any test is flagged for at least ``hold_s`` after the last failure. Everything is causal with
its state carried between blocks, so a stream fed frame by frame is flagged exactly as the whole recording.

The per-frame loop runs compiled (:mod:`glove.orientation.mag_screen_numba`) where numba is available: on the live
path, a few frames at a time, the numpy code below costs its ~30 calls per block whatever the block's size. The
numpy code stays the reference (and the fallback without numba); both give the same flags and features to rounding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.signal import lfilter

_KERNEL = False  # the compiled screen: not looked for yet


def _kernel():
    """:mod:`glove.orientation.mag_screen_numba`, loaded from numba's cache on first use, or None without numba."""
    global _KERNEL
    if _KERNEL is False:
        try:
            from glove.orientation import mag_screen_numba
            mag_screen_numba.load_compiled_code()  # now, not on a live session's first block
        except (ImportError, RuntimeError):  # no numba, or it cannot cache (e.g. a frozen app without sources)
            mag_screen_numba = None
        _KERNEL = mag_screen_numba
    return _KERNEL


@dataclass(frozen=True)
class MagScreenSettings:
    """Tolerances of :class:`MagScreen`.

    The defaults were chosen on CyberGlove subjects s1-s3 with ``bench disturbance`` (held-out subjects s4,
    s5 unused; ``docs/simulator-disturbance.md``).

    Attributes
    ----------
    norm_tolerance : allowed departure of the field's norm from the calibrated one, as a fraction of it.
    residual_factor : ... or this many times the calibration's residual (uT), whichever is wider.
    dip_tolerance_rad : allowed departure of the dip from the reference dip, rad.
    rate_uT_s : largest smoothed rate of change of the norm, uT/s (``math.inf``: no rate test).
    rate_tau_s : time constant of the smoothing of that rate, s.
    hold_s : a flagged sensor stays flagged this long after its last failed norm or rate test, s.
    dip_hold_s : ... and this long after its last failed dip test, s.
    still_acc_m_s2, still_gyr_rad_s : the dip is tested only where ``| |a| - g |``, ``|a - mean(a)|`` (running
        mean, time constant ``still_tau_s``) and the rate of turn are below these (m/s^2, rad/s).
    still_tau_s : time constant of that running mean, s.
    anchor_fraction : a sensor flagged in more than this fraction of the reference pose's frames takes no
        heading from its magnetometer for the whole session (``glove.pipeline.heading_anchor``).
    """

    norm_tolerance: float = 0.04
    residual_factor: float = 3.0
    dip_tolerance_rad: float = math.radians(6.0)
    rate_uT_s: float = math.inf
    rate_tau_s: float = 0.25
    hold_s: float = 0.2
    dip_hold_s: float = 1.0
    still_acc_m_s2: float = 0.3
    still_gyr_rad_s: float = math.radians(10.0)
    still_tau_s: float = 0.5
    anchor_fraction: float = 0.5
    gravity_m_s2: float = 9.81

    def __post_init__(self) -> None:
        for name in ("norm_tolerance", "residual_factor", "dip_tolerance_rad", "rate_uT_s", "rate_tau_s",
                     "still_acc_m_s2", "still_gyr_rad_s", "still_tau_s", "gravity_m_s2"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and v > 0):
                raise ValueError(f"{name} must be a positive number, got {v!r}")
        if not (self.hold_s >= 0 and self.dip_hold_s >= 0 and 0.0 <= self.anchor_fraction <= 1.0):
            raise ValueError(f"hold_s must be >= 0 and anchor_fraction in [0, 1], got {self}")


@dataclass(frozen=True)
class FieldFeatures:
    """What the tests look at, per frame and sensor (all (N, S)).

    Attributes
    ----------
    ok : the sample is finite and nonzero.
    norm_dev : ``(|m| - F) / F``, the norm's relative departure from the calibrated norm.
    dip_rad : the field's angle below the horizontal from the accelerometer's up (NaN where not quasi-still).
    rate_uT_s : the smoothed rate of change of the norm, uT/s.
    """

    ok: np.ndarray
    norm_dev: np.ndarray
    dip_rad: np.ndarray
    rate_uT_s: np.ndarray


def field_dip(acc_m_s2: np.ndarray, mag_uT: np.ndarray) -> np.ndarray:
    """Dip (...) rad of the field ``mag_uT`` (..., 3) below the horizontal, with up along ``acc_m_s2`` (..., 3).

    At rest an accelerometer reads +g along up, so ``sin(dip) = -(m . a) / (|m| |a|)`` (positive in the northern
    hemisphere, where the field points down).
    """
    num = -np.sum(mag_uT * acc_m_s2, axis=-1)
    den = np.linalg.norm(mag_uT, axis=-1) * np.linalg.norm(acc_m_s2, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.arcsin(np.clip(num / den, -1.0, 1.0))


class MagScreen:
    """Causal per-frame disturbance flags of S magnetometers.

    Parameters
    ----------
    field_uT : (S,) calibrated field norm of each IMU, uT; 0 (or NaN) for a sensor without a magnetometer
        calibration, which is then always flagged.
    rate_hz : frame rate, Hz.
    settings : tolerances.
    residual_uT : (S,) each calibration's residual, uT (None: 0, the fractional tolerance alone).
    compiled : run the compiled loop (:mod:`glove.orientation.mag_screen_numba`); None: where numba is
        available; False: the numpy reference. The constructor loads the compiled code, so a stream's first
        block does not wait for it.

    Attributes
    ----------
    reference_dip_rad : the dip the dip test compares with (NaN until :meth:`set_reference_dip`; no dip test
        meanwhile).
    """

    def __init__(self, field_uT: np.ndarray, rate_hz: float, settings: MagScreenSettings = MagScreenSettings(),
                 residual_uT: np.ndarray | None = None, compiled: bool | None = None):
        self.field_uT = np.asarray(field_uT, dtype=float).reshape(-1)
        self.calibrated = np.isfinite(self.field_uT) & (self.field_uT > 0)
        self.n_sensors = self.field_uT.size
        r = np.zeros(self.n_sensors) if residual_uT is None else np.asarray(residual_uT, dtype=float).reshape(-1)
        f = np.where(self.calibrated, self.field_uT, 1.0)
        #: (S,) the norm test's band, as a fraction of each calibrated norm.
        self.norm_band = np.maximum(settings.norm_tolerance, settings.residual_factor * np.nan_to_num(r) / f)
        self.settings = settings
        self.dt_s = 1.0 / float(rate_hz)
        self.hold_frames = int(round(settings.hold_s * rate_hz))
        self.dip_hold_frames = int(round(settings.dip_hold_s * rate_hz))
        lam = math.exp(-self.dt_s / settings.rate_tau_s)
        self._rate_b, self._rate_a = np.array([1.0 - lam]), np.array([1.0, -lam])
        self._rate_zi = np.zeros((1, self.n_sensors))
        lam = math.exp(-self.dt_s / settings.still_tau_s)
        self._acc_b, self._acc_a = np.array([1.0 - lam]), np.array([1.0, -lam])
        self._acc_zi: np.ndarray | None = None  # (1, S, 3) once started
        self._last_norm = np.full(self.n_sensors, np.nan)
        never = np.iinfo(np.int64).max // 2
        self._since_bad = np.full(self.n_sensors, never, dtype=np.int64)  # frames since the last failure
        self._since_dip_bad = np.full(self.n_sensors, never, dtype=np.int64)
        self.reference_dip_rad = math.nan
        kernel = _kernel() if compiled is not False else None
        if compiled and kernel is None:
            raise RuntimeError("MagScreen(compiled=True) needs numba")
        self._k = kernel
        if kernel is not None:
            self._params = np.zeros(kernel.N_PARAMS)
            self._params[[kernel.P_DT, kernel.P_RATE_LAM, kernel.P_ACC_LAM, kernel.P_GRAVITY, kernel.P_STILL_ACC,
                          kernel.P_STILL_GYR, kernel.P_RATE_MAX, kernel.P_DIP_TOL, kernel.P_HOLD,
                          kernel.P_DIP_HOLD]] = (
                self.dt_s, -self._rate_a[1], -self._acc_a[1], settings.gravity_m_s2, settings.still_acc_m_s2,
                settings.still_gyr_rad_s, settings.rate_uT_s, settings.dip_tolerance_rad, self.hold_frames,
                self.dip_hold_frames)
            self._state = (np.zeros(self.n_sensors), np.full(self.n_sensors, np.nan), np.zeros((self.n_sensors, 3)),
                           np.zeros(1, dtype=bool), self._since_bad, self._since_dip_bad)

    @property
    def compiled(self) -> bool:
        """Whether the compiled loop runs (else the numpy reference)."""
        return self._k is not None

    def _run(self, gyr, acc, mag, feat: FieldFeatures | None, do_classify: bool):
        """One call of the compiled loop: the features of the frames (when ``feat`` is None) and/or their flags."""
        k = self._k
        self._params[k.P_DIP_REF] = self.reference_dip_rad
        if feat is None:
            gyr, acc, mag = (np.ascontiguousarray(x, dtype=float) for x in (gyr, acc, mag))
            shape = mag.shape[:2]
            feat = FieldFeatures(np.empty(shape, dtype=bool), np.empty(shape), np.empty(shape), np.empty(shape))
            do_features = True
        else:  # the tests of given features (any layout and dtype: a FieldFeatures may be built by hand)
            feat = FieldFeatures(np.ascontiguousarray(feat.ok, dtype=bool),
                                 *(np.ascontiguousarray(x, dtype=float) for x in (feat.norm_dev, feat.dip_rad,
                                                                                  feat.rate_uT_s)))
            gyr = acc = mag = np.empty((0, self.n_sensors, 3))
            do_features = False
        flags = np.empty(feat.ok.shape, dtype=bool)
        k.screen_frames(gyr, acc, mag, self.field_uT, self.calibrated, self.norm_band, self._params, *self._state,
                        feat.ok, feat.norm_dev, feat.dip_rad, feat.rate_uT_s, flags, do_features, do_classify)
        return feat, flags

    def features(self, gyr_rad_s: np.ndarray, acc_m_s2: np.ndarray, mag_uT: np.ndarray) -> FieldFeatures:
        """The tests' inputs for N frames (N, S, 3) (rad/s, m/s^2, uT); advances the rate filter's state."""
        if self._k is not None:
            return self._run(gyr_rad_s, acc_m_s2, mag_uT, None, False)[0]
        mag = np.asarray(mag_uT, dtype=float)
        norm = np.linalg.norm(mag, axis=-1)
        ok = np.isfinite(norm) & (norm > 0)
        f = np.where(self.calibrated, self.field_uT, 1.0)
        norm_dev = np.where(ok, norm / f - 1.0, 0.0)
        # Rate of change of the norm: a missing sample counts as no change, and so does the step after it.
        filled = np.where(ok, norm, np.nan)
        prev = np.vstack((self._last_norm[None], filled[:-1]))
        step = np.abs(filled - prev) / self.dt_s
        step = np.where(np.isfinite(step), step, 0.0)
        rate = step  # (0, S) in an empty block: lfilter of no samples returns garbage as its final state
        if filled.shape[0]:
            rate, self._rate_zi = lfilter(self._rate_b, self._rate_a, step, axis=0, zi=self._rate_zi)
            # The block's last norm (NaN if missing) for the first difference of the next block, as in one block.
            self._last_norm = filled[-1].copy()
        s = self.settings
        acc = np.asarray(acc_m_s2, dtype=float)
        # Running mean of the accelerometer, started at the first sample (a missing sample enters it as 0, which
        # keeps the dip test off for a few still_tau_s after a gap: cautious, if not by design).
        held = np.where(np.isfinite(acc), acc, np.nan)
        mean = held  # (0, S, 3) in an empty block, which does not start the mean either
        if held.shape[0]:
            if self._acc_zi is None:
                self._acc_zi = (1.0 - self._acc_b[0]) * np.nan_to_num(held[:1], nan=0.0)
            mean, self._acc_zi = lfilter(self._acc_b, self._acc_a, np.nan_to_num(held, nan=0.0), axis=0,
                                         zi=self._acc_zi)
        with np.errstate(invalid="ignore"):
            quiet = ((np.abs(np.linalg.norm(acc, axis=-1) - s.gravity_m_s2) < s.still_acc_m_s2)
                     & (np.linalg.norm(acc - mean, axis=-1) < s.still_acc_m_s2)
                     & (np.linalg.norm(np.asarray(gyr_rad_s, dtype=float), axis=-1) < s.still_gyr_rad_s))
        dip = np.where(ok & quiet, field_dip(acc, mag), np.nan)
        return FieldFeatures(ok, norm_dev, dip, rate)

    def set_reference_dip(self, dip_rad: float) -> None:
        """The dip the dip test compares with from now on, rad (NaN: no dip test)."""
        self.reference_dip_rad = float(dip_rad)

    def classify(self, feat: FieldFeatures) -> np.ndarray:
        """(N, S) bool, the sensor's field is disturbed in that frame; advances the hold state."""
        if self._k is not None:
            return self._run(None, None, None, feat, True)[1]
        s = self.settings
        bad = feat.ok & ((np.abs(feat.norm_dev) > self.norm_band) | (feat.rate_uT_s > s.rate_uT_s))
        bad |= ~self.calibrated[None]
        dip_bad = np.zeros_like(bad)
        if math.isfinite(self.reference_dip_rad):
            with np.errstate(invalid="ignore"):
                dip_bad = feat.ok & (np.abs(feat.dip_rad - self.reference_dip_rad) > s.dip_tolerance_rad)
        flagged, self._since_bad = _held(bad, self._since_bad, self.hold_frames)
        dip_flagged, self._since_dip_bad = _held(dip_bad, self._since_dip_bad, self.dip_hold_frames)
        return flagged | dip_flagged

    def block(self, gyr_rad_s: np.ndarray, acc_m_s2: np.ndarray, mag_uT: np.ndarray) -> np.ndarray:
        """:meth:`features` then :meth:`classify` of N frames: (N, S) bool disturbed."""
        if self._k is not None:  # one compiled pass over the frames
            return self._run(gyr_rad_s, acc_m_s2, mag_uT, None, True)[1]
        return self.classify(self.features(gyr_rad_s, acc_m_s2, mag_uT))


def _held(bad: np.ndarray, since: np.ndarray, hold: int) -> tuple[np.ndarray, np.ndarray]:
    """(N, S) flags: within ``hold`` frames of a failure in ``bad`` (N, S), counting on from ``since`` (S,)
    frames since the last failure before the block; returns the flags and the new ``since``."""
    n = bad.shape[0]
    idx = np.arange(1, n + 1)[:, None]
    last_bad = np.maximum.accumulate(np.where(bad, idx, 0), axis=0)
    count = np.where(last_bad == 0, since[None] + idx, idx - last_bad)
    return count <= hold, (count[-1].copy() if n else since)


def consensus_dip(feat: FieldFeatures, window: slice, norm_band) -> float:
    """The reference dip, rad: the median dip over the window of the sensors whose norm passes there (within
    ``norm_band``, a fraction, scalar or (S,); of all sensors when none does); NaN when no dip could be measured."""
    d = feat.dip_rad[window]
    good = np.abs(feat.norm_dev[window]) <= norm_band
    pick = d[good & np.isfinite(d)]
    if pick.size == 0:
        pick = d[np.isfinite(d)]
    return float(np.median(pick)) if pick.size else math.nan
