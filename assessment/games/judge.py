"""Judging the notes from the measured fingers: was each target caught, when, and the score.

A target opens at its "go" cue (time ``cue_s``) and stays on the track until its hold ends
(``cue_s + move_s + hold_s``). The judge reads only the joint angles: the closing is the mean flexion of the
judged joints (:func:`~assessment.games.notes.judged_joints`) minus the hand's rest, the median over the
:data:`BASELINE_S` before the cue. A target is

- ``hit`` when the closing reaches the required flexion by the "hold" cue (``cue_s + move_s``) and stays
  there for :data:`SUSTAIN_S`;
- ``late`` when that happens only during the hold;
- ``close`` when the closing reached :data:`CLOSE_FRACTION` of the required flexion, but not all of it;
- ``miss`` otherwise.

So a hand that does not move catches nothing, whatever the cues said, and a hand that stays closed has no
rise over its rest. Points per grade are :data:`POINTS`, plus :data:`COMBO_POINTS` for each earlier target
in an unbroken run of hits and lates (at most :data:`MAX_COMBO`).

The judge is fed chunk by chunk and gives the same judgments whatever the chunking (a test holds it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from assessment.protocols import Event
from assessment.translations import translate
from glove.hand_model.joints import JOINT_NAMES

BASELINE_S = 0.5
"""The rest before a cue the closing is measured from, s (the protocol runner's noise baseline too)."""
SUSTAIN_S = 0.2
"""How long the closing must stay at the required flexion: a flick of noise is not a catch, s."""
CLOSE_FRACTION = 0.7
POINTS = {"hit": 100, "late": 50, "close": 20, "miss": 0}
COMBO_POINTS = 10
MAX_COMBO = 5
GRADES = tuple(POINTS)
KEEP_S = 2.0  # samples kept before the oldest open target's baseline, s


@dataclass(frozen=True)
class Target:
    """A note on the track: ``index``, cued at ``cue_s``, to be caught by ``due_s``, on the track until
    ``closes_s`` (s, the stream's clock)."""

    index: int
    cue_s: float
    due_s: float
    closes_s: float


@dataclass(frozen=True)
class TargetJudged(Event):
    """A target was judged (at ``t_s``): its ``grade`` (one of :data:`GRADES`), the ``points`` it earned
    and the running ``score``, the run of hits ``combo``, the greatest closing reached (``peak_closing_rad``,
    rad; for a hit, up to the moment it was caught) of ``required_rad``, and when the required flexion was
    first reached (``caught_s``, s; nan: never)."""

    index: int = -1
    grade: str = "miss"
    points: int = 0
    score: int = 0
    combo: int = 0
    peak_closing_rad: float = float("nan")
    required_rad: float = float("nan")
    caught_s: float = float("nan")
    kind: ClassVar[str] = "target_judged"


@dataclass(frozen=True)
class GameScore:
    """The score so far: ``points``, the count of each grade, ``targets`` judged, the best run of hits."""

    points: int
    counts: dict
    targets: int
    best_combo: int

    @property
    def caught(self) -> int:
        """Targets caught, in time or late."""
        return self.counts.get("hit", 0) + self.counts.get("late", 0)

    def words(self) -> str:
        """``"Score 640: 6 of 10 notes caught (5 in time, 1 late)"``."""
        c = self.counts
        return translate("games", "Score {points}: {caught} of {targets} notes caught ({hit} in time, {late} "
                                  "late)").format(points=self.points, caught=self.caught, targets=self.targets,
                                                  hit=c.get("hit", 0), late=c.get("late", 0))


class HitJudge:
    """Judges targets from a stream of joint angles.

    Parameters
    ----------
    required_rad : rise of the mean flexion over the rest that catches a note, rad.
    joints : the judged joints (names among ``joint_names``).
    joint_names : the columns of the angles fed (the 20 model joints by default).
    """

    def __init__(self, required_rad: float, joints, joint_names=JOINT_NAMES):
        if not required_rad > 0:
            raise ValueError(f"the required flexion must be positive, got {required_rad}")
        self.required_rad = float(required_rad)
        names = tuple(joint_names)
        self._cols = [names.index(j) for j in joints]
        self._t = np.zeros(0)
        self._c = np.zeros(0)  # the judged joints' mean flexion, rad
        self._open: list[Target] = []
        self.judged: list[TargetJudged] = []
        self._combo = 0
        self._score = 0

    def add_target(self, target: Target) -> None:
        """A note arrives (its "go" cue was given): it is judged from the angles that follow."""
        self._open.append(target)

    def drop_target(self, index: int) -> None:
        """Take note ``index`` off the track unjudged (a pause cut it short; it comes again after it)."""
        self._open = [t for t in self._open if t.index != index]

    def feed(self, t_s, angles_rad) -> list[TargetJudged]:
        """Samples ``t_s`` (N,) s and ``angles_rad`` (N, J) rad; returns the targets judged now."""
        t = np.asarray(t_s, dtype=float).reshape(-1)
        if t.size:
            a = np.asarray(angles_rad, dtype=float).reshape(t.size, -1)
            self._t = np.concatenate((self._t, t))
            self._c = np.concatenate((self._c, a[:, self._cols].mean(axis=1)))
        out = []
        while self._open:
            j = self._judge(self._open[0], final=False)
            if j is None:
                break
            self._open.pop(0)
            out.append(j)
        self._forget()
        return out

    def finish(self) -> list[TargetJudged]:
        """The stream ended: judge the open targets from what came."""
        out = [self._judge(target, final=True) for target in self._open]
        self._open = []
        return out

    @property
    def score(self) -> GameScore:
        counts = {g: sum(1 for j in self.judged if j.grade == g) for g in GRADES}
        best = max((j.combo for j in self.judged), default=0)
        return GameScore(points=self._score, counts=counts, targets=len(self.judged), best_combo=best)

    # --- judging -------------------------------------------------------------------------------------

    def _judge(self, target: Target, final: bool) -> TargetJudged | None:
        """The target's judgment, or None while the angles cannot settle it yet."""
        t, c = self._t, self._c
        base = c[(t >= target.cue_s - BASELINE_S) & (t < target.cue_s)]
        if base.size == 0:  # no rest seen before the cue (the stream began with it): the first sample after
            base = c[t >= target.cue_s][:1]
        if base.size == 0:
            return self._result(target, "miss", float("nan"), float("nan"), target.cue_s) if final else None
        rise = c - float(np.median(base))
        on = (t >= target.cue_s) & (t <= target.closes_s)
        caught_s = self._sustained(t, rise, on)
        last = float(t[-1]) if t.size else -np.inf
        peak = float(np.max(rise[on])) if on.any() else float("nan")
        if np.isfinite(caught_s) and caught_s <= target.due_s:
            # Judged the moment it is caught: its peak is the greatest closing up to then, whatever came after.
            peak = float(np.max(rise[on & (t <= caught_s + SUSTAIN_S + 1e-9)]))
            return self._result(target, "hit", peak, caught_s, caught_s + SUSTAIN_S)
        if last < target.closes_s and not final:
            return None  # it may still be caught
        if np.isfinite(caught_s):
            return self._result(target, "late", peak, caught_s, caught_s + SUSTAIN_S)
        grade = "close" if np.isfinite(peak) and peak >= CLOSE_FRACTION * self.required_rad else "miss"
        return self._result(target, grade, peak, float("nan"), min(last, target.closes_s) if final
                            else target.closes_s)

    def _sustained(self, t: np.ndarray, rise: np.ndarray, on: np.ndarray) -> float:
        """First time the rise reached the required flexion and stayed there ``SUSTAIN_S`` (nan: never)."""
        above = on & (rise >= self.required_rad)
        idx = np.flatnonzero(above)
        if idx.size == 0:
            return float("nan")
        # Runs of consecutive samples above the line; the first that lasts SUSTAIN_S.
        breaks = np.flatnonzero(np.diff(idx) > 1)
        starts = np.concatenate(([idx[0]], idx[breaks + 1]))
        ends = np.concatenate((idx[breaks], [idx[-1]]))
        for s, e in zip(starts, ends):
            if t[e] - t[s] >= SUSTAIN_S - 1e-9:
                return float(t[s])
        return float("nan")

    def _result(self, target: Target, grade: str, peak: float, caught_s: float, at_s: float) -> TargetJudged:
        self._combo = self._combo + 1 if grade in ("hit", "late") else 0
        points = POINTS[grade] + (COMBO_POINTS * min(self._combo - 1, MAX_COMBO) if self._combo > 1 else 0)
        self._score += points
        j = TargetJudged(t_s=float(at_s), index=target.index, grade=grade, points=points, score=self._score,
                         combo=self._combo, peak_closing_rad=peak, required_rad=self.required_rad,
                         caught_s=caught_s)
        self.judged.append(j)
        return j

    def _forget(self) -> None:
        if self._open:
            keep_from = self._open[0].cue_s - BASELINE_S - KEEP_S
        elif self._t.size:
            keep_from = float(self._t[-1]) - KEEP_S
        else:
            return
        cut = int(np.searchsorted(self._t, keep_from))
        if cut > 0:
            self._t, self._c = self._t[cut:], self._c[cut:]
