"""Scripted protocol motions (glove.motion): labels, determinism, postures, impairment effects, smoothness."""

from __future__ import annotations

import dataclasses
from functools import lru_cache

import numpy as np
import pytest
from scipy.signal import find_peaks

from glove.hand_model.hand import default_hand, joint_limits_rad
from glove.hand_model.joints import FINGERS, JOINT_INDEX, JOINT_NAMES, SEGMENT_INDEX, indices
from glove.hand_model.kinematics import forward
from glove.motion import (
    GESTURES,
    PHASES,
    Motion,
    MotionSpec,
    SimulatedPatient,
    cued_motion,
    min_jerk,
    min_jerk_velocity,
    motor_profile,
    reference_pose_rad,
    rest_posture_rad,
    rest_wrist_rad,
    scripted_motion,
    target_posture_rad,
)
from glove.motion.gestures import LIMIT_MARGIN_RAD
from glove.motion.profiles import draw_submovements, submovement_profile

DEG = np.pi / 180.0
FLEX = indices([f"{f}_{k}" for f in FINGERS for k in ("mcp_flex", "pip_flex")])
ACTIVE = ("reaction", "movement", "hold", "release")


@lru_cache(maxsize=None)
def motion(gesture: str, impairment: float = 0.0, seed: int = 0, reps: int = 6, hold_s: float = 1.5) -> Motion:
    return scripted_motion(MotionSpec(gesture, reps=reps, seed=seed, impairment=impairment, hold_s=hold_s))


def j(name: str) -> int:
    return JOINT_INDEX[name]


def segments(m: Motion, rep: int, phase: str) -> np.ndarray:
    """Boolean mask of one repetition's phase."""
    return (m.rep_index == rep) & (m.phase_labels == phase)


def hold_means(m: Motion) -> np.ndarray:
    """(reps, 20) mean posture over each repetition's hold."""
    return np.array([m.angles_rad[segments(m, r, "hold")].mean(axis=0) for r in range(len(m.cue_times_s))])


def start_postures(m: Motion) -> np.ndarray:
    """(reps, 20) posture at each repetition's movement onset."""
    return np.array([m.angles_rad[np.flatnonzero(segments(m, r, "movement"))[0]] for r in range(len(m.cue_times_s))])


# --- shapes, labels, reference ---------------------------------------------------------------------------


def test_shapes_and_labels_are_consistent():
    spec = MotionSpec("index_point", reps=4, seed=3, rate_hz=50.0)
    m = scripted_motion(spec)
    n = m.t_s.size
    assert m.angles_rad.shape == (n, 20) and m.wrist_rad.shape == (n, 2)
    assert m.joint_names == JOINT_NAMES
    assert m.gesture_labels.shape == m.phase_labels.shape == m.rep_index.shape == (n,)
    np.testing.assert_allclose(np.diff(m.t_s), 1.0 / 50.0)
    assert m.rate_hz == pytest.approx(50.0)
    assert set(np.unique(m.phase_labels)) == set(PHASES)
    assert m.cue_times_s.shape == (4,) and np.all(np.diff(m.cue_times_s) > 0)
    active = np.isin(m.phase_labels, ACTIVE)
    np.testing.assert_array_equal(active, m.rep_index >= 0)
    assert np.all(m.gesture_labels[active] == "index_point")
    assert np.all(m.gesture_labels[m.phase_labels == "reference"] == "reference")
    assert np.all(m.gesture_labels[~active & (m.phase_labels != "reference")] == "rest")
    for r, cue in enumerate(m.cue_times_s):
        idx = np.flatnonzero(m.rep_index == r)
        assert m.t_s[idx[0]] >= cue and m.t_s[idx[0]] - cue < 1.0 / 50.0
        assert np.all(np.diff(idx) == 1), "a repetition is one contiguous stretch"
        # Phases come in order: reaction, movement, hold, release, each present once.
        phases = m.phase_labels[idx]
        changes = [phases[0]] + [p for a, p in zip(phases[:-1], phases[1:]) if a != p]
        assert changes == list(ACTIVE)
        rep = m.repetitions[r]
        assert rep.cue_s == cue and rep.onset_s < rep.hold_start_s < rep.release_start_s < rep.end_s
    assert m.phase_labels[-1] == "rest"


