"""The compiled input screening gives the numpy screening's numbers bit for bit, bad samples included."""

from __future__ import annotations

import numpy as np
import pytest

from glove.orientation import OrientationFilter
from glove.orientation.inputs import Status, prepare
from glove.orientation.settings import OrientationSettings

FIELDS = ("gyr_rad_s", "acc_g", "mag_uT", "gyr_ok", "acc_ok", "mag_ok", "acc_dev_m_s2", "mag_norm_uT",
          "gyr_norm_rad_s", "flags")


def nasty_inputs(n: int = 400, s: int = 6, seed: int = 3):
    """Plausible samples with every kind of bad one mixed in: NaN, inf, clipped, zero, gated."""
    rng = np.random.default_rng(seed)
    settings = OrientationSettings(acc_gate_m_s2=5.0)  # the default gate is off (inf): switch it on
    gyr = rng.normal(0.0, 1.0, (n, s, 3))
    acc = rng.normal(0.0, 1.0, (n, s, 3)) + np.array([0.0, 0.0, 9.81])
    mag = rng.normal(0.0, 5.0, (n, s, 3)) + np.array([20.0, 0.0, -40.0])
    for x, full_scale in ((gyr, settings.gyr_range_rad_s), (acc, settings.acc_range_m_s2),
                          (mag, settings.mag_range_uT)):
        pick = rng.random((n, s)) < 0.04
        x[pick, rng.integers(0, 3)] = np.nan
        x[rng.random((n, s)) < 0.02, 1] = np.inf
        x[rng.random((n, s)) < 0.02, 0] = -np.inf
        x[rng.random((n, s)) < 0.03, 2] = full_scale  # clipped
        x[rng.random((n, s)) < 0.03] = 0.0  # missing
    acc[rng.random((n, s)) < 0.05] *= 2.5  # linear acceleration: gated
    return gyr, acc, mag, settings


@pytest.mark.parametrize("with_mag", [True, False])
@pytest.mark.parametrize("single", [False, True])
def test_compiled_screening_equals_numpy_bit_for_bit(with_mag, single):
    gyr, acc, mag, settings = nasty_inputs()
    if single:
        gyr, acc, mag = gyr[:, 0], acc[:, 0], mag[:, 0]
    ref = prepare(gyr, acc, mag if with_mag else None, settings)
    got = prepare(gyr, acc, mag if with_mag else None, settings, compiled=True)
    assert got.single == ref.single == single
    for name in FIELDS:
        a, b = getattr(ref, name), getattr(got, name)
        assert a.dtype == b.dtype and a.shape == b.shape, name
        np.testing.assert_array_equal(a, b, err_msg=name)
    # The case mix reached every flag the screening can set, so the comparison covered each branch.
    for bit in (Status.GYR_INVALID, Status.GYR_SATURATED, Status.ACC_INVALID, Status.ACC_SATURATED,
                Status.ACC_REJECTED, Status.MAG_MISSING):
        assert np.any(ref.flags & bit), bit.name
    if with_mag:
        assert np.any(ref.flags & Status.MAG_INVALID) and np.any(ref.flags & Status.MAG_SATURATED)


def test_the_filter_gives_the_same_orientations_with_either_screening():
    gyr, acc, mag, _ = nasty_inputs(n=300, s=4, seed=8)
    compiled = OrientationFilter(4, 100.0, backend="numba")
    reference = OrientationFilter(4, 100.0, backend="numba")
    reference.compiled_inputs = False
    a, b = compiled.run(gyr, acc, mag), reference.run(gyr, acc, mag)
    np.testing.assert_array_equal(a.status, b.status)
    np.testing.assert_array_equal(a.quaternion, b.quaternion)
