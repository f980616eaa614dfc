"""What a glove says about itself, and how its raw int16 counts become SI units.

The same description travels in the hello message of the wire protocol, in every recording and in the
database, so that any recording can be processed without knowing where it came from.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass

import numpy as np

from glove.hardware.layouts import validate_segments

STANDARD_GRAVITY_M_S2 = 9.80665  # the MPU9250's "g" (datasheet sensitivities are per standard g)
INT16_MIN, INT16_MAX = -32768, 32767

# Per-IMU status bits of each frame (the same bits the firmware sends).
STATUS_MISSING = 1 << 0  # the IMU did not answer this frame; its counts are zero and carry no data
STATUS_GYR_SATURATED = 1 << 1
STATUS_ACC_SATURATED = 1 << 2
STATUS_MAG_OVERFLOW = 1 << 3  # AK8963 HOFL: magnetic sensor overflow

# Full-scale settings the MPU9250 offers (datasheet, register GYRO_CONFIG / ACCEL_CONFIG).
GYR_FULL_SCALES_DPS = (250.0, 500.0, 1000.0, 2000.0)
ACC_FULL_SCALES_G = (2.0, 4.0, 8.0, 16.0)
MAG_LSB_UT = (0.15, 0.6)  # AK8963 16-bit and 14-bit output


LAYOUT_NAMES = ("full", "reduced", "custom")
"""Layout names a glove may report: the two of ``resources/layouts.json`` and ``custom`` (any other placement,
described by its ``sensor_segments``)."""
MAX_SERIAL_CHARS = 64  # the wire protocol's MAX_TEXT
GLOVE_HANDS = ("left", "right", "unknown")
"""The hand a glove may say it is for; ``unknown`` when it cannot say."""


@dataclass(frozen=True)
class GloveInfo:
    """A glove's description: identity, sensor layout, sample rate and full-scale ranges.

    ``sensor_segments[i]`` is the segment IMU ``i`` sits on; raw arrays are ``(N, S, 3)`` in that order.
    Counts are in each IMU's own axes (the firmware maps the AK8963 magnetometer axes onto the
    accelerometer's, so all three sensors share one frame).
    """

    serial_number: str
    firmware_version: str
    layout: str
    sensor_segments: tuple[str, ...]
    rate_hz: float
    gyr_full_scale_dps: float = 2000.0
    acc_full_scale_g: float = 8.0
    mag_lsb_uT: float = 0.15
    hand: str = "unknown"
    """The hand the glove is made for: ``left``, ``right``, or ``unknown`` when the glove does not say (a
    hello of wire-protocol version 1, a recording made before the side was recorded)."""

    def __post_init__(self) -> None:
        # A hello with a valid CRC can still carry garbage text (a firmware bug, a foreign device on the port):
        # the serial number identifies the glove in the database and on the screen, so it must be plain text.
        if not isinstance(self.serial_number, str) or len(self.serial_number) > MAX_SERIAL_CHARS or not (
                self.serial_number.isascii() and self.serial_number.isprintable()):
            raise ValueError(f"serial number {self.serial_number!r:.60} is not printable ASCII of at most "
                             f"{MAX_SERIAL_CHARS} characters")
        if not isinstance(self.firmware_version, str) or not self.firmware_version.isprintable():
            raise ValueError(f"firmware version {self.firmware_version!r:.60} is not printable text")
        if self.layout not in LAYOUT_NAMES:
            raise ValueError(f"layout {self.layout!r:.40} is not one of {', '.join(LAYOUT_NAMES)}")
        object.__setattr__(self, "sensor_segments", validate_segments(self.sensor_segments))
        if not (1.0 <= self.rate_hz <= 1000.0):
            raise ValueError(f"sample rate {self.rate_hz} Hz outside 1-1000 Hz")
        if self.gyr_full_scale_dps not in GYR_FULL_SCALES_DPS:
            raise ValueError(f"gyroscope full scale {self.gyr_full_scale_dps} dps not one of {GYR_FULL_SCALES_DPS}")
        if self.acc_full_scale_g not in ACC_FULL_SCALES_G:
            raise ValueError(f"accelerometer full scale {self.acc_full_scale_g} g not one of {ACC_FULL_SCALES_G}")
        if self.mag_lsb_uT not in MAG_LSB_UT:
            raise ValueError(f"magnetometer resolution {self.mag_lsb_uT} uT/LSB not one of {MAG_LSB_UT}")
        if self.hand not in GLOVE_HANDS:
            raise ValueError(f"hand {self.hand!r:.40} is not one of {', '.join(GLOVE_HANDS)}")

    @property
    def n_imus(self) -> int:
        return len(self.sensor_segments)

    @property
    def gyr_lsb_per_rad_s(self) -> float:
        """Counts per rad/s (32768 counts span the full scale)."""
        return 32768.0 / np.radians(self.gyr_full_scale_dps)

    @property
    def acc_lsb_per_m_s2(self) -> float:
        """Counts per m/s²."""
        return 32768.0 / (self.acc_full_scale_g * STANDARD_GRAVITY_M_S2)

    def to_si(self, raw_gyr, raw_acc, raw_mag) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Raw counts (..., S, 3) to (rad/s, m/s², µT) as float64 arrays of the same shape."""
        return (
            np.asarray(raw_gyr, dtype=float) / self.gyr_lsb_per_rad_s,
            np.asarray(raw_acc, dtype=float) / self.acc_lsb_per_m_s2,
            np.asarray(raw_mag, dtype=float) * self.mag_lsb_uT,
        )

    def to_json(self) -> str:
        return json.dumps(asdict(self))

    @staticmethod
    def from_json(text: str) -> "GloveInfo":
        d = json.loads(text)
        d["sensor_segments"] = tuple(d["sensor_segments"])
        return GloveInfo(**d)
