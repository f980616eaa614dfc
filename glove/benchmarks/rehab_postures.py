"""Peak flexion per finger on the protocol gestures of held-out simulated patients (``bench rehab-postures``).

For each evaluated patient (seeds below :data:`glove.synergy.rehab.TRAIN_SEED_BASE`, none of them used to
fit the prior; impairment spread over 0-0.85, hand lengths over 160-205 mm) and each protocol gesture (fist,
open hand, index point, pinch, thumbs-up), the simulator plays the scripted session on a glove of the layout,
the glove is calibrated from its own simulated calibration session, and the whole pipeline runs from the raw
int16 counts. Scored per repetition and digit: the peak of the estimated flexion sum (MCP + PIP + DIP; thumb
MCP + IP) minus the true peak, the true peak being the most flexed sample of the repetition (the most
extended one for the open hand, which asks for full extension). Printed: per digit the median and 90th
percentile of the absolute error and the median signed error, the median over the four fingers and the worst
finger's median against issue 11's targets (10 and 20 deg), and how often the joints' SDs cover their
errors (|error| < 1 SD, < 2 SD) over the movement frames.

``--cue-conditioned`` adds the measurement asked for before any prior chosen from the cued gesture is used:
a Gaussian fitted on the fist postures of the training patients only, applied to patients who close only
half way (every joint's excursion from rest halved), orientations simulated from the truth; a measure that
read the cue would report a full fist.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from glove.cli.options import bounded_int
from glove.hand_model.joints import FINGERS, JOINT_NAMES
from glove.ranges import SEED_RANGE

TARGET_MEDIAN_DEG = 10.0
TARGET_WORST_DEG = 20.0
DIGIT_FLEXION = {f: [JOINT_NAMES.index(f"{f}_{k}_flex") for k in ("mcp", "pip", "dip")] for f in FINGERS}
DIGIT_FLEXION["thumb"] = [JOINT_NAMES.index("thumb_mcp_flex"), JOINT_NAMES.index("thumb_ip_flex")]
DIGITS = ("thumb",) + FINGERS


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--layout", choices=("reduced", "full"), default="reduced", help="glove layout (default: reduced)")
    p.add_argument("--patients", type=bounded_int(1, 1000), default=8, help="held-out simulated patients (default: 8)")
    p.add_argument("--reps", type=bounded_int(1, 100), default=2, help="repetitions of each gesture (default: 2)")
    p.add_argument("--gloves", type=bounded_int(1, 20), default=2,
                   help="simulated gloves cycled over the patients (default: 2)")
    p.add_argument("--cue-conditioned", action="store_true",
                   help="also measure a prior chosen from the cued gesture on patients who half-close")
    p.add_argument("--first-seed", type=bounded_int(*SEED_RANGE), default=1,
                   help="seed of the first patient (default: 1; seeds from 200000 are the validation patients "
                        "the SD scale is calibrated on, apart from both the fitted and the evaluated ones)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def peak_errors(gesture: str, truth: np.ndarray, est: np.ndarray, rep_index: np.ndarray) -> dict[str, list[float]]:
    """Signed peak flexion-sum error (rad) per digit and repetition: estimated peak minus true peak.

    Parameters
    ----------
    gesture
        The cued gesture; for ``open_hand`` the peak is the most extended sample (smallest sum).
    truth, est : np.ndarray, shape (N, 20)
        True and estimated joint angles, rad.
    rep_index : np.ndarray, shape (N,)
        Repetition of each frame, -1 outside repetitions.
    """
    out: dict[str, list[float]] = {d: [] for d in DIGITS}
    peak = np.min if gesture == "open_hand" else np.max
    for k in np.unique(rep_index[rep_index >= 0]):
        sel = rep_index == k
        for d, idx in DIGIT_FLEXION.items():
            out[d].append(float(peak(est[sel][:, idx].sum(axis=1)) - peak(truth[sel][:, idx].sum(axis=1))))
    return out


def summarise(errors: dict[str, list[float]]) -> dict:
    """Per-digit median |error|, 90th percentile, median signed error (deg); median over the four fingers'
    errors and the worst finger's median (deg), against the targets."""
    deg = {d: np.degrees(np.asarray(v)) for d, v in errors.items()}
    per = {d: {"median_abs_deg": round(float(np.median(np.abs(v))), 1),
               "p90_abs_deg": round(float(np.percentile(np.abs(v), 90)), 1),
               "median_signed_deg": round(float(np.median(v)), 1), "n": int(v.size)} for d, v in deg.items()}
    fingers = np.concatenate([np.abs(deg[f]) for f in FINGERS])
    med = float(np.median(fingers))
    worst_f = max(FINGERS, key=lambda f: per[f]["median_abs_deg"])
    worst = per[worst_f]["median_abs_deg"]
    return {"per_digit": per, "median_deg": round(med, 1), "worst_finger": worst_f, "worst_finger_deg": worst,
            "meets_target": bool(med <= TARGET_MEDIAN_DEG and worst <= TARGET_WORST_DEG)}


