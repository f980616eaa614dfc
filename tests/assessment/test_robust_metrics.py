"""Metrics that hold under noise and impairment: held-posture ranges and TAM, onsets of slow movements,
repetitions without a movement, hands that never re-open, SDs and the "estimated" flag, norms and grading."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest

from assessment.metrics import (
    ESTIMATED_SD_RAD,
    PUBLISHED_NORM,
    RepetitionResult,
    RepetitionTask,
    TamNorm,
    analyse_repetition,
    held_posture,
    range_from_postures,
    sparc,
    success_rate,
    tam_all_fingers,
    tam_from_ranges,
    total_active_motion,
    unaffected_hand_norms,
)
from assessment.metrics.speed import movement_speed
from assessment.protocols import ProtocolFinished, ProtocolRunner, load_protocol
from glove.hand_model.joints import FINGERS, JOINT_INDEX, JOINT_NAMES, N_JOINTS, indices
from glove.motion import SimulatedPatient, min_jerk, target_posture_rad
from tests.assessment.test_protocols import run_closed_loop

DEG = np.pi / 180.0
RATE_HZ = 100.0
FINGER_FLEX = tuple(n for n in JOINT_NAMES if n.endswith("_flex") and not n.startswith("thumb"))
FIST = RepetitionTask("fist_clench", FINGER_FLEX, target_posture_rad("fist_clench")[indices(FINGER_FLEX)])


def finished(events) -> ProtocolFinished:
    return next(e for e in events if isinstance(e, ProtocolFinished))


def replay(protocol, t, angles, sd=None, **kw):
    runner = ProtocolRunner(protocol, **kw)
    events = runner.feed(t, angles, sd) + runner.finish()
    return runner, events


@lru_cache(maxsize=None)
def rom_session(impairment: float, seed: int):
    """A range-of-motion session (3 open hands, 3 fists) of a simulated patient: (patient, t, angles)."""
    _, patient, _, t, a = run_closed_loop(load_protocol("range_of_motion", reps=6), impairment, seed)
    return patient, t, a


def planned_tam(patient) -> dict:
    """TAM of the patient's own plan: the best planned fist and the best planned open hand, per joint."""
    flexed = [r.target_rad for r in patient.repetitions if r.gesture == "fist_clench"]
    extended = [r.target_rad for r in patient.repetitions if r.gesture == "open_hand"]
    return tam_from_ranges(range_from_postures(flexed, extended))


# --- held postures: AROM and TAM under noise ------------------------------------------------------------

@pytest.mark.parametrize("impairment", [0.0, 0.5])
def test_tam_and_arom_from_held_postures_are_not_inflated_by_noise(impairment):
    """1° RMS of frame noise moves TAM by < 2° (raw extremes: about +10 to +17°), AROM by < 0.5°."""
    p = load_protocol("range_of_motion", reps=6)
    for seed in (1, 2, 3):
        patient, t, a = rom_session(impairment, seed)
        noisy = a + np.random.default_rng(100 + seed).normal(0.0, 1.0 * DEG, a.shape)
        clean, with_noise = finished(replay(p, t, a)[1]), finished(replay(p, t, noisy)[1])
        truth = planned_tam(patient)
        raw = tam_all_fingers(noisy[t > p.calibration.duration_s + p.settle_s])  # the old way: raw extremes
        for f in FINGERS:
            inflation = with_noise.tam[f].tam_rad - clean.tam[f].tam_rad
            assert abs(inflation) < 2.0 * DEG, (seed, f, np.degrees(inflation))
            # Against what the patient planned (tremor and drift of the holds stay in it: they are real).
            assert with_noise.tam[f].tam_rad == pytest.approx(truth[f].tam_rad, abs=3.0 * DEG), (seed, f)
            assert raw[f].tam_rad - truth[f].tam_rad > 5.0 * DEG  # what the held postures remove
        for j in JOINT_NAMES:
            assert abs(with_noise.arom_rad[j] - clean.arom_rad[j]) < 0.5 * DEG, (seed, j)


