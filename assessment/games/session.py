"""A game as a guided session: :class:`GameSession` is the session service with a judge beside the runner.

Everything a guided session does, a game does (:class:`~assessment.session.GuidedSession`: the source, a
``sim://`` patient who follows the cues, calibration, runner, recogniser, recorder, repetitions, metrics),
with the game's protocol (:func:`~assessment.games.notes.game_protocol`), plus:

- every "go" cue puts a note on the track of a :class:`~assessment.games.judge.HitJudge`, which judges it
  from the same joint angles the runner reads; each judgment is stored as a ``target_judged`` event and
  returned as an ``event`` update, so the window shows it as it happens;
- the difficulty it was played at is stored as a ``game`` event at the start (with what it was set from);
- at the end the score is stored as session metrics: ``game_score`` (points), ``game_caught`` (notes caught,
  in time or late), ``game_hits`` (in time), ``game_targets`` (notes judged), ``game_required_flexion_rad``
  and ``game_move_s``;
- a pause is the guided session's (:meth:`~assessment.session.GuidedSession.pause`: the runner's clock
  stands still); a note the pause cut short is taken off the track and played again after it, judged then;
  the simulated glove's stream has room for :data:`PAUSE_ROOM_TARGETS` notes of pauses.

Nothing here decides a hit from a cue: cues only open a note's window.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from assessment.games.difficulty import Difficulty
from assessment.games.judge import HitJudge, Target, TargetJudged
from assessment.games.notes import DEFAULT_TARGETS, game_protocol, judged_joints
from assessment.protocols import Cue, Event, Paused
from assessment.session import GuidedSession, Update
from assessment.storage import Database
from glove.hand_model.joints import FINGERS
from glove.pipeline import Pipeline, PipelineOutput

GAME_EVENT = "game"
PAUSE_ROOM_TARGETS = 10
"""The simulated glove is made for this many notes more than the game has: room for pauses (about a minute
at the default tempo); a longer pause runs out of simulated stream and the game ends there, incomplete."""


class GameSession(GuidedSession):
    """The notes game for ``patient_id`` at ``difficulty`` (``targets`` notes, judged on ``fingers``).

    The other parameters are :class:`~assessment.session.GuidedSession`'s.
    """

    def __init__(self, db: Database | None, patient_id: int, difficulty: Difficulty, source_url: str,
                 targets: int = DEFAULT_TARGETS, fingers=FINGERS,
                 log: Callable[[str], None] = lambda _text: None, **kwargs):
        super().__init__(db, patient_id, game_protocol(difficulty, targets), source_url, log=log, **kwargs)
        self.difficulty = difficulty
        self.fingers = tuple(fingers)
        self.judge = HitJudge(difficulty.required_flexion_rad, judged_joints(self.fingers))
        self._new_targets: list[Target] = []
        self._scored = False

    def open_source(self):
        """As a guided session's; a simulated patient's stream is made longer, for pauses."""
        from assessment.simulated_patient_source import follows_cues, open_protocol_source

        self.source = open_protocol_source(self.source_url,
                                           self.protocol.with_reps(self.protocol.reps + PAUSE_ROOM_TARGETS))
        self.cued = follows_cues(self.source)
        return self.source

    def begin(self, pipeline: Pipeline) -> None:
        super().begin(pipeline)
        self.recorder.add_event(0.0, GAME_EVENT, {**self.difficulty.to_dict(), "fingers": list(self.fingers),
                                                  "targets": self.protocol.reps})
        self.log(f"game: {self.difficulty.basis}; close by {np.degrees(self.difficulty.required_flexion_rad):.0f} "
                 f"deg within {self.difficulty.move_s:.1f} s")

    def feed(self, device_timestamp_us, seq, raw_gyr, raw_acc, raw_mag, imu_status,
             out: PipelineOutput) -> list[Update]:
        if self.done or self.recorder is None or self.recorder.stopped is not None:
            return []
        updates = super().feed(device_timestamp_us, seq, raw_gyr, raw_acc, raw_mag, imu_status, out)
        if self.recorder.stopped is not None or self._t0_us is None:
            return updates
        for target in self._new_targets:
            self.judge.add_target(target)
        self._new_targets = []
        judged: list[TargetJudged] = []
        if out.angles_rad is not None and out.frame_index.size:
            t = (out.device_timestamp_us - self._t0_us) * 1e-6
            keep = self._until_end(t)
            judged = self.judge.feed(t[keep], out.angles_rad[keep])
        if self.done:
            judged += self.judge.finish()
        updates += self._judged(judged)
        if self.done:
            self._store_score()
        return updates

    def finish(self, reason: str = "done", message: str | None = None) -> list[Update]:
        updates: list[Update] = []
        if self.recorder is not None and self.recorder.stopped is None and not self._scored:
            if self.runner is not None and not self.runner.finished:
                ended = self.runner.finish()  # the runner's last events first, then the notes still open
                if ended:
                    self._end_s = max([e.t_s for e in ended] + [self._end_s or -np.inf])
                updates += self._handle(ended)
            for target in self._new_targets:
                self.judge.add_target(target)
            self._new_targets = []
            updates += self._judged(self.judge.finish())
            self._store_score()
        return updates + super().finish(reason, message)

    def _handle(self, events: list[Event]) -> list[Update]:
        for e in events:
            if isinstance(e, Paused) and e.abandoned_repetition >= 0:
                # The pause cut this note short: the runner gives it again after the pause, judged then.
                self._new_targets = [t for t in self._new_targets if t.index != e.abandoned_repetition]
                self.judge.drop_target(e.abandoned_repetition)
            if isinstance(e, Cue) and e.step == "go":
                tm = self.protocol.timing
                self._new_targets.append(Target(e.repetition, float(e.t_s), float(e.t_s) + tm.move_s,
                                                float(e.t_s) + tm.move_s + tm.hold_s))
        return super()._handle(events)

    def _judged(self, judged: list[TargetJudged]) -> list[Update]:
        for j in judged:
            self.recorder.add_event(j.t_s, j.kind, j.to_dict())
            self.log(f"{j.t_s:7.1f} s  note {j.index + 1}/{self.protocol.reps}: {j.grade} (+{j.points}, "
                     f"score {j.score})")
        return [Update(event=j) for j in judged]

    def _store_score(self) -> None:
        if self._scored or self.session_id is None:
            return
        self._scored = True
        s = self.judge.score
        for name, value, unit in (("game_score", s.points, "1"), ("game_caught", s.caught, "1"),
                                  ("game_hits", s.counts.get("hit", 0), "1"), ("game_targets", s.targets, "1"),
                                  ("game_required_flexion_rad", self.difficulty.required_flexion_rad, "rad"),
                                  ("game_move_s", self.difficulty.move_s, "s")):
            self.db.add_metric(self.session_id, name, float(value), unit)
        self.log(s.words())

    def results(self) -> dict:
        out = super().results()
        s = self.judge.score
        out["game"] = {"score": s.points, "caught": s.caught, "targets": s.targets, "counts": s.counts,
                       "best_combo": s.best_combo, "difficulty": self.difficulty.to_dict(),
                       "fingers": list(self.fingers)}
        return out

    def window_summary(self, reason: str) -> dict:
        out = super().window_summary(reason)
        s = self.judge.score
        out["game"] = {"score": s.points, "caught": s.caught, "targets": s.targets, "counts": s.counts,
                       "best_combo": s.best_combo, "words": s.words(), "basis": self.difficulty.basis}
        return out


def rejudge(db: Database, session_id: int) -> list[TargetJudged]:
    """The notes of a stored game judged again from its stored joint angles and "go" cues (batch).

    The stored ``target_judged`` events were judged live, chunk by chunk; this judges the whole stored
    recording at once, as a check that the score reads what the stored hand did (angles are stored as
    32-bit floats, so a closing that touched the line to within ~1e-7 rad could judge otherwise).
    """
    events = db.events(session_id)
    setup = next((p for _t, kind, p in events if kind == GAME_EVENT), None)
    if setup is None:
        raise ValueError(f"session {session_id} is not a game")
    t, angles, names = db.angles(session_id)
    judge = HitJudge(float(setup["required_flexion_rad"]), judged_joints(tuple(setup["fingers"])), names)
    for t_s, kind, p in events:
        if kind == "cue" and p.get("step") == "go":
            move, hold = float(setup["move_s"]), float(setup["hold_s"])
            judge.add_target(Target(int(p["repetition"]), float(t_s), float(t_s) + move, float(t_s) + move + hold))
    return judge.feed(t, angles) + judge.finish()
