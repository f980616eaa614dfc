"""The compiled magnetometer screen (glove.orientation.mag_screen_numba) against the numpy reference
(glove.orientation.mag_screen): the same flags exactly and features to rounding, on real BROAD trials and a simulated
disturbed session, whole and in blocks of random sizes."""

import numpy as np
import pytest

from glove.calibration.session import calibrate_session
from glove.hand_model.hand import hand_from_size
from glove.orientation.mag_screen import FieldFeatures, MagScreen, MagScreenSettings, consensus_dip
from glove.pipeline import Pipeline
from glove.simulator.scenario import Scenario, run_scenario

pytest.importorskip("numba")

#: Every test exercised: the rate test is off by default (rate_uT_s = inf); 55 uT/s fails in ~10 % of the
#: simulated frames (their smoothed rate: median 45, 99th percentile 62 uT/s).
ALL_TESTS = MagScreenSettings(rate_uT_s=55.0)


def _chunks(n: int, seed: int, largest: int = 60):
    """Slices covering range(n) in blocks of 0..largest frames (empty blocks included: they must change nothing)."""
    rng = np.random.default_rng(seed)
    k = 0
    while k < n:
        stop = min(n, k + int(rng.integers(0, largest + 1)))
        yield slice(k, stop)
        k = stop


def _run(make, gyr, acc, mag, dip, chunks=None, split=False):
    """Flags (N, S) and features of a fresh screen from ``make()`` over the frames, in ``chunks`` (None: one block);
    ``split``: features then classify, else block (whose features are then recomputed on a twin screen)."""
    screen, twin = make(), make()
    for s in (screen, twin):
        s.set_reference_dip(dip)
    flags, feats = [], []
    for sl in chunks if chunks is not None else [slice(0, gyr.shape[0])]:
        if split:
            f = screen.features(gyr[sl], acc[sl], mag[sl])
            flags.append(screen.classify(f))
        else:
            flags.append(screen.block(gyr[sl], acc[sl], mag[sl]))
            f = twin.features(gyr[sl], acc[sl], mag[sl])
        feats.append(f)
    joined = FieldFeatures(*(np.concatenate([getattr(f, name) for f in feats])
                             for name in ("ok", "norm_dev", "dip_rad", "rate_uT_s")))
    return np.concatenate(flags), joined


def _assert_same(a, b):
    flags_a, feat_a = a
    flags_b, feat_b = b
    np.testing.assert_array_equal(flags_a, flags_b)
    np.testing.assert_array_equal(feat_a.ok, feat_b.ok)
    for name in ("norm_dev", "dip_rad", "rate_uT_s"):
        # assert_allclose also requires the NaNs (the dip where not quasi-still) at the same places.
        np.testing.assert_allclose(getattr(feat_a, name), getattr(feat_b, name), rtol=0.0, atol=1e-12,
                                   err_msg=name)


def _compare(make_numpy, make_compiled, gyr, acc, mag, dip, seed):
    reference = _run(make_numpy, gyr, acc, mag, dip)
    assert not make_numpy().compiled and make_compiled().compiled
    _assert_same(_run(make_compiled, gyr, acc, mag, dip), reference)
    _assert_same(_run(make_compiled, gyr, acc, mag, dip, list(_chunks(gyr.shape[0], seed))), reference)
    _assert_same(_run(make_compiled, gyr, acc, mag, dip, list(_chunks(gyr.shape[0], seed + 1, 5)), True), reference)
    # The numpy path is chunk-invariant too (it is the reference of a live stream).
    _assert_same(_run(make_numpy, gyr, acc, mag, dip, list(_chunks(gyr.shape[0], seed + 2))), reference)
    return reference


@pytest.fixture(scope="module")
def disturbed_session():
    cal = calibrate_session(run_scenario(Scenario(motion="calibration", layout="full", seed=3))).calibration
    rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=2, seed=3, phone_cm=10.0,
                                moving_sources=True))
    p = Pipeline(rec.glove, hand_from_size(180.0), cal)
    gyr, acc, mag = p._to_si(rec.raw_gyr, rec.raw_acc, rec.raw_mag, rec.imu_status)
    return np.array([i.mag.field_uT for i in cal.imus]), rec.glove.rate_hz, gyr, acc, mag


