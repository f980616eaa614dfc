"""Training the gesture model on simulated patients (``glove-rehab train-gestures``).

The training cohort (:data:`TRAINING_SEEDS`) is disjoint from the benchmark's
(:data:`assessment.benchmarks.gestures.BENCH_FIRST_SEED` on): patients with impairment spread over
0-1 and hand lengths over 160-200 mm, three simulated gloves per layout, each patient cued through a
shuffled session of every gesture (:func:`~.dataset.mixed_protocol`), everything from raw IMU counts
through calibration, pipeline, joint solver and the runner's segmentation (:mod:`.dataset`), so the model
learns the joint-angle errors of each layout as well as the hands' variability.

One classifier per layout plus one on both pooled (for other layouts), the temperature of each fitted by
leave-patients-out cross-validation (:func:`~.model.fit_temperature`); the cross-validated accuracy is
kept in the provenance.
"""

from __future__ import annotations

import datetime as _dt
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from assessment.recognition.dataset import LabelledRepetition, SimulatedPatientSpec, cohort, patient_repetitions
from assessment.recognition.features import FEATURE_NAMES, gesture_features
from assessment.recognition.model import GestureModel, LdaClassifier, fit_temperature
from glove.hardware.layouts import layout_segments
from glove.motion import GESTURES
from glove.version import __version__

TRAINING_FIRST_SEED = 1000
TRAINING_PATIENTS = 24
TRAINING_REPS_EACH = 6
TRAINING_GLOVES = 3  # glove seeds 0..2; the benchmark uses others
LAYOUTS = ("full", "reduced")
SHRINKAGE = 0.1
CV_FOLDS = 4


def training_cohort(n: int = TRAINING_PATIENTS, first_seed: int = TRAINING_FIRST_SEED) -> list[SimulatedPatientSpec]:
    """The ``n`` simulated patients the model is trained on, seeds from ``first_seed``, on the training gloves.

    The benchmark's patients and gloves are others (held out).
    """
    return cohort(first_seed, n, gloves=TRAINING_GLOVES)


def _work(job):
    spec, layout, reps_each = job
    return patient_repetitions(spec, layout, GESTURES, reps_each)


def generate(specs: list[SimulatedPatientSpec], layouts=LAYOUTS, reps_each: int = TRAINING_REPS_EACH,
             jobs: int = 1, progress=None) -> list[LabelledRepetition]:
    """Every repetition of every patient on every layout (``jobs`` processes)."""
    work = [(s, lay, reps_each) for s in specs for lay in layouts]
    out: list[LabelledRepetition] = []
    if jobs <= 1:
        results = map(_work, work)
    else:
        pool = ProcessPoolExecutor(max_workers=jobs)
        results = pool.map(_work, work)
    try:
        for i, reps in enumerate(results):
            out += reps
            if progress:
                progress(i + 1, len(work))
    finally:
        if jobs > 1:
            pool.shutdown()
    return out


def feature_matrix(reps: list[LabelledRepetition]) -> tuple[np.ndarray, np.ndarray]:
    """Features ``(N, 40)`` and performed-gesture labels ``(N,)``."""
    x = np.stack([gesture_features(r.postures, r.reference_rad) for r in reps])
    return x, np.array([r.performed for r in reps])


def fit_classifier(reps: list[LabelledRepetition], classes=GESTURES, shrinkage: float = SHRINKAGE,
                   folds: int = CV_FOLDS) -> tuple[LdaClassifier, dict]:
    """LDA on ``reps`` with a cross-validated temperature; returns it and its cross-validation figures."""
    x, y = feature_matrix(reps)
    patients = np.array([r.patient_seed for r in reps])
    ids = np.unique(patients)
    fold_of = {p: i % folds for i, p in enumerate(ids)}
    fold = np.array([fold_of[p] for p in patients])
    m2 = np.zeros((len(y), len(classes)))
    for k in range(folds):
        test = fold == k
        clf = LdaClassifier.fit(x[~test], y[~test], tuple(classes), shrinkage)
        m2[test] = clf.mahalanobis2(x[test])
    y_index = np.array([classes.index(v) for v in y])
    temperature = fit_temperature(m2, y_index)
    held_out = LdaClassifier.fit(x, y, tuple(classes), shrinkage, temperature)
    logit = -0.5 * m2 / temperature
    p = np.exp(logit - logit.max(axis=1, keepdims=True))
    p /= p.sum(axis=1, keepdims=True)
    pred = p.argmax(axis=1)
    correct = pred == y_index
    conf = p.max(axis=1)
    cv = {"repetitions": int(len(y)), "patients": int(len(ids)), "folds": folds,
          "accuracy": round(float(correct.mean()), 4),
          "mean_confidence_right": round(float(conf[correct].mean()), 4) if correct.any() else None,
          "mean_confidence_wrong": round(float(conf[~correct].mean()), 4) if (~correct).any() else None,
          "temperature": round(temperature, 4)}
    return held_out, cv


def train(specs: list[SimulatedPatientSpec], reps_each: int = TRAINING_REPS_EACH, jobs: int = 1,
          progress=None, command: str = "") -> GestureModel:
    """Generate the training data and fit one classifier per layout and one pooled."""
    reps = generate(specs, LAYOUTS, reps_each, jobs, progress)
    classifiers, cv = {}, {}
    for lay in LAYOUTS:
        classifiers[lay], cv[lay] = fit_classifier([r for r in reps if r.layout == lay])
    classifiers["any"], cv["any"] = fit_classifier(reps)
    seeds = [s.seed for s in specs]
    provenance = {
        "trained": _dt.datetime.now(_dt.timezone.utc).date().isoformat(),
        "software_version": __version__,
        "command": command or "glove-rehab train-gestures",
        "data": ("simulated guided sessions (assessment.recognition.dataset): raw IMU counts of the simulated "
                 "glove through calibration, pipeline, joint solver and the protocol runner's segmentation"),
        "patient_seeds": [min(seeds), max(seeds)],
        "glove_seeds": sorted({s.glove_seed for s in specs}),
        "impairment_range": [min(s.impairment for s in specs), max(s.impairment for s in specs)],
        "hand_length_mm_range": [min(s.hand_length_mm for s in specs), max(s.hand_length_mm for s in specs)],
        "repetitions_per_gesture_per_patient": reps_each,
        "layouts": list(LAYOUTS),
        "layout_segments": {lay: list(layout_segments(lay)) for lay in LAYOUTS},
        "classes": list(GESTURES),
        "shrinkage": SHRINKAGE,
        "cross_validation": cv,
        "benchmark_seeds_disjoint": "the benchmark (glove-rehab bench gestures) uses patient seeds from 5000 and glove "
                                    "seeds from 50",
    }
    return GestureModel(classifiers, FEATURE_NAMES, provenance)


def main_progress(done: int, total: int) -> None:
    """Report training progress on one line of stderr."""
    print(f"\r  simulated sessions: {done}/{total}", end="" if done < total else "\n", file=sys.stderr, flush=True)
