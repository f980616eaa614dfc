"""How the notes game's difficulty settings were chosen: ``glove-rehab bench game [--patients N] [--json]``.

The difficulty (:mod:`assessment.games.difficulty`) has two settings:
:data:`~assessment.games.difficulty.REACH_FRACTION` (the share of the patient's recent range a note asks
for) and :data:`~assessment.games.difficulty.TEMPO_SLACK` (the time allowed to close, in minimum-jerk
closings at the recent peak speed). A game should be hard enough to train and easy enough to come back
to: the aim is that a patient catches :data:`TARGET_RATE` of the notes (the "challenge point" of motor
learning, Guadagnoli & Lee 2004; rehabilitation games adapt to success rates in this region). The settings
are chosen so that, across patients of every impairment, the rate caught is as close to that aim as
possible, by leave-one-patient-out cross-validation:

1. each simulated patient (impairment spread from 0 to 0.8, each its own seed; the 6-IMU glove through the
   whole pipeline, from raw IMU counts) does one guided fist clench session, stored; its difficulty for
   every candidate setting is computed from that stored session, as the window does;
2. each plays a game at each candidate (the cue-following simulated patient: it answers the notes at its
   own reaction and speed, not knowing the settings); the rate caught is judged from the reconstructed
   joint angles;
3. for each patient held out, the candidate with the smallest mean squared distance to the aim over the
   *other* patients is chosen (ties: the harder one), and the held-out patient's rate at it is the held-out
   figure. The shipped settings are the choice over all patients.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

from glove.cli.options import bounded_int

TARGET_RATE = 0.8
REACH_FRACTIONS = (0.6, 0.7, 0.8, 0.9, 1.0)
TEMPO_SLACKS = (0.7, 1.0, 1.5)
IMPAIRMENT_RANGE = (0.0, 0.8)
HISTORY_REPS = 5


def candidates() -> list[tuple[float, float]]:
    return [(f, s) for f in REACH_FRACTIONS for s in TEMPO_SLACKS]


def _url(seed: int, impairment: float) -> str:
    return (f"sim://?layout=reduced&hand=right&seed={seed}&glove_seed=31&impairment={impairment:.3f}"
            "&speed=max")


def measure(n_patients: int, targets: int, grid=None) -> dict:
    """Every patient's rate caught at every candidate, and the cross-validated choice (module docstring)."""
    from assessment.games import GameSession, difficulty_for, recent_hand
    from assessment.games.play import play
    from assessment.protocols import load_protocol
    from assessment.session import GuidedSession
    from assessment.storage import Database
    from assessment.summaries import patient_sessions

    grid = candidates() if grid is None else list(grid)
    impairments = np.linspace(*IMPAIRMENT_RANGE, n_patients)
    rates = np.full((n_patients, len(grid)), np.nan)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp, Database.open(Path(tmp) / "bench.sqlite3") as db:
        patients = []
        for i, imp in enumerate(impairments):
            pid = db.add_patient(f"Patient {i}")
            url = _url(500 + i, float(imp))
            play(GuidedSession(db, pid, load_protocol("fist_clench", HISTORY_REPS), url, hand="right"))
            recent = recent_hand(patient_sessions(db, pid), "right")
            patients.append({"impairment": float(imp), "seed": 500 + i,
                             "range_deg": float(np.degrees(recent.range_rad)),
                             "peak_speed_deg_s": float(np.degrees(recent.peak_speed_rad_s)),
                             "reaction_s": float(recent.reaction_s)})
            for k, (fraction, slack) in enumerate(grid):
                d = difficulty_for(recent, reach_fraction=fraction, tempo_slack=slack)
                game = play(GameSession(db, pid, d, url, targets=targets, hand="right"))
                s = game.judge.score
                rates[i, k] = s.caught / s.targets if s.targets else np.nan
    folds = []
    for i in range(n_patients):
        train = np.delete(rates, i, axis=0)
        k = _choose(train, grid)
        folds.append({"held_out": i, "choice": list(grid[k]), "rate": float(rates[i, k])})
    k_all = _choose(rates, grid)
    held = np.array([f["rate"] for f in folds])
    return {
        "target_rate": TARGET_RATE, "targets_per_game": targets, "patients": patients,
        "candidates": [list(c) for c in grid], "rates": rates.tolist(), "folds": folds,
        "held_out_rate_mean": float(np.mean(held)), "held_out_rate_min": float(np.min(held)),
        "held_out_rate_max": float(np.max(held)),
        "held_out_mean_abs_error": float(np.mean(np.abs(held - TARGET_RATE))),
        "chosen": {"reach_fraction": grid[k_all][0], "tempo_slack": grid[k_all][1],
                   "in_sample_rates": rates[:, k_all].tolist()},
        "seconds": time.perf_counter() - t0,
    }


def _choose(rates: np.ndarray, grid) -> int:
    """The candidate closest to the aim over ``rates`` (patients x candidates); ties: the larger fraction,
    then the shorter time (the harder game)."""
    cost = np.nanmean((rates - TARGET_RATE) ** 2, axis=0)
    order = sorted(range(len(grid)), key=lambda k: (round(float(cost[k]), 9), -grid[k][0], grid[k][1]))
    return order[0]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--patients", type=bounded_int(3, 40), default=8,
                   help="simulated patients, impairment 0 to 0.8, 3-40 (default 8)")
    p.add_argument("--targets", type=bounded_int(3, 30), default=6, help="notes per game, 3-30 (default 6)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def run(args: argparse.Namespace) -> int:
    r = measure(args.patients, args.targets)
    if args.json:
        print(json.dumps(r))
        return 0
    grid = [tuple(c) for c in r["candidates"]]
    print(f"notes game difficulty: {len(r['patients'])} simulated patients (6-IMU glove, whole pipeline), "
          f"{r['targets_per_game']} notes a game, aim: {100 * r['target_rate']:.0f} % caught")
    print("rate caught per patient (rows) and candidate (reach fraction / tempo slack):")
    print(f"{'impair':>6} {'range':>6} {'peak':>6}  " + " ".join(f"{f:.1f}/{s:.1f}" for f, s in grid))
    for p, row in zip(r["patients"], r["rates"]):
        print(f"{p['impairment']:>6.2f} {p['range_deg']:>5.0f}° {p['peak_speed_deg_s']:>5.0f}°/s  "
              + " ".join(f"{100 * x:>6.0f}%" for x in row))
    for f in r["folds"]:
        print(f"  held out patient {f['held_out']}: chose {f['choice'][0]:.1f} / {f['choice'][1]:.1f}, "
              f"caught {100 * f['rate']:.0f} %")
    print(f"held-out rate caught: mean {100 * r['held_out_rate_mean']:.0f} % (range {100 * r['held_out_rate_min']:.0f}"
          f"-{100 * r['held_out_rate_max']:.0f} %), mean distance to the aim {100 * r['held_out_mean_abs_error']:.0f} "
          "points")
    c = r["chosen"]
    print(f"chosen over all patients: reach fraction {c['reach_fraction']:.1f}, tempo slack {c['tempo_slack']:.1f} "
          f"({r['seconds']:.0f} s)")
    return 0