def test_held_posture_is_the_median_of_the_hold_and_carries_the_frame_sd():
    t = np.arange(0.0, 3.0, 0.01)
    a = np.zeros((t.size, 2))
    a[:, 0] = 1.0 + np.random.default_rng(0).normal(0.0, 1.0 * DEG, t.size)
    a[(t > 1.0) & (t < 1.05), 1] = 1.0  # a spike in the hold: the median ignores it
    sd = np.full_like(a, 2.0 * DEG)
    h = held_posture(t, a, 0.5, 2.5, sd)
    assert h.angles_rad[0] == pytest.approx(1.0, abs=0.2 * DEG) and h.angles_rad[1] == 0.0
    assert h.sd_rad == pytest.approx((2.0 * DEG, 2.0 * DEG))  # shared errors: not divided by sqrt(n)
    short = held_posture(t, a, 1.0, 1.02, centre_s=2.0)  # shorter than the minimum plateau: around the peak
    assert (short.start_s, short.end_s) == pytest.approx((1.9, 2.1)) and np.isnan(short.sd_rad[0])


# --- active extension, grading, norms --------------------------------------------------------------------

def test_tam_is_graded_only_where_full_flexion_and_extension_are_asked_for():
    rom = finished(run_closed_loop(load_protocol("range_of_motion", reps=4), 0.0, 2)[0])
    fist = finished(run_closed_loop(load_protocol("fist_clench", reps=3), 0.0, 2)[0])
    point = finished(run_closed_loop(load_protocol("index_point", reps=3), 0.0, 2)[0])
    for f in FINGERS:
        assert rom.tam[f].graded and rom.tam[f].grade in ("good", "excellent")
        assert rom.tam[f].norm_source == PUBLISHED_NORM.source == "published norm (260 deg)"
        # Active extension: the open hand is straight (deficit ~0), not the relaxed, flexed rest.
        assert rom.tam[f].extension_deficit_rad < 3.0 * DEG
        assert not fist.tam[f].graded and fist.tam[f].grade == ""
        assert fist.tam[f].extension_deficit_rad > 10.0 * DEG  # the rest posture's flexion
    assert point.tam == {}  # the index was told to stay straight
    assert set(point.arom_rad) == set(JOINT_NAMES)


def test_the_unaffected_hand_is_the_norm_when_it_has_been_measured():
    p = load_protocol("range_of_motion", reps=4)
    _, t, a = rom_session(0.0, 1)
    unaffected = finished(replay(p, t, a)[1])
    norms = unaffected_hand_norms(unaffected.tam, session_id=7)
    assert set(norms) == set(FINGERS)
    _, t2, a2 = rom_session(0.5, 1)
    affected = finished(replay(load_protocol("range_of_motion", reps=6), t2, a2, tam_norms=norms)[1])
    for f in FINGERS:
        tam = affected.tam[f]
        assert tam.norm_source == "unaffected hand, session 7" and tam.norm_rad == norms[f].norm_rad
        assert tam.percent_of_normal == pytest.approx(100.0 * tam.tam_rad / unaffected.tam[f].tam_rad)
    # An ungraded (fist-only) or estimated TAM never becomes a norm; a finger without one gets 260 deg.
    fist = finished(run_closed_loop(load_protocol("fist_clench", reps=3), 0.0, 2)[0])
    assert unaffected_hand_norms(fist.tam, 3) == {}
    partial = tam_from_ranges(range_from_postures(np.radians([[80.0] * 20]), np.zeros((1, 20))),
                              {"index": TamNorm(np.radians(240.0), "unaffected hand, session 2")})
    assert partial["index"].norm_source.startswith("unaffected")
    assert partial["middle"].norm_source == PUBLISHED_NORM.source


# --- SDs and the estimated flag --------------------------------------------------------------------------

