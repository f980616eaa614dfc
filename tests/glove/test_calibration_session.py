"""Calibrating a whole glove from a recording of the calibration session."""

import numpy as np
import pytest

from glove.calibration.session import calibrate_session, still_periods
from glove.simulator import imu_errors_of
from glove.simulator.scenario import Scenario, run_scenario


@pytest.fixture(scope="module", params=["right", "left"])
def session(request):
    # A left glove is calibrated like a right one (each IMU on its own); its errors are the mirrored ones.
    return run_scenario(Scenario(motion="calibration", layout="reduced", seed=5, hand=request.param))


def test_finds_the_still_steps_and_not_the_slow_eight(session):
    report = calibrate_session(session)
    assert report.ok, report.problems
    starts = [a for a, _ in report.still_periods_s]
    # still + flat merge, five more poses, the final still: and nothing inside the figure-eight (40-83 s).
    assert len(starts) == 7
    assert not any(41.0 < a < 82.0 for a in starts)


def test_recovers_each_imus_errors(session):
    report = calibrate_session(session)
    for cal, truth in zip(report.calibration.imus, imu_errors_of(session)):
        # Gyroscope: the bias during the first still period (it random-walks slowly afterwards).
        assert np.degrees(np.abs(cal.gyr.bias_rad_s - truth.gyr_bias_rad_s)).max() < 0.15
        # Accelerometer offsets within 5 mg (the datasheet allows +-60 to 80 mg before calibration).
        assert np.abs(cal.acc.offset_m_s2 - truth.acc_bias_m_s2).max() < 0.05
        # Hard iron within 0.5 µT of up to 40 µT; soft iron undone up to a scale.
        assert np.abs(cal.mag.hard_iron_uT - truth.mag_hard_iron_uT).max() < 0.5
        product = cal.mag.soft_iron @ truth.mag_soft_iron
        np.testing.assert_allclose(product / np.cbrt(np.linalg.det(product)), np.eye(3), atol=0.02)


def test_corrected_field_has_constant_norm(session):
    report = calibrate_session(session)
    gyr, acc, mag = session.si()
    _, acc_c, mag_c = report.calibration.apply(gyr, acc, mag)
    norm = np.linalg.norm(mag_c, axis=-1)
    assert np.std(norm, axis=0).max() < 0.02 * np.mean(norm)
    raw_norm = np.linalg.norm(mag, axis=-1)
    assert np.std(raw_norm, axis=0).min() > 5 * np.std(norm, axis=0).max()  # the correction did something


def test_a_session_that_never_stops_moving_is_refused():
    rec = run_scenario(Scenario(motion="fist_clench", layout="reduced", seed=1, reps=2, reference_s=0.5))
    with pytest.raises(ValueError, match="still"):
        calibrate_session(rec)


def test_still_periods_respects_a_known_bias():
    rate = 100.0
    t = np.arange(1000) / rate
    gyr = np.zeros((t.size, 1, 3)) + 0.02  # a bias
    gyr[400:, 0, 2] += 0.5  # then a steady slow turn: little variation within a window
    acc = np.zeros((t.size, 1, 3))
    acc[..., 2] = 9.81
    assert len(still_periods(gyr, acc, rate)) == 2  # without the bias, the steady turn looks still
    assert len(still_periods(gyr, acc, rate, np.full((1, 3), 0.02))) == 1


def test_calibrate_command_writes_a_private_file_that_reads_back(session, tmp_path):
    from app.cli import main
    from glove.calibration.session import load_calibration
    from glove.files.recording import save

    rec_path = save(session, tmp_path / "cal.npz")
    out = tmp_path / "glove.json"
    assert main(["calibrate", "--in", str(rec_path), "--out", str(out)]) == 0
    assert (out.stat().st_mode & 0o777) == 0o600
    cal, glove = load_calibration(out)
    assert glove == session.glove
    np.testing.assert_allclose(cal.imus[0].mag.hard_iron_uT,
                               calibrate_session(session).calibration.imus[0].mag.hard_iron_uT)
    bad = tmp_path / "bad.json"
    bad.write_text("{}")
    with pytest.raises(ValueError, match="not a glove calibration"):
        load_calibration(bad)


def test_accelerometer_tilt_error_is_small_in_every_direction_for_every_imu():
    # The thumb's IMUs sit turned about the bone, so the six poses reach their axes obliquely and the
    # datasheet's cross-axis coupling matters: the calibration must not leave (or create) degrees of tilt.
    rec = run_scenario(Scenario(motion="calibration", layout="full", seed=10001, glove_seed=1))
    report = calibrate_session(rec)
    rng = np.random.default_rng(0)
    g = rng.normal(size=(2000, 3))
    g *= 9.81 / np.linalg.norm(g, axis=1, keepdims=True)
    for cal, truth, seg in zip(report.calibration.imus, imu_errors_of(rec), rec.glove.sensor_segments):
        corrected = cal.acc.apply(g @ truth.acc_matrix.T + truth.acc_bias_m_s2)
        cos = np.sum(corrected * g, axis=1) / np.linalg.norm(corrected, axis=1) / 9.81
        tilt = np.degrees(np.arccos(np.clip(cos, -1, 1)))
        assert tilt.mean() < 1.2 and tilt.max() < 2.5, (seg, tilt.mean(), tilt.max())
