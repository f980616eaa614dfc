"""One repetition from its joint angles: segmentation (cue, onset, peak, release) and every metric of it.

The window handed in runs from a little before the "go" cue (the rest that sets the noise level) to the
next cue or the end of the recording. In it:

- the **movement** is the first movement detected after the cue (:func:`~assessment.metrics.timing.detect_movements`
  on the RMS speed of the gesture's joints, low-passed at 6 Hz);
- later detections that carry the hand further towards the target are corrective sub-movements and extend
  the movement; the first one that brings the hand back by more than a third of its excursion is the
  **release**;
- the **peak** is the time of the largest excursion towards the target between onset and release;
- the **hold** runs from the end of the movement to the start of the release.

Excursion towards the target: ``e(t) = (θ(t) - θ(t_onset)) · u`` with ``u`` the unit vector from the onset
posture to the gesture's target posture over the gesture's joints (rad).

Outcome: ``success`` (every criterion of :mod:`~assessment.metrics.success` met), ``not_successful`` (a
movement was made but a criterion failed; ``failure_reason`` says which, in plain words), or
``no_movement`` (nothing that moved the hand towards the target was detected: the repetition has no
timing, smoothness or posture values and enters no average).

Held postures: the median posture over the hold (:mod:`~assessment.metrics.plateau`), and the median of the
rest before the cue; the session's active ranges and TAM are read from them.

How sure the timing and attainment are, when the angles come with per-frame SDs (``sd_rad``), each to first
order (``docs/metrics.md``, "How sure a repetition's numbers are"):

- reaction time: the onset fit's own uncertainty (:func:`~assessment.metrics.timing.onset_sd_s`), estimated
  above :data:`~assessment.metrics.timing.ONSET_ESTIMATED_SD_S`;
- peak speed: the angular velocities' uncertainty at the peak through the filter and the sample period
  (:func:`~assessment.metrics.speed.velocity_sd`, :func:`~assessment.metrics.speed.speed_sd`), estimated
  above :data:`~assessment.metrics.speed.PEAK_SPEED_ESTIMATED_FRACTION` of it;
- attainment: through its formula from the SDs at the onset and at the peak (:func:`attainment_sd`; the two
  postures differ, so their errors are taken as independent, and so are the joints'), estimated above
  :data:`ATTAINMENT_ESTIMATED_SD`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from assessment.metrics.hold import hold_stability
from assessment.metrics.individuation import individuation_index
from assessment.metrics.plateau import held_posture
from assessment.metrics.sparc import sparc
from assessment.metrics.speed import (
    PEAK_SPEED_ESTIMATED_FRACTION,
    SMOOTHNESS_CUTOFF_HZ,
    angular_velocity,
    frame_jitter_rad,
    movement_speed,
    sample_rate_hz,
    speed_sd,
    velocity_sd,
)  # fmt: skip
from assessment.metrics.success import SuccessCriteria, attainment, is_success
from assessment.metrics.timing import (
    ONSET_ESTIMATED_SD_S,
    Movement,
    OnsetSettings,
    detect_movements,
    onset_sd_s,
    refine_onset,
)  # fmt: skip
from assessment.translations import QT_TRANSLATE_NOOP
from glove.hand_model.joints import JOINT_NAMES

RELEASE_FRACTION = 1.0 / 3.0  # a detected movement that undoes this much of the excursion is the release
OUTCOMES = ("success", "not_successful", "no_movement")
NO_MOVEMENT_REASON = QT_TRANSLATE_NOOP("repetitions", "no movement detected")
# A movement goes towards the target when its largest excursion towards it is at least this fraction of the
# largest distance it moved (cos 75°: a response that moves the hand mostly sideways or back is not one).
TOWARDS_FRACTION = 0.25
# A later movement extends the movement (a corrective sub-movement) only if it carries the hand further
# towards the target by this fraction of the excursion so far and at least EXTEND_MIN_RAD; drift and tremor
# during a hold do not (so a hand that never re-opens ends its movement at its hold, not at the window edge).
EXTEND_FRACTION = 0.05
EXTEND_MIN_RAD = float(np.radians(2.0))
ATTAINMENT_ESTIMATED_SD = 0.05
"""An attainment whose SD exceeds this (a twentieth of the way to the target) is *estimated*: the same share of
the way as the joint angles' threshold, 5°, is of a finger joint's range (MCP 90°, PIP 100-110°)."""


@dataclass(frozen=True)
class RepetitionTask:
    """What one repetition asks for.

    Attributes
    ----------
    gesture : name of the gesture cued.
    joints : names of the joints the gesture uses (timing, smoothness, hold and attainment use these).
    target_rad : ``(len(joints),)`` the gesture's posture on those joints, rad.
    moving_fingers, still_fingers : for individuation (empty ``still_fingers``: not measured).
    criteria : thresholds of success.
    onset : movement detection thresholds.
    """

    gesture: str
    joints: tuple[str, ...]
    target_rad: np.ndarray
    moving_fingers: tuple[str, ...] = ()
    still_fingers: tuple[str, ...] = ()
    criteria: SuccessCriteria = field(default_factory=SuccessCriteria)
    onset: OnsetSettings = field(default_factory=OnsetSettings)

    def __post_init__(self) -> None:
        if np.shape(self.target_rad) != (len(self.joints),):
            raise ValueError(f"target_rad must have one angle per joint ({len(self.joints)}), got "
                             f"{np.shape(self.target_rad)}")


@dataclass(frozen=True)
class RepetitionResult:
    """The segmentation and metrics of one repetition. Times in s on the recording clock; ``nan`` if absent.

    Attributes
    ----------
    index, gesture, cue_s : which repetition and when it was cued.
    detected : a movement was found after the cue.
    onset_s, peak_s, movement_end_s, release_s, release_end_s : the segmentation.
    reaction_time_s, movement_time_s : onset - cue, movement end - onset.
    peak_speed_rad_s : largest RMS joint speed during the movement.
    sparc : smoothness of the movement (dimensionless, <= 0).
    hold_s, hold_sd_rad, hold_mean_speed_rad_s : the hold and its stability.
    peak_excursion_rad : largest excursion towards the target.
    attainment : fraction of the asked-for excursion reached.
    individuation : 0-1, for gestures with still fingers.
    success : the repetition met its criteria.
    outcome : one of :data:`OUTCOMES` (derived from ``detected`` and ``success`` when not given).
    failure_reason : why it did not succeed, in plain words for a therapist; ``""`` on success.
    hold_posture_rad, hold_posture_sd_rad : ``(J,)`` held posture over all the window's joints and its SD,
        rad (``()`` without a movement; SD ``nan`` without per-frame SDs).
    rest_posture_rad, rest_posture_sd_rad : ``(J,)`` the posture at rest before the cue and its SD, rad.
    reaction_time_sd_s, peak_speed_sd_rad_s, attainment_sd : 1-SD uncertainty of those metrics, in their
        units (``nan`` without per-frame SDs or when it cannot be propagated; see the module docstring).
    estimated_metrics : names of the metrics whose SD exceeds their documented threshold: estimates.
    """

    index: int
    gesture: str
    cue_s: float
    detected: bool
    onset_s: float = float("nan")
    peak_s: float = float("nan")
    movement_end_s: float = float("nan")
    release_s: float = float("nan")
    release_end_s: float = float("nan")
    reaction_time_s: float = float("nan")
    movement_time_s: float = float("nan")
    peak_speed_rad_s: float = float("nan")
    sparc: float = float("nan")
    hold_s: float = float("nan")
    hold_sd_rad: float = float("nan")
    hold_mean_speed_rad_s: float = float("nan")
    peak_excursion_rad: float = float("nan")
    attainment: float = float("nan")
    individuation: float = float("nan")
    success: bool = False
    outcome: str = ""
    failure_reason: str = ""
    hold_posture_rad: tuple[float, ...] = ()
    hold_posture_sd_rad: tuple[float, ...] = ()
    rest_posture_rad: tuple[float, ...] = ()
    rest_posture_sd_rad: tuple[float, ...] = ()
    reaction_time_sd_s: float = float("nan")
    peak_speed_sd_rad_s: float = float("nan")
    attainment_sd: float = float("nan")
    estimated_metrics: tuple[str, ...] = ()

    # (name, unit) of each metric a repetition stores; the units are those of the fields.
    METRICS = (
        ("reaction_time_s", "s"), ("movement_time_s", "s"), ("peak_speed_rad_s", "rad/s"), ("sparc", "1"),
        ("hold_s", "s"), ("hold_sd_rad", "rad"), ("hold_mean_speed_rad_s", "rad/s"),
        ("peak_excursion_rad", "rad"), ("attainment", "1"), ("individuation", "1"),
    )

    def __post_init__(self) -> None:
        if not self.outcome:
            outcome = "no_movement" if not self.detected else "success" if self.success else "not_successful"
            object.__setattr__(self, "outcome", outcome)
            if outcome == "no_movement" and not self.failure_reason:
                object.__setattr__(self, "failure_reason", NO_MOVEMENT_REASON)
        if self.outcome not in OUTCOMES:
            raise ValueError(f"outcome must be one of {OUTCOMES}, got {self.outcome!r}")
        if (self.outcome == "success") != bool(self.success) or (self.outcome == "no_movement") == bool(self.detected):
            raise ValueError(f"outcome {self.outcome!r} contradicts detected={self.detected}, success={self.success}")

    @property
    def measured(self) -> bool:
        """A movement was made: the repetition's values enter session averages (``no_movement`` ones do not)."""
        return self.outcome != "no_movement"

    # metric -> the field holding its SD
    SDS = {"reaction_time_s": "reaction_time_sd_s", "peak_speed_rad_s": "peak_speed_sd_rad_s",
           "attainment": "attainment_sd"}

    def uncertainty(self) -> dict[str, tuple[float, bool]]:
        """``{name: (sd, estimated)}`` of the finite metrics whose SD is known (same unit as the metric)."""
        out = {}
        for name, field_name in self.SDS.items():
            v, sd = float(getattr(self, name)), float(getattr(self, field_name))
            if np.isfinite(v) and np.isfinite(sd):
                out[name] = (sd, name in self.estimated_metrics)
        return out

    def metrics(self) -> dict[str, tuple[float, str]]:
        """``{name: (value, unit)}`` of the finite metrics of this repetition."""
        out = {}
        for name, unit in self.METRICS:
            v = float(getattr(self, name))
            if np.isfinite(v):
                out[name] = (v, unit)
        return out