def test_frame_sds_propagate_into_arom_and_tam_and_flag_estimates():
    p = load_protocol("range_of_motion", reps=4)
    _, t, a = rom_session(0.0, 1)
    sd = np.full_like(a, 2.0 * DEG)
    sd[:, JOINT_INDEX["little_dip_flex"]] = 8.0 * DEG  # a joint the glove does not observe well
    runner, events = replay(p, t, a, sd)
    fin = finished(events)
    assert fin.arom_sd_rad["index_mcp_flex"] == pytest.approx(np.hypot(2.0, 2.0) * DEG, rel=1e-6)
    assert not fin.arom_estimated["index_mcp_flex"] and fin.arom_estimated["little_dip_flex"]
    index = fin.tam["index"]
    ranges = range_from_postures([r.hold_posture_rad for r in runner.results if r.gesture == "fist_clench"],
                                 [r.hold_posture_rad for r in runner.results if r.gesture == "open_hand"])
    ends = [ranges[f"index_{k}_flex"] for k in ("mcp", "pip", "dip")]
    counted = sum(r.max_rad > 0 for r in ends) + sum(r.min_rad > 0 for r in ends)  # terms that enter TAM
    assert index.sd_rad == pytest.approx(np.sqrt(counted) * 2.0 * DEG, rel=1e-6) and not index.estimated
    assert fin.tam["little"].estimated and fin.tam["little"].sd_rad > ESTIMATED_SD_RAD
    assert all(len(r.hold_posture_sd_rad) == N_JOINTS for r in runner.results)
    # Without SDs nothing is flagged and the SDs are unknown.
    fin = finished(replay(p, t, a)[1])
    assert np.isnan(fin.tam["index"].sd_rad) and not any(fin.arom_estimated.values())


def test_tam_sd_counts_only_the_terms_that_count():
    ranges = range_from_postures(np.radians([[90.0, 100.0, 60.0]]), np.radians([[-10.0, 5.0, 0.0]]),
                                 ("index_mcp_flex", "index_pip_flex", "index_dip_flex"),
                                 np.radians([[1.0, 2.0, 2.0]]), np.radians([[3.0, 4.0, 6.0]]))
    tam = total_active_motion(ranges, "index")
    assert np.degrees(tam.tam_rad) == pytest.approx(245.0)  # 250 flexion, 5 deficit, hyperextension ignored
    # Flexion terms 1, 2, 2; the PIP deficit 4; the hyperextended MCP and the straight DIP add nothing.
    assert np.degrees(tam.sd_rad) == pytest.approx(np.sqrt(1 + 4 + 4 + 16))
    assert not tam.estimated and tam.grade == "good"  # 94 % of 260°
    ranges["index_dip_flex"] = type(ranges["index_dip_flex"])("index_dip_flex", 0.0, np.radians(60.0), 0.0, 6.0 * DEG)
    assert total_active_motion(ranges, "index").estimated  # one joint above the threshold


# --- onset of a slow, small movement ---------------------------------------------------------------------

