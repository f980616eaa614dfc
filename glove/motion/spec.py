"""The records of a scripted motion: what to script (:class:`MotionSpec`), each repetition planned
(:class:`Repetition`) and what comes out (:class:`Motion`)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from glove.hand_model.joints import JOINT_NAMES, N_JOINTS
from glove.motion.gestures import GESTURES, REFERENCE_LABEL, REST_LABEL
from glove.motion.profiles import Submovement, submovement_profile

# The phases a protocol runner segments: the calibration reference pose, the transition into rest, rest
# between repetitions, the reaction time after the "go" cue, the movement to the gesture, the hold, the
# release back to rest.
PHASES: tuple[str, ...] = ("reference", "transition", "rest", "reaction", "movement", "hold", "release")


@dataclass(frozen=True)
class Repetition:
    """One planned repetition: the timing drawn for it and the postures it goes through.

    Times in seconds on the recording's clock; postures ``(20,)`` rad (:data:`JOINT_NAMES` order), wrist
    ``(2,)`` rad (flexion, radial deviation). Noise-free: tremor and drift are added by the patient.
    """

    index: int
    gesture: str
    cue_s: float
    reaction_s: float
    movement_s: float
    hold_s: float
    release_s: float
    start_rad: np.ndarray
    target_rad: np.ndarray
    end_rad: np.ndarray
    wrist_start_rad: np.ndarray
    wrist_target_rad: np.ndarray
    wrist_end_rad: np.ndarray
    move_strokes: tuple[Submovement, ...]
    release_strokes: tuple[Submovement, ...]

    @property
    def onset_s(self) -> float:
        """Movement onset: the cue plus the reaction time."""
        return self.cue_s + self.reaction_s

    @property
    def hold_start_s(self) -> float:
        return self.onset_s + self.movement_s

    @property
    def release_start_s(self) -> float:
        return self.hold_start_s + self.hold_s

    @property
    def end_s(self) -> float:
        """Back at rest."""
        return self.release_start_s + self.release_s

    def _progress(self, t_s) -> tuple[np.ndarray, np.ndarray]:
        t = np.asarray(t_s, dtype=float)
        move = submovement_profile((t - self.onset_s) / self.movement_s, self.move_strokes)
        release = submovement_profile((t - self.release_start_s) / self.release_s, self.release_strokes)
        return move[:, None], release[:, None]

    def posture_rad(self, t_s) -> np.ndarray:
        """``(N, 20)`` noise-free joint angles at times ``t_s`` (N,): start, to target, back to the end posture."""
        m, r = self._progress(t_s)
        return self.start_rad + (self.target_rad - self.start_rad) * m + (self.end_rad - self.target_rad) * r

    def wrist_rad(self, t_s) -> np.ndarray:
        """``(N, 2)`` noise-free wrist angles at times ``t_s`` (N,)."""
        m, r = self._progress(t_s)
        return self.wrist_start_rad + (self.wrist_target_rad - self.wrist_start_rad) * m + (
            self.wrist_end_rad - self.wrist_target_rad) * r

    def phase_labels(self, t_s) -> np.ndarray:
        """``(N,)`` phase of each time: ``rest`` outside [cue, end), else reaction/movement/hold/release."""
        t = np.asarray(t_s, dtype=float)
        edges = [self.cue_s, self.onset_s, self.hold_start_s, self.release_start_s, self.end_s]
        names = np.array(["rest", "reaction", "movement", "hold", "release", "rest"])
        return names[np.searchsorted(edges, t, side="right")]


@dataclass(frozen=True)
class Motion:
    """A labelled joint trajectory of the 20 joints (and the wrist) on a uniform time base.

    Attributes
    ----------
    t_s : (N,)
        Uniform sample times, s.
    angles_rad : (N, 20)
        Joint angles, rad, in :attr:`joint_names` order (:data:`JOINT_NAMES`).
    wrist_rad : (N, 2)
        Wrist flexion and radial deviation, rad.
    gesture_labels : (N,) str
        Gesture cued at each sample (from its cue to the end of its release); ``"reference"`` during the
        reference pose and ``"rest"`` elsewhere.
    phase_labels : (N,) str
        One of :data:`PHASES` per sample.
    cue_times_s : (R,)
        Time of each "go" cue, s.
    rep_index : (N,) int
        Repetition each sample belongs to (cue to end of release), -1 outside.
    repetitions
        The ground truth plan of each repetition (timing, postures, sub-movements).
    joint_names
        :data:`JOINT_NAMES`.
    """

    t_s: np.ndarray
    angles_rad: np.ndarray
    wrist_rad: np.ndarray
    gesture_labels: np.ndarray
    phase_labels: np.ndarray
    cue_times_s: np.ndarray
    rep_index: np.ndarray
    repetitions: tuple[Repetition, ...] = ()
    joint_names: tuple[str, ...] = field(default=JOINT_NAMES)

    def __post_init__(self):
        t = np.asarray(self.t_s)
        if t.ndim != 1 or t.size < 2:
            raise ValueError(f"t_s must be (N,) with N >= 2, got shape {t.shape}")
        dt = np.diff(t)
        if not (np.all(np.isfinite(t)) and dt[0] > 0 and np.allclose(dt, dt[0], rtol=1e-6, atol=1e-9)):
            raise ValueError("t_s must be finite, increasing and uniformly sampled")
        n = t.size
        if tuple(self.joint_names) != JOINT_NAMES:
            raise ValueError("joint_names must be glove.hand_model.joints.JOINT_NAMES")
        for name, shape in (("angles_rad", (n, N_JOINTS)), ("wrist_rad", (n, 2)), ("gesture_labels", (n,)),
                            ("phase_labels", (n,)), ("rep_index", (n,))):
            if np.shape(getattr(self, name)) != shape:
                raise ValueError(f"{name} must have shape {shape}, got {np.shape(getattr(self, name))}")
        if not np.all(np.isfinite(self.angles_rad)) or not np.all(np.isfinite(self.wrist_rad)):
            raise ValueError("angles_rad and wrist_rad must be finite")
        if np.ndim(self.cue_times_s) != 1:
            raise ValueError(f"cue_times_s must be (R,), got shape {np.shape(self.cue_times_s)}")
        bad = set(np.unique(self.phase_labels)) - set(PHASES)
        if bad:
            raise ValueError(f"unknown phase labels {sorted(bad)}; known: {', '.join(PHASES)}")
        bad = set(np.unique(self.gesture_labels)) - set(GESTURES) - {REFERENCE_LABEL, REST_LABEL}
        if bad:
            raise ValueError(f"unknown gesture labels {sorted(bad)}")
        r = np.asarray(self.rep_index)
        if not np.issubdtype(r.dtype, np.integer) or r.min() < -1 or r.max() >= len(self.cue_times_s):
            raise ValueError("rep_index must be integers in [-1, number of cues)")

    @property
    def rate_hz(self) -> float:
        """Sampling rate, Hz."""
        return float(1.0 / (self.t_s[1] - self.t_s[0]))


@dataclass(frozen=True)
class MotionSpec:
    """A scripted protocol: ``reps`` repetitions of one gesture after the reference pose.

    Attributes
    ----------
    gesture
        One of :data:`GESTURES`.
    reps
        Number of repetitions (0 gives reference, transition and rest only).
    rate_hz
        Sampling rate, Hz (10-2000).
    seed
        Non-negative integer; the same spec gives the same motion.
    impairment
        0 (healthy) to 1 (severe).
    reference_s
        Seconds still in the reference pose at the start (calibration).
    transition_s
        Seconds of the minimum-jerk transition from the reference pose into rest.
    rest_s
        Nominal rest before each cue and after the last repetition, s (each varies ±20 %).
    reaction_s, movement_s, hold_s, release_s
        Nominal healthy reaction time, movement time, hold and release time, s (slowed by impairment,
        varied per repetition).
    """

    gesture: str
    reps: int = 10
    rate_hz: float = 100.0
    seed: int = 0
    impairment: float = 0.0
    reference_s: float = 3.0
    transition_s: float = 1.5
    rest_s: float = 2.0
    reaction_s: float = 0.3
    movement_s: float = 0.6
    hold_s: float = 1.5
    release_s: float = 0.6

    def __post_init__(self):
        if self.gesture not in GESTURES:
            raise ValueError(f"unknown gesture {self.gesture!r}; known: {', '.join(GESTURES)}")
        for name in ("reps", "seed"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 0:
                raise ValueError(f"{name} must be a non-negative integer, got {v!r}")
        ranges = {"rate_hz": (10.0, 2000.0), "impairment": (0.0, 1.0), "reference_s": (0.0, 600.0),
                  "transition_s": (0.2, 30.0), "rest_s": (0.2, 600.0), "reaction_s": (0.05, 2.0),
                  "movement_s": (0.2, 5.0), "hold_s": (0.0, 600.0), "release_s": (0.2, 5.0)}
        for name, (lo, hi) in ranges.items():
            v = getattr(self, name)
            if not isinstance(v, (int, float, np.number)) or isinstance(v, bool) or not lo <= float(v) <= hi:
                raise ValueError(f"{name} must be a number in [{lo:g}, {hi:g}], got {v!r}")
