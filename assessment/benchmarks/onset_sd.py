"""Is the reaction time's SD calibrated? ``glove-rehab bench onset-sd``.

The reaction time's SD (:func:`assessment.metrics.timing.onset_sd_s`) has two parts: the frame noise
propagated through the onset fit, and the onset method's own error on the shape of a start, a misfit of the
excursion turned into time by the start's speed (:func:`~assessment.metrics.timing.onset_method_sd_s`,
:data:`~assessment.metrics.timing.ONSET_SHAPE_ERROR_RAD`). Both are scored here against the true onset of
simulated repetitions:

- scripted repetitions of simulated patients (fist clench and index point, 5 each per seed) at impairment
  0, 0.3, 0.5, 0.7 and 0.85, with 0, 0.25 and 0.5 deg of white frame noise added to every joint;
- a slow, small movement (every finger flexion 20 deg over 2 s, minimum jerk) at 0.25 and 0.5 deg.

Each repetition is analysed with the per-frame SD it was given (the added noise's, 0.05 deg where none was
added: a glove's SD is never zero), and the share of repetitions with |onset error| < 1 SD and < 2 SD is
printed per case (each impairment level, and overall), against 68 +/- 5 % and 95 +/- 3 %, with the method's
part and without it (noise alone). The shipped constant was chosen with ``--fit`` on seeds 0-9; the default
scores seeds 20-29.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from glove.cli.options import bounded_int

IMPAIRMENTS = (0.0, 0.3, 0.5, 0.7, 0.85)
NOISES_DEG = (0.0, 0.25, 0.5)
SLOW_NOISES_DEG = (0.25, 0.5)
SLOW = -1.0  # the impairment column's value for the slow, small movement
TARGET_1SD = (0.68, 0.05)
TARGET_2SD = (0.95, 0.03)
FIT_SEEDS = range(0, 10)
FORMS = (0.5, 0.75, 1.0, 1.25, 1.5)  # candidate powers of the start's speed in the method's SD (k / speed**q)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seed", type=bounded_int(0, 10_000), default=20, help="first held-out seed (default 20)")
    p.add_argument("--seeds", type=bounded_int(1, 100), default=10, help="held-out seeds (default 10)")
    p.add_argument("--fit", action="store_true", help="also choose the method's SD on seeds 0-9 and print it")
    p.add_argument("--quick", action="store_true", help="impairment 0.5 and 0.85 at 0.25 deg only, and one slow case")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _settings(error_rad: float | None):
    from assessment.metrics import OnsetSettings

    return OnsetSettings() if error_rad is None else OnsetSettings(method_error_rad=error_rad)


def _task(gesture: str, error_rad: float | None):
    from dataclasses import replace

    from assessment.benchmarks.metrics import _task as task

    return replace(task(gesture), onset=_settings(error_rad))


def cases(seeds, error_rad: float | None = None, impairments=IMPAIRMENTS, noises_deg=NOISES_DEG,
          slow_noises_deg=SLOW_NOISES_DEG) -> np.ndarray:
    """``(N, 4)`` rows ``(impairment, noise_deg, onset error s, reaction-time SD s)`` of every detected
    repetition of the module's cases over ``seeds``; impairment :data:`SLOW` for the slow, small movement.
    ``error_rad``: the method's shape error (rad; None: the shipped one, 0: the noise alone); the other
    arguments narrow the cases."""
    from assessment.benchmarks.metrics import DEG, SLOW_CUE_S, SLOW_ONSET_S, slow_small_repetition
    from assessment.metrics import analyse_repetition
    from glove.motion import MotionSpec, scripted_motion

    rows = []
    for imp in impairments:
        for noise in noises_deg:
            for gesture in ("fist_clench", "index_point"):
                task = _task(gesture, error_rad)
                for seed in seeds:
                    m = scripted_motion(MotionSpec(gesture, reps=5, seed=seed, impairment=imp))
                    rng = np.random.default_rng(seed + 1000)
                    a = m.angles_rad + rng.normal(0.0, noise * DEG, m.angles_rad.shape)
                    for i, rep in enumerate(m.repetitions):
                        end = m.cue_times_s[i + 1] if i + 1 < len(m.repetitions) else m.t_s[-1]
                        sel = (m.t_s >= rep.cue_s - 0.5) & (m.t_s < end)
                        sd = np.full((int(sel.sum()), 20), max(noise, 0.05) * DEG)
                        r = analyse_repetition(m.t_s[sel], a[sel], rep.cue_s, task, i, sd_rad=sd)
                        if r.detected:
                            rows.append((imp, noise, r.onset_s - rep.onset_s, r.reaction_time_sd_s))
    task = _task("fist_clench", error_rad)
    for noise in slow_noises_deg:
        for seed in seeds:
            t, a = slow_small_repetition(seed, noise)
            r = analyse_repetition(t, a, SLOW_CUE_S, task, 0, sd_rad=np.full(a.shape, noise * DEG))
            if r.detected:
                rows.append((SLOW, noise, r.onset_s - SLOW_ONSET_S, r.reaction_time_sd_s))
    return np.array(rows, dtype=float).reshape(-1, 4)


def coverage(err: np.ndarray, sd: np.ndarray) -> dict:
    """Shares of |err| < 1 SD and < 2 SD (finite SDs only), and whether both are in the target band."""
    ok = np.isfinite(sd)
    z = np.abs(err[ok]) / sd[ok]
    c1, c2 = float(np.mean(z < 1.0)) if z.size else float("nan"), float(np.mean(z < 2.0)) if z.size else float("nan")
    return {"within_1sd": round(c1, 3), "within_2sd": round(c2, 3), "repetitions": int(z.size),
            "rms_error_ms": round(1000 * float(np.sqrt(np.mean(err[ok] ** 2))), 1) if z.size else None,
            "median_sd_ms": round(1000 * float(np.median(sd[ok])), 1) if z.size else None,
            "meets_target": bool(abs(c1 - TARGET_1SD[0]) <= TARGET_1SD[1] and abs(c2 - TARGET_2SD[0]) <= TARGET_2SD[1])}


def _miss(z: np.ndarray) -> float:
    c1, c2 = np.mean(z < 1.0), np.mean(z < 2.0)
    return ((c1 - TARGET_1SD[0]) / TARGET_1SD[1]) ** 2 + ((c2 - TARGET_2SD[0]) / TARGET_2SD[1]) ** 2


def fit_method_sd(imp: np.ndarray, err: np.ndarray, noise_sd: np.ndarray, speed: np.ndarray) -> dict:
    """The method's SD ``k / speed**q`` (``speed``: the start's, rad/s, :func:`~assessment.metrics.timing.
    start_speed_rad_s`) whose coverage comes closest to the targets in every case of ``imp`` (each weighing the
    same; the sum over them of the squared misses in units of the tolerance), over ``q`` in :data:`FORMS` and
    ``k`` on a log grid. Returns ``{"power": q, "factor": k, "loss": ...}`` of the best and the best loss of
    every form (``k`` in rad at ``q = 1``)."""
    out = {}
    for q in FORMS:
        ks = np.exp(np.linspace(np.log(1e-4), np.log(10.0), 800))
        losses = [sum(_miss(np.abs(err[imp == i]) / np.sqrt(noise_sd[imp == i] ** 2 + (k / speed[imp == i] ** q) ** 2))
                      for i in np.unique(imp)) for k in ks]
        b = int(np.argmin(losses))
        out[q] = (float(ks[b]), float(losses[b]))
    q = min(out, key=lambda x: out[x][1])
    return {"power": q, "factor": round(out[q][0], 5), "loss": round(out[q][1], 1),
            "loss_per_form": {str(f): round(v[1], 1) for f, v in out.items()}}


def _by_case(rows: np.ndarray, noise_only: np.ndarray | None) -> list[dict]:
    out = []
    for imp in [*IMPAIRMENTS, SLOW]:
        sel = rows[:, 0] == imp
        if not sel.any():
            continue
        name = "20 deg over 2 s" if imp == SLOW else f"impairment {imp:.2f}"
        row = {"case": name} | coverage(rows[sel, 2], rows[sel, 3])
        if noise_only is not None:
            row["noise_only"] = coverage(noise_only[sel, 2], noise_only[sel, 3])
        out.append(row)
    return out


def run(args: argparse.Namespace) -> int:
    from assessment.metrics.timing import ONSET_SHAPE_ERROR_RAD

    t0 = time.perf_counter()
    seeds = range(args.seed, args.seed + args.seeds)
    narrow = {"impairments": (0.5, 0.85), "noises_deg": (0.25,), "slow_noises_deg": (0.5,)} if args.quick else {}
    shipped = cases(seeds, **narrow)
    noise_only = cases(seeds, error_rad=0.0, **narrow)
    result = {"seeds": [seeds.start, seeds.stop - 1], "shape_error_rad": ONSET_SHAPE_ERROR_RAD,
              "held_out": coverage(shipped[:, 2], shipped[:, 3]),
              "held_out_noise_only": coverage(noise_only[:, 2], noise_only[:, 3]),
              "by_case": _by_case(shipped, noise_only)}
    if args.fit:
        a, b = cases(FIT_SEEDS, error_rad=0.0), cases(FIT_SEEDS, error_rad=1.0)
        with np.errstate(divide="ignore"):  # sd^2 = noise^2 + (1 / speed)^2
            speed = 1.0 / np.sqrt(np.clip(b[:, 3] ** 2 - a[:, 3] ** 2, 0.0, None))
        ok = np.isfinite(a[:, 3]) & np.isfinite(speed)
        result["fitted_on_seeds_0_9"] = fit_method_sd(a[ok, 0], a[ok, 2], a[ok, 3], speed[ok])
    result["elapsed_s"] = round(time.perf_counter() - t0, 1)
    if args.json:
        print(json.dumps(result))
        return 0
    print(f"reaction-time SD against the true onset: seeds {result['seeds'][0]}-{result['seeds'][1]}, method's SD "
          f"{ONSET_SHAPE_ERROR_RAD} rad / start speed (rad/s) ({result['elapsed_s']:.0f} s)")
    print("coverage = share of repetitions with |onset error| < 1 SD (target 68 +/- 5 %) and < 2 SD (95 +/- 3 %)")
    print(f"  {'case':<18}{'n':>5}{'<1SD':>6}{'<2SD':>6}{'rms ms':>8}{'sd ms':>7}      noise alone: <1SD <2SD  sd ms")
    for c in [*result["by_case"], {"case": "all"} | result["held_out"] | {"noise_only": result["held_out_noise_only"]}]:
        n = c["noise_only"]
        print(f"  {c['case']:<18}{c['repetitions']:>5}{100 * c['within_1sd']:>5.0f}%{100 * c['within_2sd']:>5.0f}%"
              f"{c['rms_error_ms']:>8.1f}{c['median_sd_ms']:>7.1f} {'PASS' if c['meets_target'] else 'MISS'}"
              f"{100 * n['within_1sd']:>17.0f}%{100 * n['within_2sd']:>4.0f}%{n['median_sd_ms']:>7.1f}")
    if "fitted_on_seeds_0_9" in result:
        f = result["fitted_on_seeds_0_9"]
        print(f"fitted on seeds 0-9: SD = {f['factor']} / speed^{f['power']} (loss per power of the speed: "
              f"{f['loss_per_form']})")
    return 0
