"""The orientation filter against simulated ground truth, per-frame against batch, and bad inputs."""

from __future__ import annotations

import importlib.util
import math

import numpy as np
import pytest

from glove import quaternion as quat
from glove.orientation import OrientationFilter, OrientationSettings, Status, estimate
from glove.orientation.accuracy import earth_errors_rad, rmse_deg
from glove.orientation.initial import from_acc_mag
from glove.orientation.synthetic import FIELD_ENU_UT, integrate, random_orientations, sense, smooth_rates

RATE_HZ = 100.0


def _trajectory(seconds: float, rms_rad_s: float, n_sensors: int = 3, seed: int = 0, still_s: float = 0.0):
    n = int(seconds * RATE_HZ)
    omega = smooth_rates(n, n_sensors, RATE_HZ, rms_rad_s, seed=seed) if rms_rad_s > 0 else np.zeros((n, n_sensors, 3))
    omega[: int(still_s * RATE_HZ)] = 0.0
    q = integrate(random_orientations(n_sensors, seed + 100), omega, RATE_HZ)
    return q, omega


def _errors_deg(q_est: np.ndarray, q_true: np.ndarray, start_s: float = 0.0):
    """(total, heading, inclination) RMSE over all sensors after ``start_s``."""
    k = int(start_s * RATE_HZ)
    tot, head, inc = (np.degrees(a[k:]) for a in earth_errors_rad(q_est, q_true))
    rms = lambda a: float(np.sqrt(np.mean(a**2)))  # noqa: E731
    return rms(tot), rms(head), rms(inc)


def test_initial_orientation_recovers_random_orientations_exactly():
    q = random_orientations(200, seed=3)
    acc = quat.rotate_inverse(q, [0.0, 0.0, 9.81])
    mag = quat.rotate_inverse(q, FIELD_ENU_UT)
    # arccos resolves angles down to about 3e-8 rad.
    assert np.degrees(quat.angle_between(from_acc_mag(acc, mag), q)).max() < 1e-5


def test_static_sensors_converge_and_hold():
    q, omega = _trajectory(20.0, 0.0)
    rec = sense(q, omega, RATE_HZ)
    est = estimate(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT, RATE_HZ)
    total, _, _ = _errors_deg(est, q, start_s=2.0)
    assert total < 0.5  # deg: noise only, no motion


@pytest.mark.parametrize(("rms_rad_s", "bound_deg"), [(0.5, 1.0), (3.0, 2.0)], ids=["slow", "fast"])
def test_rotation_tracks_truth(rms_rad_s, bound_deg):
    q, omega = _trajectory(60.0, rms_rad_s, seed=1)
    rec = sense(q, omega, RATE_HZ, seed=2)
    est = estimate(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT, RATE_HZ)
    total, _, _ = _errors_deg(est, q, start_s=5.0)
    assert total < bound_deg


def test_linear_acceleration_episode_barely_tilts_the_estimate():
    q, omega = _trajectory(60.0, 0.5, seed=4)
    n = len(q)
    t = np.arange(n) / RATE_HZ
    lin = np.zeros(omega.shape)
    episode = (t > 20) & (t < 35)
    # A hand shaking back and forth: 4 m/s^2 at 1.5 Hz horizontally, 2 m/s^2 vertically.
    lin[episode, :, 0] = 4.0 * np.sin(2 * np.pi * 1.5 * t[episode])[:, None]
    lin[episode, :, 2] = 2.0 * np.sin(2 * np.pi * 1.1 * t[episode])[:, None]
    rec = sense(q, omega, RATE_HZ, lin_acc_enu_m_s2=lin, seed=5)
    est = estimate(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT, RATE_HZ)
    _, _, inclination = earth_errors_rad(est[episode], q[episode])
    assert np.degrees(np.sqrt(np.mean(inclination**2))) < 2.0


