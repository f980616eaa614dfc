"""Labelled repetitions from simulated guided sessions, from raw IMU counts through the whole pipeline.

One call (:func:`simulated_repetitions`) runs what a real session runs, in batch: the glove's calibration
session simulated and calibrated (:func:`glove.calibration.session.calibrate_session`), the patient
cued by the protocol (:func:`~assessment.simulated_patient_source.simulate_guided_session`), the
pipeline with the layout's joint solver from the raw int16 counts, the protocol runner's segmentation,
and the postures the recogniser reads (:mod:`.features`). Training (:mod:`.training`) and the benchmark
(:mod:`assessment.benchmarks.gestures`) both use it, on disjoint patient seeds.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from assessment.metrics import RepetitionResult
from assessment.protocols import Calibrated, Cue, ProtocolRunner, RepetitionSegmented, load_protocol
from assessment.protocols.definitions import Protocol
from assessment.protocols.runner import PRE_CUE_S
from assessment.recognition.features import RepetitionPostures, repetition_postures
from assessment.simulated_patient_source import (
    PatientSettings,
    calibration_recording,
    predicted_go_times_s,
    simulate_guided_session,
)
from glove.motion import GESTURES

# "Go" texts of the gestures no shipped protocol asks for.
INSTRUCTIONS = {
    "rest": "Keep your hand relaxed on the table. Go!",
    "index_point": "Point with your index finger. Go!",
    "fist_clench": "Make a fist. Go!",
    "open_hand": "Open your hand wide. Go!",
    "pinch": "Pinch: bring the tips of your thumb and index together. Go!",
    "thumbs_up": "Thumbs up: close your fingers, thumb straight up. Go!",
}


@dataclass(frozen=True)
class LabelledRepetition:
    """One repetition of a simulated session: what was cued, what the hand did, what the pipeline saw."""

    layout: str
    patient_seed: int
    impairment: float
    hand_length_mm: float
    index: int
    cued: str
    performed: str
    kind: str
    postures: RepetitionPostures
    reference_rad: np.ndarray
    detected: bool
    result: RepetitionResult | None = None
    samples: tuple[np.ndarray, np.ndarray] | None = None  # (t_s, angles_rad float32) of the window, if kept


def mixed_protocol(gestures: tuple[str, ...], reps_each: int, seed: int, base: str = "index_point") -> Protocol:
    """A protocol asking for each of ``gestures`` ``reps_each`` times in a shuffled order (``base``'s timing).

    The shipped protocols never ask for "rest"; a recogniser must still tell it (a patient who does not
    move), so benchmarks and training cue it too.
    """
    order = np.repeat(np.array(gestures), reps_each)
    np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(4242,))).shuffle(order)
    p = load_protocol(base)
    instructions = {**INSTRUCTIONS, **p.instructions}
    return replace(p, name="mixed", gestures=tuple(str(g) for g in order), instructions=instructions)


@lru_cache(maxsize=32)
def glove_calibration(layout: str, glove_seed: int, rate_hz: float = 100.0, hand: str = "right"):
    """The calibration of simulated glove ``glove_seed`` (made for ``hand``) from its own calibration session."""
    from glove.calibration.session import calibrate_session

    settings = PatientSettings(layout=layout, glove_seed=glove_seed, rate_hz=rate_hz, hand=hand)
    return calibrate_session(calibration_recording(settings)).calibration


def simulated_repetitions(protocol: Protocol, settings: PatientSettings, *, solver=None, keep_samples: bool = False,
                          hand_model_mm: float | None = None) -> list[LabelledRepetition]:
    """Every repetition of one simulated guided session, processed like a real one (see the module docstring).

    ``solver``: a joint solver (default: :func:`glove.solver.solver_for_layout` for the layout and hand).
    ``keep_samples``: keep each repetition's samples (from ``PRE_CUE_S`` before its cue to the next cue).
    ``hand_model_mm``: the hand length the pipeline assumes (default: the patient's own, as measured).
    The pipeline processes the hand the patient wears the glove on (``settings.hand``; a glove that does not
    say is worn on the right hand).
    """
    from glove.hand_model.hand import hand_from_size
    from glove.pipeline import reconstruct
    from glove.solver import solver_for_layout

    calibration = glove_calibration(settings.layout, settings.glove_seed, settings.rate_hz, settings.hand)
    side = "left" if settings.hand == "left" else "right"
    if hand_model_mm is None:
        hand = hand_from_size(settings.hand_length_mm, settings.hand_breadth_mm, side=side)
    else:
        hand = hand_from_size(hand_model_mm, side=side)
    go = predicted_go_times_s(protocol)
    for _ in range(3):
        sim = simulate_guided_session(protocol, settings, go)
        rec = sim.recording
        out = reconstruct(rec, hand, calibration, solver=solver or solver_for_layout(hand, rec.glove.sensor_segments))
        t = out.device_timestamp_us * 1e-6
        runner = ProtocolRunner(protocol)
        events = runner.feed(t, out.angles_rad)
        events += runner.finish()
        cued = [e.t_s for e in events if isinstance(e, Cue) and e.step == "go"]
        if len(cued) == len(go) and np.allclose(cued, go, atol=1e-6):
            break
        go = cued  # the runner cued elsewhere (calibration restarted): let the patient follow those cues
    else:
        raise RuntimeError("the simulated patient could not follow the runner's cues")
    reference = next((np.asarray(e.reference_rad) for e in events if isinstance(e, Calibrated)), np.zeros(20))
    performed = {p.repetition: p for p in sim.performed}
    out_reps = []
    for e in events:
        if not isinstance(e, RepetitionSegmented):
            continue
        r = e.result
        p = performed[r.index]
        samples = None
        if keep_samples:
            sel = (t >= r.cue_s - PRE_CUE_S) & (t < r.cue_s + protocol.timing.repetition_s)
            samples = (t[sel], out.angles_rad[sel].astype(np.float32))
        out_reps.append(LabelledRepetition(
            layout=settings.layout, patient_seed=settings.seed, impairment=settings.impairment,
            hand_length_mm=settings.hand_length_mm, index=r.index, cued=p.cued, performed=p.performed, kind=p.kind,
            postures=repetition_postures(t, out.angles_rad, r, protocol), reference_rad=reference,
            detected=bool(r.detected), result=r, samples=samples))
    return out_reps


@dataclass(frozen=True)
class SimulatedPatientSpec:
    """One simulated patient of a training or benchmark cohort."""

    seed: int
    impairment: float
    hand_length_mm: float
    glove_seed: int


def cohort(first_seed: int, n: int, *, impairments=None, hand_lengths_mm=None, gloves: int = 3,
           first_glove: int = 0) -> list[SimulatedPatientSpec]:
    """``n`` patients with seeds ``first_seed ..``: impairment and hand length spread evenly (or cycled)."""
    rng = np.random.default_rng(first_seed)
    out = []
    for i in range(n):
        imp = impairments[i % len(impairments)] if impairments is not None else float((i + rng.uniform()) / n)
        hand = (hand_lengths_mm[i % len(hand_lengths_mm)] if hand_lengths_mm is not None
                else float(rng.uniform(160.0, 200.0)))
        out.append(SimulatedPatientSpec(seed=first_seed + i, impairment=round(min(imp, 1.0), 3),
                                        hand_length_mm=round(hand, 1), glove_seed=first_glove + i % gloves))
    return out


def patient_repetitions(spec: SimulatedPatientSpec, layout: str, gestures=GESTURES, reps_each: int = 6,
                        errors: float = 0.0, keep_samples: bool = False,
                        hand_model_mm: float | None = None, hand: str = "right") -> list[LabelledRepetition]:
    """A mixed session of one cohort patient on one layout (the unit of work a process pool runs), wearing a
    glove on ``hand`` (``'right'`` or ``'left'``)."""
    settings = PatientSettings(layout=layout, seed=spec.seed, glove_seed=spec.glove_seed, impairment=spec.impairment,
                               hand_length_mm=spec.hand_length_mm, errors=errors, speed=float("inf"), hand=hand)
    return simulated_repetitions(mixed_protocol(tuple(gestures), reps_each, spec.seed), settings,
                                 keep_samples=keep_samples, hand_model_mm=hand_model_mm)
