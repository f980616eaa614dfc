"""The notes game in the worker thread: a guided session task running :class:`assessment.games.GameSession`.

Everything is the guided session's adapter (:class:`~app.engine.guided_task.GuidedSessionTask`: the
database opened in the worker, the service's updates turned into engine events); a game adds its judged
notes (:class:`assessment.games.TargetJudged`, which cross as they are) and a pause the window sets from the
GUI thread and the worker applies before the next chunk.
"""

from __future__ import annotations

import logging
from pathlib import Path

from app.engine.events import EngineEvent
from app.engine.guided_task import GuidedSessionTask
from assessment.games import Difficulty, GameSession, TargetJudged, game_protocol, patient_difficulty
from assessment.games.notes import DEFAULT_TARGETS
from assessment.session import Update
from assessment.storage import Database

log = logging.getLogger(__name__)


class GameTask(GuidedSessionTask):
    """The notes game for ``patient_id``: ``targets`` notes at ``difficulty`` (None: from the stored sessions,
    read when the source opens). The other parameters are :class:`GuidedSessionTask`'s."""

    name = "game"

    def __init__(self, db_path: str | Path, patient_id: int, difficulty: Difficulty | None, source_url: str,
                 targets: int = DEFAULT_TARGETS, hand: str | None = None, worn_hand: str | None = None,
                 affected_hand: str | None = None):
        super().__init__(db_path, patient_id, "fist_clench", targets, source_url, hand=hand, worn_hand=worn_hand,
                         affected_hand=affected_hand)
        self.targets = targets
        self.difficulty = difficulty
        if difficulty is not None:
            self.protocol = game_protocol(difficulty, targets)

    def open_source(self, url: str):
        if self.difficulty is None:
            with Database.open(self.db_path) as db:
                self.difficulty = patient_difficulty(db, self.patient_id, self.hand)
            self.protocol = game_protocol(self.difficulty, self.targets)
        self.session = GameSession(None, self.patient_id, self.difficulty, url, targets=self.targets, log=log.info,
                                   hand=self.hand, worn_hand=self.worn_hand, ask="say which hand is wearing it",
                                   affected_hand=self.affected_hand)
        return self.session.open_source()

    def _events(self, updates: list[Update]) -> list[EngineEvent]:
        out: list[EngineEvent] = []
        for u in updates:  # one at a time: a judged note keeps its place among the cues
            if isinstance(u.event, TargetJudged):
                out.append(u.event)
            else:
                out += super()._events([u])
        self.done = self.session.done
        return out
