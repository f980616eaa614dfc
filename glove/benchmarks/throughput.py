"""``glove-rehab bench throughput``: IMU samples per second through the filter for a glove streaming at 100 Hz.

A simulated glove (:func:`glove.orientation.synthetic.glove_recording`: 12 IMUs turning smoothly in a clean
field) is run through the batch path (``estimate`` over the whole recording, all sensors at once) and the
per-frame path (``OrientationFilter.update`` once per frame, as the live pipeline does), each with both backends
of the filter loop (numba, compiled, and numpy, the reference; see :func:`glove.orientation.filter.resolve_backend`)
and, when installed, through imufusion called from Python (one ``Ahrs`` per IMU, one call per sample). One core,
best of ``--repeat`` runs; the paths take turns within each round, so that a busy machine slows them alike and
their ratios stay meaningful. The per-frame path also reports its latency (one ``update()`` call for the whole
glove: median and 99th percentile), and the numba backend the cost of its first call in this process (loading
the compiled loop from numba's cache, or compiling it when there is none). An IMU sample is one gyroscope +
accelerometer + magnetometer triple.

``--against REV`` measures git commit REV the same way (:mod:`glove.benchmarks.against`) and prints every
figure beside this checkout's with the ratio: on a shared machine the ratios, and the batch figures per
CPU-second, are what to compare.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
import time
from typing import Callable

import numpy as np

from glove.benchmarks.pipeline_throughput import measure_pipeline, print_pipeline
from glove.cli.options import bounded_float, bounded_int
from glove.orientation import OrientationFilter, estimate
from glove.orientation.filter import numba_available
from glove.orientation.synthetic import SyntheticRecording, glove_recording
from glove.ranges import RATE_RANGE_HZ


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``bench throughput``."""
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--sensors", type=bounded_int(1, 64), default=12,
                        help="IMUs in the glove (default %(default)s)")
    parser.add_argument("--rate", type=bounded_float(*RATE_RANGE_HZ), default=100.0,
                        help="sample rate, Hz (default %(default)s)")
    parser.add_argument("--seconds", type=bounded_float(0.0, 3600.0, low_open=True), default=30.0,
                        help="recording length, s (default %(default)s)")
    parser.add_argument("--repeat", type=bounded_int(1, 100), default=3,
                        help="runs per path, best kept (default %(default)s)")
    parser.add_argument("--pipeline-minutes", type=bounded_float(0.0, 30.0, low_open=True), default=10.0,
                        help="length of the session the whole pipeline reprocesses, min (default %(default)s)")
    parser.add_argument("--no-pipeline", action="store_true", help="measure the orientation filter only")
    parser.add_argument("--against", metavar="REV", default=None,
                        help="also measure git commit REV the same way (in a subprocess, from a checkout of its own) "
                             "and print the figures side by side with their ratios, e.g. --against HEAD~3")


def _per_frame(rec: SyntheticRecording, backend: str, latencies: list[float]) -> None:
    n, s = rec.gyr_rad_s.shape[:2]
    f = OrientationFilter(s, rec.rate_hz, backend=backend)
    clock = time.perf_counter
    latencies.clear()
    for k in range(n):
        t0 = clock()
        f.update(rec.gyr_rad_s[k], rec.acc_m_s2[k], rec.mag_uT[k])
        latencies.append(clock() - t0)


def _batch_numpy_inputs(rec: SyntheticRecording) -> None:
    f = OrientationFilter(rec.gyr_rad_s.shape[1], rec.rate_hz, backend="numba")
    f.compiled_inputs = False
    f.run(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT)


def _imufusion(rec: SyntheticRecording) -> None:
    import imufusion

    n, s = rec.gyr_rad_s.shape[:2]
    filters = []
    for _ in range(s):
        settings = imufusion.AhrsSettings()
        settings.convention = imufusion.CONVENTION_ENU
        settings.sample_rate = rec.rate_hz
        ahrs = imufusion.Ahrs()
        ahrs.set_settings(settings)
        filters.append(ahrs)
    gyr = np.degrees(rec.gyr_rad_s)
    acc = rec.acc_m_s2 / 9.81
    mag = rec.mag_uT
    for k in range(n):
        for i, ahrs in enumerate(filters):
            ahrs.update(gyr[k, i], acc[k, i], mag[k, i])
            ahrs.get_quaternion()


def _numba_first_call_s(rec: SyntheticRecording) -> float:
    """Seconds from nothing numba-related loaded to the first two-frame run done (import, cache load or compile)."""
    t0 = time.perf_counter()
    OrientationFilter(rec.gyr_rad_s.shape[1], rec.rate_hz, backend="numba").run(
        rec.gyr_rad_s[:2], rec.acc_m_s2[:2], rec.mag_uT[:2]
    )
    return time.perf_counter() - t0


