"""Layout optimisation: candidates, closed-form screening against the solver, simulated noise, the shipped table."""

import json
from math import comb

import numpy as np
import pytest

import resources
from glove.datasets.shared_data import shared_data_dir
from glove.design.layout_optimisation import (
    candidate_layouts,
    evaluate_layout,
    linear_rmse_deg,
    noisy_relative_rotations,
    score,
    screen_layouts,
)  # fmt: skip
from glove.hand_model.hand import default_hand
from glove.hand_model.joints import SEGMENT_INDEX
from glove.hand_model.kinematics import forward
from glove.hardware.layouts import layout_segments
from glove.solver.geometry import rotation_log
from glove.synergy import load_synergy_model

PAPER = ("palm", "thumb_distal", "index_middle", "middle_middle", "ring_middle", "little_middle")


@pytest.fixture(scope="module")
def model():
    return load_synergy_model()


def test_candidates_put_one_imu_on_the_palm_and_enumerate_the_rest():
    cands = candidate_layouts(6)
    assert len(cands) == comb(15, 5)
    assert all(c[0] == "palm" and len(set(c)) == 6 for c in cands)
    assert len(candidate_layouts(3, required=("thumb_distal",))) == 14
    with pytest.raises(ValueError):
        candidate_layouts(1)


def test_score_criteria():
    r = np.arange(20.0)
    assert score(r, "max") == 19 and score(r, "median") == 9.5 and score(r, "mean") == 9.5
    with pytest.raises(ValueError):
        score(r, "worst")


def test_closed_form_screening_predicts_the_solver(model):
    """On postures from the prior itself (inside the joint range), the screening's per-joint RMSE is the
    solver's: the solver's start is that estimator, and without noise it has nothing to correct."""
    rng = np.random.default_rng(0)
    x = model.mean_rad + 0.5 * rng.normal(size=(4000, 20)) * np.sqrt(model.variances_rad2) @ model.components.T
    x = np.clip(x, model.limits_rad[:, 0] + 0.1, model.limits_rad[:, 1] - 0.1)
    segs = layout_segments("reduced")
    d = x - model.mean_rad
    predicted = linear_rmse_deg(segs, model, d.T @ d / len(d), noise_deg=0.0)
    measured = evaluate_layout(segs, [x], model, noise_deg=0.0, hand_lengths_mm=(180.0,),
                               solver_kwargs={"dip": "synergy"})
    np.testing.assert_allclose(measured, predicted, atol=0.05)


def test_simulated_orientation_noise_has_the_asked_size():
    hand = default_hand()
    th = np.zeros((2000, 20))
    segs = layout_segments("full")
    r = forward(hand, th).segment_rotation[:, [SEGMENT_INDEX[s] for s in segs]]
    assert np.array_equal(noisy_relative_rotations(r, 0.0, 100.0, np.random.default_rng(0)), r)
    noisy = noisy_relative_rotations(r, 3.0, 100.0, np.random.default_rng(0))
    err = np.degrees(np.linalg.norm(rotation_log(noisy @ np.swapaxes(r, -1, -2)), axis=-1))
    assert np.all(err[:, 0] < 1e-9)  # the palm relative to itself
    # Relative to the palm the errors of two IMUs compose: about sqrt(2) x 3 deg RMS.
    rms = np.sqrt(np.mean(err[:, 1:] ** 2))
    assert 3.0 < rms < 5.5
    # Slowly varying, as an orientation filter's errors are: neighbouring frames nearly agree.
    step = np.degrees(np.linalg.norm(rotation_log(noisy[1:] @ np.swapaxes(noisy[:-1], -1, -2)), axis=-1))
    assert np.median(step) < 0.2


def test_shipped_reduced_layout_heads_the_shipped_table():
    table = resources.load_json("layout_optimisation.json")
    best = table["runs"]["6"]["measured"][0]
    assert tuple(best["segments"]) == layout_segments("reduced")
    assert "command" in table["runs"]["6"] and table["runs"]["6"]["setup"]["test_subjects"] == [4, 5]


@pytest.mark.shared_data
def test_screening_on_held_out_subjects_finds_a_layout_within_the_targets(model):
    from glove.synergy.data import load_motion_data

    truth = np.concatenate(load_motion_data(shared_data_dir(), (4, 5), postures=False).trajectories)
    ranked = screen_layouts(6, model, truth, noise_deg=2.0)
    best = ranked[0]
    assert best.segments == layout_segments("reduced")
    assert best.max_deg <= 16.0 and best.median_deg <= 8.0  # measured 14.4 / 7.1
    paper = next(r for r in ranked if r.segments == PAPER)
    assert paper.max_deg > best.max_deg + 2.0


@pytest.mark.shared_data
def test_optimize_layout_command_prints_ranked_layouts(capsys):
    from app.cli import main

    code = main([
        "optimize-layout", "--sensors", "3", "--motion-data", str(shared_data_dir()), "--train", "1", "--test", "5",
        "--top", "2", "--hand-lengths-mm", "180", "--json",
    ])  # fmt: skip
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert out["setup"]["candidates"] == comb(15, 2)
    ranked = out["measured"]
    assert len(ranked) == 2 and ranked[0]["score"] <= ranked[1]["score"]
    joints = __import__("glove.hand_model.joints", fromlist=["JOINT_NAMES"]).JOINT_NAMES
    assert set(ranked[0]["rmse_deg"]) == set(joints)
