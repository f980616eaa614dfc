"""Real finger motion: the West & Hogan CyberGlove recordings mapped onto the model's 20 joints.

The recordings (``../shared/data/cyberglove/``; West & Hogan, doi:10.5281/zenodo.14532969) hold 23 joint
angles in radians, flexion negative, logged faster than the glove's sensors update, so most rows repeat the
previous one. This module

- reads a reach-and-grasp CSV (:func:`read_trial`, :func:`read_repetitions`) or a posture database
  (:func:`read_postures`) and checks it strictly,
- maps the 23 columns onto :data:`glove.hand_model.joints.JOINT_NAMES` plus two wrist angles with the table in
  ``resources/cyberglove_mapping.json`` (:func:`map_columns`; reasons in ``docs/cyberglove-mapping.md``),
- drops the repeated rows, keeping the first row of each run (and the last row of a repetition, which
  records how long the final posture was held),
- resamples to a uniform rate with a smoothing that never overshoots the data (:func:`resample`), so that
  the simulator can differentiate twice.

Each reach-and-grasp file holds several repetitions one after the other, each with its own clock starting
near 0 s: a step back in time of more than :data:`REPETITION_RESET_S` starts a new repetition. Any other
step that does not go forward in time is an error.

Nothing is clipped to the joint limits; :func:`outside_limits_fraction` reports what lies outside them.
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
from scipy.ndimage import gaussian_filter1d

import resources
from glove.hand_model.hand import joint_limits_rad
from glove.hand_model.joints import JOINT_NAMES, N_JOINTS

CYBERGLOVE_COLUMNS: tuple[str, ...] = (
    "thumb_rot", "thumb_mcp", "thumb_ip", "thumb_abd",
    "index_mcp", "index_pip", "index_dip", "index_abd",
    "middle_mcp", "middle_pip", "middle_dip", "middle_abd",
    "ring_mcp", "ring_pip", "ring_dip", "ring_abd",
    "little_mcp", "little_pip", "little_dip", "little_abd",
    "palm_arch", "wrist_pitch", "wrist_yaw",
)  # fmt: skip
"""The 23 joint-angle columns of the recordings, in file order (radians, flexion negative)."""

N_COLUMNS = len(CYBERGLOVE_COLUMNS)
WRIST_NAMES: tuple[str, str] = ("wrist_flex", "wrist_radial_dev")
"""The two wrist angles of :attr:`JointTrajectory.wrist_rad`: palmar flexion positive, radial deviation positive."""

TIME_COLUMN = "time_s"
REPETITION_RESET_S = 1.0
"""A step back in time larger than this (seconds) starts a new repetition within a reach-and-grasp file."""

DEFAULT_SMOOTHING_HZ = 6.0
"""-3 dB frequency of :func:`resample`'s Gaussian smoothing: keeps voluntary finger motion (mostly below
3 Hz; 8 % lost at 3 Hz) and removes the 8-bit sensors' quantisation steps at the 35-55 Hz update rate."""

DEFAULT_HOLD_GAP_S = 0.1
"""In :func:`resample`, a gap between updates longer than this means the hand was still: the value is held
until one update period before the next sample instead of drifting linearly across the gap."""


