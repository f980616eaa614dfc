"""The simulated glove against physics: gyroscope integration, gravity, the geomagnetic field, lever arms.

The physics tests run for a right and a left hand (``SIDES``): a left hand is simulated from its own poses.
"""

import hashlib

import numpy as np
import pytest

from glove import quaternion as quat
from glove.files.recording import load, save
from glove.hand_model.joints import JOINT_INDEX
from glove.hand_model.kinematics import sensor_offset_m
from glove.hardware.device import STATUS_GYR_SATURATED, STATUS_MISSING
from glove.simulator import MagneticDisturbance, SimulationConfig, earth_field_enu, imu_errors_of, simulate
from glove.simulator.arm import ArmMotionSettings
from glove.simulator.imu_model import Mpu9250ErrorModel, draw_errors, quantise

RATE = 100.0
SIDES = ("right", "left")
NO_SWAY = ArmMotionSettings(sway_rotation_deg=0.0, sway_translation_mm=0.0)


def finger_wave(seconds=20.0, still_s=3.0, amp_deg=40.0, freq_hz=0.7):
    """Every flexion joint oscillates after a still start; abductions sway a little."""
    t = np.arange(int(seconds * RATE)) / RATE
    x = np.clip((t - still_s) / 2.0, 0, 1)
    ramp = x**3 * (10 - 15 * x + 6 * x**2)  # smoothstep: continuous acceleration
    a = np.zeros((t.size, 20))
    for name, j in JOINT_INDEX.items():
        phase = 0.3 * j
        amp = np.radians(amp_deg if name.endswith("_flex") else 5.0)
        a[:, j] = ramp * amp * (1 - np.cos(2 * np.pi * freq_hz * t + phase)) / 2
    return t, a


def integrate(q0, gyr, dt):
    """Trapezoidal rate over each interval: q[k+1] = q[k] exp(dt (w[k] + w[k+1]) / 2)."""
    mid = 0.5 * (gyr[:-1] + gyr[1:])
    return quat.integrate_body_rate(q0, mid, dt)


@pytest.mark.parametrize("side", SIDES)
def test_integrated_gyroscope_recovers_true_orientation_ideal_sensors(side):
    t, a = finger_wave()
    rec = simulate(t, a, SimulationConfig(side=side, layout="full", seed=4, errors=Mpu9250ErrorModel.ideal(),
                                          still_until_s=3.0))
    gyr, _, _ = rec.si()
    q = integrate(rec.truth.sensor_quat_wxyz[0], gyr, 1 / RATE)
    err_deg = np.degrees(quat.angle_between(q, rec.truth.sensor_quat_wxyz))
    # Only int16 quantisation (0.061 dps) and the trapezoid rule remain: well under half a degree in 20 s.
    assert err_deg.max() < 0.3, err_deg.max()


@pytest.mark.parametrize("side", SIDES)
def test_integrated_gyroscope_within_stated_noise_with_mpu9250_errors(side):
    seconds = 20.0
    t, a = finger_wave(seconds)
    model = Mpu9250ErrorModel()
    rec = simulate(t, a, SimulationConfig(side=side, layout="full", seed=5, errors=model, still_until_s=3.0))
    gyr, _, _ = rec.si()
    for s, err in enumerate(imu_errors_of(rec)):
        # Remove what a calibration would (initial bias, scale and cross-axis); noise and drift remain.
        corrected = (gyr[:, s] - err.gyr_bias_rad_s) @ np.linalg.inv(err.gyr_matrix).T
        q = integrate(rec.truth.sensor_quat_wxyz[0, s], corrected, 1 / RATE)
        err_deg = np.degrees(quat.angle_between(q, rec.truth.sensor_quat_wxyz[:, s]))
        # One-axis 1-sigma growth: angle random walk N sqrt(T) plus rate random walk K T^1.5 / sqrt(3).
        sigma = (model.gyr_noise_density_dps_rthz * np.sqrt(seconds)
                 + model.gyr_bias_random_walk_dps_rts * seconds**1.5 / np.sqrt(3))
        assert err_deg.max() < 4 * np.sqrt(3) * sigma + 0.3, (s, err_deg.max(), sigma)