class RecordingSD:
    """A solver wrapper that keeps the SDs of :meth:`solve_with_sd` while the pipeline calls ``solve``."""

    def __init__(self, solver):
        self.solver = solver
        self.sd: list[np.ndarray] = []

    def reset(self) -> None:
        self.solver.reset()

    def solve(self, r: np.ndarray) -> np.ndarray:
        if not hasattr(self.solver, "solve_with_sd"):  # a solver without SDs: angles only
            return self.solver.solve(r)
        th, sd = self.solver.solve_with_sd(r)
        self.sd.append(sd)
        return th

    def step(self, r: np.ndarray) -> np.ndarray:
        return self.solve(np.asarray(r)[None])[0]


def evaluated_patients(n: int, first_seed: int = 1) -> list[tuple[int, float, float]]:
    """``(seed, impairment, hand length mm)`` of ``n`` held-out patients: impairment spread over 0-0.85 and
    hand length over 160-205 mm, in different orders so the two are not tied."""
    imps = np.linspace(0.0, 0.85, n) if n > 1 else np.zeros(1)
    lengths = np.linspace(160.0, 205.0, n) if n > 1 else np.full(1, 180.0)
    order = np.random.default_rng(0).permutation(n)
    return [(first_seed + k, float(imps[k]), float(lengths[order[k]])) for k in range(n)]


def run_pipeline(layout: str, patients, reps: int, gloves: int):
    """Peak errors per digit (rad) and the SD coverage over movement frames, through the whole pipeline."""
    from glove.benchmarks.reconstruction import _calibrate
    from glove.hand_model.hand import hand_from_size
    from glove.pipeline import reconstruct
    from glove.simulator.scenario import Scenario, run_scenario
    from glove.solver import solver_for_layout
    from glove.synergy.rehab import REHAB_GESTURES

    cals = {g: _calibrate(layout, g) for g in range(gloves)}
    errors: dict[str, list[float]] = {d: [] for d in DIGITS}
    by_gesture: dict[str, dict[str, list[float]]] = {g: {d: [] for d in DIGITS} for g in REHAB_GESTURES}
    z_all = []
    for i, (seed, imp, length) in enumerate(patients):
        hand = hand_from_size(length)
        for g, gesture in enumerate(REHAB_GESTURES):
            s = Scenario(motion=gesture, layout=layout, reps=reps, seed=seed * 10 + g, glove_seed=i % gloves,
                         hand_length_mm=length, impairment=imp)
            rec = run_scenario(s)
            solver = RecordingSD(solver_for_layout(hand, rec.glove.sensor_segments))
            out = reconstruct(rec, hand, cals[i % gloves], solver=solver)
            t = rec.truth
            for d, v in peak_errors(gesture, t.angles_rad, out.angles_rad, t.rep_index).items():
                errors[d] += v
                by_gesture[gesture][d] += v
            moving = np.isin(t.phase_labels, ("movement", "hold", "release"))
            if solver.sd and hasattr(solver.solver, "solve_with_sd"):
                sd = np.concatenate(solver.sd)
                if sd.shape == out.angles_rad.shape:
                    z_all.append(np.abs(out.angles_rad[moving] - t.angles_rad[moving]) / sd[moving])
    return errors, by_gesture, (np.concatenate(z_all) if z_all else None)


