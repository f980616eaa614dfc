"""The whole pipeline's speed: reprocessing a long recording, and the latency of one live frame.

Part of ``glove-rehab bench throughput``. A simulated session (fist clenches, both layouts) is reprocessed
at once (``glove.pipeline.reconstruct``: calibration, orientation, alignment, joint solver), and fed frame by
frame as the live worker does; the live latency is that of one ``Pipeline.feed`` call for one frame, after
the reference pose (whose one-time catch-up of held-back frames is reported apart). The live latency is
measured twice, side by side: with the machine as it is, and with the other core deliberately busy (a
spinning process the bench starts on another CPU than its own and stops afterwards), as when a live session
shares a laptop with a video call. Beside each wall-clock latency, the CPU time of the same calls: on a
shared machine a p99 far above the CPU's p99 is time the core was given to another process.

The live run comes first: it loads the compiled kernels (as a live session does before its first frame,
``glove.solver.load_compiled_code``), so that the batch figure, the best of ``repeat`` runs, measures the
reprocessing and not numba's cache. This module imports nothing of the project at its top: ``bench throughput
--against REV`` runs it on an older checkout of the project (:mod:`glove.benchmarks.against`).
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

import numpy as np

TARGET_REPROCESS_S = 10.0  # a 10-minute 100 Hz reduced-layout recording (issue 4)
TARGET_LIVE_P99_MS = 2.0  # with the other core busy (issue 18)
TARGET_BATCH_FRAMES_PER_S = 100_000.0  # both layouts, 1000x real time at 100 Hz (issue 18)


_SPIN = """
import os, sys, time
seconds, cpu = float(sys.argv[1]), int(sys.argv[2])
if cpu >= 0 and hasattr(os, "sched_setaffinity"):
    os.sched_setaffinity(0, {cpu})
stop, x = time.monotonic() + seconds, 0
while time.monotonic() < stop:
    x += 1
