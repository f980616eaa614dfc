"""Frames, gloves and damaged byte streams for the protocol and source tests."""

from __future__ import annotations

import numpy as np

from glove.hardware.device import GloveInfo
from glove.hardware.layouts import layout_segments
from glove.protocol import DataFrame, Hello, encode_data, encode_hello, frame


def glove_info(layout: str = "full", serial_number: str = "GR-0001", rate_hz: float = 100.0,
               hand: str = "unknown") -> GloveInfo:
    return GloveInfo(serial_number, "1.0.0", layout, layout_segments(layout), rate_hz, hand=hand)


def random_frames(n: int, n_imus: int, seed: int, small: bool = False, rate_hz: float = 100.0,
                  first_seq: int = 0, first_ts_us: int = 1_000) -> list[DataFrame]:
    """``n`` consecutive frames; ``small`` counts (-2..2) make many zero bytes, the hard case for COBS."""
    rng = np.random.default_rng(seed)
    lo, hi = (-2, 3) if small else (-32768, 32768)
    period = round(1e6 / rate_hz)
    out = []
    for k in range(n):
        out.append(DataFrame(
            seq=(first_seq + k) % 65536,
            device_timestamp_us=first_ts_us + k * period,
            imu_status=rng.integers(0, 16, n_imus).astype(np.uint8),
            raw_gyr=rng.integers(lo, hi, (n_imus, 3)).astype(np.int16),
            raw_acc=rng.integers(lo, hi, (n_imus, 3)).astype(np.int16),
            raw_mag=rng.integers(lo, hi, (n_imus, 3)).astype(np.int16),
        ))
    return out


def wire_of(frames: list[DataFrame], hello: Hello | None = None) -> tuple[bytes, list[tuple[int, int]]]:
    """The byte stream of (hello and) frames, and each data frame's span [start, end) with both delimiters."""
    parts, spans, pos = [], [], 0
    if hello is not None:
        h = frame(encode_hello(hello))
        parts.append(h)
        pos += len(h)
    for f in frames:
        w = frame(encode_data(f))
        parts.append(w)
        spans.append((pos, pos + len(w)))
        pos += len(w)
    return b"".join(parts), spans