def test_compiled_screen_equals_numpy_on_a_simulated_disturbed_session(disturbed_session):
    fields, rate, gyr, acc, mag = disturbed_session
    gyr, acc, mag = gyr.copy(), acc.copy(), mag.copy()
    # Dropped samples (a sensor's whole frame, or one axis) and an IMU without a magnetometer calibration.
    rng = np.random.default_rng(4)
    for x in (gyr, acc, mag):
        x[rng.random(x.shape[:2]) < 0.01] = np.nan
    mag[rng.random(mag.shape[:2]) < 0.005, 1] = np.nan
    fields = fields.copy()
    fields[3] = 0.0
    dip = consensus_dip(MagScreen(fields, rate, compiled=False).features(gyr, acc, mag), slice(0, 100), 0.04)

    def make(compiled):
        return lambda: MagScreen(fields, rate, ALL_TESTS, np.full(fields.size, 0.5), compiled=compiled)

    flags, feat = _compare(make(False), make(True), gyr, acc, mag, dip, seed=1)
    # The comparison means something: every test fails somewhere, and there are frames without a dip.
    assert 0.05 < flags.mean() < 0.95 and flags[:, 3].all()
    assert (feat.rate_uT_s > ALL_TESTS.rate_uT_s).any() and (np.abs(feat.norm_dev) > 0.04).any()
    assert np.isfinite(feat.dip_rad).any() and np.isnan(feat.dip_rad).any()
    assert (np.abs(feat.dip_rad - dip) > ALL_TESTS.dip_tolerance_rad).any()


@pytest.mark.shared_data
def test_compiled_screen_equals_numpy_on_real_broad_trials(shared_data):
    from glove.benchmarks.broad import load_trial

    flagged = {}
    for i, name in enumerate(("06_undisturbed_fast_rotation_A", "32_disturbed_attached_magnet_1cm")):
        t = load_trial(shared_data / "broad" / f"{name}.npz")
        n = int(60 * t.rate_hz)  # the first minute keeps the test fast
        gyr, acc, mag = (a[:n, None, :] for a in (t.gyr_rad_s, t.acc_m_s2, t.mag_uT))
        field = float(np.median(np.linalg.norm(t.mag_uT[: int(5 * t.rate_hz)], axis=-1)))
        dip = consensus_dip(MagScreen(np.array([field]), t.rate_hz, compiled=False).features(gyr, acc, mag),
                            slice(0, int(5 * t.rate_hz)), 0.04)

        def make(compiled, field=field, rate=t.rate_hz):
            return lambda: MagScreen(np.array([field]), rate, ALL_TESTS, np.array([1.54]), compiled=compiled)

        flagged[name] = _compare(make(False), make(True), gyr, acc, mag, dip, seed=10 + i)[0].mean()
    assert flagged["32_disturbed_attached_magnet_1cm"] > 0.05, flagged


def test_an_empty_first_block_changes_nothing(disturbed_session):
    fields, rate, gyr, acc, mag = disturbed_session
    for compiled in (False, True):
        whole = MagScreen(fields, rate, ALL_TESTS, compiled=compiled).block(gyr, acc, mag)
        s = MagScreen(fields, rate, ALL_TESTS, compiled=compiled)
        assert s.block(gyr[:0], acc[:0], mag[:0]).shape == (0, fields.size)
        np.testing.assert_array_equal(s.block(gyr, acc, mag), whole)


def test_classify_takes_features_of_any_layout(disturbed_session):
    fields, rate, gyr, acc, mag = disturbed_session
    feat = MagScreen(fields, rate, ALL_TESTS, compiled=False).features(gyr, acc, mag)
    fortran = FieldFeatures(*(np.asfortranarray(getattr(feat, n)) for n in ("ok", "norm_dev", "dip_rad", "rate_uT_s")))
    flags = []
    for compiled, f in ((False, feat), (True, fortran)):
        s = MagScreen(fields, rate, ALL_TESTS, compiled=compiled)
        s.set_reference_dip(0.9)
        flags.append(s.classify(f))
    np.testing.assert_array_equal(flags[0], flags[1])
    assert 0.0 < flags[0].mean() < 1.0
