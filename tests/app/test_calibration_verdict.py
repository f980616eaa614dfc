"""The wizard's reference-pose verdict judges the final flat-and-still step, not the first still period."""

import numpy as np
import pytest

from app.engine.calibration_task import hand_parts, reference_verdict
from app.engine.events import CalibrationDone
from glove.calibration.problems import ProblemCode
from glove.calibration.session import calibrate_session
from glove.hand_model.hand import default_hand
from glove.hand_model.joints import JOINT_INDEX
from glove.motion.profiles import min_jerk
from glove.simulator import simulate
from glove.simulator.calibration_motion import CalibrationTiming
from glove.simulator.scenario import Scenario, calibration_motion, simulation_config


def calibration_recording(bend_ring_at_end: bool):
    m = calibration_motion(100.0)
    angles = m.angles_rad.copy()
    timing = CalibrationTiming()
    final_still = timing.total_s - timing.final_still_s
    if bend_ring_at_end:
        # The fingers curl while the hand comes back down, and stay curled through the final still.
        blend = min_jerk((m.t_s - (final_still - 2.0)) / 1.5)
        for name, deg in (("ring_mcp_flex", 40.0), ("ring_pip_flex", 45.0), ("little_mcp_flex", 40.0)):
            angles[:, JOINT_INDEX[name]] = np.radians(deg) * blend
    cfg = simulation_config(Scenario(motion="calibration", layout="full", seed=3, glove_seed=3), m.reference_end_s,
                            arm=m.arm)
    rec = simulate(m.t_s, angles, cfg, wrist_rad=m.wrist_rad, phase_labels=m.phase_labels, palm_path=m.palm_path)
    return rec, int(round(final_still * 100.0))


@pytest.fixture(scope="module")
def calibration():
    rec, _ = calibration_recording(False)
    return calibrate_session(rec).calibration


def test_a_good_final_pose_passes(calibration):
    rec, start = calibration_recording(False)
    assert reference_verdict(rec, default_hand(), calibration, start) == []


def test_fingers_bent_only_in_the_final_still_are_caught(calibration):
    rec, start = calibration_recording(True)
    problems = reference_verdict(rec, default_hand(), calibration, start)
    assert {p.code for p in problems} == {ProblemCode.REFERENCE_POSE}, problems
    texts = [p.text for p in problems]
    assert any("Straighten your fingers" in t for t in texts), texts
    # In plain words: where on the hand, never the model's segment names.
    assert any("your ring finger and your little finger were bent" in t for t in texts), texts
    assert not any("_" in t for t in texts), texts
    # Judged from the first still period, as before, the same recording looked fine.
    assert reference_verdict(rec, default_hand(), calibration, 0) == []


def test_never_reaching_the_final_step_is_a_problem(calibration):
    rec, _ = calibration_recording(False)
    (problem,) = reference_verdict(rec, default_hand(), calibration, None)
    assert problem.code is ProblemCode.REFERENCE_NOT_HELD and problem.code.step == "reference"
    assert problem.text == "the hand was not held flat and still long enough at the end"


def test_sensor_places_are_said_in_plain_words():
    assert hand_parts(["thumb_proximal"]) == "your thumb"
    assert hand_parts(["index_proximal", "index_middle"]) == "your index finger"
    assert hand_parts(["palm", "middle_distal"]) == "the back of your hand and your middle finger"
    everything = ["thumb_proximal", "index_proximal", "index_middle", "middle_proximal", "middle_middle",
                  "ring_proximal", "ring_middle", "little_proximal", "little_middle"]
    assert hand_parts(everything) == "your thumb and all four fingers"


@pytest.mark.parametrize("layout", ["full", "reduced"])
def test_the_wizard_follows_the_simulated_glove_step_by_step(layout, tmp_path):
    """The wizard's steps begin where the simulated motion's do, and its final flat step is judged on the
    final flat pose (a still hand once counted as a whole figure-eight, and the wizard took the last static
    pose, fingers down, for the final flat one: "tilted 88 degrees")."""
    from app.engine.calibration_task import CalibrationTask
    from app.engine.chunks import FrameChunk, read_chunk
    from app.engine.events import CalibrationStepBegan
    from app.engine.status import EngineStatus
    from glove.calibration.problems import STEPS
    from glove.pipeline import Pipeline
    from glove.sources import open_source

    source = open_source(f"sim://?layout={layout}&motion=calibration&seed=1&speed=max")
    glove = source.read_hello()
    task = CalibrationTask(tmp_path / "db.sqlite3", default_hand())
    task.begin(glove, Pipeline(glove, default_hand(), None), EngineStatus())
    timing = CalibrationTiming()
    began, t0 = {}, None
    try:
        while not task.done:
            frames = read_chunk(source, 50, 0.05)
            if not frames:
                assert not source.finished, "the simulated calibration ended before the wizard did"
                continue
            chunk = FrameChunk.stack(frames)
            t0 = int(chunk.device_timestamp_us[0]) if t0 is None else t0
            for e in task.frames(chunk, None, t0):
                assert isinstance(e, CalibrationStepBegan), e
                began[e.step] = (chunk.device_timestamp_us[-1] - t0) * 1e-6
    finally:
        source.close()
    figure_eight_end = timing.figure_eight_start_s + timing.figure_eight_s
    assert set(began) == set(STEPS[1:])
    assert began["figure_eight"] < timing.figure_eight_start_s  # after the last pose
    assert began["reference"] > figure_eight_end  # not before the eight was drawn
    assert task.reference_start / glove.rate_hz >= figure_eight_end + timing.pose_move_s - 0.1
    (done,) = task.end("done")
    assert isinstance(done, CalibrationDone) and done.ok and done.stored, done


