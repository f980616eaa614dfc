"""Scripted protocol motions: a simulated hand that rests, hears "go", reacts, moves, holds and lets go.

The building blocks compose the way a protocol runner will use them:

- :func:`cued_motion` plans one repetition (a :class:`Repetition`) for a "go" cue at a given time;
- :class:`SimulatedPatient` is one hand (impairment, seed) that starts still in the reference pose, settles
  into its rest posture, follows the cues it is given and can be sampled at any times, in chunks or at once,
  with the same numbers;
- :func:`scripted_motion` runs a fixed script (:class:`MotionSpec`) on a patient and returns a labelled
  :class:`Motion`.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from glove.hand_model.hand import joint_limits_rad
from glove.hand_model.joints import DIGITS, JOINT_NAMES, N_JOINTS, digit_of
from glove.motion.gestures import (
    GESTURES,
    REFERENCE_LABEL,
    REST_LABEL,
    clip_to_limits,
    reference_pose_rad,
    reference_wrist_rad,
    rest_posture_rad,
    rest_wrist_rad,
    target_posture_rad,
    target_wrist_rad,
)
from glove.motion.impairment import MotorProfile, enslave, motor_profile, scale_excursion
from glove.motion.profiles import SinusoidField, draw_submovements, min_jerk
from glove.motion.spec import Motion, MotionSpec, Repetition

_DEG = np.pi / 180.0
_ABD = np.array([n.endswith("_abd") for n in JOINT_NAMES])
_DIGIT_OF_JOINT = np.array([DIGITS.index(digit_of(n)) for n in JOINT_NAMES])


def _lognormal(rng: np.random.Generator, cv: float, size=None) -> np.ndarray | float:
    """Positive factor with mean 1 and coefficient of variation ``cv``, clipped to [0.6, 1.8]."""
    sigma = np.sqrt(np.log1p(cv * cv))
    return np.clip(np.exp(rng.normal(-0.5 * sigma * sigma, sigma, size)), 0.6, 1.8)


def cued_motion(gesture: str, cue_s: float, rng: np.random.Generator, *, profile: MotorProfile,
                start: tuple[np.ndarray, np.ndarray] | Callable[[float], tuple[np.ndarray, np.ndarray]],
                rest: tuple[np.ndarray, np.ndarray], index: int = 0, reaction_s: float = 0.3,
                movement_s: float = 0.6, hold_s: float = 1.5, release_s: float = 0.6) -> Repetition:
    """Plan the repetition a hand makes after a "go" cue for ``gesture`` at ``cue_s`` seconds.

    Parameters
    ----------
    gesture
        One of :data:`GESTURES`.
    cue_s
        Time of the "go" cue, s.
    rng
        Source of this repetition's variability (timing, amplitude, posture noise, sub-movements).
    profile
        The hand's :class:`~glove.motion.impairment.MotorProfile`.
    start
        ``(joints (20,), wrist (2,))`` rad where the movement starts, or a function of the movement onset
        time that returns them (a patient still finishing an earlier repetition).
    rest
        ``(joints (20,), wrist (2,))`` rad the hand returns to after the release.
    index
        Repetition number carried by the result.
    reaction_s, movement_s, hold_s, release_s
        Nominal healthy timing, s; the profile slows it and each repetition varies around it.
    """
    if gesture not in GESTURES:
        raise ValueError(f"unknown gesture {gesture!r}; known: {', '.join(GESTURES)}")
    p = profile
    reaction = reaction_s * p.reaction_scale * float(_lognormal(rng, p.reaction_cv))
    movement = movement_s * p.slowness * float(_lognormal(rng, p.duration_cv))
    release = release_s * p.slowness * float(_lognormal(rng, p.duration_cv))
    hold = hold_s * float(rng.uniform(0.9, 1.1)) + p.termination_delay_s
    amplitude = float(np.clip(rng.normal(1.0, p.amplitude_cv), 0.75, 1.2))
    posture_noise = rng.normal(0.0, p.posture_sd_rad, N_JOINTS)
    rest_noise = rng.normal(0.0, p.rest_sd_rad, N_JOINTS)
    n_move = 1 + int(rng.binomial(p.extra_submovements, p.impairment))
    n_release = 1 + int(rng.binomial(p.extra_submovements, p.impairment))
    move_strokes = draw_submovements(rng, n_move)
    release_strokes = draw_submovements(rng, n_release)
    # Corrective strokes add time rather than squeezing the primary stroke into a fraction of it.
    movement *= 1.0 + 0.25 * (n_move - 1)
    release *= 1.0 + 0.25 * (n_release - 1)

    start_rad, wrist_start = start(cue_s + reaction) if callable(start) else start
    start_rad, wrist_start = np.asarray(start_rad, dtype=float), np.asarray(wrist_start, dtype=float)
    rest_rad, wrist_rest = (np.asarray(x, dtype=float) for x in rest)
    # "rest" means this hand's own rest posture, not the published healthy one.
    goal, wrist_goal = (rest_rad, wrist_rest) if gesture == "rest" else (
        target_posture_rad(gesture), target_wrist_rad(gesture) - rest_wrist_rad(0.0) + wrist_rest)
    # The intended excursion from where the hand is; neighbouring fingers drag each other along (enslaving),
    # the paretic hand reaches only part of it (flexion and extension gains).
    intended = goal - start_rad
    reached = amplitude * scale_excursion(enslave(intended, p.enslaving), p)
    target = clip_to_limits(start_rad + reached + posture_noise)
    wrist_gain = 0.5 * (p.flexion_gain + p.extension_gain)
    wrist_target = wrist_start + amplitude * wrist_gain * (wrist_goal - wrist_start)
    return Repetition(
        index=int(index), gesture=gesture, cue_s=float(cue_s), reaction_s=reaction, movement_s=movement,
        hold_s=hold, release_s=release, start_rad=start_rad, target_rad=target,
        end_rad=clip_to_limits(rest_rad + rest_noise), wrist_start_rad=wrist_start, wrist_target_rad=wrist_target,
        wrist_end_rad=wrist_rest, move_strokes=move_strokes, release_strokes=release_strokes,
    )


class SimulatedPatient:
    """One simulated hand following "go" cues; deterministic from ``(impairment, seed)`` and its cues.

    The hand lies still in the reference pose until ``reference_s``, settles into its rest posture over
    ``transition_s`` (minimum jerk; tremor and drift fade in with it), then follows :meth:`cue` calls.
    :meth:`sample` and :meth:`motion` may be called on any times, chunk by chunk as a live runner would, and
    give the same numbers as one call on the whole time base.

    Parameters
    ----------
    impairment
        0 (healthy) to 1 (severe), see :func:`~glove.motion.impairment.motor_profile`.
    seed
        Non-negative integer; the patient's own rest posture, tremor, drift and every repetition follow it.
    reference_s, transition_s
        Seconds still in the reference pose, and of the transition into rest.
    """

    def __init__(self, impairment: float = 0.0, seed: int = 0, *, reference_s: float = 3.0,
                 transition_s: float = 1.5):
        if not (0.0 <= reference_s < np.inf and 0.0 < transition_s < np.inf):
            raise ValueError(f"need reference_s >= 0 and transition_s > 0, got {reference_s}, {transition_s}")
        self.profile = motor_profile(impairment)
        self.reference_s = float(reference_s)
        self.transition_s = float(transition_s)
        p = self.profile
        s_patient, s_tremor, s_drift, self._rep_seeds = np.random.SeedSequence(int(seed)).spawn(4)
        rng = np.random.default_rng(s_patient)
        self.rest_rad = clip_to_limits(rest_posture_rad(p.impairment) + rng.normal(0.0, p.patient_sd_rad, N_JOINTS))
        self.rest_wrist_rad = rest_wrist_rad(p.impairment) + rng.normal(0.0, 1.0 * _DEG, 2)
        self._reference = reference_pose_rad()
        self._reference_wrist = reference_wrist_rad()

        # Tremor: one peak frequency per person in 8-12 Hz; 60 % of each joint's tremor is shared by its
        # digit (the digit oscillates as a whole), 40 % its own; abduction half as much as flexion.
        rng = np.random.default_rng(s_tremor)
        f0 = rng.uniform(8.5, 11.5)
        k = 3

        def tremor_freqs(c):
            return np.clip(f0 + rng.normal(0.0, 0.4, (c, k)), 8.4, 11.6)

        joint_scale = np.where(_ABD, 0.5, 1.0)[:, None]
        self._tremor_digit = SinusoidField.draw(rng, tremor_freqs(len(DIGITS)), 0.6 * p.tremor_rad / k)
        self._tremor_joint = SinusoidField.draw(rng, tremor_freqs(N_JOINTS), 0.4 * p.tremor_rad / k * joint_scale)
        self._tremor_wrist = SinusoidField.draw(rng, tremor_freqs(2), 0.5 * p.tremor_rad / k)
        # Drift: slow wandering of the posture below 0.6 Hz; the wrist wanders a few degrees.
        rng = np.random.default_rng(s_drift)
        self._drift = SinusoidField.draw(rng, rng.uniform(0.05, 0.6, (N_JOINTS, k)), p.drift_rad / k)
        self._drift_wrist = SinusoidField.draw(rng, rng.uniform(0.03, 0.3, (2, k)), 3.0 * _DEG / k)
        self.repetitions: list[Repetition] = []

    @property
    def settled_s(self) -> float:
        """Time the hand has settled in its rest posture and can follow cues."""
        return self.reference_s + self.transition_s

    @property
    def perturbation_bound_rad(self) -> np.ndarray:
        """``(20,)`` largest tremor plus drift any joint can show (below the 4° limit margin)."""
        return self._tremor_digit.bound[_DIGIT_OF_JOINT] + self._tremor_joint.bound + self._drift.bound

    def cue(self, gesture: str, cue_s: float, **timing: float) -> Repetition:
        """Give the "go" cue for ``gesture`` at ``cue_s`` s; returns the planned :class:`Repetition`.

        ``timing`` takes the nominal ``reaction_s``, ``movement_s``, ``hold_s``, ``release_s`` of
        :func:`cued_motion`. A cue that comes before the previous repetition has ended cuts it short: the
        new movement starts from wherever the hand is at its onset.
        """
        if cue_s < self.settled_s:
            raise ValueError(f"cue at {cue_s:.3f} s comes before the hand has settled at {self.settled_s:.3f} s")
        if self.repetitions and cue_s < self.repetitions[-1].cue_s:
            raise ValueError(f"cue at {cue_s:.3f} s is earlier than the previous cue")
        rng = np.random.default_rng(self._rep_seeds.spawn(1)[0])
        rep = cued_motion(gesture, cue_s, rng, profile=self.profile, start=self._start_at,
                          rest=(self.rest_rad, self.rest_wrist_rad), index=len(self.repetitions), **timing)
        self.repetitions.append(rep)
        return rep

    def _start_at(self, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        joints, wrist = self._base(np.array([t_s]))
        return joints[0], wrist[0]

    def _envelope(self, t: np.ndarray) -> np.ndarray:
        return min_jerk((t - self.reference_s) / self.transition_s)[:, None]

    def _base(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Noise-free joints ``(N, 20)`` and wrist ``(N, 2)``: reference, transition, then the repetitions."""
        env = self._envelope(t)
        joints = self._reference + (self.rest_rad - self._reference) * env
        wrist = self._reference_wrist + (self.rest_wrist_rad - self._reference_wrist) * env
        onsets = np.array([r.onset_s for r in self.repetitions])
        # Each repetition owns the time from its movement onset to the next one's.
        owner = np.searchsorted(onsets, t, side="right") - 1
        for j in np.unique(owner[owner >= 0]):
            sel = owner == j
            joints[sel] = self.repetitions[j].posture_rad(t[sel])
            wrist[sel] = self.repetitions[j].wrist_rad(t[sel])
        return joints, wrist

    def sample(self, t_s) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles ``(N, 20)`` and wrist ``(N, 2)`` rad at times ``t_s`` (N,) s, tremor and drift included."""
        t = np.asarray(t_s, dtype=float).reshape(-1)
        joints, wrist = self._base(t)
        env = self._envelope(t)
        tremor = self._tremor_digit(t)[:, _DIGIT_OF_JOINT] + self._tremor_joint(t)
        joints = joints + env * (tremor + self._drift(t))
        wrist = wrist + env * (self._tremor_wrist(t) + self._drift_wrist(t))
        lim = joint_limits_rad()
        return np.clip(joints, lim[:, 0], lim[:, 1]), wrist

    def labels(self, t_s) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Gesture label, phase label and repetition index ``(N,)`` of each time ``t_s`` (N,) s."""
        t = np.asarray(t_s, dtype=float).reshape(-1)
        phase = np.full(t.shape, "rest", dtype="<U10")
        gesture = np.full(t.shape, REST_LABEL, dtype="<U16")
        rep_index = np.full(t.shape, -1, dtype=int)
        phase[t < self.settled_s] = "transition"
        phase[t < self.reference_s] = "reference"
        gesture[t < self.reference_s] = REFERENCE_LABEL
        cues = np.array([r.cue_s for r in self.repetitions])
        # Labels belong to the latest cue; an earlier repetition cut short by a new cue loses the rest.
        owner = np.searchsorted(cues, t, side="right") - 1
        for j in np.unique(owner[owner >= 0]):
            rep = self.repetitions[j]
            sel = (owner == j) & (t < rep.end_s)
            phase[sel] = rep.phase_labels(t[sel])
            gesture[sel] = rep.gesture
            rep_index[sel] = j
        return gesture, phase, rep_index

    def motion(self, t_s) -> Motion:
        """The labelled :class:`Motion` at times ``t_s`` (uniform, N >= 2), with every cue given so far."""
        t = np.asarray(t_s, dtype=float)
        joints, wrist = self.sample(t)
        gesture, phase, rep_index = self.labels(t)
        return Motion(t_s=t, angles_rad=joints, wrist_rad=wrist, gesture_labels=gesture, phase_labels=phase,
                      cue_times_s=np.array([r.cue_s for r in self.repetitions], dtype=float), rep_index=rep_index,
                      repetitions=tuple(self.repetitions))


def scripted_motion(spec: MotionSpec) -> Motion:
    """Run the script ``spec``: reference pose, transition to rest, then ``spec.reps`` cued repetitions.

    Each repetition: rest (``rest_s`` ± 20 %), "go" cue, reaction, movement to the gesture, hold, release
    back to rest; a final rest follows the last one. Deterministic from ``spec.seed``.
    """
    patient = SimulatedPatient(spec.impairment, spec.seed, reference_s=spec.reference_s,
                               transition_s=spec.transition_s)
    # The script's own randomness (rest durations) is apart from the patient's.
    script_rng = np.random.default_rng(np.random.SeedSequence(int(spec.seed), spawn_key=(1000,)))
    t = patient.settled_s
    for _ in range(spec.reps):
        t += spec.rest_s * script_rng.uniform(0.8, 1.2)
        rep = patient.cue(spec.gesture, t, reaction_s=spec.reaction_s, movement_s=spec.movement_s,
                          hold_s=spec.hold_s, release_s=spec.release_s)
        t = rep.end_s
    t_end = t + spec.rest_s
    n = int(np.floor(t_end * spec.rate_hz)) + 1
    return patient.motion(np.arange(n) / spec.rate_hz)