def analyse_repetition(t_s: np.ndarray, angles_rad: np.ndarray, cue_s: float, task: RepetitionTask,
                       index: int = 0, joint_names=JOINT_NAMES, sd_rad: np.ndarray | None = None,
                       release_cue_s: float | None = None) -> RepetitionResult:
    """Segment one repetition and compute its metrics.

    Parameters
    ----------
    t_s
        ``(N,)`` sample times, s: from before the cue (at least a few tenths of a second of rest, for the
        noise level) to the end of the repetition's window.
    angles_rad
        ``(N, J)`` joint angles, rad, columns ``joint_names``.
    cue_s
        Time of the "go" cue, s.
    task
        What the repetition asks for.
    index
        Repetition number carried by the result.
    sd_rad
        ``(N, J)`` per-frame SD of the angles, rad (the held postures carry it), or ``None``.
    release_cue_s
        Time of the "release" cue, s, when there is one: a movement that starts after it is the release,
        never the movement (a hand that did not move before it has made no movement).
    """
    t = np.asarray(t_s, dtype=float)
    names = tuple(joint_names)
    col = {n: i for i, n in enumerate(names)}
    missing = [j for j in task.joints if j not in col]
    if missing:
        raise ValueError(f"the angles lack the gesture's joints {missing}")
    a = np.asarray(angles_rad, dtype=float)
    sd = None if sd_rad is None else np.asarray(sd_rad, dtype=float).reshape(a.shape)
    act = a[:, [col[j] for j in task.joints]]
    sd_act = None if sd is None else sd[:, [col[j] for j in task.joints]]
    rest = held_posture(t[t < cue_s], a[t < cue_s], -np.inf, float(cue_s), None if sd is None else sd[t < cue_s])
    rest_fields = {} if rest is None else {"rest_posture_rad": rest.angles_rad, "rest_posture_sd_rad": rest.sd_rad}
    nothing = RepetitionResult(index=index, gesture=task.gesture, cue_s=float(cue_s), detected=False, **rest_fields)
    omega = angular_velocity(t, act)
    speed = movement_speed(omega)
    baseline = speed[t < cue_s]
    after = t >= cue_s
    if np.count_nonzero(after) < 3:
        return nothing
    offset = int(np.argmax(after))
    moves = [_shift(m, offset) for m in detect_movements(t[after], speed[after], baseline, task.onset)]
    candidates = moves
    if release_cue_s is not None and np.isfinite(release_cue_s):
        candidates = [m for m in moves if t[m.onset_index] < release_cue_s]  # later ones: the release
    if not candidates:
        return nothing
    move = candidates[0]  # the response to the cue
    if not _goes_towards(act, move, task.target_rad):
        return _away(index, task, cue_s, t, act, move, rest_fields)
    moves = [m for m in moves if m.onset_index >= move.onset_index]
    onset_index = refine_onset(t, act, t < cue_s, move, offset, task.onset)
    # Timing sees only the part of the errors that changes from frame to frame: the per-frame SD, capped by
    # the fluctuation the recording shows at rest (an error a stretch of frames shares moves neither the
    # onset nor the speed).
    sd_fast = None if sd_act is None else _fast_sd(sd_act, t[t < cue_s], act[t < cue_s])
    reaction_sd = float("nan") if sd_fast is None else onset_sd_s(t, act, sd_fast, t < cue_s, move, offset, task.onset)
    if onset_index != move.onset_index:
        move = replace(move, onset_index=onset_index, onset_s=float(t[onset_index]))
        moves[0] = move

    start = act[move.onset_index]
    direction = task.target_rad - start
    norm = float(np.linalg.norm(direction))
    u = direction / norm if norm > 1e-9 else np.zeros_like(direction)
    excursion = (act - start) @ u
    end_index, release = move.end_index, None
    best = float(np.max(excursion[move.onset_index:move.end_index + 1]))
    for m in moves[1:]:
        so_far = float(np.max(excursion[move.onset_index:m.onset_index + 1]))
        if excursion[m.end_index] < so_far - RELEASE_FRACTION * max(so_far, 1e-9):
            release = m
            break
        gained = float(np.max(excursion[m.onset_index:m.end_index + 1]))
        if gained >= best + max(EXTEND_FRACTION * best, EXTEND_MIN_RAD):
            end_index, best = m.end_index, gained  # a corrective sub-movement: still the movement
        # else: drift or tremor during the hold, which neither extends the movement nor releases it
    stop = release.onset_index if release is not None else t.size - 1
    peak_index = move.onset_index + int(np.argmax(excursion[move.onset_index:stop + 1]))
    onset_s, end_s = float(t[move.onset_index]), float(t[end_index])
    release_s = float(t[release.onset_index]) if release is not None else float("nan")
    hold_end = release_s if release is not None else float(t[-1])

    # Smoothness from a speed filtered only at SPARC's own 10 Hz bound (the 6 Hz speed would smooth it).
    sl = slice(move.onset_index, end_index + 1)
    smooth_speed = movement_speed(angular_velocity(t, act, SMOOTHNESS_CUTOFF_HZ))[sl]
    smoothness = sparc(smooth_speed, sample_rate_hz(t))
    hold = hold_stability(t, act, end_s, hold_end, speed)
    att = attainment(start, act[peak_index], task.target_rad) if norm > np.radians(1.0) else float("nan")
    indiv = float("nan")
    if task.still_fingers:
        indiv = individuation_index(a[move.onset_index:stop + 1], task.moving_fingers, task.still_fingers, names)
    reaction = onset_s - float(cue_s)
    hold_s = hold_end - end_s
    held = held_posture(t, a, end_s, hold_end, sd, centre_s=float(t[peak_index]))
    success = is_success(reaction, att, hold_s, task.criteria, indiv)
    peak_k = sl.start + int(np.argmax(speed[sl]))
    speed_unc = att_unc = float("nan")
    if sd_act is not None:
        speed_unc = speed_sd(omega[peak_k], velocity_sd(t, sd_fast, peak_k))
        if np.isfinite(att):
            att_unc = attainment_sd(start, act[peak_index], task.target_rad, sd_act[move.onset_index],
                                    sd_act[peak_index])
    estimated = tuple(name for name, flag in (
        ("reaction_time_s", reaction_sd > ONSET_ESTIMATED_SD_S),
        ("peak_speed_rad_s", speed_unc > PEAK_SPEED_ESTIMATED_FRACTION * float(speed[peak_k])),
        ("attainment", att_unc > ATTAINMENT_ESTIMATED_SD),
    ) if flag)  # fmt: skip
    return RepetitionResult(
        index=index, gesture=task.gesture, cue_s=float(cue_s), detected=True, onset_s=onset_s,
        peak_s=float(t[peak_index]), movement_end_s=end_s, release_s=release_s,
        release_end_s=float(t[release.end_index]) if release is not None else float("nan"),
        reaction_time_s=reaction, movement_time_s=end_s - onset_s,
        peak_speed_rad_s=float(speed[peak_k]), sparc=smoothness, hold_s=hold_s, hold_sd_rad=hold.sd_rad,
        hold_mean_speed_rad_s=hold.mean_speed_rad_s, peak_excursion_rad=float(excursion[peak_index]),
        attainment=att, individuation=indiv, success=success,
        outcome="success" if success else "not_successful",
        failure_reason="" if success else failure_reason(reaction, att, hold_s, indiv, task, start),
        hold_posture_rad=held.angles_rad if held is not None else (),
        hold_posture_sd_rad=held.sd_rad if held is not None else (),
        reaction_time_sd_s=reaction_sd, peak_speed_sd_rad_s=speed_unc, attainment_sd=att_unc,
        estimated_metrics=estimated, **rest_fields,
    )


