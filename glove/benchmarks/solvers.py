"""Per-joint RMSE of the joint solvers on held-out CyberGlove subjects, orientations simulated from the truth.

``glove-rehab bench solvers --motion-data DIR [--noise-deg 0,2,3] [--json]`` prints, for each noise level,
the full layout with each DIP rule, the reduced layouts (shipped and the paper's one-per-digit) with the
synergy IK, the static Gaussian baseline (closed-form conditional, clipped to the published limits as a
first measurement did), and the prior-only baseline (the mean posture). Orientations only: alignment and
the orientation filter are out of this loop (``glove-rehab bench reconstruction`` runs the whole pipeline).
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from glove.design.layout_optimisation import DEFAULT_HAND_LENGTHS_MM, noisy_relative_rotations, observation_matrix
from glove.hand_model.hand import hand_from_size, joint_limits_rad
from glove.hand_model.joints import JOINT_NAMES, SEGMENT_INDEX
from glove.hand_model.kinematics import forward
from glove.hardware.layouts import layout_segments
from glove.solver import solver_for_layout
from glove.synergy.model import SynergyModel, load_synergy_model

PAPER_LAYOUT = ("palm", "thumb_distal", "index_middle", "middle_middle", "ring_middle", "little_middle")


def _gaussian_baseline(model: SynergyModel, segments, noise_deg: float, clip: bool):
    """A solver-like callable: the static Gaussian conditional of the linear observations (no IK)."""
    from glove.solver.synergy_solver import SynergySolver

    ik = SynergySolver(hand_from_size(180.0), segments, model=model, noise_deg=noise_deg)
    lim = joint_limits_rad()

    def solve(rot):
        abd, flex = ik._observe(rot[:, ik._sensors])
        y = np.empty((abd.shape[0], 2 * abd.shape[1]))
        y[:, 0::2], y[:, 1::2] = abd, flex
        h = observation_matrix(segments)
        c = model.covariance(20)
        r = (np.radians(max(noise_deg, 0.05)) ** 2 * 2 / 3) * np.eye(h.shape[0])
        g = np.linalg.solve(h @ c @ h.T + r, h @ c).T
        th = model.mean_rad + (y - h @ model.mean_rad) @ g.T
        return np.clip(th, lim[:, 0], lim[:, 1]) if clip else th

    return ik, solve


def run_cases(model: SynergyModel, trajectories, noise_deg: float, hand_lengths_mm=DEFAULT_HAND_LENGTHS_MM,
              seed: int = 0):
    """``{case name: per-joint RMSE (20,) degrees}`` for one noise level."""
    reduced = layout_segments("reduced")
    full = layout_segments("full")
    cases = {
        "full, DIP curve": (full, {"dip": "curve"}),
        "full, DIP synergy conditional": (full, {"dip": "synergy"}),
        "full, DIP = 2/3 PIP (paper)": (full, {"dip": "coupling"}),
        "reduced (optimised), synergy IK": (reduced, {}),
        "reduced (optimised), IK with DIP curve": (reduced, {"dip": "curve"}),
        "paper layout, synergy IK": (PAPER_LAYOUT, {}),
        "paper layout, Gaussian baseline clipped": (PAPER_LAYOUT, "gauss-clip"),
        "reduced (optimised), Gaussian baseline clipped": (reduced, "gauss-clip"),
        "prior only (mean posture)": (reduced, "mean"),
    }
    sq = {k: np.zeros(20) for k in cases}
    count = 0
    for length in hand_lengths_mm:
        hand = hand_from_size(length)
        pose_cache = [forward(hand, t).segment_rotation for t in trajectories]
        for name, (segs, kw) in cases.items():
            rng = np.random.default_rng([seed, int(length)])
            cols = [SEGMENT_INDEX[s] for s in segs]
            if kw == "gauss-clip":
                ik, solve = _gaussian_baseline(model, segs, noise_deg, True)
            elif kw != "mean":
                solver = solver_for_layout(hand_from_size(180.0), segs, model=model, noise_deg=noise_deg, **kw)
            for t, rot in zip(trajectories, pose_cache):
                r = noisy_relative_rotations(rot[:, cols], noise_deg, 100.0, rng)
                if kw == "mean":
                    est = np.broadcast_to(model.mean_rad, t.shape)
                elif kw == "gauss-clip":
                    ik.reset()
                    est = solve(r)
                else:
                    solver.reset()
                    est = solver.solve(r)
                sq[name] += np.sum((est - t) ** 2, axis=0)
        count += sum(t.shape[0] for t in trajectories)
    return {k: np.degrees(np.sqrt(v / count)) for k, v in sq.items()}


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--motion-data", required=True, help="folder of the CyberGlove CSV files (or its parent)")
    p.add_argument("--test", default="4,5", help="held-out subjects (default: 4,5)")
    p.add_argument("--noise-deg", default="0,2,3", help="orientation noise levels, degrees (default: 0,2,3)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def run(args: argparse.Namespace) -> int:
    from glove.synergy.data import load_motion_data

    model = load_synergy_model()
    subjects = tuple(int(s) for s in args.test.split(","))
    held = [f"s{s}" for s in subjects]
    if set(held) & set(model.provenance.get("training_subjects", [])):
        print("held-out subjects overlap the model's training subjects", file=sys.stderr)
        return 2
    trajs = load_motion_data(args.motion_data, subjects, postures=False).trajectories
    results = {}
    for noise in (float(x) for x in args.noise_deg.split(",")):
        results[noise] = run_cases(model, trajs, noise)
    if args.json:
        print(json.dumps({str(n): {k: v.round(3).tolist() for k, v in r.items()} for n, r in results.items()},
                         indent=1))
        return 0
    for noise, res in results.items():
        names = list(res)
        print(f"\n## {noise:g} deg orientation noise, {len(trajs)} trials of {', '.join(held)}, hands "
              f"{', '.join(f'{h:g}' for h in DEFAULT_HAND_LENGTHS_MM)} mm: per-joint RMSE, degrees\n")
        print("| joint | " + " | ".join(names) + " |")
        print("|---|" + "---:|" * len(names))
        for j, jn in enumerate(JOINT_NAMES):
            print(f"| {jn} | " + " | ".join(f"{res[n][j]:.1f}" for n in names) + " |")
        print("| **median** | " + " | ".join(f"**{np.median(res[n]):.2f}**" for n in names) + " |")
        print("| **max** | " + " | ".join(f"**{res[n].max():.2f}**" for n in names) + " |")
    return 0
