"""Exercise games driven by the measured fingers (issue 17, "a reason to come back"), free of Qt.

Modules: :mod:`.difficulty` (the flexion and tempo a game asks for, from the patient's last sessions),
:mod:`.notes` (the notes game as a guided protocol: targets on a track, timed cues), :mod:`.judge` (whether
each note was caught, from the joint angles only, and the score), :mod:`.session` (:class:`GameSession`: a
game run and stored as a guided session, with its score). ``docs/games.md`` says how it is played and scored.
"""

from assessment.games.difficulty import DEFAULT, Difficulty, difficulty_for, patient_difficulty, recent_hand
from assessment.games.judge import GameScore, HitJudge, Target, TargetJudged
from assessment.games.notes import GAME_PREFIX, NAME, TITLE, game_protocol, is_game, judged_joints
from assessment.games.session import GameSession, rejudge

__all__ = [
    "DEFAULT", "GAME_PREFIX", "NAME", "TITLE", "Difficulty", "GameScore", "GameSession", "HitJudge", "Target",
    "TargetJudged", "difficulty_for", "game_protocol", "is_game", "judged_joints", "patient_difficulty",
    "recent_hand", "rejudge",
]
