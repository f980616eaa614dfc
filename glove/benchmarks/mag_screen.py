"""How often the magnetometer screen flags real recordings (``bench magscreen``).

:class:`glove.orientation.mag_screen.MagScreen` on the BROAD trials (one real IMU, 286 Hz brought to 95 Hz as
``bench orientation`` does): the fraction of frames flagged as disturbed, which on the undisturbed trials is
the false-alarm rate and on the disturbed ones (tapping, a vibrating phone, a stationary magnet the sensor
passes, a magnet attached at 1 cm) how much of the trial it rejects. BROAD gives no calibrated field, so the
undisturbed trials stand for a calibration of that IMU in that lab: the field norm is the median norm over all
their samples and the residual the RMS of the norm about it (one figure for every trial, as one calibration of a
glove is used for all its sessions); the dip is each trial's median over its first ``--reference-s`` seconds
(the trials start at rest). The screen's settings are :class:`MagScreenSettings`' defaults, chosen on
simulated sessions, not on these trials.

``--timeit`` instead times :meth:`MagScreen.block` per call and per frame, compiled and numpy, on blocks of 1, 4
and 4000 frames of 6 and 12 IMUs (the live path's few frames, and a recording).
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from glove.cli.options import bounded_float


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--broad", default="../shared/data/broad", help="folder of BROAD .npz trials")
    p.add_argument("--reference-s", type=bounded_float(1.0, 60.0), default=5.0,
                   help="seconds at the start giving the reference norm and dip (default 5)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--timeit", action="store_true",
                   help="time MagScreen.block (compiled and numpy) on blocks of 1, 4 and 4000 frames instead")


def time_blocks(sizes=(1, 4, 4000), sensors=(6, 12), seconds: float = 0.3) -> list[dict]:
    """Microseconds per :meth:`MagScreen.block` call and per frame, compiled and numpy, the best of 5 timings of
    about ``seconds`` each, on a still sensor in a uniform field with noise (the cost does not depend on the data)."""
    import timeit

    from glove.orientation.mag_screen import MagScreen, MagScreenSettings, consensus_dip

    rng = np.random.default_rng(0)
    rows = []
    for n_sensors in sensors:
        for n in sizes:
            shape = (n, n_sensors, 3)
            gyr = 0.01 * rng.standard_normal(shape)
            acc = np.array([0.0, 0.0, 9.81]) + 0.05 * rng.standard_normal(shape)
            mag = np.array([20.0, 0.0, -40.0]) + 0.5 * rng.standard_normal(shape)
            row = {"imus": n_sensors, "frames": n}
            for compiled in (False, True):
                screen = MagScreen(np.full(n_sensors, 44.7), 100.0, MagScreenSettings(), compiled=compiled)
                screen.set_reference_dip(consensus_dip(screen.features(gyr, acc, mag), slice(0, n), 0.04))
                timer = timeit.Timer(lambda screen=screen, g=gyr, a=acc, m=mag: screen.block(g, a, m))
                number, _ = timer.autorange()
                number = max(1, int(number * seconds / 0.2))
                per_call = min(timer.repeat(5, number)) / number
                key = "compiled" if compiled else "numpy"
                row[key + "_us_call"] = 1e6 * per_call
                row[key + "_us_frame"] = 1e6 * per_call / n
            rows.append(row)
    return rows


def measure(folder, reference_s: float = 5.0) -> dict:
    """The pooled field and residual, and per trial the fraction of frames flagged (all, and moving only)."""
    from glove.benchmarks.broad import load_trial, trial_paths
    from glove.orientation.mag_screen import MagScreen, MagScreenSettings, consensus_dip

    settings = MagScreenSettings()
    out = {}
    trials = [load_trial(p) for p in trial_paths(folder)]
    clean = [np.linalg.norm(t.mag_uT, axis=-1) for t in trials if "undisturbed" in t.name]
    pooled = np.concatenate(clean) if clean else np.ones(1)
    field = float(np.median(pooled))
    residual = float(np.sqrt(np.mean((pooled - field) ** 2)))
    for t in trials:
        k = max(2, int(round(reference_s * t.rate_hz)))
        screen = MagScreen(np.array([field]), t.rate_hz, settings, np.array([residual]))
        gyr, acc, mag = (a[:, None, :] for a in (t.gyr_rad_s, t.acc_m_s2, t.mag_uT))
        feat = screen.features(gyr, acc, mag)
        screen.set_reference_dip(consensus_dip(feat, slice(0, k), screen.norm_band))
        flagged = screen.classify(feat)[:, 0]
        out[t.name] = {"flagged": round(float(flagged.mean()), 4),
                       "flagged_moving": round(float(flagged[t.movement].mean()), 4) if t.movement.any() else None,
                       "duration_s": round(t.mag_uT.shape[0] / t.rate_hz, 1)}
    return {"field_uT": round(field, 2), "residual_uT": round(residual, 2), "trials": out}


def run(args: argparse.Namespace) -> int:
    if args.timeit:
        rows = time_blocks()
        if args.json:
            print(json.dumps(rows))
            return 0
        print("MagScreen.block, us per call (per frame): numpy -> compiled")
        for r in rows:
            print(f"  {r['imus']:2d} IMUs, {r['frames']:4d} frames: {r['numpy_us_call']:9.1f} "
                  f"({r['numpy_us_frame']:7.2f}) -> {r['compiled_us_call']:8.1f} ({r['compiled_us_frame']:6.2f}), "
                  f"{r['numpy_us_call'] / r['compiled_us_call']:.0f}x")
        return 0
    res = measure(args.broad, args.reference_s)
    if not res["trials"]:
        print(f"bench magscreen: no BROAD trials in {args.broad}")
        return 2
    if args.json:
        print(json.dumps(res))
        return 0
    clean = [r["flagged"] for n, r in res["trials"].items() if "undisturbed" in n]
    print(f"magnetometer screen on BROAD, fraction of frames flagged (field {res['field_uT']:.1f} uT, residual "
          f"{res['residual_uT']:.2f} uT from the undisturbed trials;"
          f" dip from each trial's first {args.reference_s:g} s)")
    for name, r in res["trials"].items():
        moving = "" if r["flagged_moving"] is None else f", while moving {100 * r['flagged_moving']:5.1f} %"
        print(f"  {name:<45} {100 * r['flagged']:5.1f} %{moving}  ({r['duration_s']:.0f} s)")
    if clean:
        print(f"  false-alarm rate over the {len(clean)} undisturbed trials: mean {100 * np.mean(clean):.1f} %, "
              f"worst {100 * max(clean):.1f} %")
    return 0
