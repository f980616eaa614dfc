"""Calibration results: frozen dataclasses per sensor and per IMU, applied to samples, stored as JSON-able dicts.

Every result carries its quality figures and an ``ok`` verdict with the reasons against, so the GUI can ask the
user to repeat a step. ``to_dict``/``from_dict`` round-trip exactly through JSON (the database stores them);
compare two results through their ``to_dict()`` (arrays make field-wise ``==`` ambiguous, so results compare by
identity).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

#: Version of the dict layout written by ``to_dict``.
FORMAT_VERSION = 1


def _vec(x: Any, shape: tuple[int, ...], name: str) -> np.ndarray:
    try:
        a = np.array(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numbers of shape {shape}, got {x!r:.60}") from None
    if a.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} holds NaN or infinity: {a.tolist()}")
    a.setflags(write=False)
    return a


def _check_samples(x: Any, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.ndim < 1 or a.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (..., 3), got {a.shape}")
    return a


@dataclass(frozen=True, eq=False)
class GyroCalibration:
    """Gyroscope bias from a still period: ``corrected = raw - bias_rad_s``.

    Quality: ``noise_rad_s`` (rms per axis about the mean), ``drift_rad_s`` (largest change of the mean between the
    halves of the period), ``duration_s``; ``ok`` is false when the sensor was not still or the period too short.
    """

    bias_rad_s: np.ndarray = field(default_factory=lambda: np.zeros(3))
    noise_rad_s: float = 0.0
    drift_rad_s: float = 0.0
    duration_s: float = 0.0
    problems: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "bias_rad_s", _vec(self.bias_rad_s, (3,), "bias_rad_s"))
        object.__setattr__(self, "problems", tuple(self.problems))

    @property
    def ok(self) -> bool:
        return not self.problems

    def apply(self, gyr_rad_s: Any) -> np.ndarray:
        """Corrected rates (..., 3), rad/s."""
        return _check_samples(gyr_rad_s, "gyr_rad_s") - self.bias_rad_s

    def to_dict(self) -> dict[str, Any]:
        return {"bias_rad_s": self.bias_rad_s.tolist(), "noise_rad_s": self.noise_rad_s,
                "drift_rad_s": self.drift_rad_s, "duration_s": self.duration_s, "problems": list(self.problems)}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "GyroCalibration":
        return cls(**d)


@dataclass(frozen=True, eq=False)
class AccCalibration:
    """Accelerometer offset and scale from static poses: ``corrected = matrix @ (raw - offset_m_s2)``.

    ``matrix`` is symmetric: per-axis scale on its diagonal, the symmetric part of the cross-axis coupling off
    it (the antisymmetric part is a small rotation, which the sensor-to-segment alignment absorbs).
    Quality: ``residual_m_s2`` (rms of ``|corrected| - g`` over the poses), ``n_poses``, ``coverage`` (spread of
    the pose directions, :func:`glove.calibration.coverage.spread`, 1 for the six faces of a cube).
    """

    offset_m_s2: np.ndarray = field(default_factory=lambda: np.zeros(3))
    matrix: np.ndarray = field(default_factory=lambda: np.eye(3))
    residual_m_s2: float = 0.0
    n_poses: int = 0
    coverage: float = 0.0
    problems: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "offset_m_s2", _vec(self.offset_m_s2, (3,), "offset_m_s2"))
        object.__setattr__(self, "matrix", _vec(self.matrix, (3, 3), "matrix"))
        object.__setattr__(self, "problems", tuple(self.problems))

    @property
    def scale(self) -> np.ndarray:
        """(3,) per-axis scale (the matrix's diagonal)."""
        return np.diag(self.matrix).copy()

    @property
    def ok(self) -> bool:
        return not self.problems

    def apply(self, acc_m_s2: Any) -> np.ndarray:
        """Corrected specific force (..., 3), m/s^2."""
        return (_check_samples(acc_m_s2, "acc_m_s2") - self.offset_m_s2) @ self.matrix.T

    def to_dict(self) -> dict[str, Any]:
        return {"offset_m_s2": self.offset_m_s2.tolist(), "matrix": self.matrix.tolist(),
                "residual_m_s2": self.residual_m_s2, "n_poses": self.n_poses, "coverage": self.coverage,
                "problems": list(self.problems)}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "AccCalibration":
        return cls(**d)


@dataclass(frozen=True, eq=False)
class MagCalibration:
    """Magnetometer hard- and soft-iron correction: ``corrected = soft_iron @ (raw - hard_iron_uT)``.

    ``soft_iron`` is symmetric positive definite (it undoes the ellipsoid's stretch without adding a rotation);
    ``field_uT`` is the norm of the corrected field. Quality: ``residual_uT`` (rms of ``|corrected| - field_uT``),
    ``coverage`` (fraction of 26 direction cells visited) and ``spread`` (isotropy of the directions).
    """

    hard_iron_uT: np.ndarray = field(default_factory=lambda: np.zeros(3))
    soft_iron: np.ndarray = field(default_factory=lambda: np.eye(3))
    field_uT: float = 0.0
    residual_uT: float = 0.0
    coverage: float = 0.0
    spread: float = 0.0
    problems: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "hard_iron_uT", _vec(self.hard_iron_uT, (3,), "hard_iron_uT"))
        object.__setattr__(self, "soft_iron", _vec(self.soft_iron, (3, 3), "soft_iron"))
        object.__setattr__(self, "problems", tuple(self.problems))

    @property
    def ok(self) -> bool:
        return not self.problems

    def apply(self, mag_uT: Any) -> np.ndarray:
        """Corrected field (..., 3), uT."""
        return (_check_samples(mag_uT, "mag_uT") - self.hard_iron_uT) @ self.soft_iron.T

    def to_dict(self) -> dict[str, Any]:
        return {"hard_iron_uT": self.hard_iron_uT.tolist(), "soft_iron": self.soft_iron.tolist(),
                "field_uT": self.field_uT, "residual_uT": self.residual_uT, "coverage": self.coverage,
                "spread": self.spread, "problems": list(self.problems)}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "MagCalibration":
        return cls(**d)


