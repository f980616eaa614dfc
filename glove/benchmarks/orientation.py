"""``glove-rehab bench orientation``: our default filter on every BROAD trial, beside the open filters installed.

Scores exactly as BROAD does (:func:`glove.benchmarks.broad.score`) and prints per-trial and mean total, heading
and inclination RMSE in degrees. Then the cross-validated figure (:mod:`glove.benchmarks.crossval`): our filter's
settings, and VQF's, chosen on the other trials and scored on the held-out one (leave-one-trial-out, and
leave-one-group-out by kind of trial); the mean of the held-out scores is the figure to compare, since the
per-trial table scores settings on trials they were checked on. The trials are run at 285.71 /
``--decimation`` Hz; the default, 3 (95.2 Hz), is the rate a glove streams at (about 100 Hz) and the rate the
reference figures in ``data/README.md`` were measured at. ``--decimation 1`` runs the native rate.
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from pathlib import Path

import numpy as np

from glove.benchmarks import broad, crossval, reference_filters
from glove.cli.options import bounded_int
from glove.datasets.shared_data import expected_shared_data_dir
from glove.orientation import DEFAULT_SETTINGS, OrientationSettings, estimate

OURS = "ours"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``bench orientation``."""
    parser.add_argument(
        "--data",
        type=Path,
        default=None,
        help="folder of BROAD .npz trials (default: the shared data folder's broad/)",
    )
    parser.add_argument("--json", action="store_true", help="print the results as JSON instead of a table")
    parser.add_argument(
        "--decimation",
        type=bounded_int(1, 30),
        default=broad.DEFAULT_DECIMATION,
        help="run at 285.71/D Hz (default %(default)s: 95.2 Hz, a glove's rate)",
    )
    parser.add_argument(
        "--observation",
        choices=("vector", "euler"),
        default=None,
        help="observation model of our filter (default: the settings' default)",
    )
    parser.add_argument("--no-reference", action="store_true", help="run our filter only")
    parser.add_argument(
        "--no-cv", action="store_true", help="skip the cross-validated figure (it runs every candidate setting, ~1 min)"
    )


def evaluate(folder: Path, decimation: int, settings: OrientationSettings | None, with_reference: bool) -> dict:
    """Scores of every filter on every trial of ``folder``.

    Returns
    -------
    ``{"rate_hz": ..., "filters": [...], "trials": {name: {filter: {"total_deg", "heading_deg",
    "inclination_deg"}}}, "mean": {filter: {...}}, "seconds": {filter: s}}``
    """
    paths = broad.trial_paths(folder)
    if not paths:
        raise FileNotFoundError(f"no .npz trials in {folder}")
    runners = {OURS: None}
    if with_reference:
        runners.update(reference_filters.available())
    trials: dict[str, dict[str, dict[str, float]]] = {}
    seconds = {name: 0.0 for name in runners}
    rate = None
    for path in paths:
        trial = broad.load_trial(path, decimation)
        rate = trial.rate_hz
        row = {}
        for name, runner in runners.items():
            t0 = time.perf_counter()
            if runner is None:
                q = estimate(trial.gyr_rad_s, trial.acc_m_s2, trial.mag_uT, trial.rate_hz, settings)
            else:
                q = runner(trial.gyr_rad_s, trial.acc_m_s2, trial.mag_uT, trial.rate_hz)
            seconds[name] += time.perf_counter() - t0
            e = broad.score(q, trial)
            row[name] = {"total_deg": e.total_deg, "heading_deg": e.heading_deg, "inclination_deg": e.inclination_deg}
        trials[trial.name] = row
    mean = {
        name: {key: float(np.mean([trials[t][name][key] for t in trials])) for key in trials[next(iter(trials))][name]}
        for name in runners
    }
    return {"rate_hz": rate, "filters": list(runners), "trials": trials, "mean": mean, "seconds": seconds}


def _entry(row: np.ndarray) -> dict[str, float]:
    return {"total_deg": float(row[0]), "heading_deg": float(row[1]), "inclination_deg": float(row[2])}


