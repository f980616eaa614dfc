"""Pausing a protocol: its clock stands still, a repetition cut short is given again and measured on what the
hand did after the pause, the pause is marked, and the events do not depend on the chunks."""

from __future__ import annotations

import numpy as np
import pytest

from assessment.protocols import (
    Calibrated,
    Cue,
    Paused,
    ProtocolFinished,
    ProtocolRunner,
    RepetitionSegmented,
    Resumed,
    load_protocol,
)
from tests.assessment.test_protocols import RATE_HZ, run_closed_loop

PAUSE_S = 5.0


def run_with_pause(protocol, pause_s: float, resume_s: float, seed: int = 1, impairment: float = 0.0):
    """The closed loop of test_protocols, with a pause asked for at ``pause_s`` and a resumption at
    ``resume_s`` (stream time). Returns (events, patient, runner, t, angles)."""
    runner = ProtocolRunner(protocol)
    runner.pause(pause_s)
    runner.resume(resume_s)
    return run_closed_loop(protocol, impairment, seed, runner=runner)


def schedule(p, rep: int, step: str) -> float:
    """When step ``step`` of repetition ``rep`` starts in a session without a pause, s."""
    tm = p.timing
    first_go = p.calibration.duration_s + p.settle_s
    offset = {"go": 0.0, "hold": tm.move_s, "release": tm.move_s + tm.hold_s,
              "rest": tm.move_s + tm.hold_s + tm.release_s}[step]
    return first_go + rep * tm.repetition_s + offset


def test_a_pause_in_a_hold_gives_that_repetition_again_and_measures_the_new_attempt():
    p = load_protocol("fist_clench", reps=3)
    pause_at = schedule(p, 1, "hold") + 0.5
    events, patient, runner, *_ = run_with_pause(p, pause_at, pause_at + PAUSE_S)
    kinds = [e.kind for e in events]
    i, j = kinds.index("paused"), kinds.index("resumed")
    paused, resumed = events[i], events[j]
    assert j == i + 1  # nothing is cued, nor measured, during the pause
    assert isinstance(paused, Paused) and paused.step == "hold" and paused.abandoned_repetition == 1
    assert paused.t_s == pytest.approx(pause_at, abs=1.0 / RATE_HZ)
    assert isinstance(resumed, Resumed) and resumed.paused_s == pytest.approx(PAUSE_S, abs=1.5 / RATE_HZ)
    after = [e for e in events[j + 1:] if isinstance(e, Cue)]
    assert [c.step for c in after[:2]] == ["settle", "go"] and after[1].repetition == 1
    assert after[1].t_s == pytest.approx(resumed.t_s + p.settle_s)
    # Three repetitions measured, the second on the attempt after the pause: the patient made four movements.
    reps = [e.result for e in events if isinstance(e, RepetitionSegmented)]
    assert [r.index for r in reps] == [0, 1, 2] and len(patient.repetitions) == 4
    truths = [patient.repetitions[0], patient.repetitions[2], patient.repetitions[3]]
    for truth, r in zip(truths, reps):
        assert r.detected and r.success
        assert r.onset_s == pytest.approx(truth.onset_s, abs=0.03)
    assert reps[1].cue_s == pytest.approx(after[1].t_s)
    assert isinstance(events[-1], ProtocolFinished) and events[-1].complete


def test_a_pause_gives_the_same_events_in_any_chunks():
    p = load_protocol("index_point", reps=2)
    pause_at = schedule(p, 0, "go") + 0.7
    exact, _, _, t, a = run_with_pause(p, pause_at, pause_at + 3.0, seed=5, impairment=0.3)
    marks = {e.kind: e.t_s for e in exact if isinstance(e, (Paused, Resumed))}
    for chunk in (1, 7, t.size):
        runner = ProtocolRunner(p)
        runner.pause(marks["paused"])  # replayed at the times stored with the session
        runner.resume(marks["resumed"])
        replay = []
        for k in range(0, t.size, chunk):
            replay += runner.feed(t[k:k + chunk], a[k:k + chunk])
        replay += runner.finish()
        assert [(e.kind, e.t_s, e.to_dict()) for e in replay] == [(e.kind, e.t_s, e.to_dict()) for e in exact], chunk


def test_a_pause_in_a_rest_measures_the_repetition_up_to_the_pause_and_goes_on_with_the_next():
    p = load_protocol("fist_clench", reps=2)
    pause_at = schedule(p, 0, "rest") + 0.3
    events, *_ = run_with_pause(p, pause_at, pause_at + PAUSE_S)
    kinds = [e.kind for e in events]
    i = kinds.index("paused")
    assert isinstance(events[i - 1], RepetitionSegmented) and events[i - 1].t_s == events[i].t_s
    assert events[i].abandoned_repetition == -1
    goes = [e for e in events if isinstance(e, Cue) and e.step == "go"]
    assert [g.repetition for g in goes] == [0, 1]
    assert events[-1].complete and events[-1].success.n == 2


def test_a_pause_in_the_last_rest_ends_the_protocol_when_it_is_resumed():
    p = load_protocol("fist_clench", reps=1)
    pause_at = schedule(p, 0, "rest") + 0.3
    events, *_ = run_with_pause(p, pause_at, pause_at + 2.0)
    assert [e.kind for e in events[-4:]] == ["repetition", "paused", "resumed", "finished"]
    assert events[-1].complete and events[-1].t_s == events[-2].t_s


def test_a_pause_in_the_calibration_calibrates_again_afterwards_without_counting_an_attempt():
    p = load_protocol("fist_clench", reps=1)
    events, _, runner, *_ = run_with_pause(p, 0.5, 3.0)
    kinds = [e.kind for e in events]
    assert kinds[:4] == ["cue", "paused", "resumed", "cue"]
    assert events[3].step == "calibrate" and events[3].t_s == events[2].t_s
    calibrated = next(e for e in events if isinstance(e, Calibrated))
    assert calibrated.attempts == 1 and calibrated.t_s == pytest.approx(events[3].t_s + p.calibration.duration_s)
    assert events[-1].complete


def test_a_stream_that_ends_during_a_pause_closes_the_protocol_as_incomplete():
    p = load_protocol("fist_clench", reps=2)
    runner = ProtocolRunner(p)
    t = np.arange(0.0, schedule(p, 0, "hold") + 2.0, 1.0 / RATE_HZ)
    runner.pause(schedule(p, 0, "hold") + 0.5)
    events = runner.feed(t, np.zeros((t.size, 20)))
    assert runner.paused and runner.next_due_s == np.inf and events[-1].kind == "paused"
    end = runner.finish()
    assert end[-1].kind == "finished" and not end[-1].complete and end[-1].t_s == pytest.approx(t[-1])
    assert not [e for e in end if isinstance(e, RepetitionSegmented)]  # the abandoned attempt is not measured