@pytest.mark.parametrize("side", SIDES)
def test_accelerometer_reads_gravity_at_rest(side):
    t, a = finger_wave(seconds=6.0, still_s=4.0)
    rec = simulate(t, a, SimulationConfig(side=side, layout="full", seed=6, errors=Mpu9250ErrorModel.ideal(),
                                          still_until_s=4.0))
    _, acc, _ = rec.si()
    still = rec.t_s < 3.0
    g_sensor = quat.rotate_inverse(rec.truth.sensor_quat_wxyz[still], np.array([0, 0, 9.81]))
    # Quantisation is 0.0024 m/s²; the arm's micro-motion while still adds a few mm/s².
    np.testing.assert_allclose(acc[still], g_sensor, atol=0.02)
    # And with the datasheet errors, undoing bias and scale gives gravity within the noise.
    rec = simulate(t, a, SimulationConfig(side=side, layout="full", seed=6, still_until_s=4.0))
    _, acc, _ = rec.si()
    for s, err in enumerate(imu_errors_of(rec)):
        corrected = (acc[still, s] - err.acc_bias_m_s2) @ np.linalg.inv(err.acc_matrix).T
        g_s = quat.rotate_inverse(rec.truth.sensor_quat_wxyz[still, s], np.array([0, 0, 9.81]))
        _, acc_std, _ = Mpu9250ErrorModel().noise_std(RATE)
        assert np.abs(corrected.mean(axis=0) - g_s.mean(axis=0)).max() < 0.01
        assert np.std(corrected - g_s) == pytest.approx(acc_std, rel=0.15)


@pytest.mark.parametrize("side", SIDES)
def test_magnetometer_reads_the_configured_field(side):
    t, a = finger_wave(seconds=10.0)
    cfg = SimulationConfig(side=side, layout="reduced", seed=7, errors=Mpu9250ErrorModel.ideal(), field_total_uT=45.0,
                           inclination_deg=60.0)
    rec = simulate(t, a, cfg)
    _, _, mag = rec.si()
    b = earth_field_enu(45.0, 60.0)
    expected = quat.rotate_inverse(rec.truth.sensor_quat_wxyz, b)
    np.testing.assert_allclose(mag, expected, atol=0.08)  # half an LSB of 0.15 µT
    np.testing.assert_allclose(np.linalg.norm(mag, axis=-1), 45.0, atol=0.15)
    # The dip angle seen in the earth frame is the configured inclination.
    earth = quat.rotate(rec.truth.sensor_quat_wxyz, mag)
    dip = np.degrees(np.arctan2(-earth[..., 2], np.hypot(earth[..., 0], earth[..., 1])))
    np.testing.assert_allclose(dip, 60.0, atol=0.3)


@pytest.mark.parametrize("side", SIDES)
def test_lever_arm_gives_centripetal_and_tangential_acceleration(side):
    amp, w = 0.6, 2 * np.pi * 1.5  # rad, rad/s
    t = np.arange(600) / RATE
    a = np.zeros((t.size, 20))
    a[:, JOINT_INDEX["index_mcp_flex"]] = amp * np.sin(w * t)
    cfg = SimulationConfig(side=side, layout="full", seed=8, errors=Mpu9250ErrorModel.ideal(), arm=NO_SWAY)
    rec = simulate(t, a, cfg)
    s = rec.glove.sensor_segments.index("index_proximal")
    th_d = amp * w * np.cos(w * t)
    th_dd = -amp * w**2 * np.sin(w * t)
    r = np.linalg.norm(sensor_offset_m(cfg.hand(), "index_proximal"))  # the offset is perpendicular to the MCP axis
    lin = rec.truth.acc_m_s2[:, s] - quat.rotate_inverse(rec.truth.sensor_quat_wxyz[:, s], np.array([0, 0, 9.81]))
    inner = slice(5, -5)  # the spline's end conditions differ from a sine at the two ends
    np.testing.assert_allclose(np.linalg.norm(lin, axis=-1)[inner], (r * np.hypot(th_dd, th_d**2))[inner], rtol=0.01,
                               atol=0.01)
    # The gyroscope sees the flexion rate about the segment's y (flexion) axis, nothing else.
    np.testing.assert_allclose(rec.truth.gyr_rad_s[inner, s, 1], th_d[inner], atol=0.01)
    np.testing.assert_allclose(rec.truth.gyr_rad_s[inner, s, [0, 2]], 0.0, atol=1e-6)