@dataclass(frozen=True, eq=False)
class ImuCalibration:
    """The three corrections of one IMU (identity by default, for a step not yet done)."""

    gyr: GyroCalibration = field(default_factory=GyroCalibration)
    acc: AccCalibration = field(default_factory=AccCalibration)
    mag: MagCalibration = field(default_factory=MagCalibration)

    @property
    def ok(self) -> bool:
        return self.gyr.ok and self.acc.ok and self.mag.ok

    def apply(self, gyr_rad_s: Any, acc_m_s2: Any, mag_uT: Any | None = None
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """Corrected (..., 3) samples of this IMU; ``mag_uT`` may be ``None``."""
        return (self.gyr.apply(gyr_rad_s), self.acc.apply(acc_m_s2),
                None if mag_uT is None else self.mag.apply(mag_uT))

    def to_dict(self) -> dict[str, Any]:
        return {"format": FORMAT_VERSION, "gyr": self.gyr.to_dict(), "acc": self.acc.to_dict(),
                "mag": self.mag.to_dict()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "ImuCalibration":
        if d.get("format") != FORMAT_VERSION:
            raise ValueError(f"unsupported calibration format {d.get('format')!r} (expected {FORMAT_VERSION})")
        return cls(GyroCalibration.from_dict(d["gyr"]), AccCalibration.from_dict(d["acc"]),
                   MagCalibration.from_dict(d["mag"]))


@dataclass(frozen=True, eq=False)
class GloveCalibration:
    """One :class:`ImuCalibration` per IMU of a glove, in sensor order."""

    imus: tuple[ImuCalibration, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "imus", tuple(self.imus))
        if not self.imus:
            raise ValueError("a glove calibration needs at least one IMU")

    def apply(self, gyr_rad_s: Any, acc_m_s2: Any, mag_uT: Any | None = None
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """Corrected (N, S, 3) samples (or (S, 3) for one frame), S the number of IMUs, vectorised."""
        s = len(self.imus)
        gyr = _check_samples(gyr_rad_s, "gyr_rad_s")
        acc = _check_samples(acc_m_s2, "acc_m_s2")
        for name, a in (("gyr_rad_s", gyr), ("acc_m_s2", acc)):
            if a.ndim < 2 or a.shape[-2] != s:
                raise ValueError(f"{name} must have shape (..., {s}, 3) for {s} IMUs, got {a.shape}")
        bias, offset, acc_matrix, hard, soft = self._stacked
        out_mag = None
        if mag_uT is not None:
            mag = _check_samples(mag_uT, "mag_uT")
            if mag.shape != gyr.shape:
                raise ValueError(f"mag_uT shape {mag.shape} differs from gyr_rad_s shape {gyr.shape}")
            out_mag = np.einsum("sij,...sj->...si", soft, mag - hard)
        return gyr - bias, np.einsum("sij,...sj->...si", acc_matrix, acc - offset), out_mag

    @cached_property
    def _stacked(self) -> tuple[np.ndarray, ...]:
        """The IMUs' parameters stacked once, (S, 3) and (S, 3, 3): the live path applies the calibration to
        every chunk of a few frames, and stacking them again each time was most of its cost (45 us a call for
        6 IMUs). The calibration is frozen, so the stack never goes stale."""
        return (np.stack([c.gyr.bias_rad_s for c in self.imus]), np.stack([c.acc.offset_m_s2 for c in self.imus]),
                np.stack([c.acc.matrix for c in self.imus]), np.stack([c.mag.hard_iron_uT for c in self.imus]),
                np.stack([c.mag.soft_iron for c in self.imus]))

    def to_dict(self) -> dict[str, Any]:
        return {"format": FORMAT_VERSION, "imus": [c.to_dict() for c in self.imus]}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "GloveCalibration":
        if d.get("format") != FORMAT_VERSION:
            raise ValueError(f"unsupported calibration format {d.get('format')!r} (expected {FORMAT_VERSION})")
        return cls(tuple(ImuCalibration.from_dict(c) for c in d["imus"]))