def cross_validated(
    folder: Path,
    decimation: int,
    with_reference: bool,
    ekf_grid: dict | None = None,
    vqf_grid: dict | None = None,
) -> dict:
    """Held-out figures of our filter (and VQF when installed and ``with_reference``), settings chosen by CV.

    Returns
    -------
    ``{"schemes": [...], "filters": {name: {"candidates": C, scheme: {"total_deg", ...}, "chosen": {scheme:
    {trial: settings}}}}, "untuned": {name: {...}}}``; ``untuned`` holds each filter at its published defaults.
    Empty ``filters`` when the folder has fewer than two trials (nothing to hold out).
    """
    trials = [broad.load_trial(p, decimation) for p in broad.trial_paths(folder)]
    out: dict = {"schemes": ["leave-one-trial-out", "leave-one-group-out"], "filters": {}, "untuned": {}}
    if len(trials) < 2:
        return out
    names = [t.name for t in trials]
    folds = {
        "leave-one-trial-out": crossval.folds_leave_one_out(names),
        "leave-one-group-out": crossval.folds_by_group(names),
    }
    if len(folds["leave-one-group-out"]) < 2:
        del folds["leave-one-group-out"]
        out["schemes"] = list(folds)
    grids = {"ours": (crossval.EKF_GRID if ekf_grid is None else ekf_grid, DEFAULT_SETTINGS,
                      crossval.ekf_runner(trials))}
    if with_reference and "vqf" in reference_filters.available():
        grid = reference_filters.VQF_GRID if vqf_grid is None else vqf_grid

        def run_vqf(params: dict) -> list[np.ndarray]:
            return [reference_filters.run_vqf(t.gyr_rad_s, t.acc_m_s2, t.mag_uT, t.rate_hz, **params) for t in trials]

        grids["vqf"] = (grid, {}, run_vqf)
    for name, (grid, defaults, run) in grids.items():
        if isinstance(defaults, OrientationSettings):
            candidates: list = crossval.grid_settings(grid, defaults)
            describe = lambda c: crossval.describe(c, grid)  # noqa: E731
        else:
            candidates = [dict(zip(grid, values)) for values in itertools.product(*grid.values())]
            describe = lambda c: c  # noqa: E731
        table = crossval.score_table(trials, candidates, run)
        entry: dict = {"candidates": len(candidates), "chosen": {}}
        for scheme, f in folds.items():
            cv = crossval.cross_validate(table, f, scheme)
            entry[scheme] = _entry(cv.mean_deg)
            entry["chosen"][scheme] = {names[i]: describe(candidates[c]) for i, c in enumerate(cv.chosen)}
        # What the procedure ships: the candidate best on all trials (its held-out figure is the one above).
        best = int(np.argmin(table[:, :, 0].mean(axis=1)))
        entry["chosen_on_all"] = describe(candidates[best])
        out["filters"][name] = entry
        untuned = crossval.score_table(trials, [defaults], run)[0].mean(axis=0)
        out["untuned"][name] = _entry(untuned)
    return out


def format_cv(cv: dict) -> str:
    """The cross-validated figures, one line per filter."""
    if not cv["filters"]:
        return "cross-validated figure: needs at least two trials"
    schemes = cv["schemes"]
    head = (f"{'filter (held-out mean, tot/head/incl)':<40}" + "".join(f"{s:>26}" for s in schemes)
            + f"{'published defaults':>26}")
    lines = ["Cross-validated: settings chosen on the other trials, scored on the held-out ones", head, "-" * len(head)]

    def cell(e: dict) -> str:
        return f"{e['total_deg']:>10.2f}{e['heading_deg']:>8.2f}{e['inclination_deg']:>8.2f}"

    for name, entry in cv["filters"].items():
        label = f"{name} ({entry['candidates']} candidate settings)"
        lines.append(f"{label:<40}" + "".join(cell(entry[s]) for s in schemes) + cell(cv["untuned"][name]))
    for name, entry in cv["filters"].items():
        lines.append(f"{name} chosen on all trials: {entry['chosen_on_all']}")
    return "\n".join(lines)


def format_table(result: dict) -> str:
    """Per-trial rows: our total/heading/inclination, then each reference filter's total/heading/inclination."""
    filters = result["filters"]
    head = f"{'trial':<44}" + "".join(f"{name + ' tot/head/incl':>24}" for name in filters)
    lines = [f"BROAD at {result['rate_hz']:.2f} Hz, RMSE in degrees over the movement phases", head, "-" * len(head)]

    def cells(entry: dict) -> str:
        return "".join(
            f"{entry[n]['total_deg']:>8.2f}{entry[n]['heading_deg']:>8.2f}{entry[n]['inclination_deg']:>8.2f}"
            for n in filters
        )

    for name, row in result["trials"].items():
        lines.append(f"{name:<44}" + cells(row))
    lines.append("-" * len(head))
    lines.append(f"{'mean of ' + str(len(result['trials'])) + ' trials':<44}" + cells(result["mean"]))
    lines.append(
        "run time: " + ", ".join(f"{n} {s:.1f} s" for n, s in result["seconds"].items())
    )
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Run the benchmark; 0 on success, 2 when the data folder is missing or empty."""
    folder = args.data if args.data is not None else expected_shared_data_dir() / "broad"
    settings = None if args.observation is None else OrientationSettings(observation=args.observation)
    try:
        result = evaluate(folder, args.decimation, settings, not args.no_reference)
    except FileNotFoundError as exc:
        print(f"bench orientation: {exc}", file=sys.stderr)
        return 2
    if not args.no_cv:
        result["cross_validated"] = cross_validated(folder, args.decimation, not args.no_reference)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(format_table(result))
        if "cross_validated" in result:
            print()
            print(format_cv(result["cross_validated"]))
    return 0