@pytest.mark.parametrize("side", SIDES)
def test_palm_moves_too(side):
    t, a = finger_wave(seconds=20.0)
    rec = simulate(t, a,
                   SimulationConfig(side=side, layout="reduced", seed=9, errors=Mpu9250ErrorModel.ideal(),
                                    still_until_s=3.0))
    palm_rate = np.linalg.norm(rec.truth.gyr_rad_s[:, 0], axis=-1)
    assert palm_rate[rec.t_s < 2.5].max() < np.radians(0.5)  # nearly still in the reference pose
    assert palm_rate[rec.t_s > 8].max() > np.radians(1.0)  # the forearm sways afterwards


def test_same_seed_same_file_other_seed_other_data(tmp_path):
    t, a = finger_wave(seconds=5.0)
    digests = []
    for seed in (11, 11, 12):
        p = save(simulate(t, a, SimulationConfig(seed=seed, random_magnetic_disturbance=True)),
                 tmp_path / f"r{len(digests)}.npz")
        digests.append(hashlib.sha256(p.read_bytes()).hexdigest())
    assert digests[0] == digests[1]
    assert digests[0] != digests[2]


def test_saturation_is_clipped_and_flagged():
    t = np.arange(300) / RATE
    a = np.zeros((t.size, 20))
    a[:, JOINT_INDEX["index_pip_flex"]] = 0.8 * np.sin(2 * np.pi * 3.0 * t)  # peak 15 rad/s = 860 dps
    rec = simulate(t, a,
                   SimulationConfig(layout="full", seed=1, gyr_full_scale_dps=250.0, errors=Mpu9250ErrorModel.ideal()))
    s = rec.glove.sensor_segments.index("index_middle")
    flagged = (rec.imu_status[:, s] & STATUS_GYR_SATURATED) != 0
    assert flagged.mean() > 0.3
    assert np.abs(rec.raw_gyr[flagged, s]).max() >= 32767
    assert not np.any(rec.imu_status[:, 0] & STATUS_GYR_SATURATED)


def test_dropped_frames_leave_sequence_gaps_and_missing_imus_are_flagged():
    t, a = finger_wave(seconds=30.0)
    rec = simulate(t, a, SimulationConfig(seed=3, frame_drop_rate=0.05, imu_miss_rate=0.01, still_until_s=3.0))
    lost = np.diff(rec.seq.astype(int)) - 1
    trailing = t.size - 1 - int(rec.seq[-1])  # frames lost after the last one received leave no gap
    assert lost.sum() + trailing == t.size - rec.n_frames == rec.truth.details["frames_dropped"]
    assert 0.03 < lost.sum() / t.size < 0.07
    np.testing.assert_allclose(np.diff(rec.device_timestamp_us), 1e4 * (lost + 1))
    missing = rec.imu_status == STATUS_MISSING
    assert 0.005 < missing.mean() < 0.02
    assert np.all(rec.raw_gyr[missing] == 0)


