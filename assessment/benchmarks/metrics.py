"""Figures of the robust metrics on simulated patients: ``glove-rehab bench metrics``.

Prints, on seeds not used to choose any setting (the onset refinement's fraction was chosen on seeds 0-9):

- onset error of a slow, small movement (every finger joint 20° over 2 s, 0.5° of frame noise), refined
  and as first read by the speed threshold;
- onset error of scripted protocol motions (fist clench and index point) per impairment;
- TAM from held postures against raw sample extremes, at 0.5° and 1° of frame noise, on range-of-motion
  sessions of cue-following simulated patients, against the same session without noise and against the
  patient's own plan;
- movement end and SPARC of repetitions whose hand never re-opens, against the true movement.
"""

from __future__ import annotations

import argparse

import numpy as np

DEG = np.pi / 180.0
RATE_HZ = 100.0


def _finger_flex():
    from glove.hand_model.joints import JOINT_NAMES

    return tuple(n for n in JOINT_NAMES if n.endswith("_flex") and not n.startswith("thumb"))


def _task(gesture: str, refine: bool = True):
    from assessment.metrics import OnsetSettings, RepetitionTask
    from glove.hand_model.joints import indices
    from glove.motion import target_posture_rad

    ff = _finger_flex()
    onset = OnsetSettings() if refine else OnsetSettings(refine_fraction=0.0)
    still = (("middle", "ring", "little"), ("index",)) if gesture == "index_point" else ((), ())
    return RepetitionTask(gesture, ff, target_posture_rad(gesture)[indices(ff)], *still, onset=onset)


SLOW_CUE_S, SLOW_ONSET_S = 1.0, 1.7  # the slow, small movement's cue and true onset, s


