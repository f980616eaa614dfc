"""Canonical names of the hand's 20 degrees of freedom and of the segments an IMU can sit on.

Conventions (DESIGN.md): joint angles in radians, flexion positive, abduction away from the middle finger
positive (for the middle finger itself: towards the thumb). Every array of joint angles travels with
:data:`JOINT_NAMES` (or a subset of it, in this order).
"""

from __future__ import annotations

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


# Plain words for each segment, for people (messages, reports, the CLI's tables): never the internal name.
_DIGIT_WORDS = {"thumb": "thumb", "index": "index finger", "middle": "middle finger", "ring": "ring finger",
                "little": "little finger"}
_BONE_WORDS = {"metacarpal": "base in the palm", "proximal": "first bone", "middle": "middle bone",
               "distal": "tip bone"}
SEGMENT_DISPLAY_NAMES: dict[str, str] = {
    "palm": "back of the hand",
    **{s: f"{_DIGIT_WORDS[d]}, {_BONE_WORDS[s.split('_', 1)[1]]}" for d in DIGITS for s in DIGIT_SEGMENTS[d]},
}


def segment_display_name(segment: str) -> str:
    """A segment in plain words: ``'index_middle'`` -> ``'index finger, middle bone'``, ``'thumb_proximal'``
    -> ``'thumb, first bone'``, ``'palm'`` -> ``'back of the hand'``; an unknown name is returned as it is."""
    return SEGMENT_DISPLAY_NAMES.get(segment, segment)
