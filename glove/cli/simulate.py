"""``glove-rehab simulate``: write a simulated glove recording with its ground truth."""

from __future__ import annotations

import argparse
import shlex
import sys

from glove.cli.options import bounded_float, bounded_int
from glove.files.recording import save
from glove.motion import GESTURES
from glove.ranges import (
    FRAME_DROP_RANGE,
    HAND_BREADTH_RANGE_MM,
    HAND_LENGTH_RANGE_MM,
    IMPAIRMENT_RANGE,
    MAX_REPS,
    RATE_RANGE_HZ,
    REFERENCE_RANGE_S,
    REPETITION_RANGE,
    REPS_RANGE,
    SEED_RANGE,
    SOURCE_DISTANCE_RANGE_CM,
)  # fmt: skip
from glove.simulator.scenario import CALIBRATION_MOTION

MOTION_CHOICES = GESTURES + (CALIBRATION_MOTION,)


def add_scenario_arguments(p: argparse.ArgumentParser) -> None:
    """The options that define a simulated session (shared with ``simulate-glove``)."""
    p.add_argument("--motion", required=True, metavar="{" + ",".join(MOTION_CHOICES) + ",CSV_PATH}",
                   help="a protocol gesture, the calibration session (still, six poses, figure-eight), "
                   "or a CyberGlove CSV trial of real finger motion")
    p.add_argument("--layout", choices=("full", "reduced"), default="reduced", help="12 or 6 IMUs (default: reduced)")
    p.add_argument("--reps", type=bounded_int(*REPS_RANGE), default=5,
                   help=f"repetitions of the gesture, 1-{MAX_REPS} (default: 5)")
    p.add_argument("--seed", type=bounded_int(*SEED_RANGE), default=0,
                   help="random seed: the same seed gives the same file")
    p.add_argument("--glove-seed", type=bounded_int(*SEED_RANGE), default=None,
                   help="which simulated glove (its IMU errors; default: --seed): "
                        "calibrate and exercise with the same one")
    p.add_argument("--repetition", type=bounded_int(*REPETITION_RANGE), default=0,
                   help="which repetition of a CyberGlove CSV trial (default: 0)")
    p.add_argument("--hand", choices=("right", "left", "unknown"), default="right",
                   help="the hand wearing the glove (default: right); unknown: a right hand whose glove does not "
                        "say its side (wire protocol 1.0)")
    p.add_argument("--hand-length-mm", type=bounded_float(*HAND_LENGTH_RANGE_MM), default=180.0,
                   help="wrist crease to middle fingertip, 100-260 (default: 180)")
    p.add_argument("--hand-breadth-mm", type=bounded_float(*HAND_BREADTH_RANGE_MM), default=None,
                   help="across the knuckles, 40-140 (default: from the length)")
    p.add_argument("--impairment", type=bounded_float(*IMPAIRMENT_RANGE), default=0.0,
                   help="0 healthy .. 1 severely impaired (default: 0)")
    p.add_argument("--rate-hz", type=bounded_float(*RATE_RANGE_HZ), default=100.0,
                   help="sample rate, 20-1000 Hz (default: 100)")
    p.add_argument("--reference-s", type=bounded_float(*REFERENCE_RANGE_S), default=3.0,
                   help="seconds still in the reference pose first, 0-60 (default: 3; the pipeline needs 0.5)")
    p.add_argument("--magnetic-disturbance", action="store_true",
                   help="add one episode of magnetic disturbance, the same at every IMU (15-40 uT, 3-8 s)")
    from glove.simulator.field_sources import field_table

    fields = field_table()
    low, high = SOURCE_DISTANCE_RANGE_CM
    for kind in ("phone", "laptop", "magnet"):
        b5, b10, b20 = fields[kind]
        p.add_argument(f"--{kind}-cm", type=bounded_float(low, high), default=None, metavar="CM",
                       help=f"a {kind} this far beside the palm's IMU, {low:g}-{high:g} cm; each IMU sees it at its "
                       f"own position (on axis {b5:.3g}/{b10:.3g}/{b20:.3g} uT at 5/10/20 cm)")
    b5, b10, _ = fields["watch"]
    p.add_argument("--watch", action="store_true",
                   help=f"a watch with a magnetic clasp on the wrist, moving with the hand ({b5:.3g} uT at 5 cm)")
    p.add_argument("--steel-table", action="store_true",
                   help="the hand rests on a steel table top: mirror images of the sources and patchy remanence "
                   "(about 8 uT RMS 5 cm above it)")
    p.add_argument("--moving-sources", action="store_true",
                   help="bring the phone/laptop/magnet in from 3x their distance and away again every 10 s "
                   "(default: they lie still)")
    p.add_argument("--frame-drop-rate", type=bounded_float(*FRAME_DROP_RANGE), default=0.0,
                   help="fraction of frames lost, 0-0.5 (default: 0)")


def scenario_from_args(args: argparse.Namespace):
    """The :class:`~glove.simulator.scenario.Scenario` of the options; ``ValueError`` says what is wrong."""
    from glove.simulator.scenario import Scenario

    return Scenario(
        motion=args.motion,
        layout=args.layout,
        reps=args.reps,
        seed=args.seed,
        hand_length_mm=args.hand_length_mm,
        hand_breadth_mm=args.hand_breadth_mm,
        impairment=args.impairment,
        rate_hz=args.rate_hz,
        reference_s=args.reference_s,
        magnetic_disturbance=args.magnetic_disturbance,
        frame_drop_rate=args.frame_drop_rate,
        glove_seed=args.glove_seed,
        repetition=args.repetition,
        phone_cm=args.phone_cm,
        laptop_cm=args.laptop_cm,
        magnet_cm=args.magnet_cm,
        watch=args.watch,
        steel_table=args.steel_table,
        moving_sources=args.moving_sources,
        hand=args.hand,
    )


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_scenario_arguments(p)
    p.add_argument("--out", required=True, help="the .npz file to write")


def run(args: argparse.Namespace) -> int:
    from glove.simulator.scenario import run_scenario

    try:
        scenario = scenario_from_args(args)
        rec = run_scenario(scenario, source="glove-rehab simulate " + shlex.join(sys.argv[2:]))
        path = save(rec, args.out)
    except (ValueError, FileNotFoundError) as exc:
        print(f"glove-rehab simulate: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"glove-rehab simulate: cannot write {args.out}: {exc}", file=sys.stderr)
        return 1
    print(
        f"wrote {path}: {rec.n_frames} frames, {rec.t_s[-1]:.1f} s at {rec.glove.rate_hz:g} Hz, "
        f"{rec.glove.n_imus} IMUs ({rec.glove.layout} layout)"
    )
    return 0
