"""Are the joints' SDs calibrated? Coverage of both layouts (``glove-rehab bench uncertainty``).

Coverage: the fraction of samples whose error lies within 1 SD (target 68 +/- 5 %) and within 2 SD (target
95 +/- 3 %), per layout and per joint group, on two kinds of motion, each from raw IMU counts through the
whole pipeline (calibration from the glove's own simulated calibration session, orientation, alignment,
solver), as ``bench reconstruction`` does:

(a) real motion: CyberGlove reach-and-grasp repetitions played by the simulator (for the reduced layout
    never under a prior fitted on the same subject);
(b) protocol gestures (fist, open hand, index point, pinch, thumbs-up) of simulated patients, impairment
    spread over 0-0.85, hand lengths 160-205 mm.

Two SDs are scored. *As shipped*: the solvers' SDs as they are, on data they were not fitted on (the
reduced layout's: its solver's SD before the per-group factors, times the shipped
:data:`~glove.solver.mixture.GROUP_SD_SCALES`, the same numbers). *Cross-validated*: the full layout's IMU
error model (:class:`glove.solver.uncertainty.ImuErrorModel`) and the reduced layout's per-group SD factors
(:func:`fit_reduced_scales`) fitted on the other folds only (leave-one-subject-out, with the patients split
into as many groups) and scored on the held-out fold: the figure to go by. ``--fit`` prints both fitted on all
the training data given (the shipped :data:`~glove.solver.uncertainty.FULL_LAYOUT_IMU_ERROR` came from
``--fit --subjects s1,s2,s3 --repetitions-per-subject 4 --patients 10 --patient-seed 5000``, the shipped
``GROUP_SD_SCALES`` from ``--fit --repetitions-per-subject 4 --patients 12 --patient-seed 100``).

Real motion of the reduced layout covers all five subjects: one that trained the shipped grasp prior (s1-s3)
is solved under a grasp prior refitted on three others without it (:func:`_left_out_solver`), so every
subject's errors are those of a prior of the shipped size meeting a new hand.

Beside the groups it prints, cross-validated, the coverage of every joint on its own (both kinds of motion)
and of every gesture of the simulated patients, and, for the reduced layout, what the undetermined joints'
floor does (:func:`floor_report`): their coverage on the frames each mixture component answers, with the floor
and without it. That is where the two kinds of motion part: on the frames the rehabilitation component
answers, a real hand's undetermined joints err by about 15 deg RMS and a simulated patient's by about 2, at
the same postures, so no SD read from the posture alone can be calibrated on both
(``docs/joint-uncertainty.md``).

No recording measures a DIP: the CyberGlove's DIP columns are its software's function of PIP
(``docs/cyberglove-mapping.md``), so DIP coverage on real motion says how far that function lies from the
coupling, not how right the SD is. DIP calibration can only be checked on simulated motion, and there only
against the simulator's own DIP model (its gestures' DIP is about 2/3 PIP); both are printed apart and kept
out of the headline groups.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from glove.cli.options import bounded_int
from glove.hand_model.joints import FINGERS, JOINT_NAMES
from glove.ranges import SEED_RANGE

TARGET_1SD = (0.68, 0.05)
TARGET_2SD = (0.95, 0.03)
PROTOCOL_GESTURES = ("fist_clench", "open_hand", "index_point", "pinch", "thumbs_up")
GROUPS = {
    "thumb": [j for j, n in enumerate(JOINT_NAMES) if n.startswith("thumb_")],
    "finger_mcp_flex": [JOINT_NAMES.index(f"{f}_mcp_flex") for f in FINGERS],
    "finger_abduction": [JOINT_NAMES.index(f"{f}_mcp_abd") for f in FINGERS],
    "finger_pip": [JOINT_NAMES.index(f"{f}_pip_flex") for f in FINGERS],
}
DIP = [JOINT_NAMES.index(f"{f}_dip_flex") for f in FINGERS]
MEASURED = sorted(j for g in GROUPS.values() for j in g)
ALL_SUBJECTS = ("s1", "s2", "s3", "s4", "s5")  # the CyberGlove subjects; a left-out prior takes a spare from them
STRIDE = 4  # score every 4th frame: neighbouring frames at 100 Hz carry nearly the same error


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--motion-data", required=True, help="folder of CyberGlove reach_grasp_s<S>_*.csv trials")
    p.add_argument("--subjects", default="s1,s2,s3,s4,s5", help="subjects of the real motion (default: all five)")
    p.add_argument("--repetitions-per-subject", type=bounded_int(1, 100), default=10,
                   help="reach-and-grasp repetitions per subject (default 10: at 2 the real-motion shares move by "
                        "+/- 4 points with the simulated glove alone)")
    p.add_argument("--patients", type=bounded_int(1, 200), default=6,
                   help="simulated patients (impairment 0-0.85 across them)")
    p.add_argument("--patient-seed", type=bounded_int(*SEED_RANGE), default=0, help="seed of the first patient")
    p.add_argument("--gestures", default=",".join(PROTOCOL_GESTURES), help="protocol gestures of the patients")
    p.add_argument("--gloves", type=bounded_int(1, 20), default=2, help="simulated gloves per layout")
    p.add_argument("--quick", action="store_true", help="a small run (2 subjects, 4 patients, 1 repetition each)")
    p.add_argument("--fit", action="store_true", help="also print the full layout's IMU error model fitted on all data")
    p.add_argument("--json", action="store_true", help="print one JSON object")


@dataclass
class _Samples:
    """Scored samples of one layout: signed errors, SDs and estimated postures, with their fold key."""

    err: list = field(default_factory=list)
    sd: list = field(default_factory=list)
    theta: list = field(default_factory=list)
    key: list = field(default_factory=list)
    component: list = field(default_factory=list)
    bare_sd: list = field(default_factory=list)

    def add(self, est: np.ndarray, sd: np.ndarray, truth: np.ndarray, key: str, component=None, bare_sd=None) -> None:
        """``key``: ``fold|hand length|gesture``; ``component`` (N,) the mixture component that gave each
        sample's angles and ``bare_sd`` (N, 20) its SD without the floor and the group factors (mixture
        solvers only: both or neither)."""
        self.err.append(est - truth)
        self.sd.append(sd)
        self.theta.append(est)
        self.key += [key] * est.shape[0]
        if component is not None:
            self.component.append(np.asarray(component))
            self.bare_sd.append(np.asarray(bare_sd))

    def arrays(self):
        return np.concatenate(self.err), np.concatenate(self.sd), np.concatenate(self.theta), np.array(self.key)

    def mixture(self):
        """``(component (N,), bare_sd (N, 20))`` when every session came from a mixture solver, else None."""
        if not self.component or len(self.component) != len(self.err):
            return None
        return np.concatenate(self.component), np.concatenate(self.bare_sd)


def _coverage(err: np.ndarray, sd: np.ndarray, cols) -> dict:
    z = np.abs(err[:, cols]) / sd[:, cols]
    c1, c2 = float(np.mean(z < 1.0)), float(np.mean(z < 2.0))
    return {
        "within_1sd": round(c1, 3), "within_2sd": round(c2, 3), "samples": int(z.size),
        "median_sd_deg": round(float(np.degrees(np.median(sd[:, cols]))), 2),
        "rmse_deg": round(float(np.degrees(np.sqrt(np.mean(err[:, cols] ** 2)))), 2),
        "meets_target": bool(abs(c1 - TARGET_1SD[0]) <= TARGET_1SD[1] and abs(c2 - TARGET_2SD[0]) <= TARGET_2SD[1]),
    }  # fmt: skip


def _report(err: np.ndarray, sd: np.ndarray, groups: dict | None = None) -> dict:
    """Coverage per joint group (``groups``: name -> joint indices; default :data:`GROUPS`), of all the
    measured (non-DIP) joints and of the DIPs."""
    out = {g: _coverage(err, sd, cols) for g, cols in (GROUPS if groups is None else groups).items() if cols}
    out["all_measured"] = _coverage(err, sd, MEASURED)
    out["dip"] = _coverage(err, sd, DIP)
    return out


def _by_joint(err: np.ndarray, sd: np.ndarray) -> dict:
    """Coverage of each measured (non-DIP) joint on its own, by name."""
    return {JOINT_NAMES[j]: _coverage(err, sd, [j]) for j in MEASURED}


def _by_gesture(err: np.ndarray, sd: np.ndarray, key: np.ndarray, groups: dict[str, list[int]]) -> dict:
    """Coverage per gesture (the third field of each sample's key) and joint group."""
    gesture = np.array([k.split("|")[2] for k in key])
    return {g: {name: _coverage(err[gesture == g], sd[gesture == g], cols) for name, cols in groups.items() if cols}
            for g in dict.fromkeys(gesture)}


COMPONENTS = ("grasp", "rehabilitation")
"""The shipped reduced layout's mixture components, in :func:`glove.solver.solver_for_layout`'s order."""


def floor_report(err: np.ndarray, sd: np.ndarray, component: np.ndarray, bare_sd: np.ndarray, cols) -> dict:
    """What the undetermined joints' floor does, per mixture component that gave the angles: coverage of
    joints ``cols`` with the SD as given (``sd``, floored) and with the mixture's own (``bare_sd``, no floor,
    no factor), and the share of samples that component answered. The floor's case in numbers: on frames the
    rehabilitation component answers, a posture-only SD cannot tell a real hand from a simulated one."""
    out = {}
    for c, name in enumerate(COMPONENTS):
        m = component == c
        if m.any():
            out[name] = {"share": round(float(np.mean(m)), 4), "floored": _coverage(err[m], sd[m], cols),
                         "without_floor": _coverage(err[m], bare_sd[m], cols)}
    return out


def reduced_groups() -> dict[str, list[int]]:
    """The shipped reduced layout's joints by SD group (:data:`glove.solver.mixture.SD_GROUPS`), non-empty."""
    from glove.hand_model.hand import hand_from_size
    from glove.hardware.layouts import layout_segments
    from glove.solver.mixture import SD_GROUPS, sd_groups

    g = sd_groups(hand_from_size(180.0), layout_segments("reduced"))
    return {name: [j for j in range(len(g)) if g[j] == name] for name in SD_GROUPS if name in g}


SCALE_GRID = np.exp(np.linspace(np.log(0.2), np.log(3.0), 271))
"""Candidate SD factors of a group (0.2-3, 1 % apart)."""


def fit_group_scale(z_sets) -> float:
    """The SD factor ``c`` that brings ``|error| / SD`` samples closest to the targets: the least sum, over the
    sets in ``z_sets`` (each a 1-D array of |error| / SD, one per kind of motion), of the squared misses of
    the shares below ``c`` and ``2c`` from 68 % and 95 %, each in units of its tolerance (5 and 3 points).
    Each set weighs the same whatever its size, so real motion is not outvoted by the simulated patients."""
    z_sets = [np.asarray(z, dtype=float).ravel() for z in z_sets if np.size(z)]
    if not z_sets:
        raise ValueError("no samples to fit an SD factor on")
    loss = np.zeros(SCALE_GRID.size)
    for z in z_sets:
        zs = np.sort(z)
        below1 = np.searchsorted(zs, SCALE_GRID) / zs.size
        below2 = np.searchsorted(zs, 2.0 * SCALE_GRID) / zs.size
        loss += ((below1 - TARGET_1SD[0]) / TARGET_1SD[1]) ** 2 + ((below2 - TARGET_2SD[0]) / TARGET_2SD[1]) ** 2
    return float(SCALE_GRID[int(np.argmin(loss))])


def fit_reduced_scales(data: dict, groups: dict[str, list[int]]) -> dict[str, float]:
    """Per-group SD factors of the reduced layout from ``data`` ``{kind: (err, sd, ...)}`` (sd before the
    factors). The undetermined joints are fitted on real motion only (when there is any): their SD is that
    of a prior fitted on real hands about the answer, and the simulated hands follow the simulator's own
    synergies, which no measurement backs; and their factor is at least 1: that SD is a floor, which the fit
    may widen but never narrow (narrowed, the little finger's abduction, which no IMU sees, would pass for
    measured: SD just under 5 deg). The joints the IMUs determine are fitted on both kinds."""
    out = {}
    for g, cols in groups.items():
        kinds = ["real"] if g == "undetermined" and "real" in data else list(data)
        c = fit_group_scale([np.abs(data[k][0][:, cols]) / data[k][1][:, cols] for k in kinds])
        out[g] = round(max(c, 1.0) if g == "undetermined" else c, 3)
    return out


def fit_full_error_model(err: np.ndarray, theta: np.ndarray, hand, segments):
    """The full layout's :class:`~glove.solver.uncertainty.ImuErrorModel` fitted to errors ``err`` (N, 20) at
    estimated postures ``theta`` (N, 20): non-negative least squares of squared errors of the measured joints
    on their design (:func:`glove.solver.uncertainty.full_layout_design`)."""
    from scipy.optimize import nnls

    from glove.solver.geometry import digit_geometry
    from glove.solver.uncertainty import ImuErrorModel, full_layout_design

    c = full_layout_design(digit_geometry(hand), segments, theta)[:, MEASURED]  # (N, M, 12)
    a = c.reshape(-1, c.shape[-1])
    b = (err[:, MEASURED] ** 2).reshape(-1)
    scale = np.sqrt(np.mean(a**2, axis=0)) + 1e-12  # column scaling for a well-conditioned NNLS
    v, _ = nnls(a / scale, b)
    return ImuErrorModel.from_variances(v / scale)


def fit_full_sd_model(data: dict, hand, segments):
    """The full layout's error model from ``data`` ``{kind: (err (N, 20), theta (N, 20))}``: the variances by
    :func:`fit_full_error_model` on all kinds together, then one factor on every SD, the one whose shares
    within 1 SD and 2 SD come closest to the targets with each kind weighing the same
    (:func:`fit_group_scale`). Least squares on squared errors matches the variance, and the errors are
    heavier-tailed than a Gaussian, so at the matched variance more than 68 % lie within 1 SD (75 % on held-out
    simulated patients before the factor). Returns ``(model, factor)``, the model with the factor in it."""
    e = np.concatenate([d[0] for d in data.values()])
    th = np.concatenate([d[1] for d in data.values()])
    m = fit_full_error_model(e, th, hand, segments)
    z = [np.abs(d[0][:, MEASURED]) / _full_sd(d[1], m, hand, segments)[:, MEASURED] for d in data.values() if len(d[0])]
    c = fit_group_scale(z)
    return m.scaled(c), c


def _full_sd(theta: np.ndarray, model, hand, segments) -> np.ndarray:
    from glove.solver.geometry import digit_geometry
    from glove.solver.uncertainty import full_layout_sd

    return full_layout_sd(digit_geometry(hand), segments, theta, model)


def _calibrate(layout: str, glove_seed: int):
    from glove.benchmarks.reconstruction import _calibrate as calibrate

    return calibrate(layout, glove_seed)


def _jobs(args):
    """(kind, fold, scenario kwargs) of every session to run."""
    from glove.datasets.cyberglove import read_repetitions

    subjects = args.subjects.split(",")
    reps = args.repetitions_per_subject
    n_patients = args.patients
    gestures = args.gestures.split(",")
    if args.quick:
        subjects, reps, n_patients = subjects[-2:], 1, 4
    jobs = []
    folder = Path(args.motion_data)
    for s in subjects:
        pairs = [(f, r) for f in sorted(folder.glob(f"reach_grasp_{s}_*.csv")) for r in range(len(read_repetitions(f)))]
        step = max(1, len(pairs) // max(reps, 1))
        for f, r in pairs[::step][:reps]:
            jobs.append(("real", s, {"motion": str(f), "repetition": r}))
    impairments = np.linspace(0.0, 0.85, n_patients) if n_patients > 1 else np.zeros(1)
    lengths = np.linspace(160.0, 205.0, n_patients) if n_patients > 1 else np.full(1, 180.0)
    order = np.random.default_rng(args.patient_seed).permutation(n_patients)  # hand size not tied to impairment
    for p in range(n_patients):
        seed = args.patient_seed + p
        for g in gestures:
            jobs.append(("patients", f"p{seed}", {
                "motion": g, "reps": 1, "impairment": float(impairments[p]),
                "hand_length_mm": float(lengths[order[p]]), "patient_seed": seed,
            }))  # fmt: skip
    return subjects, jobs


def _left_out_solver(hand, segments, subject: str, subjects, motion_data: str, cache: dict):
    """The reduced layout's shipped mixture with its grasp component refitted without ``subject`` (one of the
    subjects the shipped grasp prior was fitted on): on as many subjects as the shipped one, ``subject``
    replaced by the first other subject of ``subjects``, so that its errors are those of a prior of the shipped
    size on a new hand. Every joint group's SD factor 1 (the bench fits them)."""
    from glove.solver.mixture import SD_SCALES, MixtureSolver
    from glove.solver.synergy_solver import DEFAULT_NOISE_DEG
    from glove.synergy.data import load_motion_data
    from glove.synergy.fit import fit_synergy_arrays
    from glove.synergy.model import load_rehab_model, load_synergy_model

    if subject not in cache:
        trained = load_synergy_model().provenance["training_subjects"]
        spare = [x for x in subjects if x not in trained]
        if not spare:
            raise SystemExit(f"bench uncertainty: to leave {subject} out of the grasp prior, give a subject "
                             f"besides {', '.join(trained)}")
        d = load_motion_data(motion_data, [int(x[1:]) for x in trained if x != subject] + [int(spare[0][1:])])
        cache[subject] = fit_synergy_arrays(np.concatenate([d.postures, *d.trajectories]))
    rehab = load_rehab_model()
    w = float(rehab.provenance["mixture_weight"])
    return MixtureSolver(hand, segments, [cache[subject], rehab], [1.0 - w, w], sd_scales=SD_SCALES,
                         group_sd_scales={}, noise_deg=DEFAULT_NOISE_DEG)


def collect(args: argparse.Namespace, layouts=("full", "reduced")):
    """Run every session of :func:`_jobs` through the whole pipeline, both layouts.

    Returns ``(subjects, jobs, samples)``: ``samples[(layout, kind)]`` a :class:`_Samples` (kind ``real`` or
    ``patients``). The reduced layout's SDs are its solver's before the per-group factors
    (:data:`glove.solver.mixture.GROUP_SD_SCALES` all 1), so that the factors can be fitted and scored here;
    its real motion of a subject that trained the shipped grasp prior is solved under a grasp prior refitted
    without that subject (:func:`_left_out_solver`).
    """
    from glove.hand_model.hand import hand_from_size
    from glove.pipeline import reconstruct
    from glove.simulator.scenario import Scenario, run_scenario
    from glove.solver import solver_for_layout
    from glove.synergy.model import load_synergy_model

    subjects, jobs = _jobs(args)
    trained = set(load_synergy_model().provenance.get("training_subjects", []))
    cals = {(lay, g): _calibrate(lay, g) for lay in layouts for g in range(args.gloves)}
    samples = {(lay, kind): _Samples() for lay in layouts for kind in ("real", "patients")}
    hands, priors = {}, {}
    for i, (kind, fold, kw) in enumerate(jobs):
        kw = dict(kw)
        glove = i % args.gloves
        seed = kw.pop("patient_seed", 20_000 + i)
        length = kw.pop("hand_length_mm", (165.0, 185.0)[i % 2])
        hand = hands.setdefault(length, hand_from_size(length))
        for lay in layouts:
            rec = run_scenario(Scenario(layout=lay, seed=seed, glove_seed=glove, hand_length_mm=length, **kw))
            segs = rec.glove.sensor_segments
            if lay == "full":
                solver = solver_for_layout(hand, segs)
            elif kind == "real" and fold in trained:
                solver = _left_out_solver(hand, segs, fold, ALL_SUBJECTS, args.motion_data, priors)
            else:
                solver = solver_for_layout(hand, segs, group_sd_scales={})
            out = reconstruct(rec, hand, cals[(lay, glove)], solver=solver)
            labels = rec.truth.phase_labels
            moving = (labels == "motion") if kind == "real" else ~np.isin(labels, ("reference", "transition"))
            scored = np.flatnonzero(moving)
            scored = scored[::STRIDE]
            comp = bare = None
            if hasattr(solver, "posterior_parts"):  # which component answered, and the SD before the floor
                solver.reset()
                th, sd, score = solver.posterior_parts(out.segment_rot_palm)
                comp = np.argmax(score, axis=0)[scored]
                bare = solver.combine_sd(th, sd, score, floor=False, factors=False)[scored]
            gesture = kw["motion"] if kind == "patients" else "reach_grasp"
            samples[(lay, kind)].add(out.angles_rad[scored], out.angles_sd_rad[scored], rec.truth.angles_rad[scored],
                                     f"{fold}|{length}|{gesture}", comp, bare)
    return subjects, jobs, samples


def run(args: argparse.Namespace) -> int:
    from glove.hand_model.hand import hand_from_size
    from glove.hardware.layouts import layout_segments
    from glove.solver.mixture import GROUP_SD_SCALES, GROUP_SD_SCALES_FIT_DATA, group_sd_factors, sd_groups
    from glove.solver.uncertainty import FULL_LAYOUT_FIT_DATA, FULL_LAYOUT_IMU_ERROR

    t0 = time.perf_counter()
    subjects, jobs = _jobs(args)
    if not any(k == "real" for k, _, _ in jobs):
        print(f"no reach_grasp trials of subjects {subjects} in {args.motion_data}")
        return 2
    subjects, jobs, samples = collect(args)
    layouts = ("full", "reduced")
    # The error model's design depends on the hand only through rest directions, equal for all sizes.
    ref_hand = hand_from_size(180.0)
    full_segs = layout_segments("full")
    red_groups = reduced_groups()
    shipped_factors = group_sd_factors(sd_groups(ref_hand, layout_segments("reduced")), GROUP_SD_SCALES)
    result = {"subjects": subjects, "reduced_groups": {g: [JOINT_NAMES[j] for j in c] for g, c in red_groups.items()},
              "sessions": len(jobs),
              "patients": sorted({f for k, f, _ in jobs if k == "patients"}), "targets": {"within_1sd": TARGET_1SD,
              "within_2sd": TARGET_2SD}, "layouts": {}}  # fmt: skip
    for lay in layouts:
        res = {}
        data = {kind: samples[(lay, kind)].arrays() for kind in ("real", "patients") if samples[(lay, kind)].err}
        groups = None if lay == "full" else red_groups | {
            "determined": sorted(j for g, c in red_groups.items() if g != "undetermined" for j in c)}
        res["as_shipped"] = {}
        for kind, (e, s, _, key) in data.items():
            keep = np.ones(len(key), dtype=bool)
            if lay == "full":  # only what the shipped error model was not fitted on
                fit_on = (set(FULL_LAYOUT_FIT_DATA["subjects"])
                          | {f"p{x}" for x in FULL_LAYOUT_FIT_DATA["patient_seeds"]})
                keep = np.array([k.split("|")[0] not in fit_on for k in key])
            else:  # the reduced layout's SDs were collected before its group factors: apply the shipped ones
                s = s * shipped_factors
                fit_on = {f"p{x}" for x in GROUP_SD_SCALES_FIT_DATA["patient_seeds"]}
                keep = np.array([k.split("|")[0] not in fit_on for k in key])
            if keep.any():
                res["as_shipped"][kind] = _report(e[keep], s[keep], groups)
        # Cross-validation: fold k = one real subject + one group of patients; fit on the rest, score on it.
        real_folds = sorted({k.split("|")[0] for k in data["real"][3]}) if "real" in data else []
        pats = sorted({k.split("|")[0] for k in data["patients"][3]}) if "patients" in data else []
        n_folds = max(len(real_folds), 2)
        fold_of = {s: i for i, s in enumerate(real_folds)} | {p: i % n_folds for i, p in enumerate(pats)}
        cv_sd = {kind: np.empty_like(d[1]) for kind, d in data.items()}
        fitted = []
        for k in range(n_folds):
            train = {kind: np.array([fold_of[x.split("|")[0]] != k for x in d[3]]) for kind, d in data.items()}
            if not any(t.any() for t in train.values()):
                raise SystemExit("bench uncertainty: a fold has nothing to train on (give more subjects or patients)")
            if lay == "full":
                m, c = fit_full_sd_model({kind: (d[0][train[kind]], d[2][train[kind]]) for kind, d in data.items()
                                          if train[kind].any()}, ref_hand, full_segs)
                fitted.append({"imu": m.sd_deg, "joints": m.joint_sd_deg, "factor": round(c, 3)})
                for kind, d in data.items():
                    held = ~train[kind]
                    sd = _full_sd(d[2][held], m, ref_hand, full_segs)
                    sd[:, DIP] = d[1][held][:, DIP]  # the DIPs keep the coupling's spread: no DIP truth to fit on
                    cv_sd[kind][held] = sd
            else:
                scales = fit_reduced_scales({kind: (d[0][train[kind]], d[1][train[kind]])
                                             for kind, d in data.items() if train[kind].any()}, red_groups)
                fitted.append(scales)
                factors = group_sd_factors(sd_groups(ref_hand, layout_segments("reduced")), scales)
                for kind, d in data.items():
                    cv_sd[kind][~train[kind]] = d[1][~train[kind]] * factors
        res["cross_validated"] = {kind: _report(d[0], cv_sd[kind], groups) for kind, d in data.items()}
        res["per_joint"] = {kind: _by_joint(d[0], cv_sd[kind]) for kind, d in data.items()}
        if "patients" in data:
            by = {"all_measured": MEASURED}
            if lay == "reduced":
                by |= {"determined": groups["determined"], "undetermined": red_groups["undetermined"]}
            res["per_gesture"] = _by_gesture(data["patients"][0], cv_sd["patients"], data["patients"][3], by)
        if lay == "reduced":
            res["floor"] = {}
            for kind, d in data.items():
                mix = samples[(lay, kind)].mixture()
                if mix is not None:
                    res["floor"][kind] = floor_report(d[0], d[1] * shipped_factors, *mix, red_groups["undetermined"])
        res["folds"] = n_folds
        res["fitted_per_fold"] = fitted
        if lay == "full":
            res["shipped_error_model"] = {"imu_sd_deg": FULL_LAYOUT_IMU_ERROR.sd_deg,
                                          "joint_sd_deg": FULL_LAYOUT_IMU_ERROR.joint_sd_deg,
                                          "fitted_on": FULL_LAYOUT_FIT_DATA}
            if args.fit:
                m, c = fit_full_sd_model({kind: (d[0], d[2]) for kind, d in data.items()}, ref_hand, full_segs)
                res["fitted_on_all"] = {"imu_sd_deg": m.sd_deg, "joint_sd_deg": m.joint_sd_deg, "factor": round(c, 3)}
        else:
            res["shipped_group_sd_scales"] = {"scales": GROUP_SD_SCALES, "fitted_on": GROUP_SD_SCALES_FIT_DATA}
            if args.fit:
                res["fitted_on_all"] = fit_reduced_scales(data, red_groups)
        result["layouts"][lay] = res
    result["elapsed_s"] = round(time.perf_counter() - t0, 1)
    if args.json:
        print(json.dumps(result))
        return 0
    _print(result)
    return 0


def _cell(c: dict) -> str:
    return (f"{100 * c['within_1sd']:>5.0f}%{100 * c['within_2sd']:>4.0f}%"
            f"{c['median_sd_deg']:>5.1f}{c['rmse_deg']:>5.1f}")


def _print_details(lay: str, res: dict) -> None:
    """Per-joint and per-gesture coverage (cross-validated SDs), and the reduced layout's floor by component."""
    kinds = list(res["per_joint"])
    print(f"  per joint, cross-validated: {'joint':<16}" + "".join(f"{k + ' <1SD <2SD  sd  rmse':>29}" for k in kinds))
    for j in res["per_joint"][kinds[0]]:
        print(f"  {'':<28}{j:<16}" + "".join(f"{_cell(res['per_joint'][k][j]):>29}" for k in kinds))
    if "per_gesture" in res:
        cols = list(next(iter(res["per_gesture"].values())))
        print(f"  per gesture (simulated patients), cross-validated: {'gesture':<12}"
              + "".join(f"{c + ' <1SD <2SD  sd  rmse':>34}" for c in cols))
        for g, row in res["per_gesture"].items():
            print(f"  {'':<51}{g:<12}" + "".join(f"{_cell(row[c]):>34}" for c in cols))
    for kind, rep in res.get("floor", {}).items():
        for comp, c in rep.items():
            print(f"  undetermined joints, {kind}, frames the {comp} component answers ({100 * c['share']:.1f} %): "
                  f"floored {_cell(c['floored'])}; without the floor {_cell(c['without_floor'])}")


def _print(result: dict) -> None:
    print(f"joint-angle SD calibration: {result['sessions']} sessions from raw IMU counts "
          f"({result['elapsed_s']:.0f} s); real motion of {', '.join(result['subjects'])} (reduced layout: a "
          "subject that trained its grasp prior is solved under one refitted without it), "
          f"{len(result['patients'])} simulated patients x {len(PROTOCOL_GESTURES)} gestures")
    print("coverage = share of samples with |error| < 1 SD (target 68 +/- 5 %) and < 2 SD (target 95 +/- 3 %); "
          "PASS: both in the band, MISS: not")
    print("reduced layout groups: " + "; ".join(f"{g}: {', '.join(n)}" for g, n in result["reduced_groups"].items()))
    for lay, res in result["layouts"].items():
        for which in ("as_shipped", "cross_validated"):
            print(f"\n{lay} layout, {which.replace('_', ' ')}"
                  + (" (held-out folds: one real subject and a group of patients each)"
                     if which == "cross_validated" else ""))
            print(f"  {'group':<18}" + "".join(f"{k + ' <1SD <2SD  sd  rmse':>36}" for k in res[which]))
            rows = next(iter(res[which].values())).keys()
            for g in rows:
                row = ""
                for kind, rep in res[which].items():
                    c = rep[g]
                    mark = "" if g == "dip" else (" PASS" if c["meets_target"] else " MISS")
                    row += (f"{100 * c['within_1sd']:>16.0f}%{100 * c['within_2sd']:>5.0f}%"
                            f"{c['median_sd_deg']:>5.1f}{c['rmse_deg']:>5.1f}{mark:>5}")
                print(f"  {g:<18}{row}")
        if lay == "full":
            m = res["shipped_error_model"]
            print(f"  shipped error model (fitted on {m['fitted_on']['subjects']}, patient seeds "
                  f"{m['fitted_on']['patient_seeds'][0]}-{m['fitted_on']['patient_seeds'][-1]}; "
                  "'as shipped' scores the "
                  f"others only): IMU x/y/z deg {m['imu_sd_deg']}")
        else:
            m = res["shipped_group_sd_scales"]
            print(f"  shipped SD factors {m['scales']} (fitted on {json.dumps(m['fitted_on'])}; 'as shipped' "
                  "scores the other patients only, and real trials it may share)")
            print(f"  fitted per fold: {res['fitted_per_fold']}")
            print("  undetermined joints on simulated patients over-cover by design: their SD is the real-hand "
                  "grasp prior's, which the simulated hands' own synergies do not follow")
        if "fitted_on_all" in res:
            print(f"  fitted on all the data given: {json.dumps(res['fitted_on_all'])}")
        _print_details(lay, res)
    print("\nDIP: no recording measures it. Real motion scores the coupling against the CyberGlove software's DIP "
          "function; simulated motion against the simulator's own DIP (about 2/3 PIP). Neither is DIP ground truth.")