def _fast_sd(sd_rad: np.ndarray, rest_t_s: np.ndarray, rest_rad: np.ndarray) -> np.ndarray:
    """``(N, J)`` the per-frame SDs ``sd_rad`` capped per joint by the fluctuation measured on the rest before
    the cue (:func:`~assessment.metrics.speed.frame_jitter_rad`; no cap where it cannot be measured)."""
    jitter = frame_jitter_rad(rest_t_s, rest_rad)
    return np.minimum(sd_rad, np.where(np.isfinite(jitter), jitter, np.inf)[None, :])


def attainment_sd(start_rad: np.ndarray, peak_rad: np.ndarray, target_rad: np.ndarray, start_sd_rad: np.ndarray,
                  peak_sd_rad: np.ndarray) -> float:
    """1-SD uncertainty of :func:`~assessment.metrics.success.attainment` from the SDs (J,) rad of the start
    and peak postures (J,) rad, independent between joints and between the two postures, to first order.

    With ``r = peak - start``, ``d = target - start`` and ``a = r.d / |d|^2``: ``da/dpeak = d / |d|^2`` and
    ``da/dstart = (2 a d - d - r) / |d|^2``.
    """
    s, p, g = (np.asarray(x, dtype=float) for x in (start_rad, peak_rad, target_rad))
    d, r = g - s, p - s
    n2 = float(d @ d)
    a = float(r @ d) / n2
    dp, ds = d / n2, (2.0 * a * d - d - r) / n2
    return float(np.sqrt(np.sum((dp * np.asarray(peak_sd_rad)) ** 2 + (ds * np.asarray(start_sd_rad)) ** 2)))


