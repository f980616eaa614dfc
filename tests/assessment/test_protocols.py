"""Protocol definitions and the runner, closed-loop with a simulated patient that follows its cues."""

from __future__ import annotations

import json
from functools import lru_cache

import numpy as np
import pytest

from assessment.protocols import (
    PRE_CUE_S,
    Calibrated,
    CalibrationFailed,
    CalibrationRestarted,
    Cue,
    ProtocolFinished,
    ProtocolRunner,
    RepetitionSegmented,
    load_protocol,
    protocol_names,
)
from assessment.protocols.definitions import parse_protocol
from assessment.storage import Database, SessionRecorder
from glove.hand_model.joints import FINGERS, N_JOINTS
from glove.motion import SimulatedPatient
from tests.assessment import recording_child as child

RATE_HZ = 100.0
NOMINAL_REACH_S = 0.9  # nominal reaction (0.3 s) + movement (0.6 s) of glove.motion


def run_closed_loop(protocol, impairment: float, seed: int, chunk: int | None = None,
                    runner: ProtocolRunner | None = None):
    """Drive a SimulatedPatient with the runner's cues; returns (events, patient, runner, t, angles).

    The patient is sampled exactly up to each due time, so it hears every "go" before any sample after it
    (as a live patient would); ``chunk`` feeds fixed-size chunks instead, to check chunking changes nothing.
    ``runner``: one of ``protocol`` made beforehand (a test has asked it for a pause).
    """
    runner = runner or ProtocolRunner(protocol)
    patient = SimulatedPatient(impairment, seed, reference_s=protocol.calibration.duration_s, transition_s=1.5)
    events, ts, angles = [], [], []
    i = 0
    while not runner.finished:
        due = runner.next_due_s
        if chunk:
            j = i + chunk
        else:  # before the first sample nothing is due yet: start with one sample
            j = max(i + 1, int(np.ceil(due * RATE_HZ)) + 1) if np.isfinite(due) else i + 1
        t = np.arange(i, j) / RATE_HZ
        joints, _ = patient.sample(t)
        ts.append(t)
        angles.append(joints)
        for e in runner.feed(t, joints):
            events.append(e)
            if isinstance(e, Cue) and e.step == "go":
                # The patient plans to let go when the runner will say "release".
                patient.cue(e.gesture, e.t_s, hold_s=max(0.0, e.release_due_s - e.t_s - NOMINAL_REACH_S))
        i = j
    return events, patient, runner, np.concatenate(ts), np.concatenate(angles)


@lru_cache(maxsize=None)
def closed_loop(name: str, impairment: float, seed: int, reps: int = 4):
    return run_closed_loop(load_protocol(name, reps=reps), impairment, seed)


# --- definitions ----------------------------------------------------------------------------------------

def test_shipped_protocols_have_every_step():
    assert {"index_point", "fist_clench", "range_of_motion"} <= set(protocol_names())
    for name in protocol_names():
        p = load_protocol(name)
        assert p.calibration.duration_s > 0 and p.settle_s > 0 and p.reps >= 3
        assert {"hold", "release", "rest"} <= set(p.instructions) and set(p.gestures) <= set(p.instructions)
        assert min(p.timing.rest_s, p.timing.move_s, p.timing.hold_s, p.timing.release_s) > 0
    rom = load_protocol("range_of_motion")
    assert rom.gestures[:2] == ("open_hand", "fist_clench") and len(set(rom.gestures)) == 2
    assert all(f"{f}_{k}_flex" in rom.joints for f in FINGERS for k in ("mcp", "pip", "dip"))
    assert load_protocol("index_point").individuation["index_point"] == (("middle", "ring", "little"), ("index",))
    assert load_protocol("range_of_motion", reps=3).gestures == ("open_hand", "fist_clench", "open_hand")


def test_a_malformed_protocol_is_refused_with_a_reason():
    good = json.loads(json.dumps(__import__("resources").load_json("protocols.json")))
    sets = good["joint_sets"]
    d = good["protocols"]["fist_clench"]
    with pytest.raises(ValueError, match="gestures must be"):
        parse_protocol("x", dict(d, blocks=[{"gestures": ["wave"], "reps": 2}]), sets)
    with pytest.raises(ValueError, match="move_s must be a positive number"):
        parse_protocol("x", dict(d, timing=dict(d["timing"], move_s=0)), sets)
    with pytest.raises(ValueError, match="missing or malformed"):
        parse_protocol("x", {k: v for k, v in d.items() if k != "calibration"}, sets)
    with pytest.raises(ValueError, match="unknown protocol"):
        load_protocol("juggling")


# --- the runner -----------------------------------------------------------------------------------------