def measure(n_sensors: int, rate_hz: float, seconds: float, repeat: int) -> dict:
    """IMU-samples/s of each path and backend, per-frame latency and numba's first-call cost.

    ``imu_samples_per_s`` holds ``batch`` and ``per_frame`` for the default backend (``default_backend``),
    ``imufusion`` when installed, and ``batch_<backend>`` / ``per_frame_<backend>`` for every available backend;
    ``per_frame_latency_us`` holds ``{"median": ..., "p99": ...}`` per backend; ``ratios`` compares them.
    """
    n = int(round(seconds * rate_hz))
    if n < 2 or n_sensors < 1:
        raise ValueError("need at least two frames and one sensor")
    rec = glove_recording(n, n_sensors, rate_hz)
    samples = n * n_sensors
    default = OrientationFilter(n_sensors, rate_hz).backend
    backends = ["numba", "numpy"] if numba_available() else ["numpy"]
    first_call_s = _numba_first_call_s(rec) if "numba" in backends else None

    latencies: dict[str, list[float]] = {b: [] for b in backends}
    best_latencies: dict[str, list[float]] = {}
    paths: dict[str, Callable[[], object]] = {}
    for b in backends:
        paths[f"batch_{b}"] = lambda b=b: estimate(rec.gyr_rad_s, rec.acc_m_s2, rec.mag_uT, rate_hz, backend=b)
    if "numba" in backends:
        # The previous implementation, side by side: the compiled loop after the input screening in numpy.
        paths["batch_numba_numpy_inputs"] = lambda: _batch_numpy_inputs(rec)
    for b in backends:
        paths[f"per_frame_{b}"] = lambda b=b: _per_frame(rec, b, latencies[b])
    if importlib.util.find_spec("imufusion"):
        paths["imufusion"] = lambda: _imufusion(rec)
    best = {name: np.inf for name in paths}
    for _ in range(max(1, repeat)):
        for name, fn in paths.items():
            t0 = time.perf_counter()
            fn()
            elapsed = time.perf_counter() - t0
            if elapsed < best[name]:
                best[name] = elapsed
                if name.startswith("per_frame_"):
                    b = name.removeprefix("per_frame_")
                    best_latencies[b] = list(latencies[b])
    rates = {name: samples / t for name, t in best.items()}
    rates = {"batch": rates[f"batch_{default}"], "per_frame": rates[f"per_frame_{default}"], **rates}
    latency_us = {
        b: {"median": float(np.median(v) * 1e6), "p99": float(np.percentile(v, 99) * 1e6)}
        for b, v in best_latencies.items()
    }
    ratios = {}
    if "numba" in backends:
        ratios["batch numba/numpy"] = rates["batch_numba"] / rates["batch_numpy"]
        ratios["batch compiled/numpy input screening"] = rates["batch_numba"] / rates["batch_numba_numpy_inputs"]
        ratios["per_frame numba/numpy"] = rates["per_frame_numba"] / rates["per_frame_numpy"]
    if "imufusion" in rates:
        ratios["batch/imufusion"] = rates["batch"] / rates["imufusion"]
    return {
        "sensors": n_sensors,
        "rate_hz": rate_hz,
        "frames": n,
        "default_backend": default,
        "backends": backends,
        "imu_samples_per_s": rates,
        "realtime_factor": {name: r / (n_sensors * rate_hz) for name, r in rates.items()},
        "per_frame_latency_us": latency_us,
        "numba_first_call_s": first_call_s,
        "ratios": ratios,
    }


def run(args: argparse.Namespace) -> int:
    """Run the benchmark and print its figures; 0 on success."""
    orientation = {"n_sensors": args.sensors, "rate_hz": args.rate, "seconds": args.seconds, "repeat": args.repeat}
    pipeline = None if args.no_pipeline else {"minutes": args.pipeline_minutes, "rate_hz": args.rate,
                                              "repeat": args.repeat}
    before = None
    if args.against:
        from glove.benchmarks.against import AgainstError, measure_against, speedups

        try:
            before = measure_against(args.against, orientation, pipeline)
        except AgainstError as exc:
            print(f"glove-rehab bench throughput: {exc}", file=sys.stderr)
            return 2
    result = measure(**orientation)
    if pipeline is not None:
        result["pipeline"] = measure_pipeline(**pipeline)
    if before is not None:
        result["against"] = {"rev": before["rev"], "commit": before["commit"], "result": before,
                             "ratios": speedups(result, before)}
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(
        f"{result['sensors']} IMUs at {result['rate_hz']:g} Hz, {result['frames']} frames, one core, best of "
        f"{args.repeat} (paths interleaved); default backend: {result['default_backend']}"
    )
    rates, realtime = result["imu_samples_per_s"], result["realtime_factor"]
    print(f"  {'path':<10} {'backend':<9} {'IMU-samples/s':>14} {'x real time':>12}   per-frame latency")
    for path in ("batch", "per_frame"):
        for b in result["backends"]:
            name = f"{path}_{b}"
            line = f"  {path:<10} {b:<9} {rates[name]:>14,.0f} {realtime[name]:>11,.0f}x"
            if path == "per_frame" and b in result["per_frame_latency_us"]:
                lat = result["per_frame_latency_us"][b]
                line += f"   median {lat['median']:,.0f} us, p99 {lat['p99']:,.0f} us"
            print(line)
    if "batch_numba_numpy_inputs" in rates:
        print(f"  {'batch':<10} {'numba':<9} {rates['batch_numba_numpy_inputs']:>14,.0f} "
              f"{realtime['batch_numba_numpy_inputs']:>11,.0f}x   inputs screened in numpy (before)")
    if "imufusion" in rates:
        print(f"  {'imufusion':<10} {'C':<9} {rates['imufusion']:>14,.0f} {realtime['imufusion']:>11,.0f}x")
    if result["ratios"]:
        print("  ratios: " + ", ".join(f"{k} {v:.2f}" for k, v in result["ratios"].items()))
    if result["numba_first_call_s"] is not None:
        first = result["numba_first_call_s"]
        print(f"  numba first call in this process (import + cache load or compile): {first:.2f} s")
    else:
        print("  numba is not installed: numpy backend only")
    if "pipeline" in result:
        print_pipeline(result["pipeline"])
    if before is not None:
        from glove.benchmarks.against import print_side_by_side

        print_side_by_side(result, before)
    return 0