"""


class OtherCoreLoad:
    """A spinning process on another CPU than this one, while the ``with`` block runs (at most ``limit_s``).

    A plain interpreter running a few lines (not ``multiprocessing``: the bench may run from a file executed
    by path, whose functions a spawned child could not import)."""

    def __init__(self, limit_s: float = 600.0) -> None:
        self.limit_s = limit_s
        self.cpu: int | None = None
        self._proc: subprocess.Popen | None = None
        self._affinity: set[int] | None = None

    def __enter__(self) -> "OtherCoreLoad":
        if hasattr(os, "sched_getaffinity"):
            self._affinity = set(os.sched_getaffinity(0))
            mine = sorted(self._affinity)
            if len(mine) > 1:
                # Measure on the first CPU, load the second: "the other core" is then literally the other one.
                os.sched_setaffinity(0, {mine[0]})
                self.cpu = mine[1]
        cpu = -1 if self.cpu is None else self.cpu
        self._proc = subprocess.Popen([sys.executable, "-c", _SPIN, str(self.limit_s), str(cpu)])
        time.sleep(0.2)  # let it start spinning before the measurement does
        return self

    def __exit__(self, *exc) -> None:
        self._proc.terminate()
        self._proc.wait(5.0)
        if self.cpu is not None:
            os.sched_setaffinity(0, self._affinity)


def _live_latency(rec, hand, cal, n_live: int) -> tuple[list[float], float, list[float]]:
    """Seconds of each one-frame ``Pipeline.feed`` after the reference, the reference's catch-up, and the CPU
    seconds of each such call (this thread's: what the pipeline itself costs, without the time another process
    held the core)."""
    from glove.pipeline import Pipeline
    from glove.solver import solver_for_layout

    p = Pipeline(rec.glove, hand, cal, solver=solver_for_layout(hand, rec.glove.sensor_segments))
    lat, cpu, catch_up = [], [], 0.0
    for k in range(n_live):
        t0, c0 = time.perf_counter(), time.thread_time()
        emitted = p.feed(rec.raw_gyr[k : k + 1], rec.raw_acc[k : k + 1], rec.raw_mag[k : k + 1],
                         rec.imu_status[k : k + 1], rec.device_timestamp_us[k : k + 1])
        dt, dc = time.perf_counter() - t0, time.thread_time() - c0
        if emitted.frame_index.size > 1:
            catch_up = dt  # the frames held back during the reference pose, once
        elif emitted.frame_index.size == 1:
            lat.append(dt)
            cpu.append(dc)
    return lat, catch_up, cpu


def _summary_ms(lat: list[float]) -> dict:
    return {"median": float(np.median(lat) * 1e3), "p99": float(np.percentile(lat, 99) * 1e3)}


def _session(layout: str, minutes: float, rate_hz: float):
    from glove.calibration.session import calibrate_session
    from glove.simulator.scenario import Scenario, run_scenario

    cal = calibrate_session(run_scenario(Scenario(motion="calibration", layout=layout, seed=1,
                                                  glove_seed=7))).calibration
    reps = max(1, int(minutes * 60 / 4.6))  # a healthy fist clench takes about 4.6 s with its rest
    rec = run_scenario(Scenario(motion="fist_clench", layout=layout, reps=reps, seed=2, glove_seed=7, rate_hz=rate_hz))
    return rec, cal


def measure_pipeline(minutes: float = 10.0, live_seconds: float = 30.0, rate_hz: float = 100.0,
                     repeat: int = 1) -> dict:
    """Reprocessing time (best of ``repeat``) and live latency for both layouts (see the module docstring)."""
    from glove.hand_model.hand import hand_from_size
    from glove.pipeline import reconstruct
    from glove.solver import solver_for_layout

    hand = hand_from_size(180.0)
    out = {}
    for layout in ("reduced", "full"):
        rec, cal = _session(layout, minutes, rate_hz)
        n_live = min(rec.n_frames, int(live_seconds * rate_hz))
        lat, catch_up, cpu = _live_latency(rec, hand, cal, n_live)
        with OtherCoreLoad() as load:
            lat_loaded, _, _ = _live_latency(rec, hand, cal, n_live)
        batch_s = batch_cpu_s = float("inf")
        for _ in range(max(1, repeat)):
            t0, c0 = time.perf_counter(), time.process_time()
            res = reconstruct(rec, hand, cal, solver=solver_for_layout(hand, rec.glove.sensor_segments))
            batch_s = min(batch_s, time.perf_counter() - t0)
            # CPU time as well: on a shared machine it leaves out the time others held the core.
            batch_cpu_s = min(batch_cpu_s, time.process_time() - c0)
            assert res.angles_rad.shape[0] == rec.n_frames
        out[layout] = {
            "recording_s": rec.n_frames / rate_hz,
            "frames": rec.n_frames,
            "batch_s": batch_s,
            "batch_frames_per_s": rec.n_frames / batch_s,
            "batch_cpu_s": batch_cpu_s,
            "batch_frames_per_cpu_s": rec.n_frames / max(batch_cpu_s, 1e-9),
            "live_frames_per_s": 1.0 / float(np.mean(lat)),
            "live_latency_ms": _summary_ms(lat),
            "live_latency_other_core_busy_ms": _summary_ms(lat_loaded),
            "live_cpu_ms": _summary_ms(cpu),
            "load_cpu": load.cpu,
            "reference_catch_up_ms": catch_up * 1e3,
        }
    scale = (10.0 * 60.0 * rate_hz) / out["reduced"]["frames"]
    out["reduced_10_min_reprocess_s"] = out["reduced"]["batch_s"] * scale
    out["targets"] = {"reduced_10_min_reprocess_s": TARGET_REPROCESS_S, "live_p99_ms": TARGET_LIVE_P99_MS,
                      "batch_frames_per_s": TARGET_BATCH_FRAMES_PER_S}
    return out


def print_pipeline(result: dict) -> None:
    print("whole pipeline (calibration, orientation, alignment, joint solver), one core:")
    for layout in ("reduced", "full"):
        r = result[layout]
        lat, busy = r["live_latency_ms"], r["live_latency_other_core_busy_ms"]
        print(f"  {layout:<8} batch {r['recording_s']:.0f} s of recording in {r['batch_s']:.2f} s "
              f"({r['batch_frames_per_s']:,.0f} frames/s, target {TARGET_BATCH_FRAMES_PER_S:,.0f}; "
              f"{r['batch_frames_per_cpu_s']:,.0f} per CPU-second); "
              f"live {r['live_frames_per_s']:,.0f} frames/s, latency "
              f"median {lat['median']:.2f} ms, p99 {lat['p99']:.2f} ms; with the other core busy median "
              f"{busy['median']:.2f} ms, p99 {busy['p99']:.2f} ms (target < {TARGET_LIVE_P99_MS:g} ms); "
              f"CPU per frame median {r['live_cpu_ms']['median']:.2f} ms, p99 {r['live_cpu_ms']['p99']:.2f} ms; "
              f"reference catch-up {r['reference_catch_up_ms']:.0f} ms once")
    print(f"  a 10-minute 100 Hz reduced-layout recording reprocesses in {result['reduced_10_min_reprocess_s']:.1f} s "
          f"(target < {TARGET_REPROCESS_S:g} s)")