def test_cues_follow_the_protocol_schedule_on_the_stream_clock():
    p = load_protocol("fist_clench", reps=3)
    events, *_ = closed_loop("fist_clench", 0.0, 1, reps=3)
    cues = [e for e in events if isinstance(e, Cue)]
    assert [c.step for c in cues] == ["calibrate", "settle"] + ["go", "hold", "release", "rest"] * 3
    tm = p.timing
    first_go = p.calibration.duration_s + p.settle_s
    for c in cues[2:]:
        offset = {"go": 0, "hold": tm.move_s, "release": tm.move_s + tm.hold_s,
                  "rest": tm.move_s + tm.hold_s + tm.release_s}[c.step]
        assert c.t_s == pytest.approx(first_go + c.repetition * tm.repetition_s + offset)
        assert c.gesture == "fist_clench" and c.text
    assert isinstance(events[1], Calibrated) and isinstance(events[-1], ProtocolFinished)
    reps = [e for e in events if isinstance(e, RepetitionSegmented)]
    assert [e.result.index for e in reps] == [0, 1, 2]
    assert all(e.t_s == pytest.approx(e.result.cue_s + tm.repetition_s - PRE_CUE_S) for e in reps[:-1])
    assert events[-1].complete and events[-1].success.n == 3
    # Every event is plain data a GUI, a terminal and the database can take.
    for e in events:
        json.dumps(e.to_dict(), allow_nan=False)


@pytest.mark.parametrize("name", ["index_point", "fist_clench"])
@pytest.mark.parametrize("impairment, tolerance_s", [(0.0, 0.03), (0.5, 0.10)])
def test_segmentation_finds_the_true_onsets(name, impairment, tolerance_s):
    """Detected onsets and releases against the simulated patient's own plan, for three patients each."""
    for seed in (1, 2, 3):
        events, patient, runner, *_ = closed_loop(name, impairment, seed)
        assert len(runner.results) == len(patient.repetitions) == 4
        for truth, r in zip(patient.repetitions, runner.results):
            assert r.detected, (seed, r.index)
            assert r.onset_s == pytest.approx(truth.onset_s, abs=tolerance_s), (seed, r.index)
            assert r.release_s == pytest.approx(truth.release_start_s, abs=tolerance_s + 0.03), (seed, r.index)
            assert truth.onset_s < r.peak_s < truth.release_start_s + tolerance_s
        if impairment == 0.0:
            assert all(r.success for r in runner.results)


def test_feeding_in_any_chunks_gives_the_same_events():
    p = load_protocol("index_point", reps=2)
    exact, patient, _, t, a = run_closed_loop(p, 0.3, 5)
    for chunk in (1, 7, t.size):
        runner = ProtocolRunner(p)
        replay = []
        for i in range(0, t.size, chunk):
            replay += runner.feed(t[i:i + chunk], a[i:i + chunk])
        replay += runner.finish()
        assert [(e.kind, e.t_s, e.to_dict()) for e in replay] == [(e.kind, e.t_s, e.to_dict()) for e in exact], chunk


def still_then(moving_s: float, total_s: float = 30.0):
    """Angles (N, 20): a hand that moves (1 Hz, ±20°) for ``moving_s`` then lies still."""
    t = np.arange(0.0, total_s, 1.0 / RATE_HZ)
    a = np.zeros((t.size, N_JOINTS))
    a[t < moving_s] = np.radians(20.0) * np.sin(2 * np.pi * t[t < moving_s])[:, None]
    return t, a


def test_calibration_restarts_while_the_hand_moves_and_gives_up_after_its_attempts():
    p = load_protocol("fist_clench", reps=1)
    t, a = still_then(moving_s=2.0)
    events = ProtocolRunner(p).feed(t, a)
    kinds = [e.kind for e in events[:5]]
    assert kinds == ["cue", "calibration_restarted", "cue", "calibrated", "cue"]
    assert events[1].attempt == 2 and events[1].max_speed_rad_s > np.radians(100)
    assert events[3].t_s == pytest.approx(2 * p.calibration.duration_s) and events[3].attempts == 2
    assert np.allclose(events[3].reference_rad, 0.0)

    runner = ProtocolRunner(p)
    t, a = still_then(moving_s=30.0)
    events = runner.feed(t, a)
    assert isinstance(events[-1], CalibrationFailed) and events[-1].attempts == p.calibration.max_attempts
    assert runner.finished and runner.step == "failed"
    assert sum(isinstance(e, CalibrationRestarted) for e in events) == p.calibration.max_attempts - 1