def _goes_towards(act: np.ndarray, m: Movement, target_rad: np.ndarray) -> bool:
    """The movement carried the hand towards the target: its largest excursion towards it is at least
    :data:`TOWARDS_FRACTION` of the largest distance it moved from its onset posture (a release, or a hand
    that moved the other way, goes away from it)."""
    start = act[m.onset_index]
    d = np.asarray(target_rad, dtype=float) - start
    norm = float(np.linalg.norm(d))
    if norm < np.radians(1.0):
        return True  # already at the target: any movement is the response
    seg = act[m.onset_index:m.end_index + 1] - start
    best = float(np.max(seg @ (d / norm)))
    return best > 0.0 and best >= TOWARDS_FRACTION * float(np.max(np.linalg.norm(seg, axis=1)))


def _away(index: int, task: RepetitionTask, cue_s: float, t: np.ndarray, act: np.ndarray, m: Movement,
          rest_fields: dict) -> RepetitionResult:
    """A repetition whose only response moved the hand away from the target: not successful, and why."""
    word = _closing_or_opening(task, act[m.onset_index])
    return RepetitionResult(
        index=index, gesture=task.gesture, cue_s=float(cue_s), detected=True, onset_s=float(t[m.onset_index]),
        reaction_time_s=float(t[m.onset_index]) - float(cue_s), success=False, outcome="not_successful",
        failure_reason=_AWAY[word], **rest_fields)