@dataclass(frozen=True)
class JointTrajectory:
    """Joint angles over time, in the model's joint order.

    Attributes
    ----------
    t_s : np.ndarray, shape (N,)
        Sample times in seconds, strictly increasing (the recording's own clock; may start below 0).
    angles_rad : np.ndarray, shape (N, 20)
        Joint angles in radians, columns in ``joint_names`` order (flexion positive, abduction away from the
        middle finger positive; DESIGN.md).
    joint_names : tuple of str, length 20
        :data:`glove.hand_model.joints.JOINT_NAMES`.
    wrist_rad : np.ndarray, shape (N, 2)
        Wrist angles in radians, :data:`WRIST_NAMES`: ``[:, 0]`` flexion (palmar flexion positive) =
        ``-wrist_pitch``; ``[:, 1]`` radial deviation (positive towards the thumb) = ``+wrist_yaw``.
    source : str
        Where the samples came from (file path and repetition, or a description).
    """

    t_s: np.ndarray
    angles_rad: np.ndarray
    joint_names: tuple[str, ...]
    wrist_rad: np.ndarray
    source: str = ""

    def __post_init__(self) -> None:
        t = np.asarray(self.t_s, dtype=float)
        a = np.asarray(self.angles_rad, dtype=float)
        w = np.asarray(self.wrist_rad, dtype=float)
        names = tuple(self.joint_names)
        if names != JOINT_NAMES:
            raise ValueError("joint_names must be glove.hand_model.joints.JOINT_NAMES (the 20 model joints, in order)")
        if t.ndim != 1:
            raise ValueError(f"t_s must be 1-D (N,), got shape {t.shape}")
        n = t.shape[0]
        if a.shape != (n, len(names)):
            raise ValueError(f"angles_rad must be (N, {len(names)}) with N = {n}, got shape {a.shape}")
        if w.shape != (n, 2):
            raise ValueError(f"wrist_rad must be (N, 2) with N = {n}, got shape {w.shape}")
        if n > 1 and not np.all(np.diff(t) > 0):
            raise ValueError("t_s must be strictly increasing")
        object.__setattr__(self, "t_s", t)
        object.__setattr__(self, "angles_rad", a)
        object.__setattr__(self, "wrist_rad", w)
        object.__setattr__(self, "joint_names", names)

    def __len__(self) -> int:
        return self.t_s.shape[0]

    @property
    def duration_s(self) -> float:
        """Time from the first to the last sample, seconds."""
        return float(self.t_s[-1] - self.t_s[0]) if len(self) else 0.0


# --- the mapping -------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Mapping:
    joint_col: np.ndarray  # (20,) source column index per model joint
    joint_gain: np.ndarray  # (20,) sign * scale
    joint_offset_rad: np.ndarray  # (20,)
    wrist_col: np.ndarray  # (2,)
    wrist_gain: np.ndarray  # (2,)
    wrist_offset_rad: np.ndarray  # (2,)


def _entry(spec: dict, what: str) -> tuple[int, float, float]:
    col = spec["column"]
    if col not in CYBERGLOVE_COLUMNS:
        raise ValueError(f"cyberglove_mapping.json: {what} maps from unknown column {col!r}")
    sign = float(spec["sign"])
    if sign not in (-1.0, 1.0):
        raise ValueError(f"cyberglove_mapping.json: {what} has sign {sign}, expected +1 or -1")
    scale = float(spec.get("scale", 1.0))
    offset = float(np.radians(spec.get("offset_deg", 0.0)))
    return CYBERGLOVE_COLUMNS.index(col), sign * scale, offset


@lru_cache(maxsize=1)
def _mapping() -> _Mapping:
    data = resources.load_json("cyberglove_mapping.json")
    if tuple(data["columns"]) != CYBERGLOVE_COLUMNS:
        raise ValueError("cyberglove_mapping.json lists other columns than CYBERGLOVE_COLUMNS")
    missing = set(JOINT_NAMES) - set(data["joints"])
    if missing:
        raise ValueError(f"cyberglove_mapping.json maps no column to {sorted(missing)}")
    joints = [_entry(data["joints"][n], n) for n in JOINT_NAMES]
    wrist = [_entry(data["wrist"][n], n) for n in WRIST_NAMES]
    return _Mapping(
        joint_col=np.array([j[0] for j in joints]),
        joint_gain=np.array([j[1] for j in joints]),
        joint_offset_rad=np.array([j[2] for j in joints]),
        wrist_col=np.array([w[0] for w in wrist]),
        wrist_gain=np.array([w[1] for w in wrist]),
        wrist_offset_rad=np.array([w[2] for w in wrist]),
    )


