"""Clinical metrics on synthetic signals with known answers, and on scripted motions with known truth."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from scipy.integrate import trapezoid

from assessment.metrics import (
    RepetitionTask,
    active_range,
    analyse_repetition,
    angular_velocity,
    assh_grade,
    attainment,
    detect_movements,
    hold_stability,
    individuation_index,
    is_success,
    movement_speed,
    sparc,
    success_rate,
    tam_all_fingers,
)
from assessment.metrics.sparc import AMPLITUDE_THRESHOLD, MAX_CUTOFF_HZ
from glove.hand_model.joints import FINGERS, JOINT_INDEX, JOINT_NAMES, N_JOINTS, indices
from glove.motion import MotionSpec, min_jerk, min_jerk_velocity, scripted_motion, target_posture_rad

DEG = np.pi / 180.0
FINGER_FLEX = tuple(n for n in JOINT_NAMES if n.endswith("_flex") and not n.startswith("thumb"))


# --- SPARC -----------------------------------------------------------------------------------------------

def continuous_sparc_min_jerk() -> float:
    """SPARC of the minimum-jerk speed profile from its Fourier transform by quadrature (no FFT).

    V(f) = ∫_0^1 30 τ² (1-τ)² exp(-i 2π f τ) dτ for a 1 s movement, on a fine frequency grid; then the arc
    length of |V|/|V(0)| up to the last frequency above the threshold, as the definition of the 2015 paper.
    """
    tau = np.linspace(0.0, 1.0, 1001)
    v = 30.0 * tau**2 * (1.0 - tau) ** 2
    f = np.linspace(0.0, MAX_CUTOFF_HZ, 4001)
    spectrum = np.abs(trapezoid(v * np.exp(-2j * np.pi * f[:, None] * tau), tau, axis=1))
    m = spectrum / spectrum[0]
    last = np.flatnonzero(m >= AMPLITUDE_THRESHOLD)[-1]
    f, m = f[: last + 1], m[: last + 1]
    return float(-np.sum(np.hypot(np.diff(f) / (f[-1] - f[0]), np.diff(m))))


def min_jerk_speed(t, onset, duration, amplitude=1.0):
    return amplitude * min_jerk_velocity((t - onset) / duration) / duration


def test_sparc_of_a_minimum_jerk_movement_matches_its_continuous_spectrum():
    expected = continuous_sparc_min_jerk()
    assert expected == pytest.approx(-1.406, abs=0.005)  # the value the published parameters give
    for duration, rate in ((0.6, 100.0), (1.0, 50.0), (2.5, 200.0)):
        t = np.arange(0.0, duration + 1e-9, 1.0 / rate)
        assert sparc(min_jerk_speed(t, 0.0, duration, amplitude=3.0), rate) == pytest.approx(expected, abs=0.01)


def test_sparc_falls_with_the_number_of_submovements():
    rate = 100.0
    values = []
    for n in (1, 2, 3, 4):
        t = np.arange(0.0, 0.6 * n + 0.6, 1.0 / rate)
        v = sum(min_jerk_speed(t, 0.6 * k, 0.8) for k in range(n))
        values.append(sparc(v, rate))
    assert all(b < a - 0.1 for a, b in zip(values, values[1:])), values


def test_sparc_ignores_what_lies_above_its_frequency_bound():
    rate = 200.0
    t = np.arange(0.0, 1.0, 1.0 / rate)
    smooth = min_jerk_speed(t, 0.0, 1.0)
    ripple = smooth + 0.5 * smooth.max() * np.sin(2 * np.pi * 40.0 * t) ** 2  # power at 0 Hz and 80 Hz
    assert sparc(ripple, rate) > sparc(smooth + 0.5 * smooth.max() * np.sin(2 * np.pi * 3.0 * t) ** 2, rate)
    assert np.isnan(sparc(np.zeros(50), rate)) and np.isnan(sparc(np.ones(2), rate))


# --- timing ---------------------------------------------------------------------------------------------

def synthetic_flexion(rate=100.0, onset=1.3, duration=0.8, amplitude=60 * DEG, noise_deg=0.2, seed=0,
                      joints=4, duration_s=4.0):
    """Angles (N, joints) of a minimum-jerk flexion of every joint from ``onset``, plus white sensor noise."""
    t = np.arange(0.0, duration_s, 1.0 / rate)
    rng = np.random.default_rng(seed)
    a = amplitude * min_jerk((t - onset) / duration)[:, None] + rng.normal(0, noise_deg * DEG, (t.size, joints))
    return t, a


@pytest.mark.parametrize("rate", [50.0, 100.0])
@pytest.mark.parametrize("duration", [0.5, 1.5])
def test_onset_end_and_peak_speed_of_a_minimum_jerk_flexion(rate, duration):
    onset, amplitude = 1.3, 60 * DEG
    t, a = synthetic_flexion(rate, onset, duration, amplitude)
    v = movement_speed(angular_velocity(t, a))
    cue = 1.0
    moves = detect_movements(t[t >= cue], v[t >= cue], baseline=v[t < cue])
    assert len(moves) == 1
    m = moves[0]
    assert m.onset_s - cue == pytest.approx(onset - cue, abs=0.03 + 0.03 * duration)  # reaction time
    assert m.duration_s == pytest.approx(duration, rel=0.12)  # movement time
    # Every joint moves alike, so the RMS speed peaks at the minimum-jerk peak 1.875 A / T.
    assert m.peak_speed_rad_s == pytest.approx(1.875 * amplitude / duration, rel=0.04)
    assert m.peak_speed_s == pytest.approx(onset + duration / 2, abs=1.5 / rate + 0.02)


def test_two_movements_are_found_apart_and_slow_drift_is_no_movement():
    t = np.arange(0.0, 6.0, 0.01)
    a = (60 * DEG * (min_jerk((t - 1.0) / 0.6) - min_jerk((t - 3.0) / 0.6)))[:, None] * np.ones(3)
    moves = detect_movements(t, movement_speed(angular_velocity(t, a)))
    assert [round(m.onset_s, 1) for m in moves] == [1.0, 3.0]
    drift = (3 * DEG * np.sin(2 * np.pi * 0.2 * t))[:, None] * np.ones(3)  # 0.07 rad/s at most
    assert detect_movements(t, movement_speed(angular_velocity(t, drift))) == []


# --- range of motion, TAM -------------------------------------------------------------------------------

def finger_sweep(ranges_deg: dict[str, tuple[float, float]], n=401) -> np.ndarray:
    """(n, 20) angles: each named joint sweeps its (min, max) in degrees once; the others stay at 0."""
    a = np.zeros((n, N_JOINTS))
    s = 0.5 - 0.5 * np.cos(np.linspace(0, 2 * np.pi, n))  # 0 -> 1 -> 0, hits both ends
    for name, (lo, hi) in ranges_deg.items():
        a[:, JOINT_INDEX[name]] = np.radians(lo + (hi - lo) * s)
    return a


def test_active_range_of_each_joint():
    a = finger_sweep({"index_mcp_flex": (-10, 80), "thumb_ip_flex": (5, 60)})
    a[3, JOINT_INDEX["index_pip_flex"]] = np.nan  # a lost sample is ignored
    r = active_range(a)
    assert np.degrees(r["index_mcp_flex"].arom_rad) == pytest.approx(90.0)
    assert np.degrees([r["thumb_ip_flex"].min_rad, r["thumb_ip_flex"].max_rad]) == pytest.approx([5.0, 60.0])
    assert r["middle_pip_flex"].arom_rad == 0.0


def test_tam_of_a_normal_a_stiff_and_a_hyperextending_finger():
    a = finger_sweep({
        "index_mcp_flex": (0, 85), "index_pip_flex": (0, 110), "index_dip_flex": (0, 65),  # normal: 260°
        "middle_mcp_flex": (0, 85), "middle_pip_flex": (20, 110), "middle_dip_flex": (10, 65),  # deficits 30°
        "ring_mcp_flex": (-15, 85), "ring_pip_flex": (0, 100), "ring_dip_flex": (0, 60),  # hyperextension
        "little_mcp_flex": (30, 60), "little_pip_flex": (40, 70), "little_dip_flex": (10, 30),
    })
    tam = tam_all_fingers(a)
    assert set(tam) == set(FINGERS)
    assert np.degrees(tam["index"].tam_rad) == pytest.approx(260.0)
    assert tam["index"].percent_of_normal == pytest.approx(100.0) and tam["index"].grade == "excellent"
    assert np.degrees(tam["middle"].extension_deficit_rad) == pytest.approx(30.0)
    assert np.degrees(tam["middle"].tam_rad) == pytest.approx(230.0) and tam["middle"].grade == "good"
    assert np.degrees(tam["ring"].tam_rad) == pytest.approx(245.0)  # the -15° counts neither way
    assert np.degrees(tam["little"].tam_rad) == pytest.approx(160 - 80)  # 30.8 % of normal
    assert tam["little"].grade == "poor"
    # Against the unaffected hand's own TAM instead of 260°.
    own = tam_all_fingers(a, norm_rad={f: np.radians(230.0) for f in FINGERS})
    assert own["middle"].grade == "excellent"


def test_assh_grade_boundaries():
    assert [assh_grade(p) for p in (120, 100, 99.9, 75, 74.9, 50, 49.9, 0, -5)] == [
        "excellent", "excellent", "good", "good", "fair", "fair", "poor", "poor", "poor"]


# --- hold, individuation, success -----------------------------------------------------------------------

def test_hold_stability_of_a_known_tremor():
    t = np.arange(0.0, 3.0, 0.01)
    amp = 1.0 * DEG
    a = np.column_stack([amp * np.sin(2 * np.pi * 10 * t), amp * np.sin(2 * np.pi * 9 * t + 1.0), np.zeros_like(t)])
    h = hold_stability(t, a, 0.5, 2.5)
    # Each oscillating joint has SD amp/√2; the RMS over three joints, one of them still: amp/√3.
    assert h.sd_rad == pytest.approx(amp / np.sqrt(3), rel=0.01)
    assert hold_stability(t, np.zeros_like(a), 0.5, 2.5).sd_rad == 0.0
    assert np.isnan(hold_stability(t, a, 1.0, 1.1).sd_rad)  # too short


def test_individuation_index_of_known_excursions():
    n = 200
    s = min_jerk(np.linspace(0, 1, n))
    a = np.zeros((n, N_JOINTS))
    for f in ("middle", "ring", "little"):
        for k, deg in (("mcp", 80), ("pip", 90), ("dip", 10)):  # 180° of total flexion
            a[:, JOINT_INDEX[f"{f}_{k}_flex"]] = np.radians(deg) * s
    moving, still = ("middle", "ring", "little"), ("index",)
    assert individuation_index(a, moving, still) == pytest.approx(1.0)
    a[:, JOINT_INDEX["index_mcp_flex"]] = np.radians(18.0) * s  # dragged along by 10 %
    assert individuation_index(a, moving, still) == pytest.approx(0.9)
    a[:, JOINT_INDEX["index_mcp_flex"]] = -np.radians(18.0) * s  # extending while the others flex is fine
    assert individuation_index(a, moving, still) == pytest.approx(1.0)
    with pytest.raises(ValueError):
        individuation_index(a, ("index",), ("index",))


def test_attainment_success_and_wilson_interval():
    start, target = np.zeros(3), np.radians([90.0, 90.0, 60.0])
    assert attainment(start, 0.5 * target, target) == pytest.approx(0.5)
    assert attainment(start, target + np.radians([0, 0, 10.0]) * 0, target) == pytest.approx(1.0)
    assert is_success(0.4, 0.8, 1.0) and not is_success(float("nan"), 0.8, 1.0)
    assert not is_success(0.4, 0.3, 1.0) and not is_success(0.4, 0.8, 0.1)
    r = success_rate([True] * 8 + [False] * 2)
    assert (r.successes, r.n, r.rate) == (8, 10, 0.8)
    assert (r.low, r.high) == pytest.approx((0.4902, 0.9433), abs=1e-4)  # Wilson 95 % for 8/10
    assert success_rate([True] * 5).high == 1.0 and np.isnan(success_rate([]).rate)


# --- a whole repetition on scripted motions with their truth --------------------------------------------

def task(gesture: str) -> RepetitionTask:
    target = target_posture_rad(gesture)[indices(FINGER_FLEX)]
    if gesture == "index_point":
        return RepetitionTask(gesture, FINGER_FLEX, target, ("middle", "ring", "little"), ("index",))
    return RepetitionTask(gesture, FINGER_FLEX, target)


@lru_cache(maxsize=None)
def analysed(gesture: str, impairment: float, seed: int = 0):
    m = scripted_motion(MotionSpec(gesture, reps=5, seed=seed, impairment=impairment))
    out = []
    for i, rep in enumerate(m.repetitions):
        end = m.cue_times_s[i + 1] if i + 1 < len(m.repetitions) else m.t_s[-1]
        sel = (m.t_s >= rep.cue_s - 0.5) & (m.t_s < end)
        out.append((rep, analyse_repetition(m.t_s[sel], m.angles_rad[sel], rep.cue_s, task(gesture), i)))
    return out


@pytest.mark.parametrize("gesture", ["fist_clench", "index_point"])
def test_a_healthy_repetition_is_segmented_at_its_true_times(gesture):
    for rep, r in analysed(gesture, 0.0):
        assert r.detected and r.success
        assert r.onset_s == pytest.approx(rep.onset_s, abs=0.03)
        assert r.reaction_time_s == pytest.approx(rep.reaction_s, abs=0.03)
        assert r.release_s == pytest.approx(rep.release_start_s, abs=0.04)
        assert r.movement_time_s == pytest.approx(rep.movement_s, rel=0.15)
        assert rep.onset_s < r.peak_s < rep.release_start_s
        assert -1.6 < r.sparc < -1.3  # one minimum-jerk stroke (plus tremor)
        assert r.attainment > 0.8 and r.hold_sd_rad < 1.0 * DEG
        assert set(r.metrics()) >= {"reaction_time_s", "movement_time_s", "peak_speed_rad_s", "sparc", "hold_sd_rad"}


def test_impairment_shows_in_smoothness_speed_and_individuation():
    healthy, severe = analysed("index_point", 0.0), analysed("index_point", 1.0)

    def mean(rs, name):
        return np.nanmean([getattr(r, name) for _, r in rs])

    assert mean(severe, "sparc") < mean(healthy, "sparc") - 0.4
    assert mean(severe, "peak_speed_rad_s") < 0.5 * mean(healthy, "peak_speed_rad_s")
    assert mean(severe, "individuation") < mean(healthy, "individuation") - 0.05
    assert mean(healthy, "individuation") > 0.9