def test_earth_frame_low_pass_keeps_the_inclination_in_sustained_translation():
    # Slow rotation while the hand is carried back and forth for 40 s (1 m/s^2 at 0.4 Hz): slow enough to pass
    # the filter's own correction, the case where VQF's low-pass in an almost inertial frame helps.
    q, omega = _trajectory(60.0, 0.3, seed=30)
    t = np.arange(len(q)) / RATE_HZ
    lin = np.zeros(omega.shape)
    episode = t > 15
    lin[episode, :, 0] = 1.0 * np.sin(2 * np.pi * 0.4 * t[episode])[:, None]
    lin[episode, :, 1] = 0.8 * np.sin(2 * np.pi * 0.3 * t[episode] + 1.0)[:, None]
    rec = sense(q, omega, RATE_HZ, lin_acc_enu_m_s2=lin, seed=31)
    incl = {}
    for tau in (0.0, 1.0):
        settings = OrientationSettings(acc_lowpass_tau_s=tau)
        est = estimate(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT, RATE_HZ, settings)
        _, _, inclination = earth_errors_rad(est[episode], q[episode])
        incl[tau] = np.degrees(np.sqrt(np.mean(inclination**2)))
    assert incl[1.0] < 0.7 * incl[0.0], incl


def test_magnetic_disturbance_is_rejected_and_heading_recovers():
    q, omega = _trajectory(80.0, 0.7, seed=6)
    n = len(q)
    t = np.arange(n) / RATE_HZ
    disturbance = np.zeros(omega.shape)
    episode = (t > 30) & (t < 45)
    disturbance[episode] = [25.0, -10.0, 15.0]  # a laptop next to the hand
    rec = sense(q, omega, RATE_HZ, mag_disturbance_enu_uT=disturbance, seed=7)
    result = OrientationFilter(q.shape[1], RATE_HZ).run(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT)
    disturbed = (result.status & Status.MAG_DISTURBED) != 0
    assert disturbed[episode].mean() > 0.95
    assert disturbed[t < 30].mean() < 0.01 and disturbed[t > 46].mean() < 0.01
    _, heading, _ = earth_errors_rad(result.quaternion, q)
    assert np.degrees(np.sqrt(np.mean(heading[episode] ** 2))) < 2.0
    assert np.degrees(np.sqrt(np.mean(heading[t > 50] ** 2))) < 1.5

    # Without rejection the same disturbance would pull the heading by tens of degrees: the test can fail.
    blind = OrientationSettings(mag_norm_tolerance=10.0, mag_dip_tolerance_rad=math.pi)
    q_blind = estimate(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT, RATE_HZ, blind)
    _, heading_blind, _ = earth_errors_rad(q_blind, q)
    assert np.degrees(np.sqrt(np.mean(heading_blind[episode] ** 2))) > 5.0


def test_new_magnetic_environment_is_adopted():
    q, omega = _trajectory(90.0, 1.0, n_sensors=2, seed=8)
    t = np.arange(len(q)) / RATE_HZ
    # From 20 s on the field is weaker and steeper for good (another room), same horizontal direction.
    shift = np.zeros(omega.shape)
    shift[t > 20] = -0.3 * FIELD_ENU_UT + [0.0, 0.0, -5.0]
    rec = sense(q, omega, RATE_HZ, mag_disturbance_enu_uT=shift, seed=9)
    result = OrientationFilter(2, RATE_HZ).run(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT)
    renewed = (result.status & Status.MAG_NEW_FIELD) != 0
    assert renewed.any(axis=0).all()
    first = np.argmax(renewed, axis=0) / RATE_HZ
    assert np.all((first > 20 + 19) & (first < 20 + 40))
    disturbed = (result.status & Status.MAG_DISTURBED) != 0
    assert disturbed[t > 70].mean() < 0.01


