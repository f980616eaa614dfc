"""``glove-rehab optimize-layout``: rank sensor layouts by reconstruction error on held-out real motion."""

from __future__ import annotations

import argparse
import json
import sys

from glove.cli.fit_synergy import subject_list
from glove.cli.options import bounded_float, bounded_int
from glove.design.layout_optimisation import CRITERIA, DEFAULT_HAND_LENGTHS_MM
from glove.hand_model.joints import JOINT_NAMES


def _floats(text: str) -> tuple[float, ...]:
    try:
        return tuple(float(s) for s in text.split(",") if s.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers like 160,185,205, got {text!r}") from None


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sensors", type=bounded_int(2, 12), required=True, metavar="K",
                   help="number of IMUs, the palm's included")
    p.add_argument("--motion-data", required=True, metavar="DIR",
                   help="folder of the CyberGlove CSV files (or its parent)")
    p.add_argument("--train", type=subject_list, default=(1, 2, 3),
                   help="subjects the synergy prior is fitted on (default: 1,2,3)")
    p.add_argument("--test", type=subject_list, default=(4, 5),
                   help="held-out subjects whose trials are scored (default: 4,5)")
    p.add_argument("--noise-deg", type=bounded_float(0.0, 45.0), default=2.0,
                   help="RMS orientation error of each IMU, degrees (default: 2)")
    p.add_argument("--hand-lengths-mm", type=_floats, default=DEFAULT_HAND_LENGTHS_MM,
                   help="simulated hand sizes (default: 160,185,205)")
    p.add_argument("--seeds", type=bounded_int(1, 100), default=1, help="noise seeds per hand size (default: 1)")
    p.add_argument("--top", type=bounded_int(1, 1000), default=8,
                   help="screened layouts measured with the solver (default: 8)")
    p.add_argument("--show", type=bounded_int(1, 1000), default=10, help="layouts printed per table (default: 10)")
    p.add_argument("--criterion", choices=CRITERIA, default="max",
                   help="rank by the worst joint (default), median or mean")
    p.add_argument("--dip", choices=("synergy", "curve", "coupling"), default=None,
                   help="DIP rule of the solver (default: the solver's)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of tables")


def _row(rank: int, res) -> str:
    return (f"{rank:>3}  {res.score:6.2f}  {res.median_deg:6.2f}  {res.max_deg:6.2f}  {res.worst_joint:16s}  "
            f"{', '.join(res.segments[1:])}")


def run(args: argparse.Namespace) -> int:
    from glove.design.layout_optimisation import optimise_layout
    from glove.synergy.data import load_motion_data
    from glove.synergy.fit import fit_synergy

    if set(args.train) & set(args.test):
        print("glove-rehab optimize-layout: --train and --test subjects overlap", file=sys.stderr)
        return 2
    try:
        model = fit_synergy(args.motion_data, args.train, args.test)
        test = load_motion_data(args.motion_data, args.test, postures=False)
        if not test.trajectories:
            raise ValueError(f"no reach-and-grasp trial of subjects {args.test} in {args.motion_data}")
        kwargs = {} if args.dip is None else {"dip": args.dip}
        measured, screened = optimise_layout(
            args.sensors, model, test.trajectories, args.noise_deg, args.top, args.criterion,
            args.hand_lengths_mm, tuple(range(args.seeds)), test.rate_hz, kwargs,
        )  # fmt: skip
    except (ValueError, FileNotFoundError) as exc:
        print(f"glove-rehab optimize-layout: {exc}", file=sys.stderr)
        return 2
    setup = {
        "sensors": args.sensors, "train_subjects": list(args.train), "test_subjects": list(args.test),
        "test_trajectories": len(test.trajectories), "noise_deg": args.noise_deg,
        "hand_lengths_mm": list(args.hand_lengths_mm), "seeds": args.seeds, "criterion": args.criterion,
        "candidates": len(screened),
    }  # fmt: skip
    if args.json:
        def dump(rs):
            return [{"segments": list(r.segments), "score": r.score, "median_deg": r.median_deg, "max_deg": r.max_deg,
                     "rmse_deg": dict(zip(JOINT_NAMES, r.rmse_deg.round(3).tolist()))} for r in rs]  # fmt: skip
        print(json.dumps({"setup": setup, "measured": dump(measured), "screened": dump(screened[: args.show])},
                         indent=1))
        return 0
    print(
        f"{setup['candidates']} layouts of {args.sensors} IMUs; prior fitted on s{',s'.join(map(str, args.train))}; "
        f"scored on {len(test.trajectories)} reach-and-grasp trials of s{',s'.join(map(str, args.test))}; "
        f"{args.noise_deg:g} deg orientation noise; hands {', '.join(f'{h:g}' for h in args.hand_lengths_mm)} mm; "
        f"criterion: {args.criterion}"
    )
    head = "  #   score  median     max  worst joint       segments besides the palm"
    print("\nMeasured with the solver (simulated orientations), per-joint RMSE in degrees:")
    print(head)
    for i, r in enumerate(measured[: args.show], 1):
        print(_row(i, r))
    print("\nPer-joint RMSE (deg) of the measured layouts, ranked:")
    print(f"{'joint':16s} " + " ".join(f"{'#' + str(i):>6s}" for i in range(1, min(len(measured), args.show) + 1)))
    for j, name in enumerate(JOINT_NAMES):
        print(f"{name:16s} " + " ".join(f"{r.rmse_deg[j]:6.2f}" for r in measured[: args.show]))
    print("\nScreened in closed form (linear-Gaussian estimate, same noise):")
    print(head)
    for i, r in enumerate(screened[: args.show], 1):
        print(_row(i, r))
    return 0