def test_magnetic_disturbance_changes_the_field_norm_only_during_the_episode():
    t, a = finger_wave(seconds=20.0)
    dist = MagneticDisturbance(start_s=8.0, duration_s=4.0, field_uT=(20.0, 0.0, 10.0))
    rec = simulate(t, a, SimulationConfig(seed=2, errors=Mpu9250ErrorModel.ideal(), magnetic_disturbances=(dist,)))
    norm = np.linalg.norm(rec.si()[2][:, 0], axis=-1)
    inside = (rec.t_s > 8.6) & (rec.t_s < 11.4)
    outside = (rec.t_s < 7.9) | (rec.t_s > 12.1)
    earth = earth_field_enu()
    np.testing.assert_allclose(norm[inside], np.linalg.norm(earth + [20.0, 0.0, 10.0]), atol=0.2)
    np.testing.assert_allclose(norm[outside], np.linalg.norm(earth), atol=0.2)


def test_recording_round_trip_and_privacy(tmp_path):
    t, a = finger_wave(seconds=4.0)
    rec = simulate(t, a, SimulationConfig(layout="full", seed=1), gesture_labels=np.full(t.size, "fist_clench"))
    p = save(rec, tmp_path / "sub" / "rec.npz")
    assert (p.stat().st_mode & 0o777) == 0o600
    back = load(p)
    np.testing.assert_array_equal(back.raw_acc, rec.raw_acc)
    np.testing.assert_array_equal(back.truth.angles_rad, rec.truth.angles_rad)
    assert back.glove == rec.glove
    assert list(back.truth.gesture_labels[:2]) == ["fist_clench", "fist_clench"]
    assert back.truth.details["config"]["seed"] == 1


def test_error_draws_stay_within_datasheet_bounds():
    model = Mpu9250ErrorModel()
    rng = np.random.default_rng(0)
    for _ in range(50):
        e = draw_errors(model, rng)
        assert np.all(np.abs(np.degrees(e.gyr_bias_rad_s)) <= model.gyr_bias_max_dps)
        assert np.all(np.abs(np.diag(e.acc_matrix) - 1) <= model.acc_scale_max)
        assert np.all(np.abs(e.acc_bias_m_s2) <= np.array(model.acc_bias_max_mg) * 1e-3 * 9.80665)
        assert np.degrees(quat.angle_between(e.mounting_quat_wxyz,
                                             quat.IDENTITY)) <= np.sqrt(3) * model.mounting_misalignment_max_deg
    counts, sat = quantise(np.array([[0.49, -0.51, 1e9]]), 1.0)
    np.testing.assert_array_equal(counts, [[0, -1, 32767]])
    assert sat.tolist() == [True]


def test_bad_trajectories_are_refused():
    t = np.arange(100) / RATE
    with pytest.raises(ValueError, match=r"\(N, 20\)"):
        simulate(t, np.zeros((100, 19)), SimulationConfig())
    with pytest.raises(ValueError, match="NaN"):
        simulate(t, np.full((100, 20), np.nan), SimulationConfig())
    with pytest.raises(ValueError, match="uniform"):
        simulate(t * 2, np.zeros((100, 20)), SimulationConfig())
    with pytest.raises(ValueError, match="unknown layout"):
        simulate(t, np.zeros((100, 20)), SimulationConfig(layout="nine"))