def test_a_stream_that_stops_early_closes_the_protocol_as_incomplete():
    p = load_protocol("fist_clench", reps=4)
    _, _, _, t, a = closed_loop("fist_clench", 0.0, 1)
    runner = ProtocolRunner(p)
    stop = t < 5.0 + 1.5 * p.timing.repetition_s  # in the middle of the second repetition
    events = runner.feed(t[stop], a[stop]) + runner.finish()
    assert [e.result.index for e in events if isinstance(e, RepetitionSegmented)] == [0, 1]
    assert isinstance(events[-1], ProtocolFinished) and not events[-1].complete
    assert runner.finish() == [] and runner.feed(t[~stop], a[~stop]) == []


def test_range_of_motion_gives_tam_that_falls_with_impairment():
    healthy = closed_loop("range_of_motion", 0.0, 2, reps=4)[0][-1]
    severe = closed_loop("range_of_motion", 1.0, 2, reps=4)[0][-1]
    for f in FINGERS:
        # The healthy fist aims at MCP 85 + PIP 100 + DIP 65 = 250°; the best of two fists overshoots a little
        # (the patient's amplitude varies by ±4 % around its aim, within the joint limits).
        assert 240.0 < np.degrees(healthy.tam[f].tam_rad) < 280.0
        assert healthy.tam[f].grade in ("good", "excellent")
        assert severe.tam[f].tam_rad < 0.75 * healthy.tam[f].tam_rad and severe.tam[f].grade in ("fair", "poor")
    assert healthy.arom_rad["index_pip_flex"] > np.radians(80.0)


def test_a_session_replayed_from_the_database_gives_the_same_repetitions(tmp_path):
    """Record the runner's input and events, then run the protocol again from the stored angles."""
    p = load_protocol("index_point", reps=3)
    events, _, runner, t, a = run_closed_loop(p, 0.3, 7)
    with Database.open(tmp_path / "db.sqlite3") as db:
        sid = db.start_session(db.add_patient("P"), child.glove(), p.name)
        with SessionRecorder(db, sid) as rec:
            for i in range(0, t.size, 10):
                rec.add_angles(t[i:i + 10], a[i:i + 10])
            for e in events:
                rec.add_event(e.t_s, e.kind, e.to_dict())
        for r in runner.results:
            db.add_repetition(sid, r)
        stored_t, stored_a, names = db.angles(sid)
        assert [k for _, k, _ in db.events(sid)] == [e.kind for e in events]
        assert len(db.repetitions(sid)) == 3
    replay = ProtocolRunner(p, names)
    replay.feed(stored_t, stored_a)
    assert replay.finished
    for r0, r1 in zip(runner.results, replay.results):
        # float32 storage moves angles by < 1e-7 rad: the same samples are found.
        assert r1.onset_s == pytest.approx(r0.onset_s, abs=0.011) and r1.success == r0.success
        assert r1.sparc == pytest.approx(r0.sparc, abs=0.01)


def test_sets_rest_between_them_and_every_repetition_is_still_measured():
    """Two sets of two: the rest after the second repetition lasts the set rest and says which set comes; the
    repetitions of both sets are segmented and measured from what the hand did, as without sets."""
    from assessment.protocols.definitions import SET_REST_S

    p = load_protocol("fist_clench").with_sets(2, 2)
    assert p.reps == 4 and p.sets == 2 and p.set_size == 2 and p.set_rest_s == SET_REST_S
    events, patient, runner, *_ = run_closed_loop(p, 0.0, 3)
    cues = [e for e in events if isinstance(e, Cue)]
    assert [c.step for c in cues] == ["calibrate", "settle"] + ["go", "hold", "release", "rest"] * 4
    tm = p.timing
    gos = [c.t_s for c in cues if c.step == "go"]
    gaps = np.diff(gos)
    np.testing.assert_allclose(gaps, [tm.repetition_s, tm.repetition_s - tm.rest_s + SET_REST_S, tm.repetition_s])
    rests = [c for c in cues if c.step == "rest"]
    assert rests[1].text == "Rest for a moment. Set 2 of 2 starts soon."
    assert rests[1].until_s - rests[1].t_s == pytest.approx(SET_REST_S)
    assert [r.text for i, r in enumerate(rests) if i != 1] == [p.instructions["rest"]] * 3
    assert len(runner.results) == 4 and all(r.detected and r.success for r in runner.results)
    for truth, r in zip(patient.repetitions, runner.results):
        assert r.onset_s == pytest.approx(truth.onset_s, abs=0.03)
    assert events[-1].complete and events[-1].success.n == 4


def test_sets_are_checked():
    p = load_protocol("fist_clench")
    with pytest.raises(ValueError, match="at least one set"):
        p.with_sets(0, 5)
    with pytest.raises(ValueError, match="must be positive"):
        p.with_sets(2, 5, rest_s=0.0)
    assert p.with_sets(3, 4).with_reps(5).sets == 1  # a new count of repetitions is one set again
