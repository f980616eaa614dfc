"""``bench throughput --against REV``: the same measurement of an older commit, side by side with this one.

On a shared machine a speed figure alone says little (the same code runs 1.5x slower when someone else
compiles); the ratio between two implementations measured the same way, one after the other, holds. The
older commit is unpacked with ``git archive`` into a folder of its own (kept in the temporary directory, one
per commit, so that its numba cache survives from one run to the next) and measured in a subprocess started
there, whose imports find that commit's packages first. The measuring code is this checkout's
(:mod:`glove.benchmarks.throughput` and :mod:`glove.benchmarks.pipeline_throughput`, executed by path), so both
sides are measured by the same loops; it calls only what both commits have (``glove.pipeline.reconstruct``,
``Pipeline.feed``, ``solver_for_layout``, the orientation filter, the simulator).
"""

from __future__ import annotations

import io
import json
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

_ROOT = Path(__file__).resolve().parents[2]

_RUN = """
import json, runpy, sys
sys.path.insert(0, sys.argv[1])
throughput = runpy.run_path(sys.argv[2])
pipeline = runpy.run_path(sys.argv[3])
kwargs = json.loads(sys.argv[4])
out = throughput["measure"](**kwargs["orientation"])
if kwargs["pipeline"] is not None:
    out["pipeline"] = pipeline["measure_pipeline"](**kwargs["pipeline"])
print("RESULT " + json.dumps(out))
"""


class AgainstError(RuntimeError):
    """The older commit could not be checked out or measured; the message says why."""


def checkout(rev: str) -> tuple[str, Path]:
    """The full hash of ``rev`` and a folder holding its files (unpacked once per commit)."""
    try:
        sha = subprocess.run(["git", "-C", str(_ROOT), "rev-parse", "--verify", f"{rev}^{{commit}}"], check=True,
                             capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError) as exc:
        raise AgainstError(f"--against {rev}: not a commit of the git checkout at {_ROOT} ({exc})") from exc
    folder = Path(tempfile.gettempdir()) / "glove-rehab-against" / sha
    complete = folder / ".unpacked"  # written last: a folder without it was interrupted, unpack again
    if not complete.exists():
        folder.mkdir(parents=True, exist_ok=True)
        archive = subprocess.run(["git", "-C", str(_ROOT), "archive", sha], check=True, capture_output=True).stdout
        with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
            tar.extractall(folder, filter="data")
        complete.write_text(sha + "\n")
    return sha, folder


def measure_against(rev: str, orientation: dict, pipeline: dict | None) -> dict:
    """The figures of :func:`glove.benchmarks.throughput.measure` (keyword arguments ``orientation``) and, unless
    None, of :func:`~glove.benchmarks.pipeline_throughput.measure_pipeline` (``pipeline``), at commit ``rev``."""
    sha, folder = checkout(rev)
    here = Path(__file__).resolve().parent
    args = [sys.executable, "-c", _RUN, str(folder), str(here / "throughput.py"), str(here / "pipeline_throughput.py"),
            json.dumps({"orientation": orientation, "pipeline": pipeline})]
    done = subprocess.run(args, cwd=folder, capture_output=True, text=True)
    lines = [line for line in done.stdout.splitlines() if line.startswith("RESULT ")]
    if done.returncode != 0 or not lines:
        raise AgainstError(f"measuring {rev} ({sha[:10]}) failed:\n{done.stderr[-2000:]}")
    out = json.loads(lines[-1].removeprefix("RESULT "))
    out["rev"] = rev
    out["commit"] = sha
    return out


_BUSY = "live_latency_other_core_busy_ms"
#: (label, path into the result, True when larger is better) of the figures shown side by side.
FIGURES = (
    ("orientation batch, numba (IMU-samples/s)", ("imu_samples_per_s", "batch_numba"), True),
    ("orientation per frame, numba (IMU-samples/s)", ("imu_samples_per_s", "per_frame_numba"), True),
    ("orientation per-frame latency p99 (us)", ("per_frame_latency_us", "numba", "p99"), False),
    ("reduced batch (frames/s)", ("pipeline", "reduced", "batch_frames_per_s"), True),
    ("full batch (frames/s)", ("pipeline", "full", "batch_frames_per_s"), True),
    ("reduced batch (frames per CPU-second)", ("pipeline", "reduced", "batch_frames_per_cpu_s"), True),
    ("full batch (frames per CPU-second)", ("pipeline", "full", "batch_frames_per_cpu_s"), True),
    ("reduced live median (ms)", ("pipeline", "reduced", "live_latency_ms", "median"), False),
    ("reduced live p99 (ms)", ("pipeline", "reduced", "live_latency_ms", "p99"), False),
    ("reduced live median, other core busy (ms)", ("pipeline", "reduced", _BUSY, "median"), False),
    ("reduced live p99, other core busy (ms)", ("pipeline", "reduced", _BUSY, "p99"), False),
    ("full live p99, other core busy (ms)", ("pipeline", "full", _BUSY, "p99"), False),
    ("reduced live CPU per frame, median (ms)", ("pipeline", "reduced", "live_cpu_ms", "median"), False),
    ("reduced live CPU per frame, p99 (ms)", ("pipeline", "reduced", "live_cpu_ms", "p99"), False),
    ("full live CPU per frame, median (ms)", ("pipeline", "full", "live_cpu_ms", "median"), False),
)


def _get(result: dict, path: tuple[str, ...]):
    for key in path:
        if not isinstance(result, dict) or key not in result:
            return None
        result = result[key]
    return result


def speedups(now: dict, before: dict) -> dict[str, float]:
    """Each figure of :data:`FIGURES` both sides have: how many times better now (> 1: faster now)."""
    out = {}
    for label, path, larger_better in FIGURES:
        a, b = _get(now, path), _get(before, path)
        if a is not None and b is not None and a > 0 and b > 0:
            out[label] = a / b if larger_better else b / a
    return out


def print_side_by_side(now: dict, before: dict) -> None:
    print(f"side by side with {before['rev']} ({before['commit'][:10]}), measured one after the other by the same "
          "code (ratio > 1: better now):")
    print(f"  {'figure':<42} {'now':>12} {'before':>12} {'ratio':>7}")
    ratios = speedups(now, before)
    for label, path, _ in FIGURES:
        a, b = _get(now, path), _get(before, path)
        if a is None or b is None:
            continue
        print(f"  {label:<42} {a:>12,.2f} {b:>12,.2f} {ratios.get(label, float('nan')):>6.2f}x")