def test_gyroscope_bias_is_estimated():
    bias = np.array([[0.02, -0.01, 0.015], [-0.015, 0.02, -0.02]])
    q, omega = _trajectory(90.0, 0.5, n_sensors=2, seed=10, still_s=5.0)
    rec = sense(q, omega, RATE_HZ, gyr_bias_rad_s=bias, seed=11)
    f = OrientationFilter(2, RATE_HZ)
    result = f.run(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT)
    assert np.abs(f.gyr_bias_rad_s - bias).max() < 0.002  # rad/s
    total, _, _ = _errors_deg(result.quaternion, q, start_s=10.0)
    assert total < 1.5
    # 6-axis the heading has no reference: only the estimated bias keeps it from drifting 1 deg/s.
    q6 = estimate(rec.gyr_rad_s, rec.acc_m_s2, None, RATE_HZ)
    _, heading6, _ = earth_errors_rad(q6, q)
    drift = np.degrees(heading6[-1] - heading6[int(10 * RATE_HZ)])
    assert np.all(np.abs(drift) < 10.0)


def test_rest_detection_flags_still_periods_only():
    q, omega = _trajectory(30.0, 1.0, n_sensors=1, seed=12)
    t = np.arange(len(q)) / RATE_HZ
    still = (t > 10) & (t < 20)
    omega[still] = 0.0
    q = integrate(q[0], omega, RATE_HZ)
    rec = sense(q, omega, RATE_HZ, seed=13)
    status = OrientationFilter(1, RATE_HZ).run(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT).status[:, 0]
    rest = (status & Status.REST) != 0
    assert rest[(t > 12) & (t < 20)].mean() > 0.9
    assert not rest[~still].any()


def test_euler_observation_model_tracks_slow_rotation():
    q, omega = _trajectory(60.0, 0.5, seed=14)
    rec = sense(q, omega, RATE_HZ, seed=15)
    est = estimate(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT, RATE_HZ, OrientationSettings(observation="euler"))
    total, _, _ = _errors_deg(est, q, start_s=5.0)
    assert total < 3.0


def _messy_recording():
    q, omega = _trajectory(20.0, 1.5, n_sensors=3, seed=16)
    t = np.arange(len(q)) / RATE_HZ
    disturbance = np.zeros(omega.shape)
    disturbance[(t > 5) & (t < 9), 1] = [30.0, 0.0, 0.0]
    rec = sense(q, omega, RATE_HZ, gyr_bias_rad_s=0.01, mag_disturbance_enu_uT=disturbance, seed=17)
    gyr, acc, mag = rec.gyr_rad_s.copy(), rec.acc_m_s2.copy(), rec.mag_uT.copy()
    gyr[300, 0, 1] = np.nan
    acc[0, 2] = np.nan  # sensor 2 starts one frame late
    acc[700:710, 1] = np.nan
    mag[1000:1200, 0] = 0.0
    return q, gyr, acc, mag


@pytest.mark.parametrize("observation", ["vector", "euler"])
def test_per_frame_update_equals_batch(observation):
    _, gyr, acc, mag = _messy_recording()
    settings = OrientationSettings(observation=observation)
    n = 600  # per-frame Python calls are the slow path; a part of the recording suffices
    batch = OrientationFilter(3, RATE_HZ, settings).run(gyr[:n], acc[:n], mag[:n])
    f = OrientationFilter(3, RATE_HZ, settings)
    frames = np.stack([f.update(gyr[k], acc[k], mag[k]) for k in range(n)])
    np.testing.assert_array_equal(np.isnan(frames), np.isnan(batch.quaternion))
    np.testing.assert_allclose(frames, batch.quaternion, rtol=0, atol=1e-12, equal_nan=True)
    np.testing.assert_array_equal(f.status, batch.status[-1])


@pytest.mark.parametrize("backend", ["numpy", "numba"])
def test_per_frame_update_equals_batch_with_each_backend(backend):
    if backend == "numba":
        pytest.importorskip("numba")
    _, gyr, acc, mag = _messy_recording()
    n = 600
    batch = OrientationFilter(3, RATE_HZ, backend=backend).run(gyr[:n], acc[:n], mag[:n])
    f = OrientationFilter(3, RATE_HZ, backend=backend)
    assert f.backend == backend
    frames = np.stack([f.update(gyr[k], acc[k], mag[k]) for k in range(n)])
    np.testing.assert_array_equal(frames, batch.quaternion)  # NaN where not started, on both sides
    np.testing.assert_array_equal(f.status, batch.status[-1])


