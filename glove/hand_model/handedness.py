"""Left and right hands: the mirror that turns one into the other, on points, frames and sensor readings.

A left hand is the mirror image of a right hand. The kinematic model is one canonical hand, the right one
(palm frame x distal, y radial, z dorsal); a left hand is its reflection across the palm's x-z plane,

    F = diag(1, -1, 1),

so that a point ``p`` of the right hand becomes ``F p`` on the left hand (the thumb moves from +y to -y).

Frames stay right-handed. Mirroring a frame's three axes gives ``F R`` (determinant -1, not a rotation);
flipping its y axis back makes it right-handed again: a segment or sensor frame on the left hand relates to
the right hand's by

    R_left = F R_right F                (quaternion (w, x, y, z) -> (w, -x, y, -z)),

which is a proper rotation. On the left hand the palm frame is therefore x distal, y ulnar, z dorsal, and
every segment frame x along the bone, y towards its ulnar side, z dorsal. A rotation by angle θ about a unit
axis ``a`` becomes a rotation by the same θ about ``-F a`` (an axis is a pseudovector): a flexion, about
the segment's y axis, keeps its sign; an abduction, about z, is mirrored with it. That is why a joint angle
has one meaning and one sign on both hands (a left fist and a right fist give the same numbers).

Sensor readings follow from ``R_left = F R_right F`` and a mirrored world (the same F applied to the earth
frame, which keeps gravity along z):

- polar vectors, specific force ``Rᵀ (p̈ + g)`` and the magnetic field ``Rᵀ B``:
  ``(F R F)ᵀ F v = F (Rᵀ v)``, they map by ``F``;
- the angular rate (an axial vector): ``R'ᵀ Ṙ' = F Rᵀ Ṙ F = F [ω]× F = [-F ω]×`` (because
  ``M [ω]× Mᵀ = det(M) [M ω]×``), it maps by ``-F``.

:func:`mirror_readings` applies these; the pipeline does not use them (it mirrors the orientations the
filter estimates, ``docs/hands.md``), the tests do, to check the relations above against the simulator.
"""

from __future__ import annotations

import numpy as np

from glove.messages import QT_TRANSLATE_NOOP

SIDES = ("right", "left")
"""The sides a hand model can have (``'right'`` is the canonical one)."""
CANONICAL_SIDE = "right"

F = np.diag([1.0, -1.0, 1.0])
"""The reflection across the palm's x-z plane (and, for world quantities, across the earth's x-z plane)."""
_Q_SIGN = np.array([1.0, -1.0, 1.0, -1.0])


def check_side(side: str) -> str:
    """``side`` if it is ``'left'`` or ``'right'``; ``ValueError`` naming the choices otherwise."""
    if side not in SIDES:
        raise ValueError(f"hand side must be 'right' or 'left', got {side!r:.40}")
    return side


def wrong_glove_message(glove_hand: str, wanted_hand: str) -> str:
    """The one message that refuses a glove made for the other hand (the pipeline, the session, the window)."""
    # Both whole sentences are marked (glove.messages): "left"/"right" change their form in other languages.
    if (glove_hand, wanted_hand) == ("left", "right"):
        return QT_TRANSLATE_NOOP("glove", "This glove is for the left hand. Today's exercise is for the right hand: "
                                          "put on the right-hand glove, or choose the left hand.")
    if (glove_hand, wanted_hand) == ("right", "left"):
        return QT_TRANSLATE_NOOP("glove", "This glove is for the right hand. Today's exercise is for the left hand: "
                                          "put on the left-hand glove, or choose the right hand.")
    return (f"This glove is for the {glove_hand} hand. Today's exercise is for the {wanted_hand} hand: "
            f"put on the {wanted_hand}-hand glove, or choose the {glove_hand} hand.")


def mirror_points(p) -> np.ndarray:
    """Points or polar vectors (..., 3) reflected: ``F p`` (the y component negated)."""
    out = np.array(p, dtype=float, copy=True)
    out[..., 1] *= -1.0
    return out


def mirror_axial(v) -> np.ndarray:
    """Axial vectors (..., 3) (angular rates, rotation axes) under the reflection: ``-F v``."""
    out = -np.array(v, dtype=float, copy=True)
    out[..., 1] *= -1.0
    return out


def mirror_rotations(r) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of the other hand's frames: ``F R F`` (still proper rotations)."""
    out = np.array(r, dtype=float, copy=True)
    out[..., 1, :] *= -1.0
    out[..., :, 1] *= -1.0
    return out


def mirror_quaternions(q) -> np.ndarray:
    """Quaternions (..., 4) wxyz of ``F R F``: ``(w, -x, y, -z)``."""
    return np.asarray(q, dtype=float) * _Q_SIGN


def mirror_readings(gyr, acc, mag) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """What a sensor on the mirrored hand, in the mirrored world, reads: ``(-F gyr, F acc, F mag)``, each (..., 3)."""
    return mirror_axial(gyr), mirror_points(acc), mirror_points(mag)