def _closing_or_opening(task: RepetitionTask, start_rad: np.ndarray) -> str:
    """What the gesture asks of the hand from ``start_rad``: ``closing`` (net flexion) or ``opening``."""
    flex = np.array([j.endswith("_flex") for j in task.joints])
    d = (np.asarray(task.target_rad) - np.asarray(start_rad))[flex]
    return "closing" if float(np.sum(d)) >= 0.0 else "opening"


def failure_reason(reaction_s: float, attained: float, hold_s: float, individuation: float,
                   task: RepetitionTask, start_rad: np.ndarray) -> str:
    """Why a repetition with a movement did not succeed, in plain words; ``""`` when every criterion is met."""
    c = task.criteria
    reasons = []
    if not (np.isfinite(reaction_s) and 0.0 <= reaction_s <= c.max_reaction_s):
        reasons.append(QT_TRANSLATE_NOOP("repetitions", "started too late: {reaction} s after the cue (at most "
                                                        "{most} s)")
                       .format(reaction=f"{reaction_s:.1f}", most=f"{c.max_reaction_s:.1f}"))
    if not (np.isfinite(attained) and attained >= c.min_attainment):
        pct = 0.0 if not np.isfinite(attained) else 100.0 * attained
        reasons.append(_NOT_REACHED[_closing_or_opening(task, start_rad)].format(
            percent=f"{pct:.0f}", least=f"{100.0 * c.min_attainment:.0f}"))
    if not (np.isfinite(hold_s) and hold_s >= c.min_hold_s):
        reasons.append(QT_TRANSLATE_NOOP("repetitions", "did not hold the gesture: {held} s (at least {least} s)")
                       .format(held=f"{max(hold_s, 0.0):.1f}", least=f"{c.min_hold_s:.1f}"))
    if c.min_individuation > 0.0 and np.isfinite(individuation) and individuation < c.min_individuation:
        reasons.append(QT_TRANSLATE_NOOP("repetitions", "the other fingers moved too: individuation {individuation} "
                                                        "(at least {least})")
                       .format(individuation=f"{individuation:.1f}", least=f"{c.min_individuation:.1f}"))
    return REASON_SEPARATOR.join(reasons)


