"""How hard a game is for this patient: the flexion a target asks for and the tempo, from their own sessions.

A target of the notes game (:mod:`assessment.games.notes`) asks for a closing of the fingers: the mean
flexion of the judged joints (MCP, PIP, DIP of the fingers) must rise by ``required_flexion_rad`` above the
hand's rest before the cue, within ``move_s`` of the cue. Both come from what the patient's hand did in
their last sessions of the same hand (:data:`RECENT_SESSIONS`, any exercise, games included):

- **range**: each session's mean flexion excursion per finger joint, from its Total Active Motion (a
  finger's TAM is the sum of its three flexion arcs, so TAM / 3 is the mean arc of its joints; the mean over
  the fingers measured), else the mean active range of the finger flexion joints; the median over the
  sessions. The target asks for :data:`REACH_FRACTION` of it;
- **tempo**: the median over the sessions of the mean peak speed (RMS over the joints, rad/s, of the
  repetitions with a movement) and of the mean reaction time. A minimum-jerk closing of amplitude A at peak
  speed v lasts 1.875 A / v, so the time to close is the reaction, plus :data:`TEMPO_SLACK` times that.

A patient with no measured session gets :data:`DEFAULT` (a gentle first game), and says so. The two
settings :data:`REACH_FRACTION` and :data:`TEMPO_SLACK` were chosen by cross-validation over held-out
simulated patients (``bench game``, ``docs/games.md``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assessment.translations import translate
from glove.hand_model.joints import FINGERS

RECENT_SESSIONS = 5
REACH_FRACTION = 0.6
"""Share of the recent range a target asks for (chosen by ``bench game``'s cross-validation)."""
TEMPO_SLACK = 0.7
"""Time allowed to close, in units of a minimum-jerk closing at the recent peak speed (``bench game``)."""
MIN_JERK_PEAK = 1.875
"""Peak speed of a minimum-jerk movement of amplitude A and duration T, in units of A / T."""
REQUIRED_RANGE_RAD = (np.radians(8.0), np.radians(75.0))
"""Bounds of the flexion a target asks for: below 8 deg it is within the noise of a resting hand; above 75
deg (a healthy fist's mean joint flexion is about 85 deg) a target would ask for a clenched fist."""
MOVE_RANGE_S = (1.2, 4.0)
"""Bounds of the time to close: faster than 1.2 s no patient's cue can be heard and answered; slower than 4 s
is no longer a rhythm."""
DEFAULT_REACTION_S = 0.6


@dataclass(frozen=True)
class Difficulty:
    """A game's difficulty.

    Attributes
    ----------
    required_flexion_rad : rise of the judged joints' mean flexion over the rest that makes a hit, rad.
    move_s : from a target's cue to the "hold" cue: the time to close, s.
    hold_s, release_s, rest_s : the hold, the opening and the rest before the next target, s.
    sessions : ids of the sessions the targets were set from (empty: the default).
    """

    required_flexion_rad: float
    move_s: float
    hold_s: float = 1.0
    release_s: float = 1.5
    rest_s: float = 1.0
    sessions: tuple[int, ...] = ()

    @property
    def basis(self) -> str:
        """What the targets were set from, as the screen says it."""
        n = len(self.sessions)
        if n == 0:
            return translate("games", "Targets set for a first game (no session measured yet)")
        if n == 1:
            return translate("games", "Targets set from your last 1 session")
        return translate("games", "Targets set from your last {n} sessions").format(n=n)

    @property
    def target_s(self) -> float:
        """From one target's cue to the next, s."""
        return self.move_s + self.hold_s + self.release_s + self.rest_s

    def to_dict(self) -> dict:
        return {"required_flexion_rad": float(self.required_flexion_rad), "move_s": float(self.move_s),
                "hold_s": float(self.hold_s), "release_s": float(self.release_s), "rest_s": float(self.rest_s),
                "sessions": list(self.sessions), "basis": self.basis}


DEFAULT = Difficulty(required_flexion_rad=float(np.radians(25.0)), move_s=3.0)
"""A first game: 25 deg of mean flexion (a third of a healthy fist) within 3 s, the guided protocols' pace."""


@dataclass(frozen=True)
class RecentHand:
    """What the last sessions measured: ``range_rad`` (mean flexion arc per finger joint), ``peak_speed_rad_s``
    and ``reaction_s`` (medians over ``sessions``; nan when none measured it)."""

    range_rad: float
    peak_speed_rad_s: float
    reaction_s: float
    sessions: tuple[int, ...]


def session_range_rad(summary) -> float:
    """One session's mean flexion arc per finger joint, rad (nan when it measured none): TAM / 3 averaged over
    its fingers, else the mean active range of the finger flexion joints."""
    tams = [f.tam.value for name, f in summary.fingers.items() if name in FINGERS and np.isfinite(f.tam.value)]
    if tams:
        return float(np.mean(tams)) / 3.0
    aroms = [j.arom.value for name, j in summary.joints.items()
             if name.split("_")[0] in FINGERS and name.endswith("_flex") and np.isfinite(j.arom.value)]
    return float(np.mean(aroms)) if aroms else float("nan")


def recent_hand(summaries, hand: str | None, n: int = RECENT_SESSIONS) -> RecentHand:
    """The last ``n`` complete sessions of ``hand`` (None: any) that measured a range, summed up.

    ``summaries``: :class:`assessment.summaries.SessionSummary` objects, oldest first.
    """
    usable = [s for s in summaries if s.info.status == "complete" and (hand is None or s.hand == hand)
              and np.isfinite(session_range_rad(s))]
    last = usable[-n:]

    def median(values) -> float:
        v = [float(x) for x in values if x is not None and np.isfinite(x)]
        return float(np.median(v)) if v else float("nan")

    return RecentHand(range_rad=median(session_range_rad(s) for s in last),
                      peak_speed_rad_s=median(s.rep_means.get("peak_speed_rad_s") for s in last),
                      reaction_s=median(s.rep_means.get("reaction_time_s") for s in last),
                      sessions=tuple(s.session_id for s in last))


def difficulty_for(recent: RecentHand, reach_fraction: float = REACH_FRACTION,
                   tempo_slack: float = TEMPO_SLACK) -> Difficulty:
    """The difficulty that follows ``recent`` (:data:`DEFAULT` when no session measured a range)."""
    if not recent.sessions or not np.isfinite(recent.range_rad):
        return DEFAULT
    required = float(np.clip(reach_fraction * recent.range_rad, *REQUIRED_RANGE_RAD))
    reaction = recent.reaction_s if np.isfinite(recent.reaction_s) else DEFAULT_REACTION_S
    if np.isfinite(recent.peak_speed_rad_s) and recent.peak_speed_rad_s > 0:
        move = reaction + tempo_slack * MIN_JERK_PEAK * required / recent.peak_speed_rad_s
    else:
        move = DEFAULT.move_s
    move = float(np.clip(move, *MOVE_RANGE_S))
    # The opening takes about as long as the closing; the hold and the rest stay short, for a rhythm.
    return Difficulty(required_flexion_rad=required, move_s=move, hold_s=DEFAULT.hold_s,
                      release_s=float(max(DEFAULT.release_s, move - reaction)), rest_s=DEFAULT.rest_s,
                      sessions=recent.sessions)


def patient_difficulty(db, patient_id: int, hand: str | None, **settings) -> Difficulty:
    """The difficulty of a game for ``patient_id``'s ``hand`` from the sessions stored in ``db``."""
    from assessment.summaries import session_summary

    # Newest first, and only as many as it takes: a year of sessions is not summed up for five of them.
    found = []
    for info in reversed(db.sessions(patient_id)):
        if info.status != "complete" or (hand is not None and getattr(info, "hand", None) != hand):
            continue
        s = session_summary(db, info)
        if np.isfinite(session_range_rad(s)):
            found.append(s)
            if len(found) == RECENT_SESSIONS:
                break
    return difficulty_for(recent_hand(found[::-1], hand), **settings)
