"""``glove-rehab calibrate``: a glove's calibration from a recording of its calibration session."""

from __future__ import annotations

import argparse
import json
import sys


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--in", dest="inp", required=True, help="recording of the calibration session (.npz)")
    p.add_argument("--out", required=True, help="calibration file to write (.json)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def run(args: argparse.Namespace) -> int:
    from glove.calibration.session import calibrate_session, save_calibration
    from glove.files.recording import RecordingError, load
    from glove.hand_model.joints import segment_display_name

    try:
        rec = load(args.inp)
        report = calibrate_session(rec)
    except (RecordingError, ValueError) as exc:
        print(f"glove-rehab calibrate: {exc}", file=sys.stderr)
        return 2
    try:
        save_calibration(args.out, rec.glove, report.calibration)
    except OSError as exc:
        print(f"glove-rehab calibrate: cannot write {args.out}: {exc}", file=sys.stderr)
        return 1
    summary = {
        "out": str(args.out),
        "ok": report.ok,
        "still_periods_s": report.still_periods_s,
        "problems": list(report.problems),
        "imus": [
            {
                "segment": seg,
                "gyr_bias_dps": [round(float(x), 3) for x in (c.gyr.bias_rad_s * 57.29577951308232)],
                "acc_residual_m_s2": round(c.acc.residual_m_s2, 4),
                "mag_residual_uT": round(c.mag.residual_uT, 3),
                "mag_coverage": round(c.mag.coverage, 2),
            }
            for seg, c in zip(rec.glove.sensor_segments, report.calibration.imus)
        ],
    }
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"wrote {args.out}: {'good' if report.ok else 'repeat the steps below'}")
        for imu in summary["imus"]:
            print(f"  {segment_display_name(imu['segment']):<28} gyro bias {imu['gyr_bias_dps']} deg/s, accel residual "
                  f"{imu['acc_residual_m_s2']} m/s², field residual {imu['mag_residual_uT']} µT")
        for p in report.problems:
            print(f"  problem: {p}")
    return 0 if report.ok else 3
