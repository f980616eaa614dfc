"""Each calibration routine recovers known simulated errors and says when a step must be repeated."""

from __future__ import annotations

import json

import numpy as np
import pytest

from glove import quaternion as quat
from glove.calibration import (
    GloveCalibration,
    ImuCalibration,
    fit_accelerometer,
    fit_magnetometer,
    gyro_bias,
)
from glove.orientation import estimate
from glove.orientation.accuracy import rmse_deg
from glove.orientation.synthetic import FIELD_ENU_UT, integrate, random_orientations, smooth_rates

RNG = np.random.default_rng(2024)
SOFT_IRON = np.array([[1.12, 0.06, -0.03], [0.06, 0.91, 0.04], [-0.03, 0.04, 1.03]])  # symmetric distortion
HARD_IRON_UT = np.array([14.0, -32.0, 6.5])


def _figure_eight(n: int, seed: int) -> np.ndarray:
    """True field (n, 3) in the sensor frame while the sensor turns through many directions."""
    return quat.rotate_inverse(random_orientations(n, seed), FIELD_ENU_UT)


def test_gyro_bias_recovers_bias():
    bias = np.array([0.012, -0.021, 0.004])
    cal = gyro_bias(bias + RNG.normal(0.0, 0.002, (500, 3)), 100.0)
    assert cal.ok
    np.testing.assert_allclose(cal.bias_rad_s, bias, atol=3e-4)
    np.testing.assert_allclose(cal.apply(np.tile(bias, (4, 1))), 0.0, atol=3e-4)
    assert cal.noise_rad_s == pytest.approx(0.002, rel=0.1)


def test_gyro_bias_flags_motion_short_periods_and_slow_turns():
    assert not gyro_bias(RNG.normal(0.0, 0.05, (500, 3)), 100.0).ok  # trembling hand
    assert not gyro_bias(RNG.normal(0.0, 0.002, (50, 3)), 100.0).ok  # 0.5 s only
    turn = np.zeros((500, 3))
    turn[:, 2] = np.linspace(0.0, 0.02, 500)  # a slow turn has low noise but drifts
    assert "drifted" in " ".join(gyro_bias(turn, 100.0).problems)
    with pytest.raises(ValueError, match="NaN"):
        gyro_bias(np.full((100, 3), np.nan), 100.0)


def _poses(n: int, offset: np.ndarray, gain: np.ndarray, seed: int, spread: float = 1.0) -> list[np.ndarray]:
    q = random_orientations(n, seed)
    if spread < 1.0:  # tilts within a cone around sensor-up only
        rv = quat.to_rotation_vector(q) * spread
        q = quat.from_rotation_vector(rv)
    up = quat.rotate_inverse(q, [0.0, 0.0, 9.81])
    return [gain * u + offset + RNG.normal(0.0, 0.02, (200, 3)) for u in up]


def test_accelerometer_recovers_offset_and_scale():
    offset, gain = np.array([0.12, -0.25, 0.18]), np.array([1.03, 0.97, 1.015])
    cal = fit_accelerometer(_poses(12, offset, gain, seed=1))
    assert cal.ok, cal.problems
    np.testing.assert_allclose(cal.offset_m_s2, offset, atol=0.01)
    np.testing.assert_allclose(1.0 / cal.scale, gain, atol=0.002)
    assert cal.residual_m_s2 < 0.01 and cal.n_poses == 12 and cal.coverage > 0.5
    corrected = cal.apply(gain * np.array([0.0, 9.81, 0.0]) + offset)
    np.testing.assert_allclose(corrected, [0.0, 9.81, 0.0], atol=0.02)


def test_accelerometer_flags_poor_coverage_and_rejects_too_few_poses():
    cal = fit_accelerometer(_poses(8, np.zeros(3), np.ones(3), seed=2, spread=0.15))
    assert not cal.ok and "directions" in " ".join(cal.problems)
    with pytest.raises(ValueError, match="at least 6"):
        fit_accelerometer(_poses(4, np.zeros(3), np.ones(3), seed=3))


@pytest.mark.parametrize("refine", [False, True])
def test_magnetometer_recovers_hard_and_soft_iron(refine):
    true = _figure_eight(800, seed=4)
    raw = true @ SOFT_IRON.T + HARD_IRON_UT + RNG.normal(0.0, 0.3, true.shape)
    field = float(np.linalg.norm(FIELD_ENU_UT))
    cal = fit_magnetometer(raw, field_uT=field, refine=refine)
    assert cal.ok, cal.problems
    np.testing.assert_allclose(cal.hard_iron_uT, HARD_IRON_UT, atol=0.2)
    # A symmetric correction of a symmetric distortion is its inverse: W D = I.
    np.testing.assert_allclose(cal.soft_iron @ SOFT_IRON, np.eye(3), atol=0.01)
    np.testing.assert_allclose(cal.apply(raw), true, atol=1.5)
    assert cal.residual_uT < 0.4 and cal.coverage > 0.9


