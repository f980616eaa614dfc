"""IMU samples generated from known orientation trajectories: ground truth for tests and load for benchmarks."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from glove import quaternion as quat

#: Earth field at Berlin (about 50 uT total, 68 deg dip), ENU components in uT.
FIELD_ENU_UT = np.array([0.0, 18.7, -46.4])
GRAVITY_M_S2 = 9.81


@dataclass(frozen=True)
class SyntheticRecording:
    """Simulated IMU samples with their true orientations (SI units, no glove description: not a file
    :class:`glove.files.recording.Recording`).

    Attributes
    ----------
    rate_hz
        Sample rate, Hz.
    q_true
        (N, S, 4) true sensor-to-ENU orientation at each sample.
    gyr_rad_s, acc_m_s2, mag_uT
        (N, S, 3) measured samples (sensor frame).
    """

    rate_hz: float
    q_true: np.ndarray
    gyr_rad_s: np.ndarray
    acc_m_s2: np.ndarray
    mag_uT: np.ndarray


def smooth_rates(
    n: int, n_sensors: int, rate_hz: float, rms_rad_s: float, max_hz: float = 1.5, seed: int = 0
) -> np.ndarray:
    """(N, S, 3) smooth body angular rates: sums of sinusoids below ``max_hz`` scaled to ``rms_rad_s`` per axis."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / rate_hz
    n_tones = 6
    freqs = rng.uniform(0.05, max_hz, (n_tones, n_sensors, 3))
    phases = rng.uniform(0, 2 * np.pi, (n_tones, n_sensors, 3))
    amps = rng.uniform(0.5, 1.0, (n_tones, n_sensors, 3))
    w = np.zeros((n, n_sensors, 3))
    for f, p, a in zip(freqs, phases, amps):
        w += a * np.sin(2 * np.pi * f * t[:, None, None] + p)
    return w * (rms_rad_s / np.sqrt(np.mean(w**2, axis=0, keepdims=True)))


def integrate(q0: np.ndarray, omega_rad_s: np.ndarray, rate_hz: float) -> np.ndarray:
    """(N, S, 4) orientations with ``q[0] = q0`` (S, 4) and ``q[k] = q[k-1] ⊗ exp(omega[k] dt / 2)``.

    This is the sampling convention the filter assumes: the rate sample ``k`` covers the interval ending at
    sample ``k``.
    """
    steps = quat.from_rotation_vector(omega_rad_s / rate_hz)
    q = np.empty(omega_rad_s.shape[:2] + (4,))
    q[0] = q0
    for k in range(1, len(q)):
        q[k] = quat.multiply(q[k - 1], steps[k])
    return q


def sense(
    q_true: np.ndarray,
    omega_rad_s: np.ndarray,
    rate_hz: float,
    *,
    gyr_bias_rad_s: np.ndarray | float = 0.0,
    gyr_noise_rad_s: float = 0.003,
    acc_noise_m_s2: float = 0.03,
    mag_noise_uT: float = 0.3,
    lin_acc_enu_m_s2: np.ndarray | None = None,
    mag_disturbance_enu_uT: np.ndarray | None = None,
    field_enu_uT: np.ndarray = FIELD_ENU_UT,
    seed: int = 1,
) -> SyntheticRecording:
    """Measured samples of an orientation trajectory.

    Parameters
    ----------
    q_true
        (N, S, 4) true orientations; ``omega_rad_s`` (N, S, 3) the body rates that produced them.
    gyr_bias_rad_s
        Constant bias added to the gyroscope, scalar or (S, 3).
    gyr_noise_rad_s, acc_noise_m_s2, mag_noise_uT
        White noise standard deviations per sample.
    lin_acc_enu_m_s2
        (N, S, 3) linear acceleration in the earth frame (added to the specific force), or ``None``.
    mag_disturbance_enu_uT
        (N, S, 3) field added in the earth frame (a magnet or steel near the hand), or ``None``.
    """
    rng = np.random.default_rng(seed)
    shape = omega_rad_s.shape
    specific_force = np.broadcast_to(np.array([0.0, 0.0, GRAVITY_M_S2]), shape)
    if lin_acc_enu_m_s2 is not None:
        specific_force = specific_force + lin_acc_enu_m_s2
    field = np.broadcast_to(np.asarray(field_enu_uT, float), shape)
    if mag_disturbance_enu_uT is not None:
        field = field + mag_disturbance_enu_uT
    return SyntheticRecording(
        rate_hz=rate_hz,
        q_true=q_true,
        gyr_rad_s=omega_rad_s + gyr_bias_rad_s + rng.normal(0.0, gyr_noise_rad_s, shape),
        acc_m_s2=quat.rotate_inverse(q_true, specific_force) + rng.normal(0.0, acc_noise_m_s2, shape),
        mag_uT=quat.rotate_inverse(q_true, field) + rng.normal(0.0, mag_noise_uT, shape),
    )


def random_orientations(n: int, seed: int = 0) -> np.ndarray:
    """(n, 4) orientations uniformly distributed over the rotation group."""
    rng = np.random.default_rng(seed)
    return quat.normalize(rng.normal(size=(n, 4)))


def glove_recording(n_frames: int, n_sensors: int = 12, rate_hz: float = 100.0, seed: int = 0) -> SyntheticRecording:
    """A glove in use: S sensors turning smoothly (1 rad/s rms per axis) in a clean field, with small biases."""
    omega = smooth_rates(n_frames, n_sensors, rate_hz, 1.0, seed=seed)
    q = integrate(random_orientations(n_sensors, seed), omega, rate_hz)
    bias = np.random.default_rng(seed + 7).normal(0.0, 0.005, (n_sensors, 3))
    return sense(q, omega, rate_hz, gyr_bias_rad_s=bias, seed=seed + 1)
