"""Canonical names of the hand's 20 degrees of freedom and of the segments an IMU can sit on.

Conventions (DESIGN.md): joint angles in radians, flexion positive, abduction away from the middle finger
positive (for the middle finger itself: towards the thumb). Every array of joint angles travels with
:data:`JOINT_NAMES` (or a subset of it, in this order).
"""

from __future__ import annotations

from glove.messages import QT_TRANSLATE_NOOP

FINGERS: tuple[str, ...] = ("index", "middle", "ring", "little")
DIGITS: tuple[str, ...] = ("thumb",) + FINGERS

THUMB_JOINTS: tuple[str, ...] = ("thumb_tmc_flex", "thumb_tmc_abd", "thumb_mcp_flex", "thumb_ip_flex")


def finger_joints(finger: str) -> tuple[str, str, str, str]:
    """The four joint names of one finger, in chain order (MCP abduction before MCP flexion is applied)."""
    return (f"{finger}_mcp_flex", f"{finger}_mcp_abd", f"{finger}_pip_flex", f"{finger}_dip_flex")


JOINT_NAMES: tuple[str, ...] = THUMB_JOINTS + tuple(j for f in FINGERS for j in finger_joints(f))
N_JOINTS = len(JOINT_NAMES)
JOINT_INDEX: dict[str, int] = {name: i for i, name in enumerate(JOINT_NAMES)}

DIGIT_JOINTS: dict[str, tuple[str, ...]] = {"thumb": THUMB_JOINTS, **{f: finger_joints(f) for f in FINGERS}}

THUMB_SEGMENTS: tuple[str, ...] = ("thumb_metacarpal", "thumb_proximal", "thumb_distal")


def finger_segments(finger: str) -> tuple[str, str, str]:
    """Proximal, middle and distal phalanx of one finger."""
    return (f"{finger}_proximal", f"{finger}_middle", f"{finger}_distal")


DIGIT_SEGMENTS: dict[str, tuple[str, ...]] = {"thumb": THUMB_SEGMENTS, **{f: finger_segments(f) for f in FINGERS}}
SEGMENT_NAMES: tuple[str, ...] = ("palm",) + tuple(s for d in DIGITS for s in DIGIT_SEGMENTS[d])
SEGMENT_INDEX: dict[str, int] = {name: i for i, name in enumerate(SEGMENT_NAMES)}
FINGERTIPS: tuple[str, ...] = tuple(f"{d}_tip" for d in DIGITS)

FLEXION_JOINTS: tuple[str, ...] = tuple(n for n in JOINT_NAMES if n.endswith("_flex"))
ABDUCTION_JOINTS: tuple[str, ...] = tuple(n for n in JOINT_NAMES if n.endswith("_abd"))


def digit_of(name: str) -> str:
    """The digit a joint or segment name belongs to (``'index_pip_flex'`` -> ``'index'``)."""
    digit = name.split("_", 1)[0]
    if digit not in DIGITS:
        raise ValueError(f"{name!r} names no digit")
    return digit


def indices(names) -> list[int]:
    """Column indices of ``names`` in :data:`JOINT_NAMES`; raises ``KeyError`` naming an unknown joint."""
    out = []
    for n in names:
        if n not in JOINT_INDEX:
            raise KeyError(f"unknown joint {n!r}; known: {', '.join(JOINT_NAMES)}")
        out.append(JOINT_INDEX[n])
    return out


# Plain words for each segment, for people (messages, reports, the CLI's tables): never the internal name. Each
# marked whole for the window's translation (glove.messages): "Zeigefinger, mittleres Glied" is not word by word.
SEGMENT_DISPLAY_NAMES: dict[str, str] = {
    "palm": QT_TRANSLATE_NOOP("glove", "back of the hand"),
    "thumb_metacarpal": QT_TRANSLATE_NOOP("glove", "thumb, base in the palm"),
    "thumb_proximal": QT_TRANSLATE_NOOP("glove", "thumb, first bone"),
    "thumb_distal": QT_TRANSLATE_NOOP("glove", "thumb, tip bone"),
    "index_proximal": QT_TRANSLATE_NOOP("glove", "index finger, first bone"),
    "index_middle": QT_TRANSLATE_NOOP("glove", "index finger, middle bone"),
    "index_distal": QT_TRANSLATE_NOOP("glove", "index finger, tip bone"),
    "middle_proximal": QT_TRANSLATE_NOOP("glove", "middle finger, first bone"),
    "middle_middle": QT_TRANSLATE_NOOP("glove", "middle finger, middle bone"),
    "middle_distal": QT_TRANSLATE_NOOP("glove", "middle finger, tip bone"),
    "ring_proximal": QT_TRANSLATE_NOOP("glove", "ring finger, first bone"),
    "ring_middle": QT_TRANSLATE_NOOP("glove", "ring finger, middle bone"),
    "ring_distal": QT_TRANSLATE_NOOP("glove", "ring finger, tip bone"),
    "little_proximal": QT_TRANSLATE_NOOP("glove", "little finger, first bone"),
    "little_middle": QT_TRANSLATE_NOOP("glove", "little finger, middle bone"),
    "little_distal": QT_TRANSLATE_NOOP("glove", "little finger, tip bone"),
}
#: Which bone of its digit a segment is, in plain words (the second half of its display name), marked alone too:
#: the calibration wizard says the digit in its own words and the bone beside it.
SEGMENT_BONE_WORDS: dict[str, str] = {
    "metacarpal": QT_TRANSLATE_NOOP("glove", "base in the palm"),
    "proximal": QT_TRANSLATE_NOOP("glove", "first bone"),
    "middle": QT_TRANSLATE_NOOP("glove", "middle bone"),
    "distal": QT_TRANSLATE_NOOP("glove", "tip bone"),
}


def segment_display_name(segment: str) -> str:
    """A segment in plain words: ``'index_middle'`` -> ``'index finger, middle bone'``, ``'thumb_proximal'``
    -> ``'thumb, first bone'``, ``'palm'`` -> ``'back of the hand'``; an unknown name is returned as it is."""
    return SEGMENT_DISPLAY_NAMES.get(segment, segment)