def test_the_wizard_shows_a_bent_finger_in_plain_words(make_window, calibration, screenshot):
    rec, start = calibration_recording(True)
    problems = reference_verdict(rec, default_hand(), calibration, start)
    window = make_window()
    window.show_view(1)
    view = window.calibration_view
    view._show_outcome(CalibrationDone(ok=False, stored=True, verdicts={
        "still": [], "poses": [], "figure_eight": [], "reference": [p.text for p in problems]}))
    text = view.rows[-1].verdict.text()
    assert "Repeat" in text or "repeat" in text.lower(), text
    assert "your ring finger" in text and "_" not in text, text
    screenshot(window, "2-calibration-repeat")


def test_a_stuck_magnetometer_is_a_figure_eight_verdict_by_its_code(tmp_path):
    """A problem is given to its step by its code: a magnetometer that cannot be fitted asks for the
    figure-eight again (matched by words it once landed on the first still step), and nothing is stored."""
    from dataclasses import replace

    from app.engine.calibration_task import CalibrationTask
    from app.engine.chunks import FrameChunk
    from app.engine.status import EngineStatus
    from glove.pipeline import Pipeline

    rec, _ = calibration_recording(False)
    raw_mag = rec.raw_mag.copy()
    raw_mag[:, 0] = raw_mag[0, 0]
    rec = replace(rec, raw_mag=raw_mag, truth=None)
    task = CalibrationTask(tmp_path / "db.sqlite3", default_hand())
    task.begin(rec.glove, Pipeline(rec.glove, default_hand(), None), EngineStatus())
    for a in range(0, rec.n_frames, 50):
        s = slice(a, a + 50)
        task.frames(FrameChunk(rec.device_timestamp_us[s], rec.seq[s], rec.raw_gyr[s], rec.raw_acc[s],
                               rec.raw_mag[s], rec.imu_status[s]), None, int(rec.device_timestamp_us[0]))
    (done,) = task.end("ended")
    assert isinstance(done, CalibrationDone) and not done.ok and not done.stored
    assert done.verdicts["still"] == [] and done.verdicts["poses"] == [], done.verdicts
    (words,) = done.verdicts["figure_eight"]
    assert words.startswith("The sensor on ") and "_" not in words, words
    assert words.endswith(".") and ".;" not in words and ")." not in words[:-2], words


def test_every_segment_has_a_plain_display_name_and_problems_read_as_sentences():
    from app.engine.calibration_task import sentences
    from glove.hand_model.joints import SEGMENT_NAMES, segment_display_name

    names = [segment_display_name(s) for s in SEGMENT_NAMES]
    assert len(set(names)) == len(SEGMENT_NAMES) and not any("_" in n for n in names)
    assert segment_display_name("thumb_proximal") == "thumb, first bone"
    assert segment_display_name("index_middle") == "index finger, middle bone"
    assert segment_display_name("palm") == "back of the hand"
    # A finger's sensor is named with its bone.
    from app.engine.calibration_task import plain_calibration_problem
    from glove.calibration.problems import CalibrationProblem, ProblemCode

    problem = CalibrationProblem(next(iter(ProblemCode)),
                                 "index finger, middle bone magnetometer: cover more directions", "index_middle")
    assert plain_calibration_problem(problem) == "The sensor on your index finger (middle bone): cover more directions."
    joined = sentences(["Lay your hand flat on the table: the back of your hand was tilted 12 degrees.",
                        "keep your hand still: your thumb moved"])
    assert joined == ("Lay your hand flat on the table: the back of your hand was tilted 12 degrees. "
                      "Keep your hand still: your thumb moved.")