def test_calibration_session_holds_six_poses_and_sweeps_the_field_directions():
    from glove.simulator.scenario import Scenario, run_scenario

    rec = run_scenario(Scenario(motion="calibration", layout="reduced", seed=3), errors=Mpu9250ErrorModel.ideal())
    acc = rec.truth.acc_m_s2[:, 0]  # the palm IMU
    phases = rec.truth.phase_labels
    seen = set()
    for name in ("flat", "palm_up", "thumb_up", "thumb_down", "fingers_up", "fingers_down"):
        held = acc[phases == f"pose_{name}"]
        assert np.linalg.norm(held.std(axis=0)) < 0.5  # held: only the arm's sway of a few degrees (a move gives m/s²)
        axis = np.argmax(np.abs(held.mean(axis=0)))
        seen.add((int(axis), bool(held.mean(axis=0)[axis] > 0)))
    assert len(seen) == 6  # gravity along each of +-x, +-y, +-z of the sensor (allowing for its mounting)
    # The eight turns the field through most directions of the sensor frame: 26 direction bins, most hit.
    mag = rec.truth.mag_uT[phases == "figure_eight", 0]
    d = mag / np.linalg.norm(mag, axis=-1, keepdims=True)
    bins = np.array([[i, j, k] for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1) if (i, j, k) != (0, 0, 0)],
                    float)
    bins /= np.linalg.norm(bins, axis=-1, keepdims=True)
    hit = np.unique(np.argmax(d @ bins.T, axis=-1))
    assert hit.size >= 22


def test_one_glove_in_two_sessions_keeps_its_errors_but_not_its_noise():
    t, a = finger_wave(seconds=4.0)
    first = simulate(t, a, SimulationConfig(seed=1, glove_seed=9))
    second = simulate(t, a, SimulationConfig(seed=2, glove_seed=9))
    other = simulate(t, a, SimulationConfig(seed=1, glove_seed=10))
    assert first.truth.details["imu_errors"] == second.truth.details["imu_errors"]
    assert first.truth.details["imu_errors"] != other.truth.details["imu_errors"]
    assert not np.array_equal(first.raw_gyr, second.raw_gyr)
    # Without a glove seed the session seed picks the glove, as before.
    assert simulate(t, a, SimulationConfig(seed=9)).truth.details["imu_errors"] == first.truth.details["imu_errors"]


# -- local sources: dipoles and a steel table, each IMU seeing the field at its own position ---------------------

from glove.simulator.field_sources import (  # noqa: E402
    SOURCE_KINDS,
    LocalField,
    SourcePlacement,
    SteelTable,
    dipole_field_uT,
    field_table,
    mirror,
)


def _numerical_dipole_field(m, source, point, h=1e-6):
    """-µ0 ∇φ with φ = m·r / (4π r³), by central differences: an independent route to the dipole field, µT."""
    def phi(p):
        r = p - source
        return 0.1 * np.dot(m, r) / np.linalg.norm(r) ** 3  # µ0/4π = 0.1 µT·m/A

    return -np.array([(phi(point + h * e) - phi(point - h * e)) / (2 * h) for e in np.eye(3)])


def test_dipole_field_matches_the_analytic_formula():
    m = np.array([0.03, -0.05, 0.08])
    for r in (0.05, 0.1, 0.2):
        # On the axis 2·0.1·m/r³, across it -0.1·m/r³: a cube law.
        m_hat = m / np.linalg.norm(m)
        np.testing.assert_allclose(dipole_field_uT(m, np.zeros(3), r * m_hat), 0.2 * m / r**3, rtol=1e-12)
        across = np.cross(m_hat, [1.0, 0.0, 0.0])
        across /= np.linalg.norm(across)
        np.testing.assert_allclose(dipole_field_uT(m, np.zeros(3), r * across), -0.1 * m / r**3, rtol=1e-12)
    rng = np.random.default_rng(0)
    for _ in range(20):
        src, pt = rng.normal(size=3) * 0.1, rng.normal(size=3) * 0.1
        np.testing.assert_allclose(dipole_field_uT(m, src, pt), _numerical_dipole_field(m, src, pt), rtol=1e-5)
    # The documented table of strengths: a phone (0.1 A·m²) gives 20 µT on axis at 10 cm.
    assert field_table()["phone"][1] == pytest.approx(0.2 * SOURCE_KINDS["phone"].moment_A_m2 / 0.1**3)


