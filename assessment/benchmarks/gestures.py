"""Gesture recognition from raw IMU counts, both layouts (``glove-rehab bench gestures``).

Simulated patients the model was not trained on (patient seeds from :data:`BENCH_FIRST_SEED`, gloves
from :data:`BENCH_FIRST_GLOVE`; training uses seeds 1000-1999 and gloves 0-2), of several hand sizes
and impairment levels, each go through one guided session per layout in which the runner cues every
gesture ``--reps`` / patients times in a shuffled order. Everything runs as in a real session: the glove's
calibration session simulated and calibrated, the exercise simulated with the patient following the
runner's cues, the pipeline with the layout's joint solver from the raw int16 counts, the runner's
segmentation, then the recogniser on each repetition's hold. Printed: accuracy per layout (all gestures,
and the gestures the shipped protocols ask for), the confusion matrix (rows: what the hand did; columns:
recognised), confidence of right and wrong answers, the share flagged unsure, and accuracy per patient.
With ``--errors`` the patients also do wrong gestures (scored against what the hand did) and incomplete
ones (30-60 % of the way: no true class, so reported apart: recognised as cued, as rest, unsure).

Both hands: every patient wears a right glove and, in a session of its own, a left glove (the mirror-image
glove of the same glove seed), and does the same cued session with that hand; the left hand's figures are
printed beside the right's with their difference (issue 13: within 0.5 percentage points). ``--hands``
picks the hands.

The issue's target is 98 % with the reduced layout; the paper (Liu et al. 2019) reports 85 % with 6
sensors and 90 % with 12 on its two gestures.
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from glove.cli.options import bounded_float, bounded_int
from glove.motion import GESTURES
from glove.ranges import HAND_LENGTH_RANGE_MM

BENCH_FIRST_SEED = 5000
BENCH_FIRST_GLOVE = 50
# (impairment, hand length mm) of the benchmark's patients: healthy to severe, small to large hands.
PATIENTS = ((0.0, 165.0), (0.25, 192.0), (0.5, 178.0), (0.7, 200.0), (0.85, 160.0))
PROTOCOL_GESTURES = ("index_point", "fist_clench", "open_hand")  # what resources/protocols.json asks for
TARGET_REDUCED = 0.98
HANDS = ("right", "left")
PAPER = {"reduced": 0.85, "full": 0.90}


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--reps", type=bounded_int(1, 10_000), default=50,
                   help="repetitions of each gesture per layout (default: 50)")
    p.add_argument("--gestures", default=",".join(GESTURES),
                   help=f"comma-separated gestures to cue (default: all six: {','.join(GESTURES)})")
    p.add_argument("--layouts", default="reduced,full", help="layouts (default: reduced,full)")
    p.add_argument("--hands", default=",".join(HANDS), help="hands wearing the glove (default: right,left)")
    p.add_argument("--patients", type=bounded_int(1, len(PATIENTS)), default=len(PATIENTS),
                   help=f"patients, at most {len(PATIENTS)} (default: all)")
    p.add_argument("--errors", type=bounded_float(0.0, 1.0), default=0.0,
                   help="fraction of repetitions the patients do wrong or incompletely (default: 0); wrong ones "
                        "are scored against what the hand did, incomplete ones reported apart")
    p.add_argument("--assumed-hand-mm", type=bounded_float(*HAND_LENGTH_RANGE_MM), default=None,
                   help="run the pipeline with this hand length for every patient instead of their own "
                        "(robustness to an unmeasured hand; default: each patient's own)")
    p.add_argument("--jobs", type=bounded_int(1, 64), default=2, help="processes (default: 2)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _session(job):
    from assessment.recognition.dataset import SimulatedPatientSpec, mixed_protocol, simulated_repetitions
    from assessment.recognition.recogniser import recognise_postures
    from assessment.simulated_patient_source import PatientSettings

    spec, layout, gestures, reps_each, errors, hand_model_mm, side = job
    assert isinstance(spec, SimulatedPatientSpec)
    settings = PatientSettings(layout=layout, seed=spec.seed, glove_seed=spec.glove_seed, impairment=spec.impairment,
                               hand_length_mm=spec.hand_length_mm, errors=errors, speed=float("inf"), hand=side)
    rows = []
    for r in simulated_repetitions(mixed_protocol(tuple(gestures), reps_each, spec.seed), settings,
                                   hand_model_mm=hand_model_mm):
        rec = recognise_postures(r.postures, r.reference_rad, layout)
        rows.append({"hand": side, "layout": layout, "patient": spec.seed, "impairment": spec.impairment,
                     "hand_length_mm": spec.hand_length_mm, "cued": r.cued, "performed": r.performed,
                     "kind": r.kind, "recognised": rec.gesture, "confidence": rec.confidence,
                     "unsure": rec.unsure, "window": r.postures.window})
    return rows


def _split(total: int, parts: int) -> list[int]:
    base, extra = divmod(total, parts)
    return [base + (1 if i < extra else 0) for i in range(parts)]


def run_benchmark(reps: int = 50, gestures=GESTURES, layouts=("reduced", "full"), n_patients: int = len(PATIENTS),
                  errors: float = 0.0, jobs: int = 2, assumed_hand_mm: float | None = None, hands=HANDS) -> dict:
    """Run the benchmark and return its figures (see the module docstring).

    ``out["hands"][hand]`` holds each hand's figures per layout; ``out["layouts"]`` and
    ``out["meets_target_reduced"]`` are the first hand's (the right's by default), as before hands had a side;
    ``out["left_minus_right"]`` the differences when both hands ran.
    """
    from assessment.recognition.dataset import SimulatedPatientSpec

    hands = tuple(hands)
    if not hands or any(h not in HANDS for h in hands):
        raise ValueError(f"--hands must name right and/or left, got {','.join(hands) or 'none'}")
    gestures = tuple(gestures)
    bad = [g for g in gestures if g not in GESTURES]
    if bad:
        raise ValueError(f"unknown gestures {bad}; known: {', '.join(GESTURES)}")
    if not 1 <= n_patients <= len(PATIENTS):
        raise ValueError(f"--patients must be 1..{len(PATIENTS)}")
    specs = [SimulatedPatientSpec(seed=BENCH_FIRST_SEED + i, impairment=imp, hand_length_mm=hand,
                                  glove_seed=BENCH_FIRST_GLOVE + i)
             for i, (imp, hand) in enumerate(PATIENTS[:n_patients])]
    per_patient = _split(reps, n_patients)
    work = [(s, lay, gestures, k, errors, assumed_hand_mm, side)
            for side in hands for lay in layouts for s, k in zip(specs, per_patient) if k > 0]
    t0 = time.perf_counter()
    if jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            results = list(pool.map(_session, work))
    else:
        results = [_session(w) for w in work]
    rows = [r for rs in results for r in rs]
    elapsed = time.perf_counter() - t0
    labels = tuple(GESTURES)
    out = {"reps_per_gesture": reps, "gestures": list(gestures), "patients": [
        {"seed": s.seed, "impairment": s.impairment, "hand_length_mm": s.hand_length_mm, "glove_seed": s.glove_seed}
        for s in specs], "errors": errors, "assumed_hand_mm": assumed_hand_mm, "elapsed_s": round(elapsed, 1),
        "hands": {}}
    for side in hands:
        out["hands"][side] = _hand_figures([r for r in rows if r["hand"] == side], layouts, specs, labels)
    first = out["hands"][hands[0]]
    out["layouts"] = first["layouts"]
    if "meets_target_reduced" in first:
        out["meets_target_reduced"] = first["meets_target_reduced"]
    if set(hands) == set(HANDS):
        left, right = out["hands"]["left"]["layouts"], out["hands"]["right"]["layouts"]
        out["left_minus_right"] = {lay: {
            "accuracy_pp": round(100 * (left[lay]["accuracy"] - right[lay]["accuracy"]), 2),
            "unsure_pp": round(100 * (left[lay]["unsure_fraction"] - right[lay]["unsure_fraction"]), 2),
        } for lay in layouts}
    return out


def _hand_figures(rows: list[dict], layouts, specs, labels) -> dict:
    """Accuracy, confusion and confidence per layout of one hand's repetitions."""
    out = {"layouts": {}}
    for lay in layouts:
        lr = [r for r in rows if r["layout"] == lay]
        # What the hand did is the truth. Incomplete repetitions (only part of the way) have no true class:
        # they are reported apart, not scored.
        done = [r for r in lr if r["kind"] != "incomplete"]
        part = [r for r in lr if r["kind"] == "incomplete"]
        truth = np.array([r["performed"] for r in done])
        pred = np.array([r["recognised"] for r in done])
        conf = np.array([r["confidence"] for r in done])
        right = truth == pred
        proto = np.isin(truth, PROTOCOL_GESTURES)
        cm = [[int(np.sum((truth == a) & (pred == b))) for b in labels] for a in labels]
        by_patient = {str(s.seed): round(float(right[[r["patient"] == s.seed for r in done]].mean()), 4) for s in specs}
        res = {
            "repetitions": int(len(done)),
            "accuracy": round(float(right.mean()), 4),
            "accuracy_protocol_gestures": round(float(right[proto].mean()), 4) if proto.any() else None,
            "confusion": {"labels": list(labels), "rows_performed_columns_recognised": cm},
            "mean_confidence_right": round(float(conf[right].mean()), 4) if right.any() else None,
            "mean_confidence_wrong": round(float(conf[~right].mean()), 4) if (~right).any() else None,
            "unsure_fraction": round(float(np.mean([r["unsure"] for r in done])), 4),
            "accuracy_by_patient": by_patient,
            "paper_accuracy": PAPER.get(lay),
        }
        if part:
            moving = [r for r in part if r["cued"] != "rest"]
            res["incomplete"] = {
                "repetitions": len(part),
                "recognised_as_cued": round(float(np.mean([r["recognised"] == r["cued"] for r in part])), 4),
                # Of the incomplete ones cued as a movement: taken for rest (the hand hardly moved).
                "recognised_as_rest": (round(float(np.mean([r["recognised"] == "rest" for r in moving])), 4)
                                       if moving else None),
                "unsure": round(float(np.mean([r["unsure"] for r in part])), 4),
                "mean_confidence": round(float(np.mean([r["confidence"] for r in part])), 4),
            }
        out["layouts"][lay] = res
    if "reduced" in out["layouts"]:
        out["meets_target_reduced"] = bool(out["layouts"]["reduced"]["accuracy"] >= TARGET_REDUCED)
    return out


