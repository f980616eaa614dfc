"""Joint angles under the magnetic disturbance of a home, and without a calibration (``bench disturbance``).

For the CyberGlove subjects the synergy model holds out, the simulator plays real reach-and-grasp finger
motion on gloves of both layouts, each glove calibrated from its own simulated calibration session, once per
condition with the same seeds, so that a condition's difference from the clean run is its own effect:

- ``clean``: no local source (the earth's field only);
- ``phone 10 cm`` / ``phone 10 cm, moving``: a phone beside the palm's IMU, still, or brought in and taken away;
- ``laptop 20 cm``, ``magnet 3 cm``, ``watch``: the other sources of :mod:`glove.simulator.field_sources`;
- ``steel table``: the hand over a steel table top (mirror images and a patchy remanence);
- ``uncalibrated``: no calibration at all (raw sensors: the magnetometers are then not used; the headings at the
  reference pose come from the hand model, :mod:`glove.pipeline.heading_anchor`; the accelerometers' offsets and
  scales come from the session itself, :mod:`glove.calibration.self_acc`, unless ``--acc-self off``).

The pipeline screens every magnetometer sample against the calibrated field (:mod:`glove.orientation.mag_screen`):
IMUs disturbed at the reference pose take their heading from the hand model and run on the gyroscope, the
others drop their disturbed samples; ``--mag-screen off`` runs without both, as before.

Each IMU sees the field at its own position (``docs/simulator-disturbance.md``), so these bend the joint angles,
not just the heading. Printed per layout and condition: the median and the worst joint's RMSE over the joints
with ground truth (the data's DIPs are the CyberGlove software's function of PIP) and the worst joint's
change from clean, against the targets of issue 16: the full layout at most 1 deg worse with a phone at 10 cm
or a steel table, at most 3 deg at its worst joint uncalibrated; the reduced layout at most 2 deg worse (with the
phone, the table, and uncalibrated).

``--constraints hinge`` (or ``all``, with the 2-DoF joints too) runs the pipeline with the kinematic heading
constraints of :mod:`glove.solver.heading_constraints` (``--constraint-window-s``, ``--constraint-prior``);
``--subjects`` and ``--conditions`` pick other subjects (to choose those settings on subjects the scoring
does not use) and fewer conditions.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time
from pathlib import Path

import numpy as np

from glove.cli.options import bounded_float, bounded_int
from glove.hand_model.joints import JOINT_NAMES

CONDITIONS: dict[str, dict] = {
    "clean": {},
    "phone 10 cm": {"phone_cm": 10.0},
    "phone 10 cm, moving": {"phone_cm": 10.0, "moving_sources": True},
    "laptop 20 cm": {"laptop_cm": 20.0},
    "magnet 3 cm": {"magnet_cm": 3.0},
    "watch": {"watch": True},
    "steel table": {"steel_table": True},
    "uncalibrated": {},
}
# (condition, layout) -> the target: ("worse", deg) the worst joint at most that much worse than clean,
# ("worst", deg) the worst joint at most that.
TARGETS: dict[tuple[str, str], tuple[str, float]] = {
    ("phone 10 cm", "full"): ("worse", 1.0), ("steel table", "full"): ("worse", 1.0),
    ("uncalibrated", "full"): ("worst", 3.0),
    ("phone 10 cm", "reduced"): ("worse", 2.0), ("steel table", "reduced"): ("worse", 2.0),
    ("uncalibrated", "reduced"): ("worse", 2.0),
}
_DIP = [j for j, n in enumerate(JOINT_NAMES) if n.endswith("_dip_flex")]
_MEASURED = [j for j in range(len(JOINT_NAMES)) if j not in _DIP]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--motion-data", required=True, help="folder of CyberGlove reach_grasp_s<S>_*.csv trials")
    p.add_argument("--repetitions", type=bounded_int(1, 1000), default=6,
                   help="held-out repetitions played per condition and layout (default 6)")
    p.add_argument("--layouts", default="full,reduced", help="comma-separated layouts (default: both)")
    p.add_argument("--constraints", choices=("off", "hinge", "all"), default="off",
                   help="kinematic heading constraints: off (default), the hinges, or hinges and 2-DoF joints")
    p.add_argument("--constraint-window-s", type=bounded_float(0.0, 600.0, low_open=True), default=None,
                   help="time constant (s) of the constraints' averages (default: the settings' default)")
    p.add_argument("--constraint-prior", type=bounded_float(0.0, 100.0), default=None,
                   help="pull of the heading offsets towards 0 (default: the settings' default)")
    p.add_argument("--mag-screen", choices=("off", "on"), default="on",
                   help="on (default): screen the magnetometers against the calibrated field and take the headings "
                        "of IMUs without a trusted field from the hand model; off: neither (the pipeline before)")
    p.add_argument("--acc-self", choices=("off", "on"), default="on",
                   help="on (default): an uncalibrated glove estimates its accelerometers from the session; off: raw")
    p.add_argument("--subjects", default=None,
                   help="comma-separated CyberGlove subjects (default: those the synergy model holds out)")
    p.add_argument("--conditions", default=None, help="comma-separated conditions (default: all)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _rmse_deg(sq: np.ndarray, n: int) -> np.ndarray:
    return np.degrees(np.sqrt(sq / max(n, 1)))


def measure(folder: Path, repetitions: int, layouts: tuple[str, ...], constraints=None,
            subjects: list[str] | None = None, conditions: tuple[str, ...] | None = None,
            mag_screen: bool = True, acc_self: bool = True) -> dict:
    """The figures of ``bench disturbance``; ``constraints`` a
    :class:`~glove.solver.heading_constraints.HeadingConstraintSettings` or None (off); ``mag_screen`` False
    runs without the magnetometer screen and the model headings; ``acc_self`` False runs an uncalibrated glove on
    its raw accelerometers."""
    from glove.benchmarks.reconstruction import _calibrate, _trials
    from glove.datasets.cyberglove import read_repetitions
    from glove.hand_model.hand import hand_from_size
    from glove.pipeline import PipelineSettings, reconstruct
    from glove.simulator.scenario import Scenario, run_scenario
    from glove.solver import solver_for_layout
    from glove.synergy.model import load_synergy_model

    if subjects is None:
        subjects = list(load_synergy_model().provenance["held_out_subjects"])
    names = ("clean",) + tuple(c for c in (conditions or CONDITIONS) if c != "clean")
    unknown = [c for c in names if c not in CONDITIONS]
    if unknown:
        raise ValueError(f"unknown conditions {unknown}; known: {', '.join(CONDITIONS)}")
    settings = PipelineSettings(heading_constraints=constraints)
    if not mag_screen:
        settings = dataclasses.replace(settings, mag_screen=None, model_headings=False)
    if not acc_self:
        settings = dataclasses.replace(settings, acc_self_calibration=None)
    files = _trials(folder, subjects)
    if not files:
        raise ValueError(f"no reach_grasp trials of subjects {subjects} in {folder}")
    jobs = [(f, r) for f in files for r in range(len(read_repetitions(f)))][:repetitions]
    out: dict = {"subjects": subjects, "repetitions": len(jobs), "layouts": {},
                 "constraints": None if constraints is None else vars(constraints),
                 "mag_screen": bool(mag_screen), "acc_self": bool(acc_self)}
    for layout in layouts:
        cals = {g: _calibrate(layout, g) for g in range(2)}
        res = {}
        for name in names:
            options = CONDITIONS[name]
            sq, n = np.zeros(len(JOINT_NAMES)), 0
            for i, (path, rep) in enumerate(jobs):
                glove, length = i % 2, (165.0, 185.0)[i % 2]
                hand = hand_from_size(length)
                rec = run_scenario(Scenario(motion=str(path), layout=layout, seed=i, glove_seed=glove,
                                            hand_length_mm=length, repetition=rep, **options))
                cal = None if name == "uncalibrated" else cals[glove]
                solver = solver_for_layout(hand, rec.glove.sensor_segments)
                est = reconstruct(rec, hand, cal, settings, solver=solver).angles_rad
                scored = rec.truth.phase_labels == "motion"
                d = est[scored] - rec.truth.angles_rad[scored]
                sq += np.sum(d * d, axis=0)
                n += d.shape[0]
            e = _rmse_deg(sq, n)[_MEASURED]
            res[name] = {"median_deg": round(float(np.median(e)), 2), "mean_deg": round(float(e.mean()), 2),
                         "worst_deg": round(float(e.max()), 2),
                         "worst_joint": JOINT_NAMES[_MEASURED[int(np.argmax(e))]],
                         "per_joint_deg": e.round(2).tolist()}
        clean = np.asarray(res["clean"]["per_joint_deg"])
        for name, r in res.items():
            worse = np.asarray(r["per_joint_deg"]) - clean
            r["worst_joint_worse_than_clean_deg"] = round(float(worse.max()), 2)
            r["joint_most_worse"] = JOINT_NAMES[_MEASURED[int(np.argmax(worse))]]
            target = TARGETS.get((name, layout))
            if target is not None:
                kind, limit = target
                value = r["worst_joint_worse_than_clean_deg"] if kind == "worse" else r["worst_deg"]
                r["target"] = {"kind": kind, "limit_deg": limit, "meets": bool(value <= limit)}
        out["layouts"][layout] = res
    return out


def run(args: argparse.Namespace) -> int:
    layouts = tuple(x for x in args.layouts.split(",") if x)
    if not layouts or any(x not in ("full", "reduced") for x in layouts):
        print("bench disturbance: --layouts takes full and/or reduced")
        return 2
    from glove.solver.heading_constraints import HeadingConstraintSettings

    constraints = None
    if args.constraints != "off":
        kw = {"two_dof": args.constraints == "all"}
        if args.constraint_window_s is not None:
            kw["window_s"] = args.constraint_window_s
        if args.constraint_prior is not None:
            kw["prior_weight"] = args.constraint_prior
        constraints = HeadingConstraintSettings(**kw)
    subjects = [x for x in args.subjects.split(",") if x] if args.subjects else None
    conditions = tuple(x for x in args.conditions.split(",") if x) if args.conditions else None
    t0 = time.perf_counter()
    try:
        screen = args.mag_screen == "on"
        res = measure(Path(args.motion_data), args.repetitions, layouts, constraints, subjects, conditions, screen,
                      args.acc_self == "on")
    except ValueError as exc:
        print(f"bench disturbance: {exc}")
        return 2
    res["elapsed_s"] = round(time.perf_counter() - t0, 1)
    if args.json:
        print(json.dumps(res))
        return 0
    print(f"joint-angle RMSE (deg) under disturbance, held-out subjects {', '.join(res['subjects'])}, "
          f"{res['repetitions']} repetitions per condition, same seeds ({res['elapsed_s']:.0f} s)")
    c = res["constraints"]
    print("  heading constraints: " + ("off" if c is None else
          f"{'hinges and 2-DoF joints' if c['two_dof'] else 'hinges'}, window {c['window_s']:g} s, "
          f"prior {c['prior_weight']:g}"))
    print(f"  magnetometer screen: {'on' if res['mag_screen'] else 'off'}; uncalibrated accelerometers: "
          f"{'estimated from the session' if res['acc_self'] else 'raw'}")
    for layout, conditions in res["layouts"].items():
        print(f"  {layout} layout:")
        for name, r in conditions.items():
            line = (f"    {name:<22} median {r['median_deg']:5.2f}, mean {r['mean_deg']:5.2f}, "
                    f"worst {r['worst_deg']:5.2f} ({r['worst_joint']}); "
                    f"worst change from clean {r['worst_joint_worse_than_clean_deg']:+5.2f} ({r['joint_most_worse']})")
            t = r.get("target")
            if t:
                what = "worse than clean" if t["kind"] == "worse" else "worst joint"
                line += f"   target {what} <= {t['limit_deg']:g}: {'meets' if t['meets'] else 'MISSES'}"
            print(line)
    return 0
