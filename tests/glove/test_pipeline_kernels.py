"""The pipeline's compiled alignment gives the numpy path's numbers to the bit; the reference search on a first
stretch of a recording finds the window the search over every frame finds (issue 18)."""

import numpy as np
import pytest

from glove import quaternion as quat
from glove.hardware.layouts import layout_segments
from glove.pipeline import alignment
from glove.pipeline.alignment import Alignment, relative_to_palm_numpy
from glove.pipeline.reference import ReferenceSettings, causal_still, find_reference, first_reference

RATE = 100.0


@pytest.fixture(scope="module")
def orientations():
    rng = np.random.default_rng(5)
    segs = layout_segments("full")
    q = quat.normalize(rng.normal(size=(300, len(segs), 4)))
    mounting = quat.normalize(rng.normal(size=(len(segs), 4)))
    return Alignment(segs, mounting, None), q


def test_compiled_alignment_is_the_numpy_alignment_to_the_bit(orientations):
    pytest.importorskip("numba")
    a, q = orientations
    assert alignment._kernels() is not None
    palm = a.sensor_segments.index("palm")
    rel = a.relative_to_palm(q)
    assert rel.shape == q.shape[:2] + (3, 3)
    assert np.array_equal(rel, relative_to_palm_numpy(a.mounting_wxyz, palm, q))
    assert np.array_equal(a.segment_quats(q), quat.multiply(q, quat.conjugate(a.mounting_wxyz)))
    # One frame (the live path) gives the rows of the whole block.
    assert np.array_equal(a.relative_to_palm(q[7:8]), rel[7:8])
    # A non-contiguous block (every other frame) too.
    assert np.array_equal(a.relative_to_palm(q[::2]), rel[::2])


def test_other_shapes_take_the_numpy_path(orientations):
    a, q = orientations
    assert np.array_equal(a.relative_to_palm(q[0]), relative_to_palm_numpy(a.mounting_wxyz, 0, q[0]))


def _motion(n: int, still_from: int, still_to: int, rng) -> tuple[np.ndarray, np.ndarray]:
    """(n, 2, 3) gyroscope and accelerometer samples, moving except over ``still_from:still_to``."""
    gyr = rng.normal(0.0, 0.5, (n, 2, 3))
    acc = np.array([0.0, 0.0, 9.81]) + rng.normal(0.0, 1.0, (n, 2, 3))
    gyr[still_from:still_to] = rng.normal(0.0, 0.002, (still_to - still_from, 2, 3))
    acc[still_from:still_to] = np.array([0.0, 0.0, 9.81]) + rng.normal(0.0, 0.01, (still_to - still_from, 2, 3))
    return gyr, acc


@pytest.mark.parametrize("still", [(100, 400), (2500, 2700), (5000, 5350), (5950, 6000), (5800, 6000), None])
@pytest.mark.parametrize("final", [False, True])
def test_first_reference_is_the_search_over_every_frame(still, final):
    rng = np.random.default_rng(11)
    n = 6000
    gyr, acc = _motion(n, *(still or (0, 0)), rng)
    settings = ReferenceSettings()
    expected = find_reference(causal_still(gyr, acc, RATE, settings), RATE, settings, final=final)
    assert first_reference(gyr, acc, RATE, settings, final=final) == expected
    if still is not None and still[1] - still[0] >= 300:  # long enough to decide before the end
        assert expected is not None
