"""``glove-rehab reconstruct``: joint angles of a whole recording (the batch path of the pipeline)."""

from __future__ import annotations

import argparse
import sys

import numpy as np

from glove.cli.options import bounded_float
from glove.ranges import HAND_BREADTH_RANGE_MM, HAND_LENGTH_RANGE_MM


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--in", dest="inp", required=True, help="the recording (.npz)")
    p.add_argument("--out", required=True,
                   help="the joint angles to write (.npz: t_s, joint_names, angles_rad, angles_sd_rad; "
                   "docs/recording-format.md)")
    p.add_argument("--calibration", help="the glove's calibration (.json from `glove-rehab calibrate`); "
                   "without it the magnetometer is not used and the heading of each IMU drifts")
    p.add_argument("--hand-length-mm", type=bounded_float(*HAND_LENGTH_RANGE_MM), default=180.0,
                   help="the patient's hand length, 100-260 mm (default: 180)")
    p.add_argument("--hand-breadth-mm", type=bounded_float(*HAND_BREADTH_RANGE_MM), default=None,
                   help="the patient's hand breadth, 40-140 mm")
    p.add_argument("--hand", choices=("right", "left"), default=None,
                   help="the hand that wore the glove (default: the side the glove says; right when it does not "
                        "say). A glove made for the other hand is refused")


def run(args: argparse.Namespace) -> int:
    from glove.calibration.session import load_calibration
    from glove.files.private_files import write_private
    from glove.files.recording import RecordingError, load
    from glove.hand_model.hand import hand_from_size
    from glove.hand_model.joints import JOINT_NAMES
    from glove.pipeline import PipelineError, reconstruct
    from glove.solver import solver_for_layout

    try:
        rec = load(args.inp)
        calibration = None
        if args.calibration:
            calibration, glove = load_calibration(args.calibration)
            if glove.serial_number != rec.glove.serial_number or glove.sensor_segments != rec.glove.sensor_segments:
                raise ValueError(
                    f"the calibration is for glove {glove.serial_number} ({glove.layout}), the recording comes from "
                    f"glove {rec.glove.serial_number} ({rec.glove.layout})"
                )
        else:
            print("glove-rehab reconstruct: no --calibration: magnetometers unused, headings will drift",
                  file=sys.stderr)
        side = args.hand or (rec.glove.hand if rec.glove.hand in ("left", "right") else "right")
        hand = hand_from_size(args.hand_length_mm, args.hand_breadth_mm, side=side)
        out = reconstruct(rec, hand, calibration, solver=solver_for_layout(hand, rec.glove.sensor_segments))
    except (RecordingError, ValueError, PipelineError) as exc:
        print(f"glove-rehab reconstruct: {exc}", file=sys.stderr)
        return 2
    t_s = (out.device_timestamp_us - rec.device_timestamp_us[0]) * 1e-6
    arrays = {
        "t_s": t_s,
        "device_timestamp_us": out.device_timestamp_us,
        "joint_names": np.array(JOINT_NAMES),
        "angles_rad": out.angles_rad,
        "angles_sd_rad": out.angles_sd_rad,
        "source": np.array(str(args.inp)),
    }
    try:
        write_private(args.out, lambda f: np.savez_compressed(f, **arrays))
    except OSError as exc:
        print(f"glove-rehab reconstruct: cannot write {args.out}: {exc}", file=sys.stderr)
        return 1
    print(f"wrote {args.out}: {t_s.size} frames x 20 joints ({rec.glove.layout} layout, {rec.glove.n_imus} IMUs, "
          f"{side} hand)")
    return 0
