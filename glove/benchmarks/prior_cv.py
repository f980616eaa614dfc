"""Cross-validation of the reduced layout's prior: one Gaussian of the union or a mixture, and their weights.

``glove-rehab bench prior-cv --motion-data DIR [--union 0,0.2,0.4,0.8] [--mixture 0.003,0.01,0.05]``
prints, per fold (each CyberGlove training subject s1-s3 left out in turn, the grasp Gaussian refitted on the
other two) and per candidate prior, the median RMSE of the 16 non-DIP joints on the left-out subject's
reach-and-grasp trials, and the median and worst-finger median of the peak flexion-sum error on validation
patients (seeds in the training range but not fitted on, impairment 0-0.85). Orientations come from the truth
with 2 deg RMS of slowly varying error per IMU (``glove.design.layout_optimisation.noisy_relative_rotations``); the
whole pipeline is ``bench reconstruction`` / ``bench rehab-postures``'s. Results: ``resources/layout_optimisation.md``.
"""

from __future__ import annotations

import argparse

import numpy as np

from glove.cli.options import bounded_int
from glove.design.layout_optimisation import noisy_relative_rotations
from glove.hand_model.hand import hand_from_size
from glove.hand_model.joints import FINGERS, SEGMENT_INDEX, indices
from glove.hand_model.kinematics import forward
from glove.hardware.layouts import layout_segments
from glove.motion import MotionSpec, scripted_motion
from glove.synergy.data import load_motion_data
from glove.synergy.fit import fit_synergy_arrays
from glove.synergy.rehab import REHAB_GESTURES, TRAIN_SEED_BASE, rehab_postures

VALIDATION_SEED_BASE = TRAIN_SEED_BASE // 10 + 500
"""Validation patients: scenario seeds 10 * (this + k) + gesture, above every fitted patient's seed."""
_NON_DIP = [j for j in range(20) if j not in indices(f"{f}_dip_flex" for f in FINGERS)]


def _validation_motions(n: int):
    out = []
    for k, imp in enumerate(np.linspace(0.0, 0.85, n)):
        for g, gesture in enumerate(REHAB_GESTURES):
            m = scripted_motion(MotionSpec(gesture, reps=2, seed=(VALIDATION_SEED_BASE + k) * 10 + g, impairment=imp))
            out.append((gesture, m.angles_rad, m.rep_index))
    return out


def _solve(solver, trajectory, rng, noise_deg):
    segs = solver.sensor_segments
    rot = forward(hand_from_size(180.0), trajectory).segment_rotation[:, [SEGMENT_INDEX[s] for s in segs]]
    solver.reset()
    return solver.solve(noisy_relative_rotations(rot, noise_deg, 100.0, rng))


def evaluate(solver, grasp_trials, motions, noise_deg: float = 2.0) -> tuple[float, float, float]:
    """(grasp non-DIP median RMSE, rehab median, rehab worst-finger median), degrees."""
    from glove.benchmarks.rehab_postures import peak_errors, summarise

    rng = np.random.default_rng(0)  # one noise stream for the grasp trials, one for the patients
    sq, n = np.zeros(20), 0
    for t in grasp_trials:
        e = _solve(solver, t, rng, noise_deg) - t
        sq += np.sum(e * e, axis=0)
        n += t.shape[0]
    grasp = float(np.median(np.degrees(np.sqrt(sq / n))[_NON_DIP]))
    errors: dict[str, list[float]] = {}
    rng = np.random.default_rng(0)
    for gesture, t, rep in motions:
        for d, v in peak_errors(gesture, t, _solve(solver, t, rng, noise_deg), rep).items():
            errors.setdefault(d, []).extend(v)
    s = summarise(errors)
    return grasp, s["median_deg"], s["worst_finger_deg"]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--motion-data", required=True, help="folder of the CyberGlove CSV files (or its parent)")
    p.add_argument("--union", default="0,0.2,0.4,0.8", help="rehab weights of a single Gaussian of the union")
    p.add_argument("--mixture", default="0.003,0.01,0.05,0.15", help="rehab component weights of the mixture")
    p.add_argument("--patients", type=bounded_int(2, 1000), default=30, help="training patients of the rehab postures")
    p.add_argument("--validation-patients", type=bounded_int(1, 1000), default=8, help="validation patients")
    p.add_argument("--every", type=bounded_int(1, 100), default=3,
                   help="score every n-th grasp trial of the left-out subject")


def run(args: argparse.Namespace) -> int:
    from glove.solver.mixture import MixtureSolver
    from glove.solver.synergy_solver import SynergySolver

    segs = layout_segments("reduced")
    hand = hand_from_size(180.0)
    rehab = rehab_postures(args.patients)
    rehab_model = fit_synergy_arrays(rehab)
    motions = _validation_motions(args.validation_patients)
    print("| left out | prior | grasp non-DIP median (deg) | rehab median (deg) | rehab worst finger (deg) |")
    print("|---|---|---:|---:|---:|")
    for held in (1, 2, 3):
        train = [s for s in (1, 2, 3) if s != held]
        d = load_motion_data(args.motion_data, train)
        x = np.concatenate([d.postures, *d.trajectories])
        trials = load_motion_data(args.motion_data, (held,), postures=False).trajectories[:: args.every]
        grasp_model = fit_synergy_arrays(x)
        cases = {}
        for w in (float(v) for v in args.union.split(",") if v):
            m = fit_synergy_arrays(x, extra_rad=rehab, extra_weight=w) if w > 0 else grasp_model
            cases[f"union, weight {w:g}"] = SynergySolver(hand, segs, model=m)
        for w in (float(v) for v in args.mixture.split(",") if v):
            cases[f"mixture, weight {w:g}"] = MixtureSolver(hand, segs, [grasp_model, rehab_model], [1 - w, w])
        for name, solver in cases.items():
            g, med, worst = evaluate(solver, trials, motions)
            print(f"| s{held} | {name} | {g:.2f} | {med:.1f} | {worst:.1f} |", flush=True)
    return 0
