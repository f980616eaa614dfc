"""What a ``kill -9`` of a guided session costs: sessions killed at random, what the database kept.

Each trial runs a real ``glove-rehab session --headless`` on the cue-following simulated glove
(``sim://``, real time) in its own process and database, and kills it with SIGKILL: half the trials at a
random time of the session, half within a second after a "go" cue (where a cue once held up to a second
of frames back from the recorder: issue 14). Then it opens the database as the next run would and counts:

- the session is recovered as ``incomplete`` and the database passes ``integrity_check``;
- **seconds lost**: the stream's time at the kill (wall time since the session started reading, the glove's
  frames being paced at real time) minus the frames committed, in seconds. The recorder commits every
  250 ms, so about 0.25 s plus scheduling slack is what a kill may cost.

``glove-rehab bench kill [--kills 20] [--seed 0]`` prints one line per trial and the summary (max and median
seconds lost, integrity failures, sessions not recovered). Sessions run one at a time, at real time: about
ten seconds per trial.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from glove.cli.options import bounded_int

BATCH_S = 0.25  # the recorder's commit interval (assessment.storage.recorder)
_TIMEOUT_S = 180.0  # a trial that has not got to its kill by then is a failure, not a hang


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--kills", type=bounded_int(1, 1000), default=20, help="trials, each one session killed, 1-1000 "
                   "(default 20)")
    p.add_argument("--seed", type=bounded_int(0, 2**31 - 1), default=0,
                   help="random source of the kill times and patients")
    p.add_argument("--layout", default="reduced", choices=("reduced", "full"))
    p.add_argument("--json", action="store_true", help="print the results as one JSON object")


def _session_command(db: Path, seed: int, layout: str) -> list[str]:
    return [sys.executable, "-m", "app.cli", "session", "--headless", "--patient", f"Probe {seed}",
            "--protocol", "fist_clench", "--reps", "5", "--db", str(db),
            "--source", f"sim://?layout={layout}&seed={seed}"]


def _read_line(proc: subprocess.Popen, deadline: float) -> str:
    if time.monotonic() > deadline:
        raise TimeoutError("the session printed nothing for too long")
    line = proc.stdout.readline()
    if not line:
        raise RuntimeError(f"the session ended before it was killed: {proc.stderr.read().strip()[-300:]}")
    return line


def one_trial(workdir: Path, seed: int, layout: str, after_go: bool, rng: random.Random) -> dict:
    """Run one session, kill it, and read back what the database kept."""
    from assessment.storage import Database

    db_path = workdir / f"probe-{seed}.sqlite3"
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen(_session_command(db_path, seed, layout), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)
    try:
        deadline = time.monotonic() + _TIMEOUT_S
        while not _read_line(proc, deadline).startswith("session "):
            pass
        started = time.monotonic()  # begin() logs this line just before the first frame is read
        if after_go:
            go_wanted = rng.randrange(1, 4)
            seen = 0
            while seen < go_wanted:
                if " GO " in _read_line(proc, deadline):
                    seen += 1
            time.sleep(rng.uniform(0.0, 1.0))
        else:
            time.sleep(rng.uniform(2.0, 30.0))
        killed = time.monotonic()
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()
    with Database.open(db_path) as db:
        problems = db.integrity_check()
        recovered = list(db.recovered_sessions)
        sessions = db.sessions()
        s = sessions[-1]
        frames = db.frame_count(s.id)
        rate = s.rate_hz
    return {"seed": seed, "after_go": after_go, "killed_after_s": round(killed - started, 3),
            "frames": frames, "lost_s": round((killed - started) - frames / rate, 3),
            "integrity_ok": problems == [], "recovered_incomplete": recovered == [s.id] and s.status == "incomplete"}


def run_probe(kills: int, seed: int, layout: str) -> dict:
    rng = random.Random(seed)
    trials = []
    with tempfile.TemporaryDirectory(prefix="glove-rehab-kill-") as tmp:
        for k in range(kills):
            t = one_trial(Path(tmp), seed * 1000 + k, layout, after_go=k % 2 == 1, rng=rng)
            trials.append(t)
            print(f"  trial {k + 1:3d}: killed {t['killed_after_s']:6.2f} s in"
                  f"{' (after a go cue)' if t['after_go'] else ''}, {t['frames']} frames kept, lost "
                  f"{t['lost_s']:.2f} s, integrity {'ok' if t['integrity_ok'] else 'FAILED'}, "
                  f"{'recovered' if t['recovered_incomplete'] else 'NOT RECOVERED'}", file=sys.stderr, flush=True)
    lost = sorted(t["lost_s"] for t in trials)
    return {"kills": len(trials), "layout": layout,
            "integrity_failures": sum(not t["integrity_ok"] for t in trials),
            "not_recovered": sum(not t["recovered_incomplete"] for t in trials),
            "lost_s_max": lost[-1] if lost else None, "lost_s_median": lost[len(lost) // 2] if lost else None,
            "lost_over_batch": sum(x > BATCH_S + 0.1 for x in lost), "trials": trials}


def run(args: argparse.Namespace) -> int:
    res = run_probe(args.kills, args.seed, args.layout)
    if args.json:
        print(json.dumps(res))
        return 0
    print(f"kill -9 of a guided session (sim://, {res['layout']} layout, real time): {res['kills']} kills")
    print(f"  integrity failures {res['integrity_failures']}, sessions not recovered as incomplete "
          f"{res['not_recovered']}")
    print(f"  seconds lost: max {res['lost_s_max']:.2f}, median {res['lost_s_median']:.2f}; more than the "
          f"{BATCH_S:.2f} s batch + 0.1 s slack: {res['lost_over_batch']} of {res['kills']}")
    return 0
