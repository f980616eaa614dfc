"""The notes game: targets arrive on a track in time, and the patient closes the hand to catch each one.

In the spirit of MusicGlove's timed cues. The game *is* a guided protocol (:func:`game_protocol`): the
same calibration and settle steps, then one repetition per target, cued "go" (the note arrives), "hold",
"release" (open the hand), "rest", at the tempo of the patient's :class:`~assessment.games.difficulty.Difficulty`.
So a game runs through the same session service, runner, recorder and metrics as any guided session
(:mod:`assessment.games.session`) and is stored as one: its repetitions are the targets, with the same
reaction time, peak speed, smoothness and TAM, under the protocol name ``game_notes``
(:data:`GAME_PREFIX` marks a game).

Whether a note was caught is judged by :class:`~assessment.games.judge.HitJudge` from the measured joint
angles only; the cues say when a note is on the track, never whether it was caught.
"""

from __future__ import annotations

from dataclasses import replace

from assessment.games.difficulty import Difficulty
from assessment.protocols import load_protocol
from assessment.protocols.definitions import Protocol, Timing
from glove.hand_model.joints import FINGERS

GAME_PREFIX = "game_"
NAME = "game_notes"
TITLE = "Catch the notes (game)"
GESTURE = "fist_clench"
DEFAULT_TARGETS = 10
INSTRUCTIONS = {
    GESTURE: "A note! Close your hand to catch it.",
    "hold": "Hold it.",
    "release": "Open your hand.",
    "rest": "Get ready for the next note.",
}


def is_game(protocol_name: str) -> bool:
    """Whether a stored session's protocol is a game."""
    return str(protocol_name).startswith(GAME_PREFIX)


def game_protocol(difficulty: Difficulty, targets: int = DEFAULT_TARGETS) -> Protocol:
    """The notes game as a protocol: ``targets`` fist closings at ``difficulty``'s tempo.

    Built on the fist clench protocol (its calibration, settle, joints, success criteria and TAM from the
    fist's holds), with the game's name, cue texts and timing.
    """
    if targets < 1:
        raise ValueError(f"a game needs at least one target, got {targets}")
    base = load_protocol(GESTURE, targets)
    timing = Timing(rest_s=float(difficulty.rest_s), move_s=float(difficulty.move_s),
                    hold_s=float(difficulty.hold_s), release_s=float(difficulty.release_s))
    return replace(base, name=NAME, title=TITLE, timing=timing, instructions=dict(INSTRUCTIONS))


def judged_joints(fingers=FINGERS) -> tuple[str, ...]:
    """The joints whose mean flexion a target is judged on: MCP, PIP and DIP flexion of ``fingers``."""
    unknown = [f for f in fingers if f not in FINGERS]
    if unknown or not fingers:
        raise ValueError(f"fingers must be among {FINGERS}, got {list(fingers)}")
    return tuple(f"{f}_{j}_flex" for f in fingers for j in ("mcp", "pip", "dip"))
