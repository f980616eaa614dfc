"""The joint solvers give today's numbers: angles and SDs held to those of the implementation before the
speed-up (``tests/glove/data/solver_reference.npz``, written by running this file as a script at commit
4893ce0, before any solver change).

The reduced layout's SDs changed deliberately once since (branch uncert2: per-group calibrated factors,
``glove.solver.mixture.GROUP_SD_SCALES``): ``reduced_sd`` and ``reduced_live_sd`` were then rewritten with
today's solver, the angles and every other array kept as written at 4893ce0, and the SDs as they were kept as
``reduced_sd_before_group_factors``, which the solver still gives without the factors. They were rewritten
once more by branch uncert3 (a power of each component's factor per group, ``DETERMINED_SCALE_POWER``, and
the group factors refitted), the angles checked unchanged to 1e-12. ``full_sd`` was rewritten by branch cover
(the full layout's error model refitted on all five subjects, with a coverage factor:
``glove.solver.uncertainty.FULL_LAYOUT_IMU_ERROR``; SDs moved by up to 0.39 deg), ``full_angles`` checked
unchanged (8.9e-16 rad) and every other array kept.

The inputs are rebuilt here from fixed seeds: postures drawn from the grasp prior, from the rehabilitation
prior, uniformly over the joint range (some outside it, so the limit penalty acts) and a flexion sweep past
180 deg (the unwrapping), each seen through a glove with slowly varying 3 deg orientation errors; the reduced
layout under the shipped mixture (batch, live frame by frame, and the warm-started IK) and the full layout.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from glove.design.layout_optimisation import noisy_relative_rotations
from glove.hand_model.hand import hand_from_size, joint_limits_rad
from glove.hand_model.joints import SEGMENT_INDEX
from glove.hand_model.kinematics import forward
from glove.hardware.layouts import layout_segments
from glove.solver import SynergySolver, solver_for_layout
from glove.synergy.model import load_rehab_model, load_synergy_model

REFERENCE = Path(__file__).parent / "data" / "solver_reference.npz"
TOL_RAD = 1e-9
N_PER_SET = 60


def _inputs(layout: str) -> np.ndarray:
    """Palm <- segment rotations (N, S, 3, 3) of the test postures through a noisy glove (fixed seeds)."""
    hand = hand_from_size(180.0)
    rng = np.random.default_rng(18)
    sets = []
    for model in (load_synergy_model(), load_rehab_model()):
        z = rng.normal(size=(N_PER_SET, 20))
        sets.append(model.mean_rad + (z * np.sqrt(model.variances_rad2)) @ model.components.T)
    lim = joint_limits_rad()
    sets.append(rng.uniform(lim[:, 0] - 0.15, lim[:, 1] + 0.15, (N_PER_SET, 20)))
    sweep = np.tile(load_synergy_model().mean_rad, (N_PER_SET, 1))
    sweep[:, [13, 14]] = np.linspace(0.0, 1.75, N_PER_SET)[:, None]  # ring MCP + PIP up to 200 deg
    sets.append(sweep)
    theta = np.concatenate(sets)
    segs = layout_segments(layout)
    truth = forward(hand, theta).segment_rotation[:, [SEGMENT_INDEX[s] for s in segs]]
    return noisy_relative_rotations(truth, 3.0, 100.0, rng)


def _outputs(**backend) -> dict:
    """Every output the file holds; ``backend=`` goes to the reduced layout's solvers (none before it existed)."""
    hand = hand_from_size(180.0)
    out = {}
    r = _inputs("reduced")
    segs = layout_segments("reduced")
    out["reduced_angles"], out["reduced_sd"] = solver_for_layout(hand, segs, **backend).solve_with_sd(r)
    plain = solver_for_layout(hand, segs, group_sd_scales={}, determined_scale_power=1.0, **backend)
    out["reduced_sd_before_group_factors"] = plain.solve_with_sd(r)[1]
    live = solver_for_layout(hand, segs, **backend)
    out["reduced_live_angles"], out["reduced_live_sd"] = (np.array(x) for x in zip(*(live.step_with_sd(f) for f in r)))
    warm = SynergySolver(hand, segs, model=load_rehab_model(), warm_start=True, dip="curve")
    out["warm_angles"], out["warm_sd"] = warm.solve_with_sd(r)
    full = solver_for_layout(hand, layout_segments("full"))
    out["full_angles"], out["full_sd"] = full.solve_with_sd(_inputs("full"))
    return out


@pytest.fixture(scope="module", params=["numba", "numpy"])
def outputs(request):
    return _outputs(backend=request.param)


@pytest.mark.parametrize("key", ["reduced_angles", "reduced_sd", "reduced_live_angles", "reduced_live_sd",
                                 "reduced_sd_before_group_factors", "warm_angles", "warm_sd", "full_angles",
                                 "full_sd"])
def test_solver_outputs_equal_those_before_the_speed_up(outputs, key):
    expected = np.load(REFERENCE)[key]
    assert outputs[key].shape == expected.shape
    assert np.max(np.abs(outputs[key] - expected)) < TOL_RAD


def test_live_equals_batch_with_the_compiled_solver(outputs):
    assert np.max(np.abs(outputs["reduced_live_angles"] - outputs["reduced_angles"])) < 1e-12
    assert np.max(np.abs(outputs["reduced_live_sd"] - outputs["reduced_sd"])) < 1e-12


if __name__ == "__main__":
    np.savez_compressed(REFERENCE, **_outputs())
    print(f"wrote {REFERENCE}")


def test_full_layout_numpy_observation_gives_the_same_numbers():
    hand = hand_from_size(180.0)
    r = _inputs("full")
    compiled = solver_for_layout(hand, layout_segments("full"))
    plain = solver_for_layout(hand, layout_segments("full"))
    plain._nb_observe = plain._nb_sd = None  # what runs without numba
    assert compiled._nb_observe is not None and compiled._nb_sd is not None
    for a, b in zip(compiled.solve_with_sd(r), plain.solve_with_sd(r)):
        assert np.max(np.abs(a - b)) < 1e-12


def test_full_layout_compiled_sd_follows_a_replaced_error_model():
    from glove.solver.uncertainty import ImuErrorModel

    hand = hand_from_size(180.0)
    r = _inputs("full")[:20]
    solver = solver_for_layout(hand, layout_segments("full"))
    before = solver.solve_with_sd(r)[1]
    solver.imu_error = ImuErrorModel({c: (2.0, 2.0, 2.0) for c in ("palm", "thumb", "proximal", "middle")})
    plain = solver_for_layout(hand, layout_segments("full"), imu_error=solver.imu_error)
    plain._nb_observe = plain._nb_sd = None
    after = solver.solve_with_sd(r)[1]
    assert np.max(np.abs(after - before)) > 1e-3
    assert np.max(np.abs(after - plain.solve_with_sd(r)[1])) < 1e-12