def _new_field_recording():
    """Two sensors: a local disturbance, then a lasting new environment, and a still period (rest updates)."""
    q, omega = _trajectory(70.0, 1.0, n_sensors=2, seed=23)
    t = np.arange(len(q)) / RATE_HZ
    omega[(t > 3) & (t < 8)] = 0.0
    q = integrate(q[0], omega, RATE_HZ)
    shift = np.zeros(omega.shape)
    shift[(t > 10) & (t < 14), 0] = [20.0, 5.0, -10.0]
    shift[t > 25] = -0.3 * FIELD_ENU_UT + [0.0, 0.0, -5.0]
    rec = sense(q, omega, RATE_HZ, gyr_bias_rad_s=0.01, mag_disturbance_enu_uT=shift, seed=24)
    return rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT


@pytest.mark.parametrize("recording", ["messy", "new_field", "saturated_6_axis", "messy_no_lowpass"])
def test_numba_backend_reproduces_the_numpy_reference(recording):
    pytest.importorskip("numba")
    settings = None
    if recording == "messy_no_lowpass":
        _, gyr, acc, mag = _messy_recording()
        settings = OrientationSettings(acc_lowpass_tau_s=0.0)
    elif recording == "messy":
        _, gyr, acc, mag = _messy_recording()
    elif recording == "new_field":
        gyr, acc, mag = _new_field_recording()
    else:
        _, gyr, acc, _ = _messy_recording()
        gyr, mag = np.clip(gyr, -1.0, 1.0), None
        settings = OrientationSettings(gyr_range_rad_s=1.0)
    ref = OrientationFilter(gyr.shape[1], RATE_HZ, settings, backend="numpy")
    fast = OrientationFilter(gyr.shape[1], RATE_HZ, settings, backend="numba")
    a, b = ref.run(gyr, acc, mag), fast.run(gyr, acc, mag)
    np.testing.assert_array_equal(np.isnan(a.quaternion), np.isnan(b.quaternion))
    np.testing.assert_allclose(b.quaternion, a.quaternion, rtol=0, atol=1e-9, equal_nan=True)
    np.testing.assert_array_equal(b.status, a.status)
    np.testing.assert_allclose(fast.gyr_bias_rad_s, ref.gyr_bias_rad_s, rtol=0, atol=1e-9)
    # The recordings exercise what the kernel does beyond the plain updates.
    bits = np.bitwise_or.reduce(a.status, axis=None)
    if recording == "new_field":
        assert bits & Status.MAG_NEW_FIELD and bits & Status.MAG_DISTURBED and bits & Status.REST
    if recording == "saturated_6_axis":
        assert bits & Status.GYR_SATURATED and bits & Status.GYR_INVALID