def test_image_in_a_steel_table_makes_the_field_normal_to_its_surface():
    # Very permeable steel: k -> 1; a tilted dipole 5 cm above the surface z = 0.
    pos, m = np.array([0.0, 0.0, 0.05]), np.array([0.04, 0.02, 0.03])
    ipos, im = mirror(pos, m, 0.0, 1.0)
    surface = np.array([[x, y, 0.0] for x in (-0.06, 0.0, 0.03) for y in (-0.04, 0.02)])
    b = dipole_field_uT(m, pos, surface) + dipole_field_uT(im, ipos, surface)
    np.testing.assert_allclose(b[:, :2], 0.0, atol=1e-9)
    assert np.all(np.abs(b[:, 2]) > 1.0)


def test_steel_table_remanence_has_the_documented_strength():
    # docs/simulator-disturbance.md: about 8 µT RMS 5 cm above the top, about 2 µT at 10 cm.
    grid = np.stack(np.meshgrid(np.linspace(-0.15, 0.15, 7), np.linspace(-0.15, 0.15, 7)), -1).reshape(1, -1, 2)
    rms = {}
    for h in (0.05, 0.10):
        pts = np.concatenate((grid, np.full((1, grid.shape[1], 1), h)), axis=-1)
        b = [LocalField((), SteelTable(), np.eye(3), np.zeros(3), np.random.default_rng(s)).at(
            np.zeros(1), pts, np.eye(3)[None], np.zeros((1, 3))) for s in range(6)]
        rms[h] = float(np.sqrt(np.mean(np.concatenate(b) ** 2) * 3))
    assert 5.0 < rms[0.05] < 12.0 and 1.0 < rms[0.10] < 3.5, rms


def _local_field_earth(rec):
    """(N, S, 3) field each IMU saw, earth frame, minus the geomagnetic field (error-free sensors)."""
    earth = quat.rotate(rec.truth.sensor_quat_wxyz, rec.truth.mag_uT)
    return earth - np.asarray(rec.truth.details["earth_field_uT"])


def test_each_imu_sees_a_phone_at_its_own_position():
    t, a = finger_wave(seconds=8.0)
    cfg = SimulationConfig(layout="full", seed=3, errors=Mpu9250ErrorModel.ideal(), still_until_s=3.0,
                           source_placements=(SourcePlacement("phone", 0.10),))
    rec = simulate(t, a, cfg)
    local = np.linalg.norm(_local_field_earth(rec), axis=-1)
    palm = rec.glove.sensor_segments.index("palm")
    # Lying flat 10 cm beside the palm's IMU, the phone's moment is across the line to it: 0.1·m/r³ = 10 µT.
    assert local[0, palm] == pytest.approx(10.0, rel=1e-6)
    # The other IMUs are elsewhere and see other fields (the old model gave every IMU the same one).
    assert np.ptp(local[0]) > 5.0
    # ... and in other directions: the horizontal field, which sets each IMU's heading, differs between them.
    total = _local_field_earth(rec)[0] + np.asarray(rec.truth.details["earth_field_uT"])
    heading_deg = np.degrees(np.arctan2(total[:, 0], total[:, 1]))
    assert np.ptp(heading_deg) > 5.0
    # The uniform episode of the old model, for contrast, is the same at every IMU.
    old = simulate(t, a, SimulationConfig(layout="full", seed=3, errors=Mpu9250ErrorModel.ideal(),
                                          magnetic_disturbances=(MagneticDisturbance(0.0, 10.0, (20.0, 0.0, 0.0)),)))
    assert np.ptp(np.linalg.norm(_local_field_earth(old)[400], axis=-1)) < 1e-9


