"""Which hand a session measures, and whether the glove fits it.

Three things name a hand in a session:

- the **exercise's hand**: the hand the therapist or the patient chose for today (``--hand`` of
  ``session --headless``, "Which hand exercises today?" on the start view);
- the **glove's hand**: what the glove says in its hello (:attr:`glove.hardware.device.GloveInfo.hand`: ``left``,
  ``right``, or ``unknown`` for a glove that cannot say: wire protocol v1, old recordings);
- the **patient's affected side**: the hand the stroke affected (``patients.affected_hand``).

A glove for the other hand than the exercise's is refused with one plain message (:class:`WrongGlove`);
a glove that cannot say which hand it is on needs the hand said (:class:`GloveSideUnknown`): the window
asks, the headless session needs ``--hand``. The session's hand decides its role: the affected hand, the
unaffected one (whose measures become that patient's norm, :mod:`assessment.session.norms`), or unknown
when the affected side was never recorded.
"""

from __future__ import annotations

from glove.hand_model.handedness import SIDES, check_side, wrong_glove_message

__all__ = ["SIDES", "GloveSideUnknown", "WrongGlove", "check_side", "hand_role", "other_side", "session_side",
           "wrong_glove_message"]


class WrongGlove(ValueError):
    """The glove is for the other hand than the exercise's; the message says what to do."""


class GloveSideUnknown(ValueError):
    """The glove does not say which hand it is on and nobody said either; the message says what to do."""


def other_side(side: str) -> str:
    """``'left'`` -> ``'right'`` and back."""
    check_side(side)
    return "right" if side == "left" else "left"


def session_side(glove_hand: str, exercise_hand: str | None, worn_hand: str | None = None,
                 ask: str = "say which hand wears it") -> str:
    """The hand a session measures (``left`` or ``right``).

    Parameters
    ----------
    glove_hand : what the glove says (``left``, ``right``, ``unknown``).
    exercise_hand : the hand chosen for the exercise; None: the glove's own.
    worn_hand : the hand the user says wears the glove (the window's question; ``--hand`` headless), which
        stands in for a glove that cannot say.
    ask : how the :class:`GloveSideUnknown` message tells the user to say it (``--hand`` headless).

    Raises
    ------
    WrongGlove
        The glove (or the hand said to wear it) is the other hand than the exercise's.
    GloveSideUnknown
        Neither the glove nor the user says which hand wears it.
    """
    if exercise_hand is not None:
        check_side(exercise_hand)
    if worn_hand is not None:
        check_side(worn_hand)
    if glove_hand in SIDES and worn_hand is not None and worn_hand != glove_hand:
        raise WrongGlove(wrong_glove_message(glove_hand, worn_hand))
    known = glove_hand if glove_hand in SIDES else worn_hand
    if known is None:
        raise GloveSideUnknown(f"This glove does not say which hand it is for: {ask}.")
    if exercise_hand is not None and known != exercise_hand:
        raise WrongGlove(wrong_glove_message(known, exercise_hand))
    return known


def hand_role(affected_side: str, side: str) -> str:
    """``affected``, ``unaffected`` or ``unknown`` (the affected side never recorded) for hand ``side``."""
    check_side(side)
    if affected_side not in SIDES:
        return "unknown"
    return "affected" if side == affected_side else "unaffected"
