"""The calibration session's steps followed live (glove.calibration.wizard_steps) and its problem codes."""

import numpy as np
import pytest

from glove.calibration import session as calibration_session
from glove.calibration import still
from glove.calibration.problems import STEPS, CalibrationError, ProblemCode
from glove.calibration.session import calibrate_session
from glove.calibration.wizard_steps import WizardSteps
from glove.hand_model.joints import segment_display_name
from glove.simulator.calibration_motion import CalibrationTiming
from glove.simulator.scenario import Scenario, run_scenario


@pytest.fixture(scope="module")
def session():
    return run_scenario(Scenario(motion="calibration", layout="reduced", seed=5))


def follow(rec, chunk: int = 4):
    """Feed ``rec`` in chunks of ``chunk`` frames (as the worker does); the time (s) each step began."""
    gyr, acc, mag = rec.si()
    steps = WizardSteps(rec.glove.rate_hz, rec.glove.sensor_segments.index("palm"))
    began = {}
    for a in range(0, len(gyr), chunk):
        for i in steps.feed(gyr[a:a + chunk], acc[a:a + chunk], mag[a:a + chunk]):
            began[STEPS[i]] = (a + chunk) / rec.glove.rate_hz
        if steps.done:
            break
    return steps, began


def test_the_steps_begin_where_the_simulated_session_does(session):
    steps, began = follow(session)
    timing = CalibrationTiming()
    figure_eight_end = timing.figure_eight_start_s + timing.figure_eight_s
    assert steps.done and steps.progress == [1.0] * 4 and steps.poses_found == 6
    assert set(began) == set(STEPS[1:])
    assert timing.still_s - 1.5 < began["poses"] < timing.poses_start_s + 0.5  # after 4 s of the 5 s still
    assert began["figure_eight"] < timing.figure_eight_start_s  # after the last pose
    assert began["reference"] > figure_eight_end  # not before the eight was drawn
    assert steps.reference_start / session.glove.rate_hz >= figure_eight_end + timing.pose_move_s - 0.1


def test_chunk_size_does_not_change_the_steps(session):
    one, began_one = follow(session, 1)
    many, began_many = follow(session, 50)
    assert one.poses_found == many.poses_found == 6
    # A chunk ends only when it has been followed to its end (or to the done frame): the same frames count.
    assert one.reference_start == many.reference_start
    assert abs(began_one["reference"] - began_many["reference"]) <= 0.5


def test_a_hand_held_still_covers_no_figure_eight(session):
    rec = session
    gyr, acc, mag = rec.si()
    n = int(30 * rec.glove.rate_hz)
    first = slice(0, int(CalibrationTiming().still_s * rec.glove.rate_hz))
    # Thirty seconds of the first still period's samples over and over: still, one pose, nothing more.
    idx = np.resize(np.arange(first.start, first.stop), n)
    steps = WizardSteps(rec.glove.rate_hz, rec.glove.sensor_segments.index("palm"))
    steps.feed(gyr[idx], acc[idx], mag[idx])
    assert steps.step == 1 and steps.poses_found == 1 and steps.progress[2] == 0.0 and not steps.done


def test_one_copy_of_the_still_thresholds():
    for name in ("STILL_WINDOW_S", "STILL_GYR_RAD_S", "STILL_ACC_M_S2", "STILL_RATE_RAD_S", "MIN_STILL_S", "EDGE_S"):
        assert getattr(calibration_session, name) is getattr(still, name)


def test_every_problem_code_names_a_step():
    assert {code.step for code in ProblemCode} <= set(STEPS)


def test_a_session_that_never_stops_moving_has_the_no_still_code():
    rec = run_scenario(Scenario(motion="fist_clench", layout="reduced", seed=1, reps=2, reference_s=0.5))
    with pytest.raises(CalibrationError) as caught:
        calibrate_session(rec)
    assert caught.value.problem.code is ProblemCode.NO_STILL_PERIOD and caught.value.problem.code.step == "still"


def test_a_session_without_the_poses_has_the_too_few_poses_code(session):
    # Only the first minute's still period and the first pose: the accelerometer cannot be fitted.
    cut = int(CalibrationTiming().poses_start_s * session.glove.rate_hz) + 300
    with pytest.raises(CalibrationError) as caught:
        calibrate_session(_take(session, slice(0, cut)))
    assert caught.value.problem.code is ProblemCode.TOO_FEW_POSES and caught.value.problem.code.step == "poses"


def test_a_sensor_that_cannot_be_fitted_carries_its_sensor_code_and_segment(session):
    # A magnetometer that reads the same all along (stuck): its step to repeat is the figure-eight, not the
    # first still period (where a substring match on the words once put it).
    from dataclasses import replace

    raw_mag = session.raw_mag.copy()
    raw_mag[:, 0] = raw_mag[0, 0]
    with pytest.raises(CalibrationError) as caught:
        calibrate_session(replace(session, raw_mag=raw_mag, truth=None))
    problem = caught.value.problem
    assert problem.code is ProblemCode.MAGNETOMETER and problem.code.step == "figure_eight"
    assert problem.segment == session.glove.sensor_segments[0]
    assert problem.text.startswith(f"{segment_display_name(problem.segment)} magnetometer: ")  # plain words


def test_the_problems_of_a_good_session_are_none_and_words_follow_issues(session):
    report = calibrate_session(session)
    assert report.issues == () and report.problems == () and report.ok


def _take(rec, idx):
    from dataclasses import replace

    fields = ("device_timestamp_us", "seq", "raw_gyr", "raw_acc", "raw_mag", "imu_status")
    return replace(rec, truth=None, **{f: getattr(rec, f)[idx] for f in fields})
