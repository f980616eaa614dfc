"""The MPU9250 error model: what stands between the true motion and the counts an IMU sends.

Figures are the datasheet's (InvenSense PS-MPU-9250A-01 rev. 1.1, tables 1-3: noise densities, initial
zero-rate and zero-g tolerances, sensitivity tolerances, cross-axis sensitivity) where it gives one, and
marked ``model`` where it does not (bias drift, magnetometer noise and iron errors, how a glove's fabric
mounts a sensor). Tolerances are bounds: each IMU draws its errors uniformly within them.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from glove import quaternion as quat
from glove.hand_model.handedness import mirror_axial, mirror_points, mirror_quaternions, mirror_rotations


@dataclass(frozen=True)
class Mpu9250ErrorModel:
    """Error magnitudes of one MPU9250 (9-axis: MPU6500 gyroscope and accelerometer, AK8963 magnetometer)."""

    gyr_noise_density_dps_rthz: float = 0.01  # datasheet: rate noise spectral density
    gyr_bias_max_dps: float = 5.0  # datasheet: initial ZRO tolerance
    gyr_bias_random_walk_dps_rts: float = 0.003  # model: slow drift, about 0.02 dps per minute
    gyr_scale_max: float = 0.03  # datasheet: sensitivity scale factor tolerance +-3 %
    gyr_cross_axis_max: float = 0.02  # datasheet: cross-axis sensitivity +-2 %
    acc_noise_density_ug_rthz: float = 300.0  # datasheet: noise power spectral density
    acc_bias_max_mg: tuple[float, float, float] = (60.0, 60.0, 80.0)  # datasheet: zero-g initial tolerance
    acc_scale_max: float = 0.03  # datasheet: initial tolerance +-3 %
    acc_cross_axis_max: float = 0.02  # datasheet: cross-axis sensitivity +-2 %
    mag_noise_uT: float = 0.4  # model: AK8963 rms noise at 16 bit, about 2-3 LSB
    mag_hard_iron_max_uT: float = 40.0  # model: offsets from the board's own parts
    mag_soft_iron_max: float = 0.06  # model: scale and cross-coupling of the field by nearby metal
    bandwidth_hz: float = 41.0  # DLPF_CFG = 3: gyroscope 41 Hz, accelerometer 44.8 Hz
    mounting_misalignment_max_deg: float = 6.0  # model: a sensor on glove fabric, about each axis

    @staticmethod
    def ideal() -> "Mpu9250ErrorModel":
        """No error at all (quantisation and saturation remain): for tests of the physics."""
        return Mpu9250ErrorModel(
            gyr_noise_density_dps_rthz=0.0,
            gyr_bias_max_dps=0.0,
            gyr_bias_random_walk_dps_rts=0.0,
            gyr_scale_max=0.0,
            gyr_cross_axis_max=0.0,
            acc_noise_density_ug_rthz=0.0,
            acc_bias_max_mg=(0.0, 0.0, 0.0),
            acc_scale_max=0.0,
            acc_cross_axis_max=0.0,
            mag_noise_uT=0.0,
            mag_hard_iron_max_uT=0.0,
            mag_soft_iron_max=0.0,
            mounting_misalignment_max_deg=0.0,
        )

    def noise_std(self, rate_hz: float) -> tuple[float, float, float]:
        """Per-sample white-noise standard deviation (rad/s, m/s², µT) at ``rate_hz``.

        The density integrates over the low-pass bandwidth, or over the Nyquist band if that is narrower.
        """
        band = min(self.bandwidth_hz, rate_hz / 2.0)
        gyr = np.radians(self.gyr_noise_density_dps_rthz) * np.sqrt(band)
        acc = self.acc_noise_density_ug_rthz * 1e-6 * 9.80665 * np.sqrt(band)
        return float(gyr), float(acc), float(self.mag_noise_uT)


@dataclass(frozen=True)
class ImuErrors:
    """The errors one simulated IMU actually has (drawn from a :class:`Mpu9250ErrorModel`).

    ``measured = matrix @ true + bias``; the mounting rotates segment-frame vectors into the sensor frame
    as ``sensor <- segment``.
    """

    gyr_bias_rad_s: np.ndarray  # (3,) at t = 0
    gyr_matrix: np.ndarray  # (3, 3) I + scale + cross-axis
    acc_bias_m_s2: np.ndarray
    acc_matrix: np.ndarray
    mag_hard_iron_uT: np.ndarray
    mag_soft_iron: np.ndarray  # (3, 3)
    mounting_quat_wxyz: np.ndarray  # (4,) rotation segment <- sensor

    def to_dict(self) -> dict:
        return {k: np.asarray(v).tolist() for k, v in asdict(self).items()}

    @staticmethod
    def from_dict(d: dict) -> "ImuErrors":
        return ImuErrors(**{k: np.asarray(v, dtype=float) for k, v in d.items()})

    def mirrored(self) -> "ImuErrors":
        """The same imperfections on the mirror-image glove (``glove.hand_model.handedness``): matrices ``F A F``, the
        gyroscope bias (an angular rate) ``-F b``, the other offsets ``F b``, the mounting ``F M F``.

        A left glove of a glove seed is the mirror image of that seed's right glove, so that the same seeds
        give a left session that mirrors the right one exactly (what checks the pipeline's mirror).
        """
        return ImuErrors(
            gyr_bias_rad_s=mirror_axial(self.gyr_bias_rad_s), gyr_matrix=mirror_rotations(self.gyr_matrix),
            acc_bias_m_s2=mirror_points(self.acc_bias_m_s2), acc_matrix=mirror_rotations(self.acc_matrix),
            mag_hard_iron_uT=mirror_points(self.mag_hard_iron_uT), mag_soft_iron=mirror_rotations(self.mag_soft_iron),
            mounting_quat_wxyz=mirror_quaternions(self.mounting_quat_wxyz),
        )  # fmt: skip


def _sensor_matrix(rng: np.random.Generator, scale_max: float, cross_max: float) -> np.ndarray:
    m = np.diag(1.0 + rng.uniform(-scale_max, scale_max, 3))
    off = rng.uniform(-cross_max, cross_max, (3, 3))
    np.fill_diagonal(off, 0.0)
    return m + off


def draw_errors(model: Mpu9250ErrorModel, rng: np.random.Generator) -> ImuErrors:
    """One IMU's errors, drawn uniformly within the model's bounds."""
    soft = np.eye(3) + rng.uniform(-model.mag_soft_iron_max, model.mag_soft_iron_max, (3, 3))
    soft = 0.5 * (soft + soft.T)  # soft iron is a symmetric distortion of the field
    mis = np.radians(model.mounting_misalignment_max_deg) * rng.uniform(-1.0, 1.0, 3)
    return ImuErrors(
        gyr_bias_rad_s=np.radians(model.gyr_bias_max_dps) * rng.uniform(-1.0, 1.0, 3),
        gyr_matrix=_sensor_matrix(rng, model.gyr_scale_max, model.gyr_cross_axis_max),
        acc_bias_m_s2=np.asarray(model.acc_bias_max_mg) * 1e-3 * 9.80665 * rng.uniform(-1.0, 1.0, 3),
        acc_matrix=_sensor_matrix(rng, model.acc_scale_max, model.acc_cross_axis_max),
        mag_hard_iron_uT=model.mag_hard_iron_max_uT * rng.uniform(-1.0, 1.0, 3),
        mag_soft_iron=soft,
        mounting_quat_wxyz=quat.from_rotation_vector(mis),
    )


@dataclass(frozen=True)
class ImuNoise:
    """One IMU's random errors at each of N samples, drawn once: (N, 3) arrays in SI units.

    ``gyr_bias_rad_s`` is the gyroscope bias at each sample (the drawn bias plus its random walk); the others
    are the white noise added to each reading. Drawing them once lets a stretch of frames be re-computed
    for a changed motion with the noise it had (:class:`~glove.simulator.simulate.GloveSimulation`).
    """

    gyr_bias_rad_s: np.ndarray
    gyr_rad_s: np.ndarray
    acc_m_s2: np.ndarray
    mag_uT: np.ndarray

    def window(self, rows: slice) -> "ImuNoise":
        """The noise of samples ``rows``."""
        return ImuNoise(self.gyr_bias_rad_s[rows], self.gyr_rad_s[rows], self.acc_m_s2[rows], self.mag_uT[rows])


def draw_noise(errors: ImuErrors, model: Mpu9250ErrorModel, rate_hz: float, n: int,
               rng: np.random.Generator, mirror: bool = False) -> ImuNoise:
    """One IMU's noise for ``n`` samples at ``rate_hz``; the gyroscope bias starts at ``errors.gyr_bias_rad_s``
    and random-walks from there. ``mirror`` mirrors the random draws as :meth:`ImuErrors.mirrored` does the
    errors (the same distribution; a left glove's draws mirror the right glove's of the same seed)."""
    gyr_std, acc_std, mag_std = model.noise_std(rate_hz)
    axial, polar = (mirror_axial, mirror_points) if mirror else (np.asarray, np.asarray)
    walk_step = np.radians(model.gyr_bias_random_walk_dps_rts) / np.sqrt(rate_hz)
    # The order of the draws is the order corrupt() has always used: the same seed gives the same counts.
    bias = errors.gyr_bias_rad_s + np.cumsum(axial(rng.normal(0.0, 1.0, (n, 3))) * walk_step, axis=0)
    gyr = axial(rng.normal(0.0, 1.0, (n, 3))) * gyr_std
    acc = polar(rng.normal(0.0, 1.0, (n, 3))) * acc_std
    mag = polar(rng.normal(0.0, 1.0, (n, 3))) * mag_std
    return ImuNoise(bias, gyr, acc, mag)


def apply_errors(true_gyr_rad_s: np.ndarray, true_acc_m_s2: np.ndarray, true_mag_uT: np.ndarray,
                 errors: ImuErrors, noise: ImuNoise) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One IMU's true readings (N, 3) in the sensor frame with its errors and the noise of those N samples."""
    gyr = true_gyr_rad_s @ errors.gyr_matrix.T + noise.gyr_bias_rad_s + noise.gyr_rad_s
    acc = true_acc_m_s2 @ errors.acc_matrix.T + errors.acc_bias_m_s2 + noise.acc_m_s2
    mag = true_mag_uT @ errors.mag_soft_iron.T + errors.mag_hard_iron_uT + noise.mag_uT
    return gyr, acc, mag


def corrupt(
    true_gyr_rad_s: np.ndarray,
    true_acc_m_s2: np.ndarray,
    true_mag_uT: np.ndarray,
    errors: ImuErrors,
    model: Mpu9250ErrorModel,
    rate_hz: float,
    rng: np.random.Generator,
    mirror_noise: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Apply one IMU's errors to its true readings (N, 3) in the sensor frame; returns SI float arrays.

    The gyroscope bias starts at ``errors.gyr_bias_rad_s`` and random-walks from there. ``mirror_noise``
    mirrors the random draws as :meth:`ImuErrors.mirrored` does the errors (the same distribution; a left
    glove's draws mirror the right glove's of the same seed).
    """
    noise = draw_noise(errors, model, rate_hz, true_gyr_rad_s.shape[0], rng, mirror=mirror_noise)
    return apply_errors(true_gyr_rad_s, true_acc_m_s2, true_mag_uT, errors, noise)


def quantise(values: np.ndarray, lsb_per_unit: float) -> tuple[np.ndarray, np.ndarray]:
    """SI values to int16 counts, rounding to nearest and saturating at the int16 limits.

    Returns ``(counts int16, saturated bool)`` where ``saturated`` marks samples with any axis clipped
    (reduced over the last axis).
    """
    scaled = np.rint(np.asarray(values, dtype=float) * lsb_per_unit)
    saturated = np.any((scaled > 32767) | (scaled < -32768), axis=-1)
    return np.clip(scaled, -32768, 32767).astype(np.int16), saturated
