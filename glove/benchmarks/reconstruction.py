"""Joint angles against ground truth, both layouts, from raw IMU counts (``glove-rehab bench reconstruction``).

For every reach-and-grasp repetition of the CyberGlove subjects the synergy model was not fitted on, the
simulator plays the real finger motion on a glove of each layout (several gloves, hand sizes and sessions,
each with its own IMU errors and mounting), the glove is calibrated from its own simulated calibration
session, and the whole pipeline runs from the raw int16 counts: calibration, orientation, alignment, joint
solver. Printed: per-joint RMSE in degrees for the full and reduced layouts and for a prior-only baseline (the
model's mean posture, what the IK would give with no data), the paper's Table 4 view (mean and SD of
reduced minus full, radians), and the medians and worst joints against the targets of issue 4, over the
joints with ground truth: the data's DIP columns are the CyberGlove software's function of PIP, so the DIPs'
RMSE is printed apart.

RMSE is over the frames after the reference pose and its transition, pooled over all repetitions.

Both hands: each repetition is also played on a left hand wearing a left glove (the mirror-image glove of the
same glove seed, with its own simulated calibration session), simulated from the left hand's own poses, and
the pipeline processes it as a left hand. The left hand's RMSE is printed beside the right's with the largest
per-joint difference (issue 13: within 0.5 deg). ``--hands`` picks the hands.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from glove.cli.options import bounded_int
from glove.hand_model.joints import JOINT_NAMES

TARGETS_DEG = {"full": (3.0, 6.0), "reduced": (8.0, 16.0)}  # (median, worst joint), issue 4
HANDS = ("right", "left")
_DIP = [j for j, n in enumerate(JOINT_NAMES) if n.endswith("_dip_flex")]
_MEASURED = [j for j in range(len(JOINT_NAMES)) if j not in _DIP]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--motion-data", required=True, help="folder of CyberGlove reach_grasp_s<S>_*.csv trials")
    p.add_argument("--subjects", default=None,
                   help="comma-separated subjects (default: those the synergy model holds out)")
    p.add_argument("--gloves", type=bounded_int(1, 20), default=2, help="simulated gloves per layout (default: 2)")
    p.add_argument("--hand-lengths-mm", default="165,185", help="hand sizes cycled over the trials")
    p.add_argument("--max-repetitions", type=bounded_int(1, 10_000), default=None,
                   help="use at most this many repetitions")
    p.add_argument("--hands", default=",".join(HANDS), help="hands wearing the glove (default: right,left)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


@dataclass
class _Pooled:
    """Per-joint sums of squared errors and counts, and the signed errors for Table 4."""

    sq: np.ndarray
    n: int
    diffs: list

    @staticmethod
    def new() -> "_Pooled":
        return _Pooled(np.zeros(len(JOINT_NAMES)), 0, [])

    def add(self, est: np.ndarray, truth: np.ndarray) -> None:
        d = est - truth
        self.sq += np.sum(d * d, axis=0)
        self.n += d.shape[0]

    def rmse_deg(self) -> np.ndarray:
        return np.degrees(np.sqrt(self.sq / max(self.n, 1)))


def _trials(folder: Path, subjects: list[str]) -> list[Path]:
    files = []
    for s in subjects:
        files += sorted(folder.glob(f"reach_grasp_{s}_*.csv"))
    return files


def _calibrate(layout: str, glove_seed: int, side: str = "right"):
    from glove.calibration.session import calibrate_session
    from glove.simulator.scenario import Scenario, run_scenario

    rec = run_scenario(Scenario(motion="calibration", layout=layout, seed=10_000 + glove_seed, glove_seed=glove_seed,
                                hand=side))
    return calibrate_session(rec).calibration


def run(args: argparse.Namespace) -> int:
    from glove.datasets.cyberglove import read_repetitions
    from glove.hand_model.hand import hand_from_size
    from glove.pipeline import reconstruct
    from glove.simulator.scenario import Scenario, run_scenario
    from glove.solver import solver_for_layout
    from glove.synergy.model import load_synergy_model

    model = load_synergy_model()
    folder = Path(args.motion_data)
    subjects = args.subjects.split(",") if args.subjects else list(model.provenance["held_out_subjects"])
    files = _trials(folder, subjects)
    if not files:
        print(f"no reach_grasp trials of subjects {subjects} in {folder}")
        return 2
    lengths = [float(x) for x in args.hand_lengths_mm.split(",")]
    hands = tuple(x for x in args.hands.split(",") if x)
    if not hands or any(h not in HANDS for h in hands):
        print(f"--hands must name right and/or left, got {args.hands!r}")
        return 2
    layouts = ("full", "reduced")
    t0 = time.perf_counter()
    cals = {(lay, g, h): _calibrate(lay, g, h) for lay in layouts for g in range(args.gloves) for h in hands}
    by_hand = {(lay, h): _Pooled.new() for lay in layouts for h in hands}
    pooled = {lay: by_hand[lay, hands[0]] for lay in layouts}  # the first hand's: the tables as before
    mirrored = {lay: _Pooled.new() for lay in layouts}  # left-hand angles against the right hand's, same motion
    prior = _Pooled.new()
    paired: list[np.ndarray] = []  # reduced - full, per frame
    runs = 0
    jobs = [(f, r) for f in files for r in range(len(read_repetitions(f)))]
    if args.max_repetitions:
        jobs = jobs[: args.max_repetitions]
    for i, (path, rep) in enumerate(jobs):
        length = lengths[i % len(lengths)]
        glove = i % args.gloves
        estimates, by_side = {}, {}
        for side in hands:
            hand = hand_from_size(length, side=side)
            for lay in layouts:
                s = Scenario(motion=str(path), layout=lay, seed=i, glove_seed=glove, hand_length_mm=length,
                             repetition=rep, hand=side)
                rec = run_scenario(s)
                out = reconstruct(rec, hand, cals[(lay, glove, side)],
                                  solver=solver_for_layout(hand, rec.glove.sensor_segments))
                scored = rec.truth.phase_labels == "motion"
                truth = rec.truth.angles_rad[scored]
                est = out.angles_rad[scored]
                by_hand[lay, side].add(est, truth)
                by_side[lay, side] = est
                if side == hands[0]:
                    estimates[lay] = est
                runs += 1
        if set(hands) == set(HANDS):
            for lay in layouts:
                mirrored[lay].add(by_side[lay, "left"], by_side[lay, "right"])
        prior.add(np.broadcast_to(model.mean_rad, truth.shape), truth)
        paired.append(estimates["reduced"] - estimates["full"])
    elapsed = time.perf_counter() - t0
    diff = np.concatenate(paired)
    result = {
        "subjects": subjects,
        "repetitions": len(jobs),
        "pipeline_runs": runs,
        "frames_scored_per_layout": pooled["full"].n,
        "elapsed_s": round(elapsed, 1),
        "joints": list(JOINT_NAMES),
        "hands": list(hands),
        "rmse_deg": {lay: pooled[lay].rmse_deg().round(2).tolist() for lay in layouts},
        "rmse_deg_by_hand": {h: {lay: by_hand[lay, h].rmse_deg().round(2).tolist() for lay in layouts} for h in hands},
        "prior_only_rmse_deg": prior.rmse_deg().round(2).tolist(),
        "reduced_minus_full_mean_rad": diff.mean(axis=0).round(3).tolist(),
        "reduced_minus_full_sd_rad": diff.std(axis=0).round(3).tolist(),
    }
    summary = {}
    for lay in layouts:
        # The CyberGlove's DIP columns are its software's function of PIP, not a measurement: the targets are
        # scored on the joints with ground truth, the DIPs are shown apart.
        e = pooled[lay].rmse_deg()[_MEASURED]
        med, worst = TARGETS_DEG[lay]
        summary[lay] = {
            "median_deg": round(float(np.median(e)), 2),
            "max_deg": round(float(e.max()), 2),
            "worst_joint": JOINT_NAMES[_MEASURED[int(np.argmax(e))]],
            "dip_rmse_deg_vs_cyberglove_function": pooled[lay].rmse_deg()[_DIP].round(2).tolist(),
            "target_median_deg": med,
            "target_max_deg": worst,
            "meets_target": bool(np.median(e) <= med and e.max() <= worst),
        }
    summary["prior_only"] = {"median_deg": round(float(np.median(prior.rmse_deg())), 2),
                             "max_deg": round(float(prior.rmse_deg().max()), 2)}
    result["summary"] = summary
    if set(hands) == set(HANDS):
        diff_deg = {lay: by_hand[lay, "left"].rmse_deg() - by_hand[lay, "right"].rmse_deg() for lay in layouts}
        result["left_minus_right"] = {lay: {
            "max_abs_joint_rmse_difference_deg": round(float(np.abs(d).max()), 3),
            "median_difference_deg": round(float(np.median(d[_MEASURED])), 3),
            "left_median_deg": round(float(np.median(by_hand[lay, "left"].rmse_deg()[_MEASURED])), 2),
            "left_max_deg": round(float(by_hand[lay, "left"].rmse_deg()[_MEASURED].max()), 2),
            # The mirrored simulation: the same motion on both hands gives the same joint angles.
            "left_vs_right_angles_rms_deg_max_joint": float(f"{mirrored[lay].rmse_deg().max():.3g}"),
        } for lay, d in diff_deg.items()}
    if args.json:
        print(json.dumps(result))
        return 0
    print(f"joint-angle RMSE (deg) on held-out subjects {', '.join(subjects)}: {len(jobs)} repetitions, "
          f"{args.gloves} gloves per layout, hands {args.hand_lengths_mm} mm, from raw IMU counts ({elapsed:.0f} s)")
    print(f"{'joint':<17}{'full':>7}{'reduced':>9}{'prior':>8}   {'reduced-full mean':>17} {'sd (rad)':>8}")
    for j, name in enumerate(JOINT_NAMES):
        print(f"{name:<17}{result['rmse_deg']['full'][j]:>7.1f}{result['rmse_deg']['reduced'][j]:>9.1f}"
              f"{result['prior_only_rmse_deg'][j]:>8.1f}   {result['reduced_minus_full_mean_rad'][j]:>17.3f} "
              f"{result['reduced_minus_full_sd_rad'][j]:>8.3f}")
    for lay in layouts:
        s = summary[lay]
        print(f"{lay:>8}: median {s['median_deg']:.1f} deg (target <= {s['target_median_deg']:g}), worst "
              f"{s['max_deg']:.1f} deg at {s['worst_joint']} (target <= {s['target_max_deg']:g}): "
              f"{'meets' if s['meets_target'] else 'MISSES'} the target (DIPs apart: no ground truth, "
              f"{'/'.join(f'{x:.0f}' for x in s['dip_rmse_deg_vs_cyberglove_function'])} deg from the CyberGlove's DIP "
              "function)")
    print(f"prior only: median {summary['prior_only']['median_deg']:.1f} deg, worst "
          f"{summary['prior_only']['max_deg']:.1f} deg")
    if "left_minus_right" in result:
        r, left = result["rmse_deg_by_hand"]["right"], result["rmse_deg_by_hand"]["left"]
        print(f"\nboth hands (the table above is the {hands[0]} hand's): RMSE (deg), right | left")
        print(f"{'joint':<17}{'full R':>8}{'full L':>8}{'red. R':>8}{'red. L':>8}")
        for j, name in enumerate(JOINT_NAMES):
            print(f"{name:<17}{r['full'][j]:>8.2f}{left['full'][j]:>8.2f}{r['reduced'][j]:>8.2f}{left['reduced'][j]:>8.2f}")
        for lay, d in result["left_minus_right"].items():
            print(f"{lay:>8}: left hand median {d['left_median_deg']:.2f} deg, worst {d['left_max_deg']:.2f} deg; "
                  f"largest |left - right| per joint {d['max_abs_joint_rmse_difference_deg']:.3f} deg "
                  "(issue 13: within 0.5 deg); left-hand angles against the right hand's for the same motion: "
                  f"RMS {d['left_vs_right_angles_rms_deg_max_joint']:.3g} deg at the worst joint")
    return 0