def test_first_seconds_are_the_reference_pose_and_still():
    spec = MotionSpec("fist_clench", reps=2, seed=5, impairment=0.7, reference_s=2.5)
    m = scripted_motion(spec)
    ref = m.t_s < spec.reference_s
    assert np.all(m.phase_labels[ref] == "reference") and ref.sum() == 250
    np.testing.assert_array_equal(m.angles_rad[ref], np.broadcast_to(reference_pose_rad(), (ref.sum(), 20)))
    np.testing.assert_array_equal(reference_pose_rad(), np.zeros(20))
    np.testing.assert_array_equal(m.wrist_rad[ref], 0.0)
    # Then it moves: the transition ends near the (impaired) rest posture.
    settled = np.flatnonzero(m.phase_labels == "rest")[0]
    assert np.all(m.phase_labels[ref.sum():settled] == "transition")
    err = m.angles_rad[settled] - rest_posture_rad(0.7)
    assert np.max(np.abs(err)) < 8 * DEG


def test_same_seed_same_motion_different_seed_different():
    a = scripted_motion(MotionSpec("pinch", reps=3, seed=11, impairment=0.3))
    b = scripted_motion(MotionSpec("pinch", reps=3, seed=11, impairment=0.3))
    c = scripted_motion(MotionSpec("pinch", reps=3, seed=12, impairment=0.3))
    for name in ("t_s", "angles_rad", "wrist_rad", "gesture_labels", "phase_labels", "cue_times_s", "rep_index"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    n = min(a.t_s.size, c.t_s.size)
    assert not np.allclose(a.angles_rad[:n], c.angles_rad[:n])
    assert not np.allclose(a.cue_times_s, c.cue_times_s)


# --- postures -------------------------------------------------------------------------------------------


@pytest.mark.parametrize("gesture", GESTURES)
def test_hold_is_near_the_gesture_target(gesture):
    m = motion(gesture)
    held = hold_means(m)
    target = rest_posture_rad(0.0) if gesture == "rest" else target_posture_rad(gesture)
    err = np.degrees(held - target)
    # Healthy: within posture noise and healthy enslaving of the target, every joint, every repetition.
    assert np.max(np.abs(err)) < 15.0, (gesture, np.round(err, 1))
    assert np.median(np.abs(err)) < 4.0
    h = np.degrees(held.mean(axis=0))
    others = [f for f in FINGERS if f != "index"]
    if gesture == "index_point":
        assert h[j("index_mcp_flex")] < 20 and h[j("index_pip_flex")] < 20
        assert all(h[j(f"{f}_mcp_flex")] > 60 and h[j(f"{f}_pip_flex")] > 70 for f in others)
        assert h[j("thumb_mcp_flex")] > 35
    if gesture in ("fist_clench", "thumbs_up"):
        assert all(h[j(f"{f}_mcp_flex")] > 70 and h[j(f"{f}_pip_flex")] > 85 for f in FINGERS)
    if gesture == "fist_clench":
        assert h[j("thumb_mcp_flex")] > 40 and h[j("thumb_ip_flex")] > 40
    if gesture == "thumbs_up":
        assert abs(h[j("thumb_mcp_flex")]) < 10 and abs(h[j("thumb_ip_flex")]) < 10
    if gesture == "open_hand":
        assert all(h[j(f"{f}_mcp_flex")] < 0 and h[j(f"{f}_pip_flex")] < 5 for f in FINGERS)
        assert h[j("index_mcp_abd")] > 8 and h[j("ring_mcp_abd")] > 6 and h[j("little_mcp_abd")] > 12
    if gesture == "rest":
        assert all(3 < h[j(f"{f}_pip_flex")] < 30 for f in FINGERS)


def test_thumb_meets_its_target_in_the_hand_model():
    hand = default_hand()
    pinch = forward(hand, hold_means(motion("pinch")))
    gap_mm = 1e3 * np.linalg.norm(pinch.fingertip_m[:, 0] - pinch.fingertip_m[:, 1], axis=1)
    assert np.all(gap_mm < 25.0), gap_mm  # tip to tip: two finger pads apart

    def near_middle_phalanx(pose, finger):
        mid = 0.5 * (pose.segment_origin_m[:, SEGMENT_INDEX[f"{finger}_middle"]]
                     + pose.segment_origin_m[:, SEGMENT_INDEX[f"{finger}_distal"]])
        return 1e3 * np.linalg.norm(pose.fingertip_m[:, 0] - mid, axis=1)

    assert np.all(near_middle_phalanx(forward(hand, hold_means(motion("index_point"))), "middle") < 25.0)
    fist = forward(hand, hold_means(motion("fist_clench")))
    assert np.all(np.minimum(near_middle_phalanx(fist, "index"), near_middle_phalanx(fist, "middle")) < 25.0)


@pytest.mark.parametrize("impairment", [0.0, 0.5, 1.0])
def test_every_motion_stays_within_the_joint_limits(impairment):
    lim = joint_limits_rad()
    for gesture in GESTURES:
        for seed in (0, 1):
            a = motion(gesture, impairment, seed).angles_rad
            assert np.all(a >= lim[:, 0]) and np.all(a <= lim[:, 1])
            # ... without relying on the final clip: tremor and drift stay inside the planning margin.
            assert np.all(SimulatedPatient(impairment, seed).perturbation_bound_rad < LIMIT_MARGIN_RAD)
    for p in [reference_pose_rad(), rest_posture_rad(impairment)] + [target_posture_rad(g) for g in GESTURES]:
        assert np.all(p >= lim[:, 0] + LIMIT_MARGIN_RAD - 1e-12) and np.all(p <= lim[:, 1] - LIMIT_MARGIN_RAD + 1e-12)


# --- impairment -----------------------------------------------------------------------------------------


def movement_stats(m: Motion) -> dict:
    dt = 1.0 / m.rate_hz
    speed = np.linalg.norm(np.gradient(m.angles_rad[:, FLEX], dt, axis=0), axis=1)
    peak, duration, reaction = [], [], []
    for r in range(len(m.cue_times_s)):
        move = segments(m, r, "movement")
        peak.append(speed[move].max())
        duration.append(move.sum() * dt)
        reaction.append(segments(m, r, "reaction").sum() * dt)
    excursion = np.degrees(hold_means(m) - start_postures(m))[:, FLEX].mean(axis=1)
    return {"peak": np.median(peak), "duration": np.mean(duration), "reaction": np.mean(reaction),
            "excursion": np.mean(excursion)}


def test_impairment_reduces_range_and_slows_movement():
    healthy = movement_stats(motion("fist_clench", 0.0))
    severe = movement_stats(motion("fist_clench", 1.0))
    assert healthy["excursion"] > 60.0
    assert severe["excursion"] < 0.7 * healthy["excursion"]
    assert severe["duration"] > 2.0 * healthy["duration"]
    assert severe["peak"] < 0.5 * healthy["peak"]
    assert 0.2 <= healthy["reaction"] <= 0.5 and severe["reaction"] > 1.5 * healthy["reaction"]
    # Monotonic in between.
    mid = movement_stats(motion("fist_clench", 0.5))
    assert severe["excursion"] < mid["excursion"] < healthy["excursion"]
    assert healthy["duration"] < mid["duration"] < severe["duration"]


INDEX_FLEX = indices(["index_mcp_flex", "index_pip_flex"])
OTHERS_FLEX = indices([f"{f}_{k}" for f in ("middle", "ring", "little") for k in ("mcp_flex", "pip_flex")])


def test_impairment_reduces_individuation_during_index_point():
    """Index straight, the others flexed: how well the fingers separate (Lang & Schieber 2003)."""

    def separation(impairment):
        # Flexion of the other fingers minus the index's, as a fraction of what the gesture asks for.
        asked = target_posture_rad("index_point")
        asked = asked[OTHERS_FLEX].mean() - asked[INDEX_FLEX].mean()
        held = np.concatenate([hold_means(motion("index_point", impairment, seed)) for seed in (0, 1)])
        return float(np.mean(held[:, OTHERS_FLEX].mean(axis=1) - held[:, INDEX_FLEX].mean(axis=1)) / asked)

    healthy, mid, severe = separation(0.0), separation(0.5), separation(1.0)
    assert healthy > 0.8
    assert severe < 0.4
    assert healthy > mid > severe


def test_enslaving_alone_drags_the_index_along_and_the_others_back():
    """Same hand, same draws, only the enslaving matrix changed: the non-target excursions grow."""
    healthy = motor_profile(0.0)
    enslaved = dataclasses.replace(healthy, enslaving=motor_profile(1.0).enslaving)
    rest = (rest_posture_rad(0.0), np.zeros(2))
    reps = {}
    for name, profile in (("healthy", healthy), ("enslaved", enslaved)):
        rep = cued_motion("index_point", 5.0, np.random.default_rng(2), profile=profile, start=rest, rest=rest)
        reps[name] = np.degrees(rep.target_rad - rep.start_rad)
    index_gain = reps["enslaved"][INDEX_FLEX].mean() - reps["healthy"][INDEX_FLEX].mean()
    others_loss = reps["healthy"][OTHERS_FLEX].mean() - reps["enslaved"][OTHERS_FLEX].mean()
    assert abs(reps["healthy"][INDEX_FLEX].mean()) < 6.0  # the healthy index barely moves
    assert index_gain > 15.0  # the enslaved index flexes along with its neighbours
    assert others_loss > 5.0  # and the others fail to stay fully flexed
    e0, e1 = motor_profile(0.0).enslaving, motor_profile(1.0).enslaving
    assert np.all(e1 >= e0) and np.all(e1.sum(axis=1) < 1.0)


def test_impairment_flexes_the_rest_posture_and_limits_extension():
    bias = np.degrees(rest_posture_rad(1.0) - rest_posture_rad(0.0))
    assert np.all(bias[FLEX] >= 20.0)
    assert rest_wrist_rad(1.0)[0] > rest_wrist_rad(0.0)[0]
    open_healthy = np.degrees(hold_means(motion("open_hand", 0.0))[:, FLEX].mean())
    open_severe = np.degrees(hold_means(motion("open_hand", 1.0))[:, FLEX].mean())
    assert open_healthy < 0.0  # fully extended
    assert open_severe > open_healthy + 20.0  # incomplete extension


def count_speed_peaks(rep) -> int:
    t = np.linspace(rep.onset_s, rep.hold_start_s, 2000)
    speed = np.linalg.norm(np.gradient(rep.posture_rad(t), t, axis=0), axis=1)
    peaks, _ = find_peaks(np.r_[0.0, speed, 0.0], prominence=0.05 * speed.max())
    return len(peaks)


def test_impaired_movements_are_made_of_submovements():
    healthy = [count_speed_peaks(r) for s in (0, 1) for r in motion("fist_clench", 0.0, s).repetitions]
    severe = [count_speed_peaks(r) for s in (0, 1) for r in motion("fist_clench", 1.0, s).repetitions]
    assert healthy == [1] * len(healthy)  # one bell-shaped stroke
    assert np.mean(severe) >= 1.8 and max(severe) >= 3


# --- smoothness and tremor ------------------------------------------------------------------------------

# Bound on |angular acceleration|: a minimum-jerk stroke peaks at 5.77 A / T² (A <= 1.6 rad for a fist from
# rest, T >= 0.36 s: <= 71 rad/s²) plus tremor of amplitude a at f <= 12 Hz, a (2π f)² <= 0.013 rad × 5700
# ≈ 75 rad/s² at the severe end. A sample-to-sample jump of 0.02 rad at 100 Hz alone would show as 200.
MAX_ACCEL_RAD_S2 = 150.0
MAX_SPEED_RAD_S = 10.0


@pytest.mark.parametrize("impairment", [0.0, 0.3, 1.0])
def test_motion_is_smooth(impairment):
    for gesture in GESTURES:
        m = motion(gesture, impairment)
        dt = 1.0 / m.rate_hz
        vel = np.gradient(m.angles_rad, dt, axis=0)
        acc = np.gradient(vel, dt, axis=0)
        assert np.all(np.isfinite(acc))
        assert np.abs(vel).max() < MAX_SPEED_RAD_S, gesture
        assert np.abs(acc).max() < MAX_ACCEL_RAD_S2, (gesture, np.abs(acc).max())
        wrist_acc = np.gradient(np.gradient(m.wrist_rad, dt, axis=0), dt, axis=0)
        assert np.abs(wrist_acc).max() < MAX_ACCEL_RAD_S2


def hold_spectrum(m: Motion) -> tuple[np.ndarray, np.ndarray]:
    """Mean power spectrum of the finger flexions over the holds, after removing a quadratic trend."""
    n_fft = 1024
    power = []
    for r in range(len(m.cue_times_s)):
        x = m.angles_rad[segments(m, r, "hold")][:, FLEX]
        k = np.arange(x.shape[0])
        trend = np.polynomial.polynomial.polyval(k, np.polynomial.polynomial.polyfit(k, x, 2)).T
        y = (x - trend) * np.hanning(x.shape[0])[:, None]
        power.append(np.abs(np.fft.rfft(y, n_fft, axis=0)) ** 2)
    return np.fft.rfftfreq(n_fft, 1.0 / m.rate_hz), np.mean(power, axis=(0, 2))


def test_tremor_at_8_to_12_hz_in_the_hold_phase():
    band_power = {}
    for impairment in (0.0, 1.0):
        f, p = hold_spectrum(motion("fist_clench", impairment, reps=4, hold_s=4.0))
        window = (f >= 3.0) & (f <= 40.0)
        peak_hz = f[window][np.argmax(p[window])]
        assert 8.0 <= peak_hz <= 12.0, peak_hz
        band = (f >= 7.5) & (f <= 12.5)
        assert p[band].sum() > 0.9 * p[window].sum()
        band_power[impairment] = p[band].sum()
    assert band_power[1.0] > 4.0 * band_power[0.0]  # tremor amplitude larger when impaired


# --- building blocks ------------------------------------------------------------------------------------


def test_min_jerk_profile():
    tau = np.linspace(-0.5, 1.5, 2001)
    s = min_jerk(tau)
    assert s[0] == 0.0 and s[-1] == 1.0 and np.all(np.diff(s) >= 0)
    assert min_jerk(0.5) == pytest.approx(0.5)
    v = min_jerk_velocity(tau)
    assert v.max() == pytest.approx(1.875) and tau[np.argmax(v)] == pytest.approx(0.5)
    np.testing.assert_allclose(np.gradient(s, tau), v, atol=1e-3)
    rng = np.random.default_rng(0)
    for n in (1, 2, 4):
        strokes = draw_submovements(rng, n)
        assert sum(k.amplitude for k in strokes) == pytest.approx(1.0)
        assert max(k.onset + k.duration for k in strokes) == pytest.approx(1.0)
        p = submovement_profile(tau, strokes)
        assert p[0] == 0.0 and p[-1] == 1.0 and np.all(np.diff(p) >= -1e-12)


def test_patient_follows_cues_live_in_chunks():
    """A runner cueing live, sampling chunk by chunk, gets what one call on the whole time base gives."""
    rate = 100.0
    live = SimulatedPatient(0.4, seed=9)
    whole = SimulatedPatient(0.4, seed=9)
    t_all = np.arange(int(15 * rate)) / rate
    chunks = []
    for t0 in np.arange(0.0, 15.0, 0.5):
        if t0 == 6.0:
            live.cue("pinch", 6.05)
        chunks.append(live.sample(t_all[(t_all >= t0) & (t_all < t0 + 0.5)])[0])
    whole.cue("pinch", 6.05)
    np.testing.assert_array_equal(np.concatenate(chunks), whole.sample(t_all)[0])
    m = whole.motion(t_all)
    assert m.cue_times_s.tolist() == [6.05] and m.gesture_labels[m.t_s >= 6.05][0] == "pinch"
    with pytest.raises(ValueError, match="settled"):
        SimulatedPatient(seed=1).cue("pinch", 1.0)
    with pytest.raises(ValueError, match="earlier"):
        whole.cue("pinch", 6.0)


def test_cued_motion_alone():
    rng = np.random.default_rng(4)
    rest = (rest_posture_rad(0.0), np.zeros(2))
    rep = cued_motion("fist_clench", 2.0, rng, profile=motor_profile(0.0), start=rest, rest=rest, hold_s=1.0)
    assert 0.15 < rep.reaction_s < 0.6 and rep.onset_s == pytest.approx(2.0 + rep.reaction_s)
    np.testing.assert_allclose(rep.posture_rad(np.array([0.0, rep.onset_s]))[1], rest[0])
    np.testing.assert_allclose(rep.posture_rad(np.array([rep.hold_start_s]))[0], rep.target_rad)
    np.testing.assert_allclose(rep.posture_rad(np.array([rep.end_s + 1.0]))[0], rep.end_rad)
    assert list(rep.phase_labels(np.array([1.9, 2.01, rep.onset_s + 0.01, rep.hold_start_s + 0.01,
                                           rep.release_start_s + 0.01, rep.end_s + 0.01]))) == [
        "rest", "reaction", "movement", "hold", "release", "rest"]
    with pytest.raises(ValueError, match="unknown gesture"):
        cued_motion("wave", 2.0, rng, profile=motor_profile(0.0), start=rest, rest=rest)


@pytest.mark.parametrize("kwargs, match", [
    ({"gesture": "wave"}, "unknown gesture"),
    ({"reps": -1}, "reps"),
    ({"reps": 2.5}, "reps"),
    ({"seed": -3}, "seed"),
    ({"impairment": 1.5}, "impairment"),
    ({"rate_hz": 0.0}, "rate_hz"),
    ({"reference_s": -1.0}, "reference_s"),
    ({"transition_s": 0.0}, "transition_s"),
    ({"hold_s": float("nan")}, "hold_s"),
    ({"movement_s": 10.0}, "movement_s"),
])
def test_spec_rejects_bad_values(kwargs, match):
    args = {"gesture": "fist_clench", **kwargs}
    with pytest.raises(ValueError, match=match):
        MotionSpec(**args)


def test_motion_rejects_inconsistent_arrays():
    m = motion("rest", reps=1)
    good = dict(t_s=m.t_s, angles_rad=m.angles_rad, wrist_rad=m.wrist_rad, gesture_labels=m.gesture_labels,
                phase_labels=m.phase_labels, cue_times_s=m.cue_times_s, rep_index=m.rep_index)
    Motion(**good)
    for name, bad, match in [
        ("angles_rad", m.angles_rad[:, :19], "angles_rad"),
        ("wrist_rad", m.wrist_rad[:-1], "wrist_rad"),
        ("t_s", m.t_s ** 1.01, "uniform"),
        ("phase_labels", np.where(m.phase_labels == "hold", "grasp", m.phase_labels), "phase"),
        ("rep_index", m.rep_index + 1, "rep_index"),
    ]:
        with pytest.raises(ValueError, match=match):
            Motion(**{**good, name: bad})
    with pytest.raises(ValueError, match="joint_names"):
        Motion(**good, joint_names=JOINT_NAMES[::-1])