def coverage(z: np.ndarray, layout: str = "reduced") -> dict:
    """Fractions of |error| / SD below 1 and 2: pooled, over the joints the IMUs determine one by one, over
    the others (decided by the prior; their SD is bounded from below, :mod:`glove.solver.mixture`), and per
    joint."""
    from glove.hand_model.hand import default_hand
    from glove.hardware.layouts import layout_segments
    from glove.solver.mixture import undetermined_joints

    un = undetermined_joints(default_hand(), layout_segments(layout))
    seen = np.array([j not in un for j in range(len(JOINT_NAMES))])
    return {"within_1sd": round(float(np.mean(z < 1.0)), 3), "within_2sd": round(float(np.mean(z < 2.0)), 3),
            "determined_within_1sd": round(float(np.mean(z[:, seen] < 1.0)), 3),
            "determined_within_2sd": round(float(np.mean(z[:, seen] < 2.0)), 3),
            "prior_decided_within_1sd": round(float(np.mean(z[:, ~seen] < 1.0)), 3) if un.size else None,
            "prior_decided_within_2sd": round(float(np.mean(z[:, ~seen] < 2.0)), 3) if un.size else None,
            "per_joint_within_1sd": dict(zip(JOINT_NAMES, np.mean(z < 1.0, axis=0).round(3).tolist())),
            "per_joint_within_2sd": dict(zip(JOINT_NAMES, np.mean(z < 2.0, axis=0).round(3).tolist()))}


def cue_conditioned(patients, noise_deg: float = 2.0) -> dict:
    """What a prior chosen from the cue (fist) reads on patients who close only half way, beside the shipped
    prior: median peak flexion sum per finger (deg), true and read, orientations simulated from the truth."""
    from glove.design.layout_optimisation import noisy_relative_rotations
    from glove.hand_model.hand import hand_from_size
    from glove.hand_model.joints import SEGMENT_INDEX
    from glove.hand_model.kinematics import forward
    from glove.hardware.layouts import layout_segments
    from glove.motion import MotionSpec, scripted_motion
    from glove.solver import solver_for_layout
    from glove.solver.synergy_solver import SynergySolver
    from glove.synergy.fit import fit_synergy_arrays
    from glove.synergy.rehab import rehab_postures

    segs = layout_segments("reduced")
    cols = [SEGMENT_INDEX[s] for s in segs]
    from glove.synergy.rehab import TRAIN_SEED_BASE

    cue_sessions = fit_synergy_arrays(rehab_postures(30, gestures=("fist_clench",)))
    holds = []
    for k in range(30):
        m = scripted_motion(MotionSpec("fist_clench", reps=3, seed=TRAIN_SEED_BASE + 5 * k, impairment=k / 29))
        holds.append(m.angles_rad[m.phase_labels == "hold"][::5])
    cue_holds = fit_synergy_arrays(np.concatenate(holds))
    solvers = {"cue prior, fist sessions": SynergySolver(hand_from_size(180.0), segs, model=cue_sessions),
               "cue prior, fist holds": SynergySolver(hand_from_size(180.0), segs, model=cue_holds),
               "shipped": solver_for_layout(hand_from_size(180.0), segs)}
    peaks = {"true": {f: [] for f in FINGERS}, **{k: {f: [] for f in FINGERS} for k in solvers}}
    rng = np.random.default_rng(0)
    for seed, imp, length in patients:
        m = scripted_motion(MotionSpec("fist_clench", reps=2, seed=seed * 10, impairment=imp))
        rest = np.median(m.angles_rad[m.phase_labels == "rest"], axis=0)
        half = rest + 0.5 * (m.angles_rad - rest)  # every joint closes half as far as the patient would
        rot = noisy_relative_rotations(forward(hand_from_size(length), half).segment_rotation[:, cols], noise_deg,
                                       100.0, rng)
        est = {}
        for k, s in solvers.items():
            s.reset()
            est[k] = s.solve(rot)
        for r in np.unique(m.rep_index[m.rep_index >= 0]):
            sel = m.rep_index == r
            for f in FINGERS:
                idx = DIGIT_FLEXION[f]
                peaks["true"][f].append(np.degrees(half[sel][:, idx].sum(axis=1).max()))
                for k in solvers:
                    peaks[k][f].append(np.degrees(est[k][sel][:, idx].sum(axis=1).max()))
    return {k: {f: round(float(np.median(v)), 1) for f, v in d.items()} for k, d in peaks.items()}


