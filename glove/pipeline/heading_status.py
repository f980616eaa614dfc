"""Which joints lean on which heading source, per frame: the magnetometer, a joint constraint, or the gyroscope.

The pipeline's per-frame ``orientation_status`` (:class:`glove.pipeline.PipelineOutput`, (K, S) uint16 bits of
:class:`glove.orientation.Status`) says for every IMU whether its magnetometer was used in that frame
(``MAG_DISTURBED``, ``MAG_INVALID`` ... when not), whether its heading came from the hand model at the
reference pose (``HEADING_FROM_MODEL``) and whether a joint constraint corrects it (``HEADING_CONSTRAINED``).
A joint angle depends on the relative heading of the palm and of its digit's IMUs, so its source is the weakest
of theirs: :data:`GYRO` if any of them runs on its gyroscope alone, else :data:`CONSTRAINT` if any is corrected
by a constraint, else :data:`MAGNETOMETER`. These are what a display of "which joints to trust" shows.
"""

from __future__ import annotations

import numpy as np

from glove.hand_model.joints import JOINT_NAMES, digit_of
from glove.orientation import Status

#: Heading source codes, weakest last (the larger code wins when combining IMUs).
MAGNETOMETER, CONSTRAINT, GYRO = 0, 1, 2
SOURCE_NAMES: tuple[str, ...] = ("magnetometer", "constraint", "gyro only")

_NO_FIELD = np.uint16(Status.MAG_INVALID | Status.MAG_MISSING | Status.MAG_SATURATED | Status.MAG_DISTURBED
                      | Status.HEADING_FROM_MODEL | Status.NOT_INITIALISED)
_CONSTRAINED = np.uint16(Status.HEADING_CONSTRAINED)
_DISTURBED = np.uint16(Status.MAG_DISTURBED)


def disturbed_imus(status: np.ndarray) -> np.ndarray:
    """(K, S) bool: the IMU's magnetometer sample was rejected as disturbed in that frame."""
    return (np.asarray(status, dtype=np.uint16) & _DISTURBED) != 0


def imu_heading_sources(status: np.ndarray) -> np.ndarray:
    """(K, S) uint8 heading source of each IMU in each frame from the status bits (K, S)."""
    st = np.asarray(status, dtype=np.uint16)
    out = np.where((st & _NO_FIELD) != 0, GYRO, MAGNETOMETER)
    return np.where((st & _CONSTRAINED) != 0, CONSTRAINT, out).astype(np.uint8)


def joint_imus(sensor_segments) -> list[list[int]]:
    """For each of the 20 joints (:data:`glove.joints.JOINT_NAMES`), the IMU columns its angle leans on: the
    palm's and those of its digit (a reduced layout's unmeasured digits lean on the palm and the synergy)."""
    segs = tuple(sensor_segments)
    palm = [segs.index("palm")] if "palm" in segs else []
    return [palm + [i for i, s in enumerate(segs) if s != "palm" and digit_of(s) == digit_of(j)]
            for j in JOINT_NAMES]


def joint_heading_sources(status: np.ndarray, sensor_segments) -> np.ndarray:
    """(K, 20) uint8 heading source of each joint in each frame: the weakest of its IMUs'
    (:func:`joint_imus`)."""
    imu = imu_heading_sources(status)
    cols = joint_imus(sensor_segments)
    out = np.zeros(imu.shape[:1] + (len(cols),), dtype=np.uint8)
    for j, c in enumerate(cols):
        if c:
            out[:, j] = imu[:, c].max(axis=1)
    return out