# The reasons are stored in the database in English (as the command line prints them); each is a marked template
# (context "repetitions") so that the window and the report show it translated
# (:func:`assessment.summaries.translate_reason`). Whole sentences per direction: "closing" changes its form.
#: Several reasons of one repetition are joined with this.
REASON_SEPARATOR = "; "
_AWAY = {"closing": QT_TRANSLATE_NOOP("repetitions", "moved the other way: the hand opened instead of closing"),
         "opening": QT_TRANSLATE_NOOP("repetitions", "moved the other way: the hand closed instead of opening")}
_NOT_REACHED = {
    "closing": QT_TRANSLATE_NOOP("repetitions", "did not reach the target: {percent} % of the asked-for closing "
                                                "(at least {least} %)"),
    "opening": QT_TRANSLATE_NOOP("repetitions", "did not reach the target: {percent} % of the asked-for opening "
                                                "(at least {least} %)"),
}


def _shift(m: Movement, offset: int) -> Movement:
    """A movement found in a sub-window, with its indices into the whole window."""
    return Movement(onset_index=m.onset_index + offset, peak_index=m.peak_index + offset,
                    end_index=m.end_index + offset, onset_s=m.onset_s, peak_speed_s=m.peak_speed_s, end_s=m.end_s,
                    peak_speed_rad_s=m.peak_speed_rad_s)
