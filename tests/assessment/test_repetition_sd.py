"""SDs of a repetition's reaction time, peak speed and attainment: the first-order propagation of
``assessment.metrics.repetition`` against Monte Carlo on a synthetic repetition with known errors."""

from __future__ import annotations

import numpy as np
import pytest

from assessment.metrics import OnsetSettings, RepetitionTask, analyse_repetition
from assessment.metrics.repetition import ATTAINMENT_ESTIMATED_SD, attainment_sd
from assessment.metrics.speed import angular_velocity, velocity_sd
from assessment.metrics.success import attainment
from glove.motion import min_jerk

DEG = np.pi / 180.0
RATE_HZ = 100.0
JOINTS = ("index_mcp_flex", "index_pip_flex", "middle_mcp_flex", "middle_pip_flex")
TARGET = np.radians([70.0, 90.0, 70.0, 90.0])
TASK = RepetitionTask("fist_clench", JOINTS, TARGET)
# The propagation alone: without the onset method's own error, which noise-free Monte Carlo cannot show
# (it is scored against the true onset by ``bench onset-sd``, tests/assessment/test_onset_sd.py).
NOISE_ONLY = RepetitionTask("fist_clench", JOINTS, TARGET, onset=OnsetSettings(method_error_rad=0.0))
CUE_S = 1.0


def _repetition(reached: float = 0.6, duration_s: float = 1.2):
    """A hand that starts 0.4 s after the cue, closes to ``reached`` of the target over ``duration_s``, holds
    and re-opens: times (N,) s and true angles (N, 4) rad."""
    t = np.arange(0.0, 6.0, 1.0 / RATE_HZ)
    s = min_jerk(np.clip((t - CUE_S - 0.4) / duration_s, 0.0, 1.0)) - min_jerk(np.clip((t - 4.0) / 0.8, 0.0, 1.0))
    start = np.radians([5.0, 8.0, 5.0, 8.0])
    return t, start + s[:, None] * reached * (TARGET - start)


def _monte_carlo(t, truth, noise, n=300, seed=7, task=TASK):
    """Results of ``n`` repetitions whose angles carry ``noise(rng)`` (N, 4) rad, analysed with the SD given."""
    rng = np.random.default_rng(seed)
    return [analyse_repetition(t, truth + e, CUE_S, task, joint_names=JOINTS, sd_rad=sd)
            for e, sd in (noise(rng) for _ in range(n))]


def test_velocity_sd_is_that_of_the_filtered_derivative_of_white_errors():
    t = np.arange(0.0, 4.0, 1.0 / RATE_HZ)
    sd = np.full((t.size, 2), 0.5 * DEG)
    sd[:, 1] *= 3.0
    rng = np.random.default_rng(0)
    k = 200
    draws = np.array([angular_velocity(t, rng.normal(size=(t.size, 2)) * sd)[k] for _ in range(1500)])
    np.testing.assert_allclose(velocity_sd(t, sd, k), draws.std(axis=0), rtol=0.06)
    # Twice the sample rate, the same white SD per frame: more frames in the filter's window, less noise.
    t2 = np.arange(0.0, 4.0, 0.5 / RATE_HZ)
    assert velocity_sd(t2, np.full((t2.size, 2), 0.5 * DEG), 400)[0] < velocity_sd(t, sd, k)[0]


def test_reaction_time_and_peak_speed_sds_match_monte_carlo_with_white_errors():
    """Errors independent from frame to frame (as the propagation takes them): 0.25 deg on two joints, 0.75 on
    the others. The SD stands for the error against the noise-free value (the peak speed, a maximum, is biased
    up by noise: its SD covers that too)."""
    t, truth = _repetition(reached=0.6)
    sd = np.tile(np.radians([0.25, 0.75, 0.25, 0.75]), (t.size, 1))
    clean = analyse_repetition(t, truth, CUE_S, TASK, joint_names=JOINTS)
    results = _monte_carlo(t, truth, lambda rng: (rng.normal(size=truth.shape) * sd, sd), n=150, task=NOISE_ONLY)
    assert all(r.detected for r in results)
    rt_err = np.array([r.reaction_time_s for r in results]) - clean.reaction_time_s
    rt_sd = np.array([r.reaction_time_sd_s for r in results])
    assert np.median(rt_sd) == pytest.approx(np.sqrt(np.mean(rt_err**2)), rel=0.25)
    v_err = np.array([r.peak_speed_rad_s for r in results]) - clean.peak_speed_rad_s
    v_sd = np.array([r.peak_speed_sd_rad_s for r in results])
    assert np.median(v_sd) == pytest.approx(np.sqrt(np.mean(v_err**2)), rel=0.25)
    assert not any({"reaction_time_s", "peak_speed_rad_s"} & set(r.estimated_metrics) for r in results)


