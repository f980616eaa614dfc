"""The simulated glove whose patient follows the runner's cues (``sim://`` during a session)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from assessment.protocols import Cue, ProtocolRunner, load_protocol
from assessment.simulated_patient_source import (
    BLOCK_FRAMES,
    CuedPatient,
    CuedSimulatedGlove,
    PatientSettings,
    follows_cues,
    longest_duration_s,
    open_protocol_source,
    predicted_go_times_s,
    simulate_guided_session,
)
from glove.hand_model.hand import hand_from_size
from glove.motion import GESTURES
from glove.pipeline import Pipeline
from glove.solver import solver_for_layout
from glove.sources import SourceError, open_source
from glove.sources.recorded import RecordingSource


def test_url_options():
    s = PatientSettings.from_url("sim://?layout=full&seed=7&impairment=0.4&errors=0.1&speed=max&hand-length-mm=170")
    assert (s.layout, s.seed, s.glove_seed, s.impairment, s.errors, s.hand_length_mm) == ("full", 7, 7, 0.4, 0.1, 170.0)
    assert math.isinf(s.speed) and s.serial_number == "SIM-0007"
    assert PatientSettings.from_url("sim://?seed=7&glove_seed=2&motion=fist_clench&reps=9").glove_seed == 2
    with pytest.raises(SourceError, match="unknown option"):
        PatientSettings.from_url("sim://?wobble=1")
    with pytest.raises(SourceError, match="errors"):
        PatientSettings.from_url("sim://?errors=2")
    with pytest.raises(SourceError, match="layout"):
        PatientSettings.from_url("sim://?layout=tiny")


@pytest.mark.parametrize("query", [
    "errors=0.1", "reaction_s=0.5&movement_s=1.2", "reference_s=2", "phone_cm=10&watch=1&steel_table=yes",
    "laptop_cm=30&magnet_cm=5&moving_sources=true", "frame_drop_rate=0.05&glove_seed=3", "motion=rest&reps=2",
])
def test_the_cued_glove_and_open_source_accept_the_same_sim_urls(query):
    # One schema (glove.simulator.scenario.parse_sim_options): a scripted sim:// takes the cue options (and
    # has no cue to answer), the cued glove takes the scenario's (and its protocol decides motion and reps).
    url = f"sim://?{query}&speed=max&rate_hz=50"
    s = PatientSettings.from_url(url)
    src = open_source(url)
    src.close()
    assert s.rate_hz == 50.0 and math.isinf(s.speed)


@pytest.mark.parametrize("query, match", [
    ("errors=2", "errors must be a number from 0 to 1, got 2.0"),
    ("reaction_s=0", "reaction_s must be a number from 0.05 to 5, got 0.0"),
    ("movement_s=nan", "option movement_s='nan' is not a valid float"),
    ("reference_s=-1", "reference_s must be a number from 0 to 60, got -1.0"),
    ("phone_cm=1", "phone_cm must be a number from 2 to 100, got 1.0"),
    ("watch=maybe", "option watch='maybe' is not a valid bool"),
    ("reps=0", "reps must be a whole number from 1 to 500, got 0"),
    ("wobble=1", "unknown option"),
])
def test_the_cued_glove_and_open_source_refuse_the_same_values_with_the_same_message(query, match):
    url = f"sim://?{query}"
    with pytest.raises(SourceError, match=re.escape(match)):
        PatientSettings.from_url(url)
    with pytest.raises(SourceError, match=re.escape(match)):
        open_source(url)


def test_settings_made_in_code_are_checked_like_a_url():
    with pytest.raises(SourceError, match=re.escape("movement_s must be a number from 0.1 to 10, got 0.0")):
        PatientSettings(movement_s=0.0)
    with pytest.raises(SourceError, match="layout must be full or reduced"):
        PatientSettings(layout="tiny")


def test_the_cued_patient_uses_the_scenario_magnetic_options_and_reference_pose():
    p = load_protocol("fist_clench", reps=1)
    s = PatientSettings.from_url("sim://?phone_cm=10&steel_table=1&reference_s=1.5&glove_seed=4")
    cfg = s.simulation_config(1.5)
    assert [q.kind for q in cfg.source_placements] == ["phone"] and cfg.steel_table is not None
    assert cfg.serial_number == "SIM-0004"
    assert CuedPatient(p, s).reference_s == 1.5
    assert CuedPatient(p, PatientSettings()).reference_s > p.calibration.duration_s  # default: the protocol's


def test_open_protocol_source_picks_the_cue_following_glove_only_for_sim_during_a_protocol():
    p = load_protocol("fist_clench", reps=1)
    src = open_protocol_source("sim://?speed=max", p)
    assert isinstance(src, CuedSimulatedGlove) and follows_cues(src)
    src.close()
    plain = open_protocol_source("sim://?motion=rest&reps=1&speed=max", None)
    assert isinstance(plain, RecordingSource) and not follows_cues(plain)
    plain.close()


def test_wrong_and_incomplete_repetitions_when_asked_for():
    p = load_protocol("fist_clench", reps=40)
    patient = CuedPatient(p, PatientSettings(errors=1.0, seed=3))
    tm = p.timing
    for k, t in enumerate(predicted_go_times_s(p)):
        patient.follow(Cue(t_s=t, step="go", gesture="fist_clench", repetition=k,
                           release_due_s=t + tm.move_s + tm.hold_s))
    kinds = [d.kind for d in patient.performed]
    assert set(kinds) == {"wrong", "incomplete"} and 10 < kinds.count("wrong") < 30
    for d, rep in zip(patient.performed, patient.patient.repetitions):
        if d.kind == "wrong":
            assert d.performed != "fist_clench" and d.performed in GESTURES and rep.gesture == d.performed
        else:
            assert 0.3 <= d.fraction <= 0.6 and rep.gesture == "fist_clench"
    clean = CuedPatient(p, PatientSettings(errors=0.0, seed=3))
    clean.follow(Cue(t_s=5.0, step="go", gesture="pinch", repetition=0, release_due_s=10.0))
    assert clean.performed[0].kind == "correct" and clean.performed[0].performed == "pinch"


def test_the_stream_never_runs_ahead_of_the_runner():
    """With a runner attached, no frame past its next due event goes out until the runner has seen it."""
    p = load_protocol("fist_clench", reps=1)
    src = CuedSimulatedGlove("sim://", p, PatientSettings(speed=math.inf))
    runner = ProtocolRunner(p)
    src.attach(runner)
    runner.feed([0.0], np.zeros((1, 20)))  # the runner has started: calibration due at 3 s
    times = []
    for _ in range(2000):
        f = src.read(timeout_s=0)
        if f is None:
            break
        times.append(f.device_timestamp_us * 1e-6)
    assert not src.finished
    assert times[-1] == pytest.approx(runner.next_due_s) and times[-2] < runner.next_due_s
    src.close()
    assert src.finished


def test_the_patient_follows_the_cues_and_the_stream_is_one_simulation_of_them():
    """Closed loop through pipeline and runner; the frames sent equal one simulation of the final cue list."""
    p = load_protocol("fist_clench", reps=2)
    settings = PatientSettings(seed=11, glove_seed=11, impairment=0.5, speed=math.inf)
    src = CuedSimulatedGlove("sim://", p, settings)
    glove = src.read_hello()
    hand = hand_from_size(settings.hand_length_mm)
    pipe = Pipeline(glove, hand, None, solver=solver_for_layout(hand, glove.sensor_segments))
    runner = ProtocolRunner(p)
    src.attach(runner)
    frames, go = [], []
    while not runner.finished:
        chunk = []
        while len(chunk) < 25 and (f := src.read(timeout_s=0)) is not None:
            chunk.append(f)
        assert chunk and not src.finished  # the source waits for the runner, never for nothing
        frames += chunk
        fields = ("raw_gyr", "raw_acc", "raw_mag", "imu_status")
        out = pipe.feed(*(np.stack([getattr(f, k) for f in chunk]) for k in fields),
                        [f.device_timestamp_us for f in chunk])
        if out.frame_index.size:
            events = runner.feed(out.device_timestamp_us * 1e-6, out.angles_rad)
            go += [e.t_s for e in events if isinstance(e, Cue) and e.step == "go"]
            src.notify(events)
    src.close()
    assert go == pytest.approx(predicted_go_times_s(p))
    assert src.simulations == 1 + p.reps
    # A cue costs at most the block computed ahead of the stream, never a re-simulation of the session: the
    # pause a cue puts in the stream (frames held back from the recorder, lost if the session is killed) is
    # one block's computation, whatever the session's length.
    sent_through = round(frames[-1].device_timestamp_us * settings.rate_hz / 1e6) + 1
    assert sent_through <= src.frames_computed <= sent_through + (p.reps + 1) * BLOCK_FRAMES
    # The hand answered each cue: it started moving a reaction time after the "go", never before.
    for cue_s, rep in zip(go, src.patient.patient.repetitions):
        assert rep.cue_s == cue_s and 0.2 < rep.onset_s - cue_s < 1.5
    once = simulate_guided_session(p, settings, go, duration_s=longest_duration_s(p)).recording
    n = len(frames)
    gyr = np.stack([f.raw_gyr for f in frames]).astype(int)
    np.testing.assert_array_equal([f.device_timestamp_us for f in frames], once.device_timestamp_us[:n])
    # Same counts, up to an int16 rounding flip where the re-simulated spline differs by ~1e-15.
    for name, sent in (("raw_gyr", gyr), ("raw_acc", np.stack([f.raw_acc for f in frames]).astype(int)),
                       ("raw_mag", np.stack([f.raw_mag for f in frames]).astype(int))):
        ref = getattr(once, name)[:n].astype(int)
        assert np.max(np.abs(sent - ref)) <= 1, name
        assert np.mean(sent != ref) < 1e-3, name


@pytest.mark.parametrize("hand", ["left", "right", "unknown"])
def test_the_cued_glove_is_worn_on_the_hand_the_url_names(hand):
    """``sim://?hand=`` works for the cue-following glove too: its hello says the side (or not, for unknown)."""
    p = load_protocol("fist_clench", reps=1)
    src = open_protocol_source(f"sim://?hand={hand}&speed=max", p)
    try:
        assert isinstance(src, CuedSimulatedGlove) and src.read_hello(timeout_s=10).hand == hand
    finally:
        src.close()
    assert PatientSettings.from_url(f"sim://?hand={hand}").simulation_config(3.0).side == (
        "right" if hand == "unknown" else hand)
    with pytest.raises(SourceError, match="hand must be left, right, unknown"):
        PatientSettings.from_url("sim://?hand=both")