def test_magnetometer_refinement_is_no_worse_than_algebraic_fit():
    true = _figure_eight(300, seed=5)
    raw = true @ SOFT_IRON.T + HARD_IRON_UT + RNG.normal(0.0, 1.0, true.shape)
    algebraic = fit_magnetometer(raw, refine=False)
    refined = fit_magnetometer(raw, refine=True)
    assert refined.residual_uT <= algebraic.residual_uT + 1e-9
    assert np.linalg.det(refined.soft_iron) == pytest.approx(1.0)  # volume preserving without a known field


def test_magnetometer_flags_a_turn_in_one_plane():
    angle = np.linspace(0, 2 * np.pi, 400)
    q = quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), angle)  # flat on the table, turned about up only
    true = quat.rotate_inverse(q, FIELD_ENU_UT)
    raw = true + HARD_IRON_UT + RNG.normal(0.0, 0.3, true.shape)
    try:
        cal = fit_magnetometer(raw)
    except ValueError as exc:  # the quadric may not even be an ellipsoid
        assert "directions" in str(exc)
    else:
        assert not cal.ok


def test_results_round_trip_through_json_and_apply_per_glove():
    true = _figure_eight(400, seed=6)
    mag = fit_magnetometer(true @ SOFT_IRON.T + HARD_IRON_UT)
    acc = fit_accelerometer(_poses(10, np.array([0.1, 0.0, -0.1]), np.array([1.01, 0.99, 1.0]), seed=7))
    gyr = gyro_bias(np.array([0.01, 0.0, -0.01]) + RNG.normal(0.0, 0.002, (300, 3)), 100.0)
    imu = ImuCalibration(gyr, acc, mag)
    again = ImuCalibration.from_dict(json.loads(json.dumps(imu.to_dict())))
    assert again.to_dict() == imu.to_dict()
    glove = GloveCalibration((imu, ImuCalibration()))
    assert GloveCalibration.from_dict(json.loads(json.dumps(glove.to_dict()))).to_dict() == glove.to_dict()

    g, a, m = RNG.normal(size=(3, 5, 2, 3))
    gg, aa, mm = glove.apply(g, a, m)
    for s, c in enumerate(glove.imus):
        eg, ea, em = c.apply(g[:, s], a[:, s], m[:, s])
        np.testing.assert_allclose(gg[:, s], eg)
        np.testing.assert_allclose(aa[:, s], ea)
        np.testing.assert_allclose(mm[:, s], em)
    with pytest.raises(ValueError, match="2 IMUs"):
        glove.apply(g[:, :1], a[:, :1], m[:, :1])
    with pytest.raises(ValueError, match="format"):
        ImuCalibration.from_dict({"format": 99})


def test_calibrated_samples_give_accurate_orientation():
    rate = 100.0
    n = int(40 * rate)
    omega = smooth_rates(n, 1, rate, 0.7, seed=8)
    q = integrate(random_orientations(1, 9), omega, rate)[:, 0]
    true_mag = quat.rotate_inverse(q, FIELD_ENU_UT)
    raw_mag = true_mag @ SOFT_IRON.T + HARD_IRON_UT + RNG.normal(0.0, 0.3, true_mag.shape)
    acc = quat.rotate_inverse(q, [0.0, 0.0, 9.81]) + RNG.normal(0.0, 0.03, true_mag.shape)
    gyr = omega[:, 0] + RNG.normal(0.0, 0.003, true_mag.shape)
    # Calibrate on a separate figure-eight, as the user does before a session.
    eight = _figure_eight(600, seed=10) @ SOFT_IRON.T + HARD_IRON_UT + RNG.normal(0.0, 0.3, (600, 3))
    mag_cal = fit_magnetometer(eight, field_uT=float(np.linalg.norm(FIELD_ENU_UT)))
    assert mag_cal.ok
    raw_error = rmse_deg(estimate(gyr, acc, raw_mag, rate)[500:], q[500:]).heading_deg
    cal_error = rmse_deg(estimate(gyr, acc, mag_cal.apply(raw_mag), rate)[500:], q[500:]).heading_deg
    assert cal_error < 1.0 < raw_error