def run(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    from glove.synergy.rehab import TRAIN_SEED_BASE

    patients = evaluated_patients(args.patients, args.first_seed)
    # Scenario seeds are 10 * patient + gesture; the prior's patients have motion seeds from TRAIN_SEED_BASE.
    if 10 * (args.first_seed + args.patients) > TRAIN_SEED_BASE and 10 * args.first_seed < TRAIN_SEED_BASE + 1000:
        print("these patients' seeds overlap the patients the rehabilitation prior was fitted on", file=sys.stderr)
        return 2
    errors, by_gesture, z = run_pipeline(args.layout, patients, args.reps, args.gloves)
    result = {
        "layout": args.layout,
        "patients": [{"seed": s, "impairment": round(i, 3), "hand_length_mm": round(h, 1)} for s, i, h in patients],
        "summary": summarise(errors),
        "per_gesture": {g: summarise(e) for g, e in by_gesture.items()},
        "sd_coverage": coverage(z, args.layout) if z is not None else None,
    }
    if args.cue_conditioned:
        result["cue_conditioned_half_close"] = cue_conditioned(patients)
    result["elapsed_s"] = round(time.perf_counter() - t0, 1)
    if args.json:
        print(json.dumps(result))
        return 0
    s = result["summary"]
    print(f"peak flexion-sum error per digit (deg), {args.layout} layout, {len(patients)} held-out patients "
          f"(impairment 0-0.85, hands 160-205 mm), {args.reps} repetitions of each gesture, from raw IMU counts "
          f"({result['elapsed_s']:.0f} s)")
    print(f"{'digit':<8}{'median |e|':>11}{'p90 |e|':>9}{'median e':>10}")
    for d in DIGITS:
        p = s["per_digit"][d]
        print(f"{d:<8}{p['median_abs_deg']:>11.1f}{p['p90_abs_deg']:>9.1f}{p['median_signed_deg']:>10.1f}")
    for g, gs in result["per_gesture"].items():
        print(f"  {g:<12} median {gs['median_deg']:5.1f}, worst finger {gs['worst_finger']} "
              f"{gs['worst_finger_deg']:.1f}")
    print(f"fingers: median {s['median_deg']:.1f} deg (target <= {TARGET_MEDIAN_DEG:g}), "
          f"worst finger {s['worst_finger']} "
          f"{s['worst_finger_deg']:.1f} deg (target <= {TARGET_WORST_DEG:g}): "
          f"{'meets' if s['meets_target'] else 'MISSES'} the target")
    if result["sd_coverage"]:
        c = result["sd_coverage"]
        print(f"SD coverage over movement frames: |error| < 1 SD {c['within_1sd']:.1%} (target 68 +- 5 %), "
              f"< 2 SD {c['within_2sd']:.1%} (target 95 +- 3 %); joints the IMUs determine "
              f"{c['determined_within_1sd']:.1%}, {c['determined_within_2sd']:.1%}")
        if c["prior_decided_within_1sd"] is not None:
            print(f"  joints the prior decides (SD bounded from below by the real-hand prior): "
                  f"{c['prior_decided_within_1sd']:.1%}, {c['prior_decided_within_2sd']:.1%}")
    if args.cue_conditioned:
        cc = result["cue_conditioned_half_close"]
        print("patients who close half way (fist cued), median peak flexion sum per finger (deg):")
        for k, v in cc.items():
            print(f"  {k:<26}" + "".join(f"{f} {v[f]:6.1f}  " for f in FINGERS))
    return 0