def slow_small_repetition(seed: int, noise_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """One slow, small closing (typical after a stroke): 20° over 2 s (minimum jerk) from 10° on every finger
    flexion joint, starting at :data:`SLOW_ONSET_S` after a cue at :data:`SLOW_CUE_S`, with ``noise_deg`` of
    white noise, 100 Hz. Returns time (n,) s and angles (n, 20) rad."""
    from glove.hand_model.joints import indices
    from glove.motion import min_jerk

    rng = np.random.default_rng(seed)
    t = np.arange(SLOW_CUE_S - 0.5, SLOW_ONSET_S + 5.0, 1.0 / RATE_HZ)
    a = np.zeros((t.size, 20))
    a[:, indices(_finger_flex())] = 10 * DEG + 20 * DEG * min_jerk((t - SLOW_ONSET_S) / 2.0)[:, None]
    a += rng.normal(0.0, noise_deg * DEG, a.shape)
    return t, a


def slow_small_onsets(seeds=range(10, 20), refine: bool = True) -> np.ndarray:
    """Onset errors (s) of :func:`slow_small_repetition` at 0.5° of noise, one per seed."""
    from assessment.metrics import analyse_repetition

    out = []
    for seed in seeds:
        t, a = slow_small_repetition(seed, 0.5)
        out.append(analyse_repetition(t, a, SLOW_CUE_S, _task("fist_clench", refine)).onset_s - SLOW_ONSET_S)
    return np.array(out)


def scripted_onsets(impairment: float, seeds=range(10, 14), refine: bool = True) -> np.ndarray:
    """Onset errors (s) of 5 scripted repetitions per seed of fist clench and index point (nan: missed)."""
    from assessment.metrics import analyse_repetition
    from glove.motion import MotionSpec, scripted_motion

    out = []
    for gesture in ("fist_clench", "index_point"):
        for seed in seeds:
            m = scripted_motion(MotionSpec(gesture, reps=5, seed=seed, impairment=impairment))
            for i, rep in enumerate(m.repetitions):
                end = m.cue_times_s[i + 1] if i + 1 < len(m.repetitions) else m.t_s[-1]
                sel = (m.t_s >= rep.cue_s - 0.5) & (m.t_s < end)
                r = analyse_repetition(m.t_s[sel], m.angles_rad[sel], rep.cue_s, _task(gesture, refine), i)
                out.append(r.onset_s - rep.onset_s if r.detected else np.nan)
    return np.array(out)


def closed_loop(protocol, impairment: float, seed: int):
    """A cue-following simulated patient through ``protocol``: (patient, t (N,), angles (N, 20))."""
    from assessment.protocols import Cue, ProtocolRunner
    from glove.motion import SimulatedPatient

    runner = ProtocolRunner(protocol)
    patient = SimulatedPatient(impairment, seed, reference_s=protocol.calibration.duration_s, transition_s=1.5)
    ts, angles, i = [], [], 0
    while not runner.finished:
        due = runner.next_due_s
        j = max(i + 1, int(np.ceil(due * RATE_HZ)) + 1) if np.isfinite(due) else i + 1
        t = np.arange(i, j) / RATE_HZ
        a, _ = patient.sample(t)
        ts.append(t)
        angles.append(a)
        for e in runner.feed(t, a):
            if isinstance(e, Cue) and e.step == "go":
                patient.cue(e.gesture, e.t_s, hold_s=max(0.0, e.release_due_s - e.t_s - 0.9))
        i = j
    return patient, np.concatenate(ts), np.concatenate(angles)


def tam_under_noise(impairment: float, noise_deg: float, seeds=(1, 2, 3)) -> dict[str, np.ndarray]:
    """TAM errors (rad) per finger and seed: held postures vs the noise-free session and the plan; raw extremes."""
    from assessment.metrics import range_from_postures, tam_all_fingers, tam_from_ranges
    from assessment.protocols import ProtocolFinished, ProtocolRunner, load_protocol
    from glove.hand_model.joints import FINGERS

    p = load_protocol("range_of_motion", reps=6)
    out = {"vs_clean": [], "vs_plan": [], "raw_vs_plan": []}
    for seed in seeds:
        patient, t, a = closed_loop(p, impairment, seed)
        noisy = a + np.random.default_rng(100 + seed).normal(0.0, noise_deg * DEG, a.shape)
        fins = []
        for x in (a, noisy):
            runner = ProtocolRunner(p)
            fins.append(next(e for e in runner.feed(t, x) + runner.finish() if isinstance(e, ProtocolFinished)))
        targets = {g: [r.target_rad for r in patient.repetitions if r.gesture == g]
                   for g in ("fist_clench", "open_hand")}
        plan = tam_from_ranges(range_from_postures(targets["fist_clench"], targets["open_hand"]))
        raw = tam_all_fingers(noisy[t > p.calibration.duration_s + p.settle_s])
        for f in FINGERS:
            out["vs_clean"].append(fins[1].tam[f].tam_rad - fins[0].tam[f].tam_rad)
            out["vs_plan"].append(fins[1].tam[f].tam_rad - plan[f].tam_rad)
            out["raw_vs_plan"].append(raw[f].tam_rad - plan[f].tam_rad)
    return {k: np.array(v) for k, v in out.items()}


def never_reopening(impairment: float, seeds=range(4)) -> tuple[np.ndarray, np.ndarray]:
    """(movement end error s, SPARC error) of fists held past the window's end, against the true movement."""
    from assessment.metrics import analyse_repetition, sparc
    from assessment.metrics.speed import movement_speed
    from glove.hand_model.joints import indices
    from glove.motion import SimulatedPatient

    cols = indices(_finger_flex())
    ends, sparcs = [], []
    for seed in seeds:
        patient = SimulatedPatient(impairment, seed)
        cue = patient.settled_s + 1.0
        rep = patient.cue("fist_clench", cue, hold_s=30.0)
        t = np.arange(0.0, cue + 10.5, 1.0 / RATE_HZ)
        a, _ = patient.sample(t)
        w = t >= cue - 0.5
        r = analyse_repetition(t[w], a[w], cue, _task("fist_clench"), release_cue_s=cue + 5.0)
        tt = t[(t >= rep.onset_s) & (t <= rep.hold_start_s)]
        truth = sparc(movement_speed(np.gradient(rep.posture_rad(tt)[:, cols], tt, axis=0)), RATE_HZ)
        ends.append(r.movement_end_s - rep.hold_start_s)
        sparcs.append(r.sparc - truth)
    return np.array(ends), np.array(sparcs)


def add_arguments(p: argparse.ArgumentParser) -> None:
    """``bench metrics`` has no options: its seeds are fixed (the figures are those of docs/metrics.md)."""


def run(args: argparse.Namespace) -> int:
    """Print the figures (about a minute)."""
    def ms(e):
        e = 1000 * np.asarray(e)
        return (f"median {np.nanmedian(e):+4.0f} ms, largest |error| {np.nanmax(np.abs(e)):4.0f} ms, "
                f"missed {int(np.isnan(e).sum())}")

    print("Onset of 20 deg over 2 s at 0.5 deg noise (seeds 10-19)")
    print(f"  refined:      {ms(slow_small_onsets())}")
    print(f"  first read:   {ms(slow_small_onsets(refine=False))}")
    print("Onset of scripted fist clench and index point (5 reps x seeds 10-13 x 2 gestures)")
    for imp in (0.0, 0.3, 0.5, 0.7, 1.0):
        print(f"  impairment {imp:.1f}: refined {ms(scripted_onsets(imp))}; first read "
              f"{ms(scripted_onsets(imp, refine=False))}")
    print("TAM of range-of-motion sessions (6 reps, seeds 1-3, 4 fingers): held postures vs raw extremes, deg")
    for imp in (0.0, 0.5):
        for noise in (0.5, 1.0):
            r = {k: np.degrees(v) for k, v in tam_under_noise(imp, noise).items()}
            print(f"  impairment {imp:.1f}, noise {noise:.1f} deg: held - clean {np.mean(r['vs_clean']):+.2f} "
                  f"(|max| {np.max(np.abs(r['vs_clean'])):.2f}); held - plan {np.mean(r['vs_plan']):+.2f} "
                  f"(|max| {np.max(np.abs(r['vs_plan'])):.2f}); raw extremes - plan {np.mean(r['raw_vs_plan']):+.1f}")
    print("Hand that never re-opens (fist held past the window, seeds 0-3)")
    for imp in (0.3, 0.6, 0.85):
        end, sp = never_reopening(imp)
        print(f"  impairment {imp:.2f}: movement end error {ms(end)}; SPARC error median {np.median(sp):+.2f}, "
              f"largest |error| {np.max(np.abs(sp)):.2f}")
    return 0