def map_columns(raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Map CyberGlove columns onto the model's joints and the wrist.

    Parameters
    ----------
    raw : np.ndarray, shape (N, 23) or (23,)
        Angles in radians in :data:`CYBERGLOVE_COLUMNS` order, as recorded (flexion negative).

    Returns
    -------
    angles : np.ndarray, shape (N, 20) (or (20,))
        ``sign * scale * column + offset`` per joint of :data:`glove.hand_model.joints.JOINT_NAMES`, radians.
    wrist : np.ndarray, shape (N, 2) (or (2,))
        Wrist flexion and radial deviation (:data:`WRIST_NAMES`), radians.
    """
    x = np.asarray(raw, dtype=float)
    if x.shape[-1] != N_COLUMNS or x.ndim not in (1, 2):
        raise ValueError(f"expected (N, {N_COLUMNS}) CyberGlove angles, got shape {x.shape}")
    m = _mapping()
    angles = x[..., m.joint_col] * m.joint_gain + m.joint_offset_rad
    wrist = x[..., m.wrist_col] * m.wrist_gain + m.wrist_offset_rad
    return angles, wrist


# --- reading -----------------------------------------------------------------------------------------------


def _read_numeric(path: Path, expected: tuple[str, ...]) -> np.ndarray:
    """The numeric rows of a CSV whose header must be exactly ``expected``; clear ``ValueError`` otherwise."""
    with path.open(encoding="utf-8") as f:
        header_line = f.readline()
        header = tuple(h.strip() for h in header_line.strip().split(","))
        if header != expected:
            missing = [c for c in expected if c not in header]
            extra = [c for c in header if c not in expected]
            if missing or extra:
                detail = f"missing columns {missing}" if missing else ""
                detail += ("; " if missing and extra else "") + (f"unexpected columns {extra}" if extra else "")
            else:
                detail = "columns in the wrong order or repeated"
            raise ValueError(f"{path}: malformed header ({detail}); expected {','.join(expected)}")
        body = f.read()
    if not body.strip():
        raise ValueError(f"{path}: no data rows")
    try:
        data = np.loadtxt(io.StringIO(body), delimiter=",", dtype=float, ndmin=2)
    except ValueError as e:
        raise ValueError(f"{path}: non-numeric value or wrong number of fields ({e})") from e
    if data.shape[1] != len(expected):
        raise ValueError(f"{path}: rows have {data.shape[1]} fields, header has {len(expected)}")
    bad = ~np.isfinite(data)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise ValueError(
            f"{path}: {int(bad.sum())} NaN or infinite values, first in column {expected[c]!r} of data row {r + 1}"
        )
    return data


def dedup_mask(raw: np.ndarray) -> np.ndarray:
    """Rows to keep: ``(N,)`` bool, False where a row equals the previous one in every column.

    The glove's sensors update (about 35-55 Hz) more slowly than the rows are logged (33-200 Hz), so runs of
    identical rows are one sensor value seen several times. The first row of each run is kept: its time is
    the best estimate of when the value changed (late by up to one logging interval, never early).
    """
    x = np.asarray(raw)
    keep = np.ones(x.shape[0], dtype=bool)
    if x.shape[0] > 1:
        keep[1:] = np.any(x[1:] != x[:-1], axis=1)
    return keep


def _split_repetitions(t: np.ndarray, path: Path) -> list[slice]:
    dt = np.diff(t)
    resets = np.flatnonzero(dt < -REPETITION_RESET_S)
    bad = np.flatnonzero((dt <= 0) & ~(dt < -REPETITION_RESET_S))
    if bad.size:
        i = int(bad[0])
        raise ValueError(
            f"{path}: time does not increase at data row {i + 2} ({t[i]:.4f} s -> {t[i + 1]:.4f} s); "
            f"only a step back of more than {REPETITION_RESET_S} s (a new repetition) is allowed"
        )
    bounds = [0, *(resets + 1).tolist(), t.shape[0]]
    return [slice(a, b) for a, b in zip(bounds[:-1], bounds[1:])]


def read_repetitions(path: str | os.PathLike, *, keep_end: bool = True) -> tuple[JointTrajectory, ...]:
    """Read every repetition of a reach-and-grasp CSV, each deduplicated and mapped.

    Parameters
    ----------
    path
        ``reach_grasp_s<S>_<object>.csv``: header ``time_s`` then :data:`CYBERGLOVE_COLUMNS`, radians.
    keep_end
        Also keep the last row of each repetition when it repeats the row before: it adds no new value but
        records how long the final posture was held (a hand held still ends a repetition with seconds of
        identical rows; without this row the trajectory would stop at the last change). False drops exactly
        the rows equal to their predecessor (:func:`dedup_mask`).

    Returns
    -------
    tuple of JointTrajectory
        One per repetition (the file's clock restarts near 0 s for each), in file order; raw, non-uniform
        sample times (the first row of each run of identical rows).

    Raises
    ------
    ValueError
        On a missing, extra or misordered column, a non-numeric, NaN or infinite value, or a time that does
        not increase within a repetition.
    """
    p = Path(path)
    data = _read_numeric(p, (TIME_COLUMN, *CYBERGLOVE_COLUMNS))
    t, raw = data[:, 0], data[:, 1:]
    reps = []
    for k, s in enumerate(_split_repetitions(t, p)):
        keep = dedup_mask(raw[s])
        keep[-1] |= keep_end
        angles, wrist = map_columns(raw[s][keep])
        reps.append(JointTrajectory(t[s][keep], angles, JOINT_NAMES, wrist, source=f"{p} (repetition {k})"))
    return tuple(reps)


def read_trial(path: str | os.PathLike, repetition: int = 0, *, keep_end: bool = True) -> JointTrajectory:
    """Read one repetition of a reach-and-grasp CSV: checked, mapped, deduplicated, raw sample times.

    Parameters
    ----------
    path
        ``reach_grasp_s<S>_<object>.csv`` (see :func:`read_repetitions`).
    repetition
        Which repetition of the file (0 = the first; the shared files hold 4, about 11 s each).
    keep_end
        See :func:`read_repetitions`.

    Returns
    -------
    JointTrajectory
        ``t_s (N,)`` non-uniform, ``angles_rad (N, 20)``, ``wrist_rad (N, 2)``.
    """
    reps = read_repetitions(path, keep_end=keep_end)
    if not -len(reps) <= repetition < len(reps):
        raise IndexError(f"{path} holds {len(reps)} repetitions, no repetition {repetition}")
    return reps[repetition]


def read_postures(path: str | os.PathLike) -> np.ndarray:
    """Read a posture database ``manipulation_postures_s<S>.csv`` (no time column) and map it.

    Returns
    -------
    np.ndarray, shape (N, 20)
        Joint angles in radians, :data:`glove.hand_model.joints.JOINT_NAMES` order. Rows are independent postures, kept
        as they are (no deduplication: a repeated posture is data, not a logging artefact).
    """
    angles, _ = map_columns(_read_numeric(Path(path), CYBERGLOVE_COLUMNS))
    return angles


# --- resampling --------------------------------------------------------------------------------------------


def _gaussian_sigma_s(smoothing_hz: float) -> float:
    # |H(f)| = exp(-2 pi^2 sigma^2 f^2) is 1/sqrt(2) at f = smoothing_hz.
    return float(np.sqrt(np.log(2.0) / 4.0) / (np.pi * smoothing_hz))


def _with_hold_knots(t: np.ndarray, x: np.ndarray, hold_gap_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Insert a knot holding the previous value one update period before each sample after a long gap."""
    dt = np.diff(t)
    period = float(np.median(dt))
    gaps = np.flatnonzero(dt > max(hold_gap_s, 2.0 * period))
    if gaps.size == 0:
        return t, x
    t_hold = t[gaps + 1] - period
    tt = np.concatenate([t, t_hold])
    xx = np.concatenate([x, x[gaps]])
    order = np.argsort(tt, kind="stable")
    return tt[order], xx[order]


def resample(
    traj: JointTrajectory,
    rate_hz: float,
    smoothing_hz: float = DEFAULT_SMOOTHING_HZ,
    hold_gap_s: float = DEFAULT_HOLD_GAP_S,
) -> JointTrajectory:
    """Resample to a uniform rate with zero-phase smoothing, ready to be differentiated.

    Method: the samples are joined linearly (after a gap longer than ``hold_gap_s`` the value is held until
    one median update period before the next sample: the hand was still, the sensor repeated itself) on a
    grid at an integer multiple of ``rate_hz`` of at least 200 Hz, smoothed with a Gaussian kernel whose -3 dB
    frequency is ``smoothing_hz`` (edges padded with the end values), then taken every k-th point. A
    Gaussian rather than a Butterworth filter: its impulse response is positive, so the output is a weighted
    mean of the data and never leaves the data's range (a 2nd-order Butterworth with filtfilt overshoots the
    shared recordings by up to 2 deg), and it is infinitely smooth, so both derivatives exist.

    Parameters
    ----------
    traj
        Samples at any (increasing) times, e.g. from :func:`read_trial`; at least 2.
    rate_hz
        Output rate, Hz.
    smoothing_hz
        -3 dB frequency of the smoothing, Hz (default :data:`DEFAULT_SMOOTHING_HZ`); amplitude kept is
        ``exp(-ln2/2 * (f / smoothing_hz)**2)``: 99 % at 1 Hz, 92 % at 3 Hz with the default.
    hold_gap_s
        Gaps longer than this (seconds) are treated as stillness, see above.

    Returns
    -------
    JointTrajectory
        ``t_s = t0 + arange(M) / rate_hz`` from the first sample to the last whole period before the final
        sample (span kept within one output period), angles and wrist smoothed the same way.
    """
    if not rate_hz > 0 or not smoothing_hz > 0:
        raise ValueError(f"rate_hz and smoothing_hz must be positive, got {rate_hz} and {smoothing_hz}")
    if len(traj) < 2:
        raise ValueError("resample needs at least 2 samples")
    t = traj.t_s
    x = np.concatenate([traj.angles_rad, traj.wrist_rad], axis=1)
    tk, xk = _with_hold_knots(t, x, hold_gap_s)

    k = max(1, int(np.ceil(200.0 / rate_hz)))
    fine_hz = k * rate_hz
    n_out = int(np.floor((t[-1] - t[0]) * rate_hz + 1e-9)) + 1
    t_fine = t[0] + np.arange((n_out - 1) * k + 1) / fine_hz
    x_fine = np.empty((t_fine.size, x.shape[1]))
    for j in range(x.shape[1]):
        x_fine[:, j] = np.interp(t_fine, tk, xk[:, j])
    sigma = _gaussian_sigma_s(smoothing_hz) * fine_hz
    x_fine = gaussian_filter1d(x_fine, sigma, axis=0, mode="nearest", truncate=5.0)
    out = x_fine[::k]
    return JointTrajectory(
        t_s=t[0] + np.arange(n_out) / rate_hz,
        angles_rad=out[:, :N_JOINTS],
        joint_names=traj.joint_names,
        wrist_rad=out[:, N_JOINTS:],
        source=f"{traj.source} resampled at {rate_hz:g} Hz, smoothed at {smoothing_hz:g} Hz",
    )


# --- limits ------------------------------------------------------------------------------------------------


def outside_limits_fraction(angles: np.ndarray) -> np.ndarray:
    """Fraction of samples outside :func:`glove.hand_model.hand.joint_limits_rad` per joint.

    Parameters
    ----------
    angles : np.ndarray, shape (N, 20)
        Joint angles in radians, :data:`glove.hand_model.joints.JOINT_NAMES` order.

    Returns
    -------
    np.ndarray, shape (20,)
        Fraction in [0, 1] of the N samples below the lower or above the upper limit (NaN when N = 0).
    """
    a = np.asarray(angles, dtype=float)
    if a.ndim != 2 or a.shape[1] != N_JOINTS:
        raise ValueError(f"expected (N, {N_JOINTS}) joint angles, got shape {a.shape}")
    if a.shape[0] == 0:
        return np.full(N_JOINTS, np.nan)
    lim = joint_limits_rad()
    return np.mean((a < lim[:, 0]) | (a > lim[:, 1]), axis=0)
