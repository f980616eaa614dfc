"""Settings of the orientation filter: one small frozen object with units in the names.

The noise figures are *densities*, so the same settings behave the same at any sample rate: a per-sample standard
deviation is ``density / sqrt(dt)`` for a measurement and ``density * sqrt(dt)`` for a random walk. Two figures set
how fast the filter trusts gravity and the magnetic field over the gyroscope; in steady state the correction time
constant of the inclination is about ``acc_noise_rad_sqrt_s / gyr_noise_rad_s_sqrt_hz`` seconds and that of the
heading about ``mag_noise_rad_sqrt_s / gyr_noise_rad_s_sqrt_hz`` seconds.

The defaults (:data:`DEFAULT_SETTINGS`) are chosen by cross-validation over the BROAD trials: every candidate of
:data:`glove.benchmarks.crossval.EKF_GRID` is scored, and ``glove-rehab bench orientation`` reports the procedure's
held-out figure. The measured figures behind each choice are in ``docs/orientation.md``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

#: Observation models the filter implements (``OrientationSettings.observation``).
OBSERVATIONS: tuple[str, ...] = ("vector", "euler")


@dataclass(frozen=True)
class OrientationSettings:
    """How the filter weighs its sensors and when it rejects them.

    Attributes
    ----------
    observation
        ``"vector"`` (default): error-state (multiplicative) EKF with the gyroscope bias in the state, observing the
        gravity direction and the magnetic heading as vectors in the earth frame. ``"euler"``: the paper's
        quaternion EKF (Liu et al. 2019, eqs. 32-46), observing roll, pitch and yaw computed from the accelerometer
        and magnetometer; no bias state. Both share the rejection logic below.
    gyr_noise_rad_s_sqrt_hz
        Angular-rate noise density driving the attitude uncertainty, rad/s/sqrt(Hz). Larger than the MPU9250's
        white noise (about 1.7e-4) on purpose: it also covers scale-factor and misalignment errors, which grow
        with the rate of turn.
    gyr_bias_walk_rad_s_sqrt_s
        Random-walk density of the gyroscope bias, rad/s/sqrt(s).
    gyr_bias_initial_rad_s
        Standard deviation of the bias at start (the filter starts from zero bias), rad/s.
    attitude_initial_rad
        Standard deviation of the first attitude (from accelerometer and magnetometer), rad; large so that the
        first seconds converge quickly.
    acc_noise_rad_sqrt_s
        Density of the gravity-direction observation, rad*sqrt(s). Covers sensor noise and the linear
        accelerations of a moving hand left after the low-pass below.
    acc_lowpass_tau_s
        Time constant of a second-order Butterworth low-pass (cut-off ``sqrt(2) / (2 pi tau)`` Hz) applied to the
        accelerometer in the estimated earth frame before the gravity observation, s; 0 turns it off. VQF's idea
        (Laidig & Seel 2023, "VQF: Highly accurate IMU orientation estimation with bias estimation and magnetic
        disturbance rejection"): in an almost inertial frame the accelerations of a moving hand change sign
        within a second or two and average out, while gravity stays; the filter's memory is turned with each
        correction of the frame. The ``"vector"`` model only (the paper's ``"euler"`` model observes the raw
        accelerometer). What it gains on BROAD and costs on the simulated glove: ``docs/orientation.md``.
    acc_rejection_m_s2
        Scale of the down-weighting during linear acceleration: the gravity observation variance is multiplied
        by ``1 + (| |a| - g | / acc_rejection_m_s2)**2``; ``math.inf`` turns it off.
    acc_gate_m_s2
        The gravity observation is skipped altogether when ``| |a| - g |`` exceeds this, m/s^2.

        Both are off by default, on measurement (``docs/orientation.md``): the gravity observation is linear in
        the acceleration, so a moving hand's accelerations average out instead of tilting the estimate, and what
        is rejected is information. They are there for sensors that report impacts as huge spikes.
    mag_noise_rad_sqrt_s
        Density of the magnetic heading observation, rad*sqrt(s).
    mag_norm_tolerance
        The field is taken as disturbed when its norm departs from the reference by more than this fraction.
    mag_dip_tolerance_rad
        ... or when its dip angle departs from the reference by more than this, rad.
    mag_reference_tau_s
        Time constant with which the reference norm and dip follow undisturbed samples, s.
    mag_new_field_s
        A disturbed field that stays steady (norm and dip within the tolerances of its own running mean) for this
        long while the sensor turns is accepted as the new reference (another room, a new table), s.
    mag_new_field_min_gyr_rad_s
        Only samples turning faster than this count towards ``mag_new_field_s``: a magnet fixed to the sensor
        changes the field as the sensor turns, a new environment does not, rad/s.
    rest_gyr_rad_s, rest_acc_m_s2, rest_min_s
        Rest detection: angular rate below ``rest_gyr_rad_s`` and acceleration within ``rest_acc_m_s2`` of its
        running mean for ``rest_min_s`` seconds.
    rest_gyr_noise_rad_s_sqrt_hz
        Noise density of the zero-rate observation of the bias used at rest, rad/s/sqrt(Hz).
    gravity_m_s2
        Magnitude of gravity, m/s^2.
    gyr_range_rad_s, acc_range_m_s2, mag_range_uT
        Full-scale ranges: a sample with an axis at ``0.999 *`` its range is saturated (MPU9250 maxima:
        2000 deg/s, 16 g, 4912 uT).
    """

    observation: str = "vector"
    gyr_noise_rad_s_sqrt_hz: float = 0.01
    gyr_bias_walk_rad_s_sqrt_s: float = 2e-5
    gyr_bias_initial_rad_s: float = 0.01
    attitude_initial_rad: float = 0.2
    acc_noise_rad_sqrt_s: float = 0.015
    acc_rejection_m_s2: float = math.inf
    acc_gate_m_s2: float = math.inf
    acc_lowpass_tau_s: float = 1.0
    mag_noise_rad_sqrt_s: float = 0.2
    mag_norm_tolerance: float = 0.05
    mag_dip_tolerance_rad: float = math.radians(10.0)
    mag_reference_tau_s: float = 30.0
    mag_new_field_s: float = 20.0
    mag_new_field_min_gyr_rad_s: float = math.radians(20.0)
    rest_gyr_rad_s: float = math.radians(2.0)
    rest_acc_m_s2: float = 0.5
    rest_min_s: float = 1.5
    rest_gyr_noise_rad_s_sqrt_hz: float = 0.003
    gravity_m_s2: float = 9.81
    gyr_range_rad_s: float = math.radians(2000.0)
    acc_range_m_s2: float = 16 * 9.80665
    mag_range_uT: float = 4912.0

    def __post_init__(self) -> None:
        if self.observation not in OBSERVATIONS:
            raise ValueError(f"observation must be one of {OBSERVATIONS}, got {self.observation!r}")
        for field in dataclasses.fields(self):
            if field.name == "observation":
                continue
            if field.name == "acc_lowpass_tau_s" and self.acc_lowpass_tau_s == 0:
                continue
            value = getattr(self, field.name)
            if not isinstance(value, (int, float)) or math.isnan(value) or value <= 0:
                raise ValueError(f"{field.name} must be a positive number, got {value!r}")

    def to_dict(self) -> dict[str, Any]:
        """JSON-able dict (``math.inf`` is written as the string ``"inf"``)."""
        return {k: ("inf" if v == math.inf else v) for k, v in dataclasses.asdict(self).items()}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "OrientationSettings":
        """Inverse of :meth:`to_dict`; unknown keys raise ``ValueError``."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = set(data) - names
        if unknown:
            raise ValueError(f"unknown orientation settings: {sorted(unknown)}")
        return cls(**{k: (math.inf if v == "inf" else v) for k, v in data.items()})


DEFAULT_SETTINGS = OrientationSettings()