def test_backends_hand_over_state_either_way():
    pytest.importorskip("numba")
    gyr, acc, mag = _new_field_recording()
    whole = OrientationFilter(2, RATE_HZ, backend="numpy").run(gyr, acc, mag)
    f = OrientationFilter(2, RATE_HZ, backend="numpy")
    parts = [f.run(gyr[:2000], acc[:2000], mag[:2000])]
    from glove.orientation.kernel_numba import NumbaLoop

    f.backend, f._run_frames = "numba", NumbaLoop(f._core)  # switch mid-recording: same state arrays
    parts.append(f.run(gyr[2000:4000], acc[2000:4000], mag[2000:4000]))
    f.backend = "numpy"
    parts.append(f.run(gyr[4000:], acc[4000:], mag[4000:]))
    np.testing.assert_allclose(np.concatenate([p.quaternion for p in parts]), whole.quaternion, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(np.concatenate([p.status for p in parts]), whole.status)


def test_backend_selection(monkeypatch):
    from glove.orientation import filter as filter_mod

    euler = OrientationSettings(observation="euler")
    assert OrientationFilter(1, RATE_HZ, backend="numpy").backend == "numpy"
    assert OrientationFilter(1, RATE_HZ, euler).backend == "numpy"  # the compiled loop is the vector model's
    with pytest.raises(ValueError, match="backend"):
        OrientationFilter(1, RATE_HZ, backend="cuda")
    monkeypatch.setenv(filter_mod.BACKEND_ENV, "numpy")
    assert OrientationFilter(1, RATE_HZ).backend == "numpy"
    monkeypatch.delenv(filter_mod.BACKEND_ENV)
    if importlib.util.find_spec("numba"):  # installed: the compiled loop must load, not fall back quietly
        assert filter_mod.numba_available()
        assert OrientationFilter(1, RATE_HZ).backend == "numba"
        with pytest.raises(ValueError, match="vector"):
            OrientationFilter(1, RATE_HZ, euler, backend="numba")
    # Without numba, "auto" falls back to numpy and asking for numba says why it cannot.
    monkeypatch.setattr(filter_mod, "numba_available", lambda: False)
    assert OrientationFilter(1, RATE_HZ).backend == "numpy"
    with pytest.raises(ValueError, match="not installed"):
        OrientationFilter(1, RATE_HZ, backend="numba")


@pytest.mark.parametrize("backend", ["numpy", "numba"])
def test_run_in_blocks_equals_one_run(backend):
    if backend == "numba":
        pytest.importorskip("numba")
    _, gyr, acc, mag = _messy_recording()
    whole = OrientationFilter(3, RATE_HZ, backend=backend).run(gyr, acc, mag)
    f = OrientationFilter(3, RATE_HZ, backend=backend)
    parts = [f.run(gyr[a:b], acc[a:b], mag[a:b]) for a, b in ((0, 1), (1, 777), (777, len(gyr)))]
    np.testing.assert_allclose(np.concatenate([p.quaternion for p in parts]), whole.quaternion, rtol=0,
                               atol=1e-12, equal_nan=True)
    np.testing.assert_array_equal(np.concatenate([p.status for p in parts]), whole.status)


def test_bad_samples_are_flagged_and_skipped_never_garbage():
    q, gyr, acc, mag = _messy_recording()
    result = OrientationFilter(3, RATE_HZ).run(gyr, acc, mag)
    s = result.status
    assert s[300, 0] & Status.GYR_INVALID
    assert np.all(s[700:710, 1] & Status.ACC_INVALID)
    assert np.all(s[1000:1200, 0] & Status.MAG_MISSING)
    assert s[0, 2] & Status.NOT_INITIALISED and not s[1, 2] & Status.NOT_INITIALISED
    assert np.all(np.isnan(result.quaternion[0, 2])) and np.all(np.isfinite(result.quaternion[1:]))
    np.testing.assert_allclose(np.linalg.norm(result.quaternion[1:], axis=-1), 1.0, atol=1e-12)
    total, _, _ = _errors_deg(result.quaternion[200:], q[200:])
    assert total < 2.0


def test_saturated_gyroscope_is_flagged_and_recovers():
    n = int(40 * RATE_HZ)
    t = np.arange(n) / RATE_HZ
    omega = smooth_rates(n, 1, RATE_HZ, 0.3, seed=18)
    burst = (t > 5) & (t < 6)
    omega[burst, 0, 2] += 6.0  # a fast flick beyond a 3 rad/s range
    q = integrate(random_orientations(1, 5), omega, RATE_HZ)
    rec = sense(q, omega, RATE_HZ, seed=19)
    settings = OrientationSettings(gyr_range_rad_s=3.0)
    gyr = np.clip(rec.gyr_rad_s, -3.0, 3.0)
    result = OrientationFilter(1, RATE_HZ, settings).run(gyr, rec.acc_m_s2, rec.mag_uT)
    flagged = (result.status[:, 0] & Status.GYR_SATURATED) != 0
    np.testing.assert_array_equal(flagged, np.abs(gyr[:, 0]).max(axis=-1) >= 0.999 * 3.0)
    assert flagged[burst].all()
    total, _, _ = _errors_deg(result.quaternion[t > 20], q[t > 20])
    assert total < 1.5  # gravity and field pulled the estimate back after the clipped flick


def test_all_zero_magnetometer_falls_back_to_six_axis():
    q, omega = _trajectory(10.0, 0.5, seed=20)
    rec = sense(q, omega, RATE_HZ, seed=21)
    zeros = np.zeros_like(rec.mag_uT)
    result = OrientationFilter(3, RATE_HZ).run(rec.gyr_rad_s, rec.acc_m_s2, zeros)
    assert np.all(result.status & Status.MAG_MISSING)
    six_axis = estimate(rec.gyr_rad_s, rec.acc_m_s2, None, RATE_HZ)
    np.testing.assert_array_equal(result.quaternion, six_axis)
    _, _, inclination = earth_errors_rad(six_axis[200:], q[200:])
    assert np.degrees(np.sqrt(np.mean(inclination**2))) < 1.0


def test_shapes():
    q, omega = _trajectory(2.0, 0.5)
    rec = sense(q, omega, RATE_HZ)
    assert estimate(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT, RATE_HZ).shape == (200, 3, 4)
    assert estimate(rec.gyr_rad_s[:, 0], rec.acc_m_s2[:, 0], rec.mag_uT[:, 0], RATE_HZ).shape == (200, 4)
    f = OrientationFilter(1, RATE_HZ)
    assert f.update(rec.gyr_rad_s[0, 0], rec.acc_m_s2[0, 0], rec.mag_uT[0, 0]).shape == (4,)


@pytest.mark.parametrize(
    ("gyr_shape", "acc_shape", "mag_shape", "match"),
    [
        ((10, 2), (10, 2), None, "shape"),
        ((10, 3), (11, 3), None, "differs"),
        ((10, 2, 3), (10, 2, 3), (10, 3, 3), "differs"),
        ((10,), (10,), None, "shape"),
        ((0, 3), (0, 3), None, "empty"),
    ],
)
def test_wrong_shapes_raise(gyr_shape, acc_shape, mag_shape, match):
    mag = None if mag_shape is None else np.ones(mag_shape)
    with pytest.raises(ValueError, match=match):
        estimate(np.zeros(gyr_shape), np.ones(acc_shape), mag, RATE_HZ)


@pytest.mark.parametrize("rate", [0.0, -100.0, float("nan"), "fast"])
def test_bad_rate_raises(rate):
    with pytest.raises(ValueError, match="rate_hz"):
        estimate(np.zeros((5, 3)), np.ones((5, 3)), None, rate)


def test_update_with_wrong_sensor_count_raises():
    f = OrientationFilter(3, RATE_HZ)
    with pytest.raises(ValueError, match="3, 3"):
        f.update(np.zeros((2, 3)), np.ones((2, 3)))
    with pytest.raises(ValueError, match="runs 3 sensors"):
        f.run(np.zeros((4, 2, 3)), np.ones((4, 2, 3)))


def test_settings_validate_and_round_trip():
    s = OrientationSettings(acc_noise_rad_sqrt_s=0.05)
    assert OrientationSettings.from_dict(s.to_dict()) == s
    with pytest.raises(ValueError, match="observation"):
        OrientationSettings(observation="magic")
    with pytest.raises(ValueError, match="gyr_noise"):
        OrientationSettings(gyr_noise_rad_s_sqrt_hz=-1.0)
    with pytest.raises(ValueError, match="unknown"):
        OrientationSettings.from_dict({"gain": 0.5})


def test_rmse_scoring_splits_heading_and_inclination():
    q_true = random_orientations(50, seed=22)
    about_up = quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), np.radians(3.0))
    about_east = quat.from_axis_angle(np.array([1.0, 0.0, 0.0]), np.radians(4.0))
    e = rmse_deg(quat.multiply(about_up, q_true), q_true)
    assert e.total_deg == pytest.approx(3.0) and e.heading_deg == pytest.approx(3.0) and e.inclination_deg < 1e-6
    e = rmse_deg(quat.multiply(about_east, q_true), q_true)
    assert e.inclination_deg == pytest.approx(4.0) and e.heading_deg < 1e-6