def test_field_falls_with_the_cube_of_the_distance_in_the_simulator():
    t, a = finger_wave(seconds=5.0)
    palm_field = {}
    for d in (0.05, 0.10, 0.20):
        cfg = SimulationConfig(layout="reduced", seed=3, errors=Mpu9250ErrorModel.ideal(),
                               source_placements=(SourcePlacement("laptop", d),))
        rec = simulate(t, a, cfg)
        palm_field[d] = np.linalg.norm(_local_field_earth(rec)[0, rec.glove.sensor_segments.index("palm")])
    assert palm_field[0.05] / palm_field[0.10] == pytest.approx(8.0, rel=1e-6)
    assert palm_field[0.10] / palm_field[0.20] == pytest.approx(8.0, rel=1e-6)


def test_moving_source_comes_and_goes_and_a_watch_moves_with_the_hand():
    t, a = finger_wave(seconds=25.0)
    cfg = SimulationConfig(layout="reduced", seed=5, errors=Mpu9250ErrorModel.ideal(), still_until_s=3.0,
                           source_placements=(SourcePlacement("magnet", 0.05, moving=True),))
    rec = simulate(t, a, cfg)
    palm = rec.glove.sensor_segments.index("palm")
    b = np.linalg.norm(_local_field_earth(rec)[:, palm], axis=-1)
    start, near = b[rec.t_s < 3.0], b[np.abs(rec.t_s - 8.0) < 0.05]  # at 3x the distance, then near at 3 + 5 s
    assert start.max() < 1.5 * start.min() and near.min() > 15.0 * start.max()
    # A watch clasp is rigid with the palm: in the palm IMU's frame its field does not change as the hand turns.
    watch = simulate(t, a, SimulationConfig(layout="reduced", seed=5, errors=Mpu9250ErrorModel.ideal(),
                                            still_until_s=3.0,
                                            source_placements=(SourcePlacement("watch"),)))
    plain = simulate(t, a,
                     SimulationConfig(layout="reduced", seed=5, errors=Mpu9250ErrorModel.ideal(), still_until_s=3.0))
    in_palm = watch.truth.mag_uT[:, palm] - plain.truth.mag_uT[:, palm]
    assert np.linalg.norm(in_palm, axis=-1).min() > 5.0
    np.testing.assert_allclose(in_palm, np.broadcast_to(in_palm[0], in_palm.shape), atol=1e-6)
    assert np.degrees(quat.angle_between(watch.truth.palm_quat_wxyz[0], watch.truth.palm_quat_wxyz)).max() > 2.0


def test_steel_table_bends_the_field_differently_at_each_imu_and_same_seed_same_table():
    t, a = finger_wave(seconds=4.0)
    cfg = SimulationConfig(layout="full", seed=8, errors=Mpu9250ErrorModel.ideal(), steel_table=SteelTable())
    rec = simulate(t, a, cfg)
    local = np.linalg.norm(_local_field_earth(rec)[0], axis=-1)
    assert local.max() > 2.0 and np.ptp(local) > 1.0
    np.testing.assert_array_equal(simulate(t, a, cfg).raw_mag, rec.raw_mag)
    assert "field_sources" in rec.truth.details and rec.truth.details["config"]["steel_table"] is not None


def test_recordings_without_local_sources_keep_their_configuration_record():
    # Old seeds give the same files: the new options leave no trace in a recording that does not use them.
    t, a = finger_wave(seconds=2.0)
    rec = simulate(t, a, SimulationConfig(seed=1))
    assert not {"dipole_sources", "source_placements", "steel_table"} & set(rec.truth.details["config"])
    assert "field_sources" not in rec.truth.details


def test_scenario_and_sim_url_options_of_the_sources():
    from glove.simulator.scenario import Scenario, simulation_config

    s = Scenario.from_query({"phone_cm": "10", "magnet_cm": "3", "watch": "1", "steel_table": "true",
                             "moving_sources": "yes"})
    cfg = simulation_config(s)
    assert [p.kind for p in cfg.source_placements] == ["phone", "magnet", "watch"]
    assert cfg.source_placements[0].distance_m == pytest.approx(0.10) and cfg.source_placements[0].moving
    assert cfg.steel_table == SteelTable()
    assert simulation_config(Scenario()).source_placements == () and simulation_config(Scenario()).steel_table is None
    for bad in ({"phone_cm": "1"}, {"laptop_cm": "nan"}, {"watch": "maybe"}):
        with pytest.raises(ValueError):
            Scenario.from_query(bad)


