"""A hand description: segment lengths, joint centres and joint limits, scaled from hand length and breadth.

Every function of the hand model takes a :class:`Hand`; :func:`default_hand` gives an adult hand and
:func:`hand_from_size` scales the published ratios (``resources/hand_model.json``) to one person.
A hand has a side: the numbers describe the right hand (the canonical model); a left hand is its mirror
image (:mod:`glove.hand_model.handedness`, ``docs/hands.md``), with the same joint angles meaning the same posture.
Lengths in metres, angles in radians.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np

import resources
from glove.hand_model.handedness import check_side
from glove.hand_model.joints import DIGITS, FINGERS, JOINT_NAMES

_MM = 1e-3


@lru_cache(maxsize=1)
def _model_data() -> dict:
    return resources.load_json("hand_model.json")


@dataclass(frozen=True)
class Hand:
    """One person's hand for the kinematic model.

    The geometry is given for the right hand, in its palm frame (x distal, y radial, z dorsal); ``side``
    says which hand this is. A left hand's poses (:func:`glove.hand_model.kinematics.forward`) are the mirror image of
    the right hand's across the palm's x-z plane, its palm frame x distal, y ulnar, z dorsal
    (:mod:`glove.hand_model.handedness`).

    Attributes
    ----------
    hand_length_m, hand_breadth_m
        Wrist crease to middle fingertip; across the metacarpal heads.
    segment_lengths_m
        ``{digit: (metacarpal, proximal, [middle,] distal)}`` bone lengths (thumb: 3, fingers: 4).
    mcp_position_m
        ``{finger: (3,)}`` MCP joint centre in the palm frame; ``'thumb'`` holds the TMC joint centre.
    mcp_splay_rad
        ``{finger: angle}`` rest direction of each finger about the palm's z axis (radial positive).
    thumb_rest_rad
        ``(radial_splay, palmar_tilt, pronation)`` of the thumb metacarpal at zero joint angles.
    joint_limits_rad
        ``(20, 2)`` lower and upper active limit per joint of :data:`JOINT_NAMES`.
    segment_thickness_m
        Distance from a bone's axis to the dorsal skin, where an IMU sits.
    side
        ``'right'`` or ``'left'``.
    """

    hand_length_m: float
    hand_breadth_m: float
    segment_lengths_m: dict[str, tuple[float, ...]]
    mcp_position_m: dict[str, tuple[float, float, float]]
    mcp_splay_rad: dict[str, float]
    thumb_rest_rad: tuple[float, float, float]
    joint_limits_rad: np.ndarray = field(repr=False)
    segment_thickness_m: float = 0.0
    side: str = "right"

    def __post_init__(self) -> None:
        check_side(self.side)

    def with_side(self, side: str) -> "Hand":
        """The same person's other (or same) hand: identical geometry, mirrored when ``side`` is ``'left'``."""
        return self if side == self.side else replace(self, side=check_side(side))

    def to_json(self) -> str:
        """The numbers that define a hand built by :func:`hand_from_size`: its size and side."""
        return json.dumps({"hand_length_mm": self.hand_length_m / _MM, "hand_breadth_mm": self.hand_breadth_m / _MM,
                           "side": self.side})

    @staticmethod
    def from_json(text: str) -> "Hand":
        """Inverse of :meth:`to_json` (a hand stored before hands had a side is a right hand)."""
        d = json.loads(text)
        return hand_from_size(float(d["hand_length_mm"]), float(d["hand_breadth_mm"]), side=d.get("side", "right"))


def joint_limits_rad() -> np.ndarray:
    """``(20, 2)`` published active range of motion (min, max) per joint of :data:`JOINT_NAMES`, radians."""
    lim = _model_data()["joint_limits_deg"]
    return np.radians(np.array([[lim[n]["min"], lim[n]["max"]] for n in JOINT_NAMES], dtype=float))


def hand_from_size(hand_length_mm: float, hand_breadth_mm: float | None = None, side: str = "right") -> Hand:
    """A hand scaled from its length and breadth in millimetres (breadth defaults to the adult ratio).

    ``side`` is ``'right'`` or ``'left'``. Raises ``ValueError`` outside 100-260 mm length (no adult or child
    hand a glove fits) or for another side.
    """
    check_side(side)
    data = _model_data()
    default = data["default_hand"]
    if hand_breadth_mm is None:
        hand_breadth_mm = hand_length_mm * default["hand_breadth_mm"] / default["hand_length_mm"]
    if not (100.0 <= hand_length_mm <= 260.0) or not (40.0 <= hand_breadth_mm <= 140.0):
        raise ValueError(
            f"hand {hand_length_mm:.0f} x {hand_breadth_mm:.0f} mm is outside the model's range "
            "(length 100-260 mm, breadth 40-140 mm)"
        )
    L = hand_length_mm * _MM
    B = hand_breadth_mm * _MM
    ratios = data["segment_length_ratio"]
    lengths = {}
    for d in DIGITS:
        parts = ("metacarpal", "proximal", "distal") if d == "thumb" else ("metacarpal", "proximal", "middle", "distal")
        lengths[d] = tuple(ratios[d][p] * L for p in parts)
    geo = data["palm_geometry"]
    mcp = {}
    for f in FINGERS:
        mcp[f] = (lengths[f][0], geo["mcp_lateral_ratio_of_breadth"][f] * B, 0.0)
    tmc = geo["tmc_position_ratio"]
    mcp["thumb"] = (tmc["x_of_length"] * L, tmc["y_of_breadth"] * B, tmc["z_of_length"] * L)
    rest = geo["thumb_rest_direction_deg"]
    return Hand(
        hand_length_m=L,
        hand_breadth_m=B,
        segment_lengths_m=lengths,
        mcp_position_m=mcp,
        mcp_splay_rad={f: float(np.radians(geo["mcp_splay_deg"][f])) for f in FINGERS},
        thumb_rest_rad=tuple(float(np.radians(rest[k])) for k in ("radial_splay", "palmar_tilt", "pronation")),
        joint_limits_rad=joint_limits_rad(),
        segment_thickness_m=geo["segment_thickness_ratio_of_length"] * L,
        side=side,
    )


def default_hand(side: str = "right") -> Hand:
    """The default adult hand of ``resources/hand_model.json``, right or left."""
    d = _model_data()["default_hand"]
    return hand_from_size(d["hand_length_mm"], d["hand_breadth_mm"], side=side)
