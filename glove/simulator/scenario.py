"""A whole simulated session from a handful of options: the ``simulate`` command and ``sim://`` URLs.

A scenario names a motion (a scripted protocol gesture or a CyberGlove CSV of real finger motion), a layout,
a hand and a seed. Like a real session, every recording starts with the hand still in the reference pose
(flat, natural extension) and moves smoothly into the motion.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, replace
from numbers import Integral, Real
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline

from glove.files.recording import Recording
from glove.hand_model.hand import joint_limits_rad
from glove.hardware.device import GLOVE_HANDS
from glove.motion import GESTURES
from glove.motion.profiles import min_jerk
from glove.ranges import (
    ERROR_RATE_RANGE,
    FRAME_DROP_RANGE,
    HAND_BREADTH_RANGE_MM,
    HAND_LENGTH_RANGE_MM,
    IMPAIRMENT_RANGE,
    MOVEMENT_RANGE_S,
    RATE_RANGE_HZ,
    REACTION_RANGE_S,
    REFERENCE_RANGE_S,
    REPETITION_RANGE,
    REPS_RANGE,
    SEED_RANGE,
    SOURCE_DISTANCE_RANGE_CM,
)  # fmt: skip
from glove.simulator.arm import ArmMotionSettings
from glove.simulator.field_sources import SourcePlacement, SteelTable
from glove.simulator.simulate import SimulationConfig, simulate, simulated_serial

# Holding a calibration pose on purpose, a person sways far less than a forearm resting during exercise.
CALIBRATION_ARM = ArmMotionSettings(sway_rotation_deg=0.6, sway_translation_mm=2.0)

REFERENCE_PHASE = "reference"
TRANSITION_PHASE = "transition"
CALIBRATION_MOTION = "calibration"


@dataclass(frozen=True)
class GloveOptions:
    """A simulated glove on a simulated hand: the ``sim://`` options every simulated source shares.

    A scripted session (:class:`Scenario`) and a cue-following patient
    (``assessment.simulated_patient_source.PatientSettings``) extend it; :func:`check_options` checks it.

    Attributes
    ----------
    layout : ``'full'`` or ``'reduced'``.
    seed : the patient (rest posture, tremor, every repetition) and the session's sensor noise.
    hand_length_mm, hand_breadth_mm : the hand (breadth from the length when None).
    impairment : 0 (healthy) to 1 (severely impaired).
    rate_hz : the glove's sample rate.
    magnetic_disturbance : add one episode of magnetic disturbance, the same at every IMU (the old model).
    frame_drop_rate : fraction of frames lost on the way.
    glove_seed : which simulated glove (its IMU errors); the session's ``seed`` when None. Record the
        calibration session and the exercise sessions with the same ``glove_seed`` and their own ``seed``.
    phone_cm, laptop_cm, magnet_cm : a phone, a laptop, a small magnet this far (cm) beside the palm's IMU,
        each a dipole seen by every IMU at its own position (``docs/simulator-disturbance.md``); None for none.
    watch : a watch with a magnetic clasp on the wrist (moves with the hand).
    steel_table : the hand rests on a steel table top (images of the sources, patchy remanence).
    moving_sources : the phone, laptop and magnet are brought in from three times their distance and taken
        away again every 10 s once the reference pose is over; else they lie still for the whole session.
    hand : the hand that wears the glove, ``'right'`` or ``'left'`` (a glove made for that hand, which says
        so in its hello); ``'unknown'``: a right hand whose glove does not say its side (protocol 1.0).
    """

    layout: str = "reduced"
    seed: int = 0
    hand_length_mm: float = 180.0
    hand_breadth_mm: float | None = None
    impairment: float = 0.0
    rate_hz: float = 100.0
    magnetic_disturbance: bool = False
    frame_drop_rate: float = 0.0
    glove_seed: int | None = None
    phone_cm: float | None = None
    laptop_cm: float | None = None
    magnet_cm: float | None = None
    watch: bool = False
    steel_table: bool = False
    moving_sources: bool = False
    hand: str = "right"

    def __post_init__(self) -> None:
        # One schema for every way a simulated glove is made (``simulate``, ``simulate-glove``, ``sim://``, a
        # cued patient): the ranges of glove.ranges, with a message that names the option.
        check_options(self)

    def source_placements(self) -> tuple[SourcePlacement, ...]:
        """The magnetic sources around the hand, placed when it is simulated."""
        out = [
            SourcePlacement(kind, distance_cm / 100.0, self.moving_sources)
            for kind, distance_cm in (("phone", self.phone_cm), ("laptop", self.laptop_cm), ("magnet", self.magnet_cm))
            if distance_cm is not None
        ]
        if self.watch:
            out.append(SourcePlacement("watch"))
        return tuple(out)


@dataclass(frozen=True)
class CueOptions:
    """The options of a patient who follows a protocol's cues (``assessment.simulated_patient_source``).

    Declared with the rest of the ``sim://`` schema so that a scripted ``sim://`` (which gets no cues and
    ignores them) and a cued one parse and check them alike.

    Attributes
    ----------
    errors : fraction of repetitions done wrong (half another gesture, half only part of the way).
    reaction_s, movement_s : nominal healthy reaction and movement times, s (impairment slows them).
    """

    errors: float = 0.0
    reaction_s: float = 0.3
    movement_s: float = 0.6

    def __post_init__(self) -> None:
        check_options(self)


@dataclass(frozen=True)
class Scenario(GloveOptions):
    """Options of one scripted simulated session (the query keys of a ``sim://`` URL): a glove and a motion.

    Attributes
    ----------
    motion : a gesture of :data:`glove.motion.GESTURES`, ``'calibration'`` (the calibration session of
        :mod:`glove.simulator.calibration_motion`), or the path of a CyberGlove CSV trial.
    reps : repetitions of a scripted gesture (ignored for a CSV).
    reference_s : seconds held still in the reference pose at the start.
    repetition : which repetition of a CyberGlove trial file (each file holds several, one after another).

    The glove, the hand and their surroundings: :class:`GloveOptions` (``impairment`` applies to scripted
    gestures only).
    """

    motion: str = "fist_clench"
    reps: int = 5
    reference_s: float = 3.0
    repetition: int = 0

    def __post_init__(self) -> None:
        motions = GESTURES + (CALIBRATION_MOTION,)
        if not isinstance(self.motion, str) or (self.motion not in motions and not self.is_csv()):
            raise ValueError(f"motion must be one of {', '.join(motions)} or a CyberGlove .csv file, got "
                             f"{self.motion!r}")
        super().__post_init__()

    def is_csv(self) -> bool:
        return self.motion.lower().endswith(".csv")

    @staticmethod
    def from_query(options: Mapping[str, str]) -> "Scenario":
        """A scenario from text options (a ``sim://`` URL's query), each converted to its field's type.

        The cue options (:data:`CUE_OPTIONS`) are checked and then left out: a scripted scenario has no
        cues to answer. Raises ``ValueError`` naming an unknown key or a value that is not of its type or range.
        """
        values = parse_sim_options(options)
        return Scenario(**{k: v for k, v in values.items() if k not in CUE_OPTIONS})



# The options of a cue-following simulated patient beyond the scenario's, with their types.
CUE_OPTIONS = {f.name: str(f.type) for f in dataclasses.fields(CueOptions)}
LAYOUTS = ("full", "reduced")
FLAG_OPTIONS = ("magnetic_disturbance", "watch", "steel_table", "moving_sources")
# Every number a ``sim://`` URL may carry, scripted or cued: (name, closed range, kind).
OPTION_RANGES = (
    ("reps", REPS_RANGE, Integral),
    ("seed", SEED_RANGE, Integral),
    ("glove_seed", SEED_RANGE, Integral),
    ("repetition", REPETITION_RANGE, Integral),
    ("hand_length_mm", HAND_LENGTH_RANGE_MM, Real),
    ("hand_breadth_mm", HAND_BREADTH_RANGE_MM, Real),
    ("impairment", IMPAIRMENT_RANGE, Real),
    ("rate_hz", RATE_RANGE_HZ, Real),
    ("reference_s", REFERENCE_RANGE_S, Real),
    ("frame_drop_rate", FRAME_DROP_RANGE, Real),
    ("phone_cm", SOURCE_DISTANCE_RANGE_CM, Real),
    ("laptop_cm", SOURCE_DISTANCE_RANGE_CM, Real),
    ("magnet_cm", SOURCE_DISTANCE_RANGE_CM, Real),
    ("errors", ERROR_RATE_RANGE, Real),
    ("reaction_s", REACTION_RANGE_S, Real),
    ("movement_s", MOVEMENT_RANGE_S, Real),
)


def check_options(obj) -> None:
    """Check the ``sim://`` options a dataclass holds (a :class:`Scenario`, a cued patient's settings).

    The one check of these options: every attribute of ``obj`` named in :data:`OPTION_RANGES`, ``layout`` and
    the flags of :data:`FLAG_OPTIONS`; None passes where the field's type allows it. ``ValueError`` names the
    option, its range and the value.
    """
    optional = {f.name for f in dataclasses.fields(obj) if "None" in str(f.type)}
    if hasattr(obj, "layout") and obj.layout not in LAYOUTS:
        raise ValueError(f"layout must be full or reduced, got {obj.layout!r}")
    if hasattr(obj, "hand") and obj.hand not in GLOVE_HANDS:
        raise ValueError(f"hand must be {', '.join(GLOVE_HANDS)}, got {obj.hand!r:.40}")
    for name, (low, high), kind in OPTION_RANGES:
        if not hasattr(obj, name):
            continue
        value = getattr(obj, name)
        if value is None and name in optional:
            continue
        if isinstance(value, bool) or not isinstance(value, kind) or not (low <= value <= high):  # NaN fails too
            raise ValueError(f"{name} must be {'a whole number' if kind is Integral else 'a number'} from {low:g} "
                             f"to {high:g}, got {value!r}")
    for name in FLAG_OPTIONS:
        if hasattr(obj, name) and not isinstance(getattr(obj, name), bool):
            raise ValueError(f"{name} must be true or false, got {getattr(obj, name)!r}")


def parse_sim_options(options: Mapping[str, str]) -> dict:
    """The text options of a ``sim://`` URL (without ``speed``) as checked values of their declared types.

    The one parser of these options, for a scripted glove (:meth:`Scenario.from_query`) and a cue-following
    one alike, each converted to the type its field declares (:class:`Scenario`, :class:`CueOptions`) and
    checked by building them (so ``motion`` and ``reps`` are checked even where a protocol decides them).
    """
    fields = {f.name: str(f.type) for f in dataclasses.fields(Scenario)}
    types = {**fields, **CUE_OPTIONS}
    unknown = sorted(set(options) - set(types))
    if unknown:
        raise ValueError(f"unknown option(s) {', '.join(unknown)}; known: {', '.join(types)}")
    values = {key: _field_value(key, text, types[key]) for key, text in options.items()}
    Scenario(**{k: v for k, v in values.items() if k in fields})
    cue = {k: v for k, v in values.items() if k in CUE_OPTIONS}
    CueOptions(**cue)  # checks them
    return values

def _field_value(key: str, text: str, annotation: str):
    """Text as the type a Scenario field declares (``annotation``, e.g. ``'int | None'``)."""
    try:
        if "None" in annotation and text.lower() in ("", "none"):
            return None
        if annotation.startswith("bool"):
            low = text.lower()
            if low not in ("1", "true", "yes", "on", "0", "false", "no", "off", ""):
                raise ValueError(text)
            return low in ("1", "true", "yes", "on", "")
        if annotation.startswith("int"):
            return int(text)
        if annotation.startswith("float"):
            value = float(text)
            if not np.isfinite(value):
                raise ValueError(text)
            return value
        return text
    except ValueError:
        raise ValueError(f"option {key}={text!r} is not a valid {annotation}") from None


@dataclass(frozen=True)
class LabelledMotion:
    """A joint trajectory ready to simulate: uniform ``t_s`` (N,) from 0, angles (N, 20), wrist (N, 2), labels."""

    t_s: np.ndarray
    angles_rad: np.ndarray
    wrist_rad: np.ndarray
    gesture_labels: np.ndarray
    phase_labels: np.ndarray
    rep_index: np.ndarray
    palm_path: object = None
    arm: ArmMotionSettings | None = None

    @property
    def reference_end_s(self) -> float:
        """End of the still reference pose at the start."""
        ref = self.phase_labels == REFERENCE_PHASE
        return float(self.t_s[ref][-1]) if ref.any() else 0.0


def with_reference_start(
    t_s: np.ndarray, angles_rad: np.ndarray, wrist_rad: np.ndarray, rate_hz: float, reference_s: float,
    transition_s: float = 1.5
) -> LabelledMotion:
    """Resample a trajectory to ``rate_hz`` and put a still reference pose and a smooth transition before it.

    The transition blends from the reference pose (all joints 0, wrist straight) into the trajectory's first
    posture with a minimum-jerk profile, so velocities and accelerations stay continuous.
    """
    from glove.motion import reference_pose_rad, reference_wrist_rad

    t = np.asarray(t_s, float) - float(t_s[0])
    n_motion = int(np.floor(t[-1] * rate_hz)) + 1
    tm = np.arange(n_motion) / rate_hz
    angles = CubicSpline(t, angles_rad, axis=0)(tm)
    wrist = CubicSpline(t, wrist_rad, axis=0)(tm)
    n_ref = int(round(reference_s * rate_hz))
    n_tr = int(round(transition_s * rate_hz))
    ref_pose, ref_wrist = reference_pose_rad(), reference_wrist_rad()
    blend = min_jerk(np.arange(1, n_tr + 1) / n_tr)[:, None]
    out_angles = np.concatenate(
        (np.tile(ref_pose, (n_ref, 1)), ref_pose + blend * (angles[0] - ref_pose), angles)
    )
    out_wrist = np.concatenate((np.tile(ref_wrist, (n_ref, 1)), ref_wrist + blend * (wrist[0] - ref_wrist), wrist))
    n = out_angles.shape[0]
    phases = np.array([REFERENCE_PHASE] * n_ref + [TRANSITION_PHASE] * n_tr + ["motion"] * n_motion)
    return LabelledMotion(
        t_s=np.arange(n) / rate_hz,
        angles_rad=out_angles,
        wrist_rad=out_wrist,
        gesture_labels=np.full(n, ""),
        phase_labels=phases,
        rep_index=np.full(n, -1, dtype=np.int64),
    )


def calibration_motion(rate_hz: float) -> LabelledMotion:
    """The calibration session: fingers in the reference pose, the whole hand through still, poses, eight."""
    from glove.simulator.calibration_motion import CalibrationPath

    path = CalibrationPath()
    n = int(round(path.timing.total_s * rate_hz))
    t = np.arange(n) / rate_hz
    phases = np.full(n, TRANSITION_PHASE, dtype="<U24")
    for name, start, end in path.segments():
        phases[(t >= start) & (t < end)] = REFERENCE_PHASE if name == "still" else name
    return LabelledMotion(
        t_s=t,
        angles_rad=np.zeros((n, 20)),
        wrist_rad=np.zeros((n, 2)),
        gesture_labels=np.full(n, ""),
        phase_labels=phases,
        rep_index=np.full(n, -1, dtype=np.int64),
        palm_path=path,
        arm=CALIBRATION_ARM,
    )


def scenario_motion(s: Scenario) -> LabelledMotion:
    """The labelled joint trajectory of a scenario (scripted gesture, calibration, or CyberGlove CSV)."""
    if s.motion == CALIBRATION_MOTION:
        return calibration_motion(s.rate_hz)
    if s.is_csv():
        from glove.datasets.cyberglove import read_trial, resample

        path = Path(s.motion)
        if not path.is_file():
            raise FileNotFoundError(f"motion file {path} not found")
        traj = resample(read_trial(path, repetition=s.repetition), s.rate_hz)
        # The CyberGlove's calibration puts some samples beyond what a hand can do (ring MCP at 150 deg);
        # the simulated hand moves within the published limits (see docs/cyberglove-mapping.md).
        lim = joint_limits_rad()
        angles = np.clip(traj.angles_rad, lim[:, 0], lim[:, 1])
        return with_reference_start(traj.t_s, angles, traj.wrist_rad, s.rate_hz, s.reference_s)
    from glove.motion import GESTURES, MotionSpec, scripted_motion

    if s.motion not in GESTURES:
        raise ValueError(f"unknown motion {s.motion!r}: give one of {', '.join(GESTURES)} or a CSV file")
    m = scripted_motion(
        MotionSpec(
            gesture=s.motion, reps=s.reps, rate_hz=s.rate_hz, seed=s.seed, impairment=s.impairment,
            reference_s=s.reference_s
        )
    )
    return LabelledMotion(
        t_s=m.t_s,
        angles_rad=m.angles_rad,
        wrist_rad=m.wrist_rad,
        gesture_labels=np.asarray(m.gesture_labels).astype(str),
        phase_labels=np.asarray(m.phase_labels).astype(str),
        rep_index=np.asarray(m.rep_index, dtype=np.int64),
    )


def simulation_config(s: GloveOptions, reference_end_s: float = 0.0, **overrides) -> SimulationConfig:
    """The simulator settings of a scenario (or any glove options); ``overrides`` replace any config field."""
    cfg = SimulationConfig(
        layout=s.layout,
        rate_hz=s.rate_hz,
        seed=s.seed,
        hand_length_mm=s.hand_length_mm,
        hand_breadth_mm=s.hand_breadth_mm,
        side="right" if s.hand == "unknown" else s.hand,
        glove_says_side=s.hand != "unknown",
        random_magnetic_disturbance=s.magnetic_disturbance,
        source_placements=s.source_placements(),
        steel_table=SteelTable() if s.steel_table else None,
        frame_drop_rate=s.frame_drop_rate,
        still_until_s=reference_end_s,
        glove_seed=s.glove_seed,
        serial_number=simulated_serial(s.seed if s.glove_seed is None else s.glove_seed),
    )
    return replace(cfg, **overrides) if overrides else cfg


def run_scenario(s: Scenario, source: str = "", **overrides) -> Recording:
    """Simulate a whole scenario into a recording with its ground truth."""
    m = scenario_motion(s)
    if m.arm is not None:
        overrides = {"arm": m.arm, **overrides}
    cfg = simulation_config(s, m.reference_end_s, **overrides)
    return simulate(
        m.t_s,
        m.angles_rad,
        cfg,
        wrist_rad=m.wrist_rad,
        gesture_labels=m.gesture_labels,
        phase_labels=m.phase_labels,
        rep_index=m.rep_index,
        source=source,
        palm_path=m.palm_path,
    )
