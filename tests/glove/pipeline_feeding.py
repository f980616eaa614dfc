"""Feeding a pipeline a recording's first frames at once (batch) and in random chunks (live), for the tests
that hold live to batch."""

from __future__ import annotations

import numpy as np

from glove.pipeline import PipelineOutput


def batch_and_live(make_pipeline, rec, n: int, seed: int = 0) -> tuple[PipelineOutput, PipelineOutput]:
    """The first ``n`` frames of ``rec`` fed to ``make_pipeline()`` at once, and to a second one in chunks of
    1-39 frames drawn with ``seed``: (batch, live)."""
    def feed(p, sl):
        return p.feed(rec.raw_gyr[sl], rec.raw_acc[sl], rec.raw_mag[sl], rec.imu_status[sl],
                      rec.device_timestamp_us[sl])

    batch = feed(make_pipeline(), slice(0, n))
    p, rng, parts, k = make_pipeline(), np.random.default_rng(seed), [], 0
    while k < n:
        sl = slice(k, min(n, k + int(rng.integers(1, 40))))
        parts.append(feed(p, sl))
        k = sl.stop
    return batch, PipelineOutput.concatenate(parts)