def test_simulate_command_line_source_options():
    import argparse

    from glove.cli.simulate import add_scenario_arguments, scenario_from_args
    from glove.simulator.scenario import simulation_config

    p = argparse.ArgumentParser()
    add_scenario_arguments(p)
    args = p.parse_args(["--motion", "fist_clench", "--laptop-cm", "20", "--steel-table", "--watch"])
    s = scenario_from_args(args)
    assert s.laptop_cm == 20.0 and s.steel_table and s.watch and s.phone_cm is None and s.hand == "right"
    with pytest.raises(SystemExit):
        p.parse_args(["--motion", "fist_clench", "--magnet-cm", "200"])
    for hand, side, says in (("left", "left", True), ("unknown", "right", False)):
        s = scenario_from_args(p.parse_args(["--motion", "pinch", "--hand", hand]))
        cfg = simulation_config(s)
        assert (s.hand, cfg.side, cfg.glove_says_side, cfg.hand().side) == (hand, side, says, side)
    with pytest.raises(SystemExit):
        p.parse_args(["--motion", "pinch", "--hand", "both"])


def test_compiled_table_field_equals_the_numpy_formula():
    pytest.importorskip("numba")
    pts = np.random.default_rng(1).normal(size=(50, 4, 3)) * 0.05 + [0.0, 0.0, 0.06]
    pts[0, 0] = [0.0, 0.0, 0.0]  # inside the minimum distance of a patch: both clamp the same way
    fields = {}
    for backend in ("numba", "numpy"):
        lf = LocalField((), SteelTable(), np.eye(3), np.zeros(3), np.random.default_rng(0), backend=backend)
        fields[backend] = lf.at(np.zeros(50), pts, np.tile(np.eye(3), (50, 1, 1)), np.zeros((50, 3)))
    np.testing.assert_allclose(fields["numba"], fields["numpy"], rtol=0, atol=1e-9)
    assert np.abs(fields["numpy"]).max() > 1.0


def test_a_phone_bends_relative_orientations_where_a_uniform_field_did_not():
    # Ideal sensors, fingers moving: what the orientation filter makes of each IMU's field. The uniform episode
    # turns every heading alike (relative orientations, so joint angles, untouched); a phone 5 cm from the palm
    # turns the palm's heading more than an index finger's.
    from glove.orientation import estimate

    t, a = finger_wave(seconds=20.0)
    palm_tip = None
    errors = {}
    for name, extra in (("uniform", {"magnetic_disturbances": (MagneticDisturbance(0.0, 30.0, (25.0, 10.0, 0.0)),)}),
                        ("phone", {"source_placements": (SourcePlacement("phone", 0.05),)})):
        rec = simulate(t, a, SimulationConfig(layout="full", seed=6, errors=Mpu9250ErrorModel.ideal(),
                                              still_until_s=3.0,
                                              **extra))
        if palm_tip is None:
            palm_tip = (rec.glove.sensor_segments.index("palm"), rec.glove.sensor_segments.index("index_middle"))
        gyr, acc, mag = rec.si()
        q = estimate(gyr, acc, mag, RATE)
        p, f = palm_tip
        rel_est = quat.multiply(quat.conjugate(q[:, p]), q[:, f])
        rel_true = quat.multiply(quat.conjugate(rec.truth.sensor_quat_wxyz[:, p]), rec.truth.sensor_quat_wxyz[:, f])
        errors[name] = float(np.median(np.degrees(quat.angle_between(rel_est, rel_true))[rec.t_s > 5.0]))
    assert errors["uniform"] < 1.0 and errors["phone"] > errors["uniform"] + 2.0, errors