def _print(res: dict) -> None:
    for side, figures in res["hands"].items():
        print(f"\n=== {side} hand ===")
        _print_hand(res, figures)
    if "left_minus_right" in res:
        print("\nleft hand minus right hand: " + "; ".join(
            f"{lay} accuracy {d['accuracy_pp']:+.2f} pp, unsure {d['unsure_pp']:+.2f} pp"
            for lay, d in res["left_minus_right"].items()) + " (issue 13: within 0.5 pp)")


def _print_hand(res: dict, figures: dict) -> None:
    print(f"gesture recognition from raw IMU counts: {res['reps_per_gesture']} repetitions of each of "
          f"{len(res['gestures'])} gestures per layout, {len(res['patients'])} held-out simulated patients "
          f"({res['elapsed_s']:.0f} s)")
    if res.get("assumed_hand_mm"):
        print(f"  the pipeline assumes a {res['assumed_hand_mm']:.0f} mm hand for every patient")
    for p in res["patients"]:
        print(f"  patient {p['seed']}: impairment {p['impairment']:.2f}, hand {p['hand_length_mm']:.0f} mm, "
              f"glove {p['glove_seed']}")
    for lay, r in figures["layouts"].items():
        labels = r["confusion"]["labels"]
        short = [g[:9] for g in labels]
        print(f"\n{lay} layout: accuracy {100 * r['accuracy']:.1f} % over {r['repetitions']} repetitions"
              + (f" (protocol gestures {100 * r['accuracy_protocol_gestures']:.1f} %)"
                 if r["accuracy_protocol_gestures"] is not None else "")
              + f"; paper {100 * r['paper_accuracy']:.0f} %")
        print(f"  mean confidence: right {r['mean_confidence_right']}, wrong {r['mean_confidence_wrong']}; "
              f"unsure {100 * r['unsure_fraction']:.1f} %")
        print("  by patient: " + ", ".join(f"{k} {100 * v:.0f} %" for k, v in r["accuracy_by_patient"].items()))
        if "incomplete" in r:
            inc = r["incomplete"]
            print(f"  {inc['repetitions']} incomplete repetitions (not scored): recognised as cued "
                  f"{100 * inc['recognised_as_cued']:.0f} %, as rest (of those cued to move) "
                  f"{100 * (inc['recognised_as_rest'] or 0):.0f} %, "
                  f"unsure {100 * inc['unsure']:.0f} %, mean confidence {inc['mean_confidence']:.2f}")
        print("  confusion (rows: performed, columns: recognised)")
        print("  " + " " * 12 + "".join(f"{s:>10}" for s in short))
        for name, row in zip(labels, r["confusion"]["rows_performed_columns_recognised"]):
            if sum(row):
                print(f"  {name:<12}" + "".join(f"{v:>10}" for v in row))
    if "meets_target_reduced" in figures:
        print(f"\nreduced layout target {100 * TARGET_REDUCED:.0f} %: "
              f"{'met' if figures['meets_target_reduced'] else 'NOT met'}")


def run(args: argparse.Namespace) -> int:
    try:
        res = run_benchmark(args.reps, [g for g in args.gestures.split(",") if g],
                            tuple(x for x in args.layouts.split(",") if x), args.patients, args.errors, args.jobs,
                            args.assumed_hand_mm, tuple(x for x in args.hands.split(",") if x))
    except ValueError as exc:
        print(f"bench gestures: {exc}")
        return 2
    if args.json:
        print(json.dumps(res))
    else:
        _print(res)
    return 0
