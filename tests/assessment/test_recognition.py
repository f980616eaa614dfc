"""Gesture recognition on held-out simulated patients, from raw IMU counts through the whole pipeline.

The patients here (seeds 7000+, gloves 70+) are apart from the training cohort (seeds 1000-1999, gloves
0-2) and from the benchmark's (seeds 5000+, gloves 50+). ``glove-rehab bench gestures`` measures the
accuracy on 300 repetitions per layout (docs/recognition.md: about 99 %); these small sessions are held
to bounds that leave room for one or two errors in a couple of dozen repetitions.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest

from assessment.protocols import Cue, load_protocol
from assessment.recognition import SessionRecogniser, recognise_postures
from assessment.recognition.dataset import SimulatedPatientSpec, patient_repetitions
from glove.motion import GESTURES


@lru_cache(maxsize=None)
def held_out(seed: int, impairment: float, hand_mm: float, layout: str, reps_each: int, errors: float = 0.0,
             hand: str = "right"):
    spec = SimulatedPatientSpec(seed=seed, impairment=impairment, hand_length_mm=hand_mm, glove_seed=70 + seed % 100)
    reps = patient_repetitions(spec, layout, GESTURES, reps_each, errors=errors, hand=hand)
    return [(r, recognise_postures(r.postures, r.reference_rad, layout)) for r in reps]


@pytest.mark.slow  # about 10 s (measured with --durations=30)
def test_recognition_on_held_out_patients_reduced_layout():
    """Two patients, mild and moderate impairment, small and large hands: >= 22 of 24 right (6 IMUs)."""
    rows = held_out(7000, 0.15, 168.0, "reduced", 2) + held_out(7001, 0.6, 196.0, "reduced", 2)
    assert len(rows) == 24 and {r.performed for r, _ in rows} == set(GESTURES)
    right = [rec.gesture == r.performed for r, rec in rows]
    assert sum(right) >= 22, [(r.performed, rec.gesture, round(rec.confidence, 2)) for r, rec in rows]


@pytest.mark.parametrize("hand", ["right", pytest.param("left", marks=pytest.mark.slow)])  # left: about 10 s more
def test_recognition_on_a_held_out_patient_full_layout(hand):
    rows = held_out(7002, 0.4, 182.0, "full", 2, hand=hand)
    right = [rec.gesture == r.performed for r, rec in rows]
    assert sum(right) >= 11, [(r.performed, rec.gesture) for r, rec in rows]


@pytest.mark.slow  # both sessions: about 15 s alone, nothing more after the test above
def test_a_left_hand_session_is_recognised_and_measured_as_the_same_patients_right_hand_session():
    """The same patient doing the same session with a left glove on the left hand (simulated from the left
    hand's own poses): the recogniser gives the same answers and every repetition the same metrics, because
    the joint angles keep one meaning on both hands (the left glove is the mirror-image glove of the same seed,
    so the two sessions are mirror images and differ only by rounding)."""
    rows_r = held_out(7002, 0.4, 182.0, "full", 2)
    rows_l = held_out(7002, 0.4, 182.0, "full", 2, hand="left")
    assert [r.performed for r, _ in rows_l] == [r.performed for r, _ in rows_r]
    assert [rec.gesture for _, rec in rows_l] == [rec.gesture for _, rec in rows_r]
    np.testing.assert_allclose([rec.confidence for _, rec in rows_l], [rec.confidence for _, rec in rows_r],
                               atol=1e-3)
    for (left, _), (right, _) in zip(rows_l, rows_r):
        a, b = left.result, right.result
        assert (a.outcome, a.detected, a.success) == (b.outcome, b.detected, b.success)
        for name, unit in a.METRICS:
            tol = np.radians(0.5) if unit in ("rad", "rad/s") else (0.02 if unit == "s" else 0.01)
            np.testing.assert_allclose(getattr(a, name), getattr(b, name), atol=tol, equal_nan=True, err_msg=name)
        np.testing.assert_allclose(a.hold_posture_rad, b.hold_posture_rad, atol=np.radians(0.5))


@pytest.mark.slow  # about 13 s (measured with --durations=30)
def test_confidence_is_lower_for_wrong_answers_and_incomplete_gestures():
    """A patient who does a third of the repetitions only 30-60 % of the way, or the wrong gesture."""
    rows = held_out(7003, 0.3, 175.0, "reduced", 4, errors=0.6)
    # What the hand did is the truth; an incomplete gesture still counts as the gesture cued.
    right = np.array([rec.gesture == r.performed for r, rec in rows])
    conf = np.array([rec.confidence for _, rec in rows])
    incomplete = np.array([r.kind == "incomplete" for r, _ in rows])
    assert incomplete.sum() >= 3 and (~right).sum() >= 1
    assert conf[~right].mean() < conf[right].mean() - 0.1
    assert conf[incomplete].mean() < conf[~incomplete].mean()
    complete_right = right[~incomplete]
    assert complete_right.mean() >= 0.9  # wrong gestures are recognised as what the hand did


def test_session_recogniser_follows_the_runner_events():
    """Beside the runner, the recogniser answers each segmented repetition and keeps bounded memory."""
    from assessment.protocols import ProtocolRunner
    from glove.motion import SimulatedPatient

    p = load_protocol("index_point", reps=3)
    runner = ProtocolRunner(p)
    rec = SessionRecogniser(p, "full")
    patient = SimulatedPatient(0.2, 3, reference_s=3.1, transition_s=1.5)
    answered, i = [], 0
    while not runner.finished:
        t = np.arange(i, i + 20) / 100.0
        i += 20
        joints, _ = patient.sample(t)
        rec.feed(t, joints)
        events = runner.feed(t, joints)
        for e in events:
            if isinstance(e, Cue) and e.step == "go":
                patient.cue(e.gesture, e.t_s, hold_s=max(0.5, e.release_due_s - e.t_s - 0.9))
        answered += rec.events(events)
        assert rec._t.size <= (p.timing.repetition_s + 3.0) * 100 + 20
    assert rec.reference_rad is not None and np.abs(rec.reference_rad).max() < np.radians(3)
    assert [a.result.index for a in answered] == [0, 1, 2]
    assert all(a.recognition.gesture == "index_point" and a.recognition.confidence > 0.9 for a in answered)
    assert all(a.postures.window == "hold" for a in answered)


def test_bench_gestures_command_prints_accuracy_and_confusion(capsys):
    """A tiny run of ``glove-rehab bench gestures --json`` (the real one: 300 repetitions per layout)."""
    import json

    from app.cli import main

    code = main(["bench", "gestures", "--reps", "2", "--gestures", "fist_clench,open_hand", "--layouts", "full",
                 "--patients", "1", "--jobs", "1", "--json"])
    assert code == 0
    res = json.loads(capsys.readouterr().out)
    assert res["layouts"] == res["hands"]["right"]["layouts"]  # the right hand's, as before hands had a side
    for side in ("right", "left"):  # both hands by default, the left one in a left glove
        r = res["hands"][side]["layouts"]["full"]
        assert r["repetitions"] == 4 and set(res["gestures"]) == {"fist_clench", "open_hand"}
        cm = np.array(r["confusion"]["rows_performed_columns_recognised"])
        assert cm.shape == (len(GESTURES), len(GESTURES)) and cm.sum() == 4
        assert r["accuracy"] == pytest.approx(np.trace(cm) / 4)
        assert r["accuracy"] == 1.0
    assert "meets_target_reduced" not in res and res["left_minus_right"]["full"]["accuracy_pp"] == 0.0
    code = main(["bench", "gestures", "--gestures", "juggling", "--jobs", "1"])
    assert code == 2 and "unknown gestures" in capsys.readouterr().out
