"""Sensor layouts: which segment each IMU of the glove sits on (data in ``resources/layouts.json``)."""

from __future__ import annotations

from functools import lru_cache

import resources
from glove.hand_model.joints import SEGMENT_NAMES


@lru_cache(maxsize=1)
def _layouts() -> dict[str, tuple[str, ...]]:
    data = resources.load_json("layouts.json")["layouts"]
    out = {name: tuple(entry["segments"]) for name, entry in data.items()}
    for name, segs in out.items():
        validate_segments(segs, what=f"layout {name!r}")
    return out


def layout_names() -> tuple[str, ...]:
    """Names of the shipped layouts (``'full'``, ``'reduced'``)."""
    return tuple(_layouts())


def layout_segments(name: str) -> tuple[str, ...]:
    """Segments of layout ``name``, one per IMU in wire order; raises ``ValueError`` naming the known ones."""
    layouts = _layouts()
    if name not in layouts:
        raise ValueError(f"unknown layout {name!r}; known layouts: {', '.join(layouts)}")
    return layouts[name]


def validate_segments(segments, what: str = "sensor segments") -> tuple[str, ...]:
    """Check a list of IMU segments: known names, no repeats, the palm carries one. Returns it as a tuple."""
    segs = tuple(str(s) for s in segments)
    unknown = [s for s in segs if s not in SEGMENT_NAMES]
    if unknown:
        raise ValueError(f"{what}: unknown segment(s) {unknown}; known: {', '.join(SEGMENT_NAMES)}")
    if len(set(segs)) != len(segs):
        raise ValueError(f"{what}: a segment carries two IMUs: {list(segs)}")
    if "palm" not in segs:
        raise ValueError(f"{what}: the palm must carry an IMU (every joint angle is relative to it)")
    return segs
