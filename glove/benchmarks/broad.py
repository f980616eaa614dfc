"""BROAD trials (Laidig et al. 2021, doi:10.3390/data6070072): loading, resampling to a glove's rate, scoring.

A trial is one ``.npz`` with ``sampling_rate_hz``, ``gyr_rad_s``, ``acc_m_s2``, ``mag_uT`` (N, 3),
``opt_quat_wxyz`` (N, 4, sensor to ENU, may hold NaN) and ``movement`` (N,) bool (see ``data/README.md``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from glove.orientation.accuracy import ErrorRmse, rmse_deg

#: BROAD is recorded at 285.71 Hz; a glove streams at about 100 Hz. Every third sample gives 95.2 Hz.
DEFAULT_DECIMATION = 3


@dataclass(frozen=True)
class Trial:
    """One BROAD trial at the rate it is run at.

    Attributes
    ----------
    name
        File stem, e.g. ``"01_undisturbed_slow_rotation_A"``.
    rate_hz
        Sample rate after decimation, Hz.
    gyr_rad_s, acc_m_s2, mag_uT
        (N, 3) float64.
    opt_quat_wxyz
        (N, 4) optical ground truth, sensor to ENU, NaN where the markers were lost.
    movement
        (N,) bool, the samples that are scored.
    """

    name: str
    rate_hz: float
    gyr_rad_s: np.ndarray
    acc_m_s2: np.ndarray
    mag_uT: np.ndarray
    opt_quat_wxyz: np.ndarray
    movement: np.ndarray


def trial_paths(folder: Path | str) -> list[Path]:
    """The ``.npz`` trials of a folder, sorted by name."""
    return sorted(Path(folder).glob("*.npz"))


def load_trial(path: Path | str, decimation: int = DEFAULT_DECIMATION) -> Trial:
    """Load one trial and bring it to ``rate / decimation``.

    The IMU signals are averaged over each block of ``decimation`` samples (a boxcar anti-alias filter, as a
    sensor's own low-pass does before it is read at a lower rate, and the same rotation to first order as
    integrating the gyroscope at the full rate). Truth and movement are taken at the last sample of each block,
    the instant a filter's output refers to after it has consumed the block.
    """
    if int(decimation) != decimation or decimation < 1:
        raise ValueError(f"decimation must be a positive integer, got {decimation!r}")
    path = Path(path)
    with np.load(path) as d:
        rate = float(d["sampling_rate_hz"])
        n = (len(d["gyr_rad_s"]) // decimation) * decimation

        def block_mean(key: str) -> np.ndarray:
            return d[key][:n].astype(np.float64).reshape(-1, decimation, 3).mean(axis=1)

        return Trial(
            name=path.stem,
            rate_hz=rate / decimation,
            gyr_rad_s=block_mean("gyr_rad_s"),
            acc_m_s2=block_mean("acc_m_s2"),
            mag_uT=block_mean("mag_uT"),
            opt_quat_wxyz=d["opt_quat_wxyz"][decimation - 1 : n : decimation].astype(np.float64),
            movement=d["movement"][decimation - 1 : n : decimation].astype(bool),
        )


def score(q_est: np.ndarray, trial: Trial) -> ErrorRmse:
    """BROAD's score of estimates (N, 4) on a trial: RMSE over the movement samples, NaN truth ignored."""
    return rmse_deg(q_est, trial.opt_quat_wxyz, trial.movement)