def slow_small_movement(seed: int, amplitude_deg=20.0, duration_s=2.0, noise_deg=0.5, onset_s=1.7, cue_s=1.0):
    """Every finger flexion joint closes ``amplitude_deg`` (minimum jerk) over ``duration_s``, plus white noise."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, onset_s + duration_s + 3.0, 1.0 / RATE_HZ)
    a = np.zeros((t.size, N_JOINTS))
    a[:, indices(FINGER_FLEX)] = 10.0 * DEG + amplitude_deg * DEG * min_jerk((t - onset_s) / duration_s)[:, None]
    a += rng.normal(0.0, noise_deg * DEG, a.shape)
    keep = t >= cue_s - 0.5
    return t[keep], a[keep], cue_s, onset_s


def test_onset_of_a_slow_small_movement_is_within_100_ms():
    """20° over 2 s at 0.5° of noise; seeds 10-19 (the refinement's setting was chosen on seeds 0-9)."""
    errors = []
    for seed in range(10, 20):
        t, a, cue, onset = slow_small_movement(seed)
        r = analyse_repetition(t, a, cue, FIST)
        assert r.detected
        errors.append(r.onset_s - onset)
    assert np.max(np.abs(errors)) < 0.100, np.round(errors, 3)


# --- no movement -----------------------------------------------------------------------------------------

def no_movement_then_release(seed: int, cue_s=1.0, release_cue_s=6.0):
    """A hand that closes 4° over 3 s (below detection) and lets go quickly after the release cue."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 10.0, 1.0 / RATE_HZ)
    close = 4.0 * DEG * min_jerk((t - cue_s - 0.5) / 3.0) * (1.0 - min_jerk((t - release_cue_s - 0.3) / 0.3))
    a = np.zeros((t.size, N_JOINTS))
    a[:, indices(FINGER_FLEX)] = 10.0 * DEG + close[:, None]
    a += rng.normal(0.0, 0.3 * DEG, a.shape)
    keep = t >= cue_s - 0.5
    return t[keep], a[keep], cue_s, release_cue_s


def test_no_movement_is_an_outcome_of_its_own_and_enters_no_average():
    t, a, cue, release = no_movement_then_release(0)
    r = analyse_repetition(t, a, cue, FIST, release_cue_s=release)
    assert r.outcome == "no_movement" and not r.detected and r.failure_reason == "no movement detected"
    assert r.metrics() == {} and r.hold_posture_rad == () and len(r.rest_posture_rad) == N_JOINTS
    # Without the release cue the release is the only response, and it goes the wrong way: not the movement.
    r = analyse_repetition(t, a, cue, FIST)
    assert r.outcome == "not_successful" and "the other way" in r.failure_reason and np.isnan(r.sparc)
    with pytest.raises(ValueError):
        RepetitionResult(0, "fist_clench", 0.0, detected=False, outcome="success")


def test_the_runner_leaves_repetitions_without_movement_out_of_every_average():
    p = load_protocol("fist_clench", reps=4)
    events, patient, runner, t, a = run_closed_loop(p, 0.0, 4)
    # Freeze the hand (at rest, with its noise) through repetitions 1 and 3: no movement in them.
    go = [r.cue_s for r in patient.repetitions]
    frozen = a.copy()
    for k in (1, 3):
        sel = (t >= go[k]) & (t < go[k] + p.timing.repetition_s - 0.5)
        rest = a[(t >= go[k] - 0.5) & (t < go[k])]
        frozen[sel] = rest[np.arange(np.count_nonzero(sel)) % len(rest)]
    runner, events = replay(p, t, frozen)
    fin = finished(events)
    assert [r.outcome for r in runner.results] == ["success", "no_movement", "success", "no_movement"]
    assert fin.no_movement == 2 and (fin.success.successes, fin.success.n) == (2, 2)
    assert fin.success == success_rate([True, True])
    full = finished(replay(p, t, a)[1])
    for f in FINGERS:  # the two frozen repetitions change no range
        assert fin.tam[f].flexion_rad <= full.tam[f].flexion_rad + 1e-12


# --- a hand that never re-opens --------------------------------------------------------------------------

@pytest.mark.parametrize("impairment", [0.3, 0.6, 0.85])
def test_a_repetition_whose_hand_never_reopens_ends_at_its_hold(impairment):
    """Spasticity: the fist is held to the end of the window; movement end and SPARC are the movement's."""
    cols = indices(FINGER_FLEX)
    for seed in range(4):
        patient = SimulatedPatient(impairment, seed)
        cue = patient.settled_s + 1.0
        rep = patient.cue("fist_clench", cue, hold_s=30.0)
        t = np.arange(0.0, cue + 10.5, 1.0 / RATE_HZ)
        a, _ = patient.sample(t)
        w = t >= cue - 0.5
        r = analyse_repetition(t[w], a[w], cue, FIST, release_cue_s=cue + 5.0)
        assert np.isnan(r.release_s) and r.outcome == "success"
        assert r.movement_end_s == pytest.approx(rep.hold_start_s, abs=0.2), seed
        tt = t[(t >= rep.onset_s) & (t <= rep.hold_start_s)]
        truth = sparc(movement_speed(np.gradient(rep.posture_rad(tt)[:, cols], tt, axis=0)), RATE_HZ)
        assert r.sparc == pytest.approx(truth, abs=0.5), seed
        assert r.hold_s > 4.0 and r.hold_posture_rad[JOINT_INDEX["index_pip_flex"]] == pytest.approx(
            rep.target_rad[JOINT_INDEX["index_pip_flex"]], abs=3.0 * DEG)


# --- failure reasons -------------------------------------------------------------------------------------

def test_failure_reasons_are_plain_words():
    t, a, cue, onset = slow_small_movement(3, amplitude_deg=25.0, duration_s=1.0, noise_deg=0.2)
    r = analyse_repetition(t, a, cue, FIST)
    assert r.outcome == "not_successful" and r.failure_reason.startswith("did not reach the target: ")
    assert r.failure_reason.endswith("% of the asked-for closing (at least 50 %)")
    assert float(r.failure_reason.split(": ")[1].split(" %")[0]) == pytest.approx(100 * r.attainment, abs=0.5)
    # 25° of each joint's 55-90° from rest to the fist: about a third of the asked-for closing.
    assert r.attainment == pytest.approx(np.mean(25.0 / (np.degrees(FIST.target_rad) - 10.0)), abs=0.05)
    # Index point in which the index closes along with the others.
    task = RepetitionTask("index_point", FINGER_FLEX, target_posture_rad("index_point")[indices(FINGER_FLEX)],
                          ("middle", "ring", "little"), ("index",),
                          criteria=load_protocol("index_point").success)
    t = np.arange(0.0, 6.0, 0.01)
    s = min_jerk((t - 1.5) / 0.8)[:, None]
    a = np.zeros((t.size, N_JOINTS))
    a[:, indices(FINGER_FLEX)] = target_posture_rad("fist_clench")[indices(FINGER_FLEX)] * s
    r = analyse_repetition(t, a, 1.0, task)
    assert r.outcome == "not_successful" and "the other fingers moved too: individuation 0.0" in r.failure_reason
    ok = RepetitionResult(0, "fist_clench", 0.0, detected=True, success=True)
    assert ok.outcome == "success" and ok.failure_reason == ""


# --- published norms -------------------------------------------------------------------------------------

def test_joint_norms_are_the_published_ones_and_the_limits_contain_them():
    from assessment.metrics.norms import joint_norms
    from glove.hand_model.hand import joint_limits_rad

    norms = joint_norms()
    deg = {n: (np.degrees(v.min_rad), np.degrees(v.max_rad), np.degrees(v.arc_rad)) for n, v in norms.items()}
    assert deg["thumb_tmc_flex"][2] == pytest.approx(53.0) and deg["thumb_tmc_abd"][2] == pytest.approx(42.0)  # Cooney
    for f in FINGERS:  # AAOS 1965
        assert deg[f"{f}_mcp_flex"] == pytest.approx((-45.0, 90.0, 135.0))
        assert deg[f"{f}_pip_flex"] == pytest.approx((0.0, 100.0, 100.0))
        assert deg[f"{f}_dip_flex"] == pytest.approx((0.0, 90.0, 90.0))
        assert f"{f}_mcp_abd" not in norms
    lim = joint_limits_rad()
    for n, v in norms.items():
        lo, hi = lim[JOINT_INDEX[n]]
        assert hi - lo >= v.arc_rad - 1e-12, n
        if np.isfinite(v.min_rad):
            assert lo <= v.min_rad + 1e-12 and hi >= v.max_rad - 1e-12, n
            assert v.max_rad - v.min_rad == pytest.approx(v.arc_rad), n
        assert v.source


def test_sds_fed_in_any_chunks_give_the_same_events():
    p = load_protocol("range_of_motion", reps=2)
    _, t, a = rom_session(0.0, 1)
    keep = t < 5.0 + 2 * p.timing.repetition_s + 1.0
    t, a = t[keep], a[keep]
    sd = np.abs(np.random.default_rng(0).normal(2.0 * DEG, 1.0 * DEG, a.shape))
    _, whole = replay(p, t, a, sd)
    runner, chunked = ProtocolRunner(p), []
    for i in range(0, t.size, 7):
        chunked += runner.feed(t[i:i + 7], a[i:i + 7], sd[i:i + 7])
    chunked += runner.finish()
    assert [(e.kind, e.t_s, e.to_dict()) for e in chunked] == [(e.kind, e.t_s, e.to_dict()) for e in whole]


def test_a_protocol_whose_tam_gestures_it_does_not_ask_for_is_refused():
    import json

    from assessment.protocols.definitions import parse_protocol

    raw = json.loads(json.dumps(__import__("resources").load_json("protocols.json")))
    d = raw["protocols"]["fist_clench"]
    with pytest.raises(ValueError, match="TAM gesture 'open_hand' is not among its gestures"):
        parse_protocol("x", dict(d, tam={"flexion": ["fist_clench"], "extension": ["open_hand"]}), raw["joint_sets"])
    with pytest.raises(ValueError, match="needs a flexion gesture"):
        parse_protocol("x", dict(d, tam={"extension": ["fist_clench"]}), raw["joint_sets"])
    assert load_protocol("range_of_motion").tam_graded and not load_protocol("fist_clench").tam_graded
    assert load_protocol("index_point").tam_flexion == ()
