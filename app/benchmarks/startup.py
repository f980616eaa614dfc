"""Start-up times of the command line (issue 18): wall time and peak memory of commands run as a user runs
them, one fresh process each.

``glove-rehab bench startup`` times ``--version``, ``history --json`` (on a database with sessions),
``session --help``, ``program show``, ``sync --status`` (no clinic server set up) and ``report`` (the PDF
written), each the best of ``--repeat`` runs (5), in a new Python process started the way ``glove-rehab`` is
(``python -m app.cli``, from the checkout being measured). Best of n, not the mean: on a shared machine the
other processes only ever add time, so the minimum is the figure that says what the code costs.

``--against REV`` measures the same commands beside it on the tree of git revision ``REV`` of this checkout
(``git archive`` into a temporary folder, run with the same interpreter): the ratio is what counts on a
noisy machine. The database is made once by ``session --headless`` on the simulator (``--sessions``,
``--reps``) unless ``--db`` gives one (with ``--patient``).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

from glove.cli.options import bounded_int

ROOT = Path(__file__).resolve().parents[2]  # the checkout this module belongs to
PATIENT = "Startup Bench"
TARGETS_S = {"--version": 0.3, "history --json": 0.5}  # issue 18
_TIMEOUT_S = 300.0


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--repeat", type=bounded_int(1, 1000), default=5, help="runs per command, the best kept (5)")
    p.add_argument("--against", metavar="REV", help="also time the git revision REV of this checkout")
    p.add_argument("--db", help="a session database to read (default: one made by session --headless)")
    p.add_argument("--patient", default=PATIENT, help="with --db: the patient whose history is read")
    p.add_argument("--sessions", type=bounded_int(1, 100), default=2, help="sessions made (2)")
    p.add_argument("--reps", type=bounded_int(1, 50), default=2, help="repetitions a session (2)")
    p.add_argument("--json", action="store_true", help="print the results as one JSON object")


def commands(db: str, patient: str, out_dir: Path) -> dict[str, list[str]]:
    """The commands timed, by name: the arguments after ``glove-rehab`` (``report`` writes into ``out_dir``)."""
    return {
        "--version": ["--version"],
        "history --json": ["history", "--patient", patient, "--db", db, "--json"],
        "session --help": ["session", "--help"],
        "program show": ["program", "show", "--patient", patient, "--db", db],
        "sync --status": ["sync", "--status", "--db", db],
        # The whole report, PDF written: matplotlib's PDF backend is most of it, and it is needed.
        "report": ["report", "--patient", patient, "--db", db, "--out", str(out_dir / "report.pdf")],
    }


_PEAK_MARK = "@@glove-rehab-peak-kib "
# ``python -m app.cli ARGV`` that also reports its own peak memory when it exits (a SystemExit included).
_LAUNCH = (
    "import atexit, runpy, sys\n"
    "def _peak():\n"
    "    try:\n"
    "        for line in open('/proc/self/status'):\n"
    "            if line.startswith('VmHWM:'):\n"
    f"                sys.stderr.write('\\n{_PEAK_MARK}' + line.split()[1] + '\\n')\n"
    "    except OSError:\n"
    "        pass\n"
    "atexit.register(_peak)\n"
    "sys.argv = ['glove-rehab', *sys.argv[1:]]\n"
    "runpy.run_module('app.cli', run_name='__main__', alter_sys=True)\n"
)


def run_once(argv: list[str], cwd: Path) -> tuple[float, float]:
    """Wall time (s) and peak resident memory (MiB) of one ``python -m app.cli ARGV`` run in ``cwd``.

    Raises
    ------
    RuntimeError
        When the command does not exit 0 (a figure of a failed command would mean nothing).
    """
    # The checkout's packages come first on sys.path (cwd), whatever is installed in the interpreter.
    env = dict(os.environ, PYTHONPATH=str(cwd))
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", _LAUNCH, *argv], cwd=cwd, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    # wait4: this child's own rusage (RUSAGE_CHILDREN would be the maximum over every child so far).
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    if proc.returncode != 0:
        raise RuntimeError(f"glove-rehab {' '.join(argv)} exited {proc.returncode} in {cwd}: {err.strip()[-300:]}")
    # The child's own high-water mark (VmHWM, from its /proc at exit). ru_maxrss also counts the parent's pages
    # the child held between fork and exec: run from a large process (pytest), it is the parent's size.
    peak = [line.split()[1] for line in err.splitlines() if line.startswith(_PEAK_MARK)]
    return wall, (float(peak[-1]) if peak else float(usage.ru_maxrss)) / 1024.0  # KiB -> MiB


def best_of(argv: list[str], cwd: Path, repeat: int) -> dict:
    """The fastest of ``repeat`` runs: ``{"wall_s", "rss_mib"}`` (the memory of that run)."""
    runs = [run_once(argv, cwd) for _ in range(max(1, repeat))]
    wall, rss = min(runs)
    return {"wall_s": wall, "rss_mib": rss}


def make_database(path: Path, sessions: int, reps: int) -> None:
    """Record ``sessions`` simulated fist-clench sessions of :data:`PATIENT` into ``path`` (the real command)."""
    for _ in range(sessions):
        subprocess.run([sys.executable, "-m", "app.cli", "session", "--headless", "--patient", PATIENT,
                        "--protocol", "fist_clench", "--reps", str(reps), "--source", "sim://?speed=max",
                        "--db", str(path)], cwd=ROOT, check=True, stdout=subprocess.DEVNULL, timeout=_TIMEOUT_S)


def extract_revision(rev: str, into: Path) -> Path:
    """The tree of git revision ``rev`` of this checkout, written under ``into`` (``git archive``)."""
    tar = into / "tree.tar"
    with open(tar, "wb") as f:
        subprocess.run(["git", "archive", "--format=tar", rev], cwd=ROOT, check=True, stdout=f)
    tree = into / "tree"
    with tarfile.open(tar) as t:
        t.extractall(tree, filter="data")
    tar.unlink()
    return tree


def run_bench(repeat: int = 5, against: str | None = None, db: str | None = None, patient: str = PATIENT,
              sessions: int = 2, reps: int = 2) -> dict:
    """Best-of-``repeat`` figures of every command of :func:`commands`, here and (``against``) at a revision."""
    with tempfile.TemporaryDirectory(prefix="glove-rehab-startup-") as tmp:
        tmp_path = Path(tmp)
        if db is None:
            db = str(tmp_path / "bench.sqlite3")
            patient = PATIENT
            make_database(Path(db), sessions, reps)
        trees = {"now": ROOT}
        if against:
            trees[against] = extract_revision(against, tmp_path)
        results = {}
        for name, argv in commands(db, patient, tmp_path).items():
            # Interleaved per command, so a burst of load on the machine hits both trees alike.
            results[name] = {label: best_of(argv, tree, repeat) for label, tree in trees.items()}
    return {"repeat": repeat, "against": against, "commands": results, "targets_s": TARGETS_S}


def run(args: argparse.Namespace) -> int:
    res = run_bench(args.repeat, args.against, args.db, args.patient, args.sessions, args.reps)
    if args.json:
        print(json.dumps(res))
        return 0
    print(f"start-up, best of {res['repeat']} fresh processes (wall time, peak memory)")
    for name, by_tree in res["commands"].items():
        now = by_tree["now"]
        line = f"  {name:<16} {now['wall_s']:6.3f} s {now['rss_mib']:6.0f} MiB"
        if name in TARGETS_S:
            line += f"  (target < {TARGETS_S[name]:.1f} s)"
        if args.against:
            old = by_tree[args.against]
            line += (f"   at {args.against}: {old['wall_s']:6.3f} s {old['rss_mib']:6.0f} MiB, "
                     f"{old['wall_s'] / now['wall_s']:.1f}x the time")
        print(line)
    return 0