def test_errors_that_frames_share_make_the_attainment_but_not_the_timing_an_estimate():
    """A per-frame SD of 15 deg (a joint the prior decides) with 0.1 deg of frame-to-frame jitter: the
    timing's SD follows the jitter the rest shows, the attainment's the 15 deg."""
    t, truth = _repetition(reached=0.6)
    sd = np.full(truth.shape, np.radians(15.0))
    noisy = truth + np.random.default_rng(1).normal(size=truth.shape) * np.radians(0.1)
    r = analyse_repetition(t, noisy, CUE_S, TASK, joint_names=JOINTS, sd_rad=sd)
    assert r.reaction_time_sd_s < 0.02 and r.peak_speed_sd_rad_s < 0.02 * r.peak_speed_rad_s
    assert r.estimated_metrics == ("attainment",) and r.attainment_sd > 0.1


def test_attainment_sd_matches_monte_carlo_with_errors_that_follow_the_posture():
    """Errors as the solver's are: shared by the frames of one posture and different between postures (here a
    random error at rest and another at the target, blended as the hand moves), 3 deg at rest, 6-9 at the
    peak; the propagation takes the onset's and the peak's errors as independent."""
    t, truth = _repetition(reached=0.6)
    blend = (truth - truth[0]) / (truth.max(axis=0) - truth[0])  # 0 at rest, 1 at the peak, per joint
    sd_rest, sd_peak = np.radians([3.0, 3.0, 3.0, 3.0]), np.radians([9.0, 6.0, 9.0, 6.0])
    sd = sd_rest + blend * (sd_peak - sd_rest)

    def noise(rng):
        e0, e1 = rng.normal(size=4) * sd_rest, rng.normal(size=4) * sd_peak
        return e0 + blend * (e1 - e0), sd

    results = _monte_carlo(t, truth, noise, n=200)
    att = np.array([r.attainment for r in results])
    att_sd = np.array([r.attainment_sd for r in results])
    assert np.median(att_sd) == pytest.approx(att.std(), rel=0.15), (np.median(att_sd), att.std())
    exact = attainment(truth[0], truth.max(axis=0), TARGET)
    assert abs(np.mean(att) - exact) < 3.0 * att.std() / np.sqrt(att.size) + 0.01
    # An estimate exactly when the SD is above a twentieth of the way.
    for r in results:
        flag = r.attainment_sd > ATTAINMENT_ESTIMATED_SD
        assert ("attainment" in r.estimated_metrics) == flag
        assert r.uncertainty()["attainment"] == (r.attainment_sd, flag)
    small = analyse_repetition(t, truth, CUE_S, TASK, joint_names=JOINTS, sd_rad=sd / 9.0)
    assert "attainment" not in small.estimated_metrics and np.isfinite(small.attainment_sd)


def test_attainment_sd_gradient_is_the_formulas():
    rng = np.random.default_rng(3)
    s, p, g = rng.normal(size=(3, 5))
    eps = 1e-6
    for which in ("start", "peak"):
        for j in range(5):
            sd = np.zeros(5)
            sd[j] = 1.0
            args = (s, p, g, sd, np.zeros(5)) if which == "start" else (s, p, g, np.zeros(5), sd)
            x = (s if which == "start" else p).copy()
            x[j] += eps
            moved = attainment(x, p, g) if which == "start" else attainment(s, x, g)
            assert attainment_sd(*args) == pytest.approx(abs(moved - attainment(s, p, g)) / eps, rel=1e-4)


def test_no_sds_without_frame_sds():
    t, truth = _repetition()
    r = analyse_repetition(t, truth, CUE_S, TASK, joint_names=JOINTS)
    assert np.isnan(r.reaction_time_sd_s) and np.isnan(r.peak_speed_sd_rad_s) and np.isnan(r.attainment_sd)
    assert r.uncertainty() == {} and r.estimated_metrics == ()


def test_the_sds_and_estimates_are_stored_with_the_repetitions_metrics(tmp_path):
    from assessment.storage import Database
    from glove.hardware.device import GloveInfo
    from glove.hardware.layouts import layout_segments

    t, truth = _repetition(reached=0.6)
    sd = np.full(truth.shape, np.radians(15.0))
    noisy = truth + np.random.default_rng(1).normal(size=truth.shape) * np.radians(0.1)
    r = analyse_repetition(t, noisy, CUE_S, TASK, joint_names=JOINTS, sd_rad=sd)
    with Database.open(tmp_path / "t.db") as db:
        pid = db.add_patient("P")
        glove = GloveInfo("G1", "test", "reduced", layout_segments("reduced"), 100.0)
        sid = db.start_session(pid, glove, "fist_clench", source="test://", glove_id=db.register_glove(glove))
        db.add_repetition(sid, r)
        rows = {m["name"]: m for m in db.metrics(sid)}
    assert rows["attainment"]["sd"] == pytest.approx(r.attainment_sd) and rows["attainment"]["estimated"] == 1
    assert rows["reaction_time_s"]["sd"] == pytest.approx(r.reaction_time_sd_s)
    assert rows["reaction_time_s"]["estimated"] == 0
    assert rows["sparc"]["sd"] is None and rows["sparc"]["estimated"] is None  # no SD propagated for it
