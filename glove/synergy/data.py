"""The CyberGlove files a synergy fit or a layout evaluation reads, found by subject in a motion-data folder."""

from __future__ import annotations

import hashlib
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from glove.datasets.cyberglove import read_postures, read_repetitions, resample

DEFAULT_TRAIN_SUBJECTS: tuple[int, ...] = (1, 2, 3)
DEFAULT_HELD_OUT_SUBJECTS: tuple[int, ...] = (4, 5)
DEFAULT_RATE_HZ = 100.0
"""Rate the reach-and-grasp trials are resampled at before fitting or evaluating (the glove's rate)."""

_POSTURES = re.compile(r"^manipulation_postures_s(\d+)\.csv$")
_REACH = re.compile(r"^reach_grasp_s(\d+)_(.+)\.csv$")


def cyberglove_dir(motion_dir: str | os.PathLike) -> Path:
    """The folder holding the CSV files: ``motion_dir`` itself or its ``cyberglove/`` subfolder."""
    d = Path(motion_dir)
    if (d / "cyberglove").is_dir():
        d = d / "cyberglove"
    if not d.is_dir():
        raise FileNotFoundError(f"motion-data folder {motion_dir} not found")
    return d


def subjects_in(motion_dir: str | os.PathLike) -> tuple[int, ...]:
    """Subject numbers that have a posture database or a reach-and-grasp trial in the folder."""
    found = set()
    for p in cyberglove_dir(motion_dir).iterdir():
        m = _POSTURES.match(p.name) or _REACH.match(p.name)
        if m:
            found.add(int(m.group(1)))
    return tuple(sorted(found))


def subject_files(motion_dir: str | os.PathLike, subject: int) -> tuple[list[Path], list[Path]]:
    """``(posture_files, reach_files)`` of one subject, sorted by name."""
    d = cyberglove_dir(motion_dir)
    post = sorted(p for p in d.iterdir() if (m := _POSTURES.match(p.name)) and int(m.group(1)) == subject)
    reach = sorted(p for p in d.iterdir() if (m := _REACH.match(p.name)) and int(m.group(1)) == subject)
    return post, reach


@dataclass(frozen=True)
class MotionData:
    """Joint angles of some subjects, radians, :data:`glove.hand_model.joints.JOINT_NAMES` order.

    Attributes
    ----------
    subjects : tuple of int
    postures : np.ndarray, shape (P, 20)
        Every posture database row of these subjects.
    trajectories : tuple of np.ndarray, each (T_i, 20)
        Every reach-and-grasp repetition, resampled at ``rate_hz``.
    trajectory_subjects : tuple of int
        Subject of each trajectory.
    files : tuple of Path
        The files read.
    rate_hz : float
    """

    subjects: tuple[int, ...]
    postures: np.ndarray
    trajectories: tuple[np.ndarray, ...]
    trajectory_subjects: tuple[int, ...]
    files: tuple[Path, ...]
    rate_hz: float


def load_motion_data(
    motion_dir: str | os.PathLike, subjects, rate_hz: float = DEFAULT_RATE_HZ, postures: bool = True
) -> MotionData:
    """Read the posture databases (when ``postures``) and all reach-and-grasp repetitions of ``subjects``.

    Raises ``FileNotFoundError`` when a subject has no file in the folder.
    """
    post, trajs, traj_subj, files = [], [], [], []
    for s in subjects:
        pf, rf = subject_files(motion_dir, int(s))
        if not pf and not rf:
            raise FileNotFoundError(f"no CyberGlove file of subject s{s} in {cyberglove_dir(motion_dir)}")
        if postures:
            for p in pf:
                post.append(read_postures(p))
                files.append(p)
        for p in rf:
            for rep in read_repetitions(p):
                trajs.append(resample(rep, rate_hz).angles_rad)
                traj_subj.append(int(s))
            files.append(p)
    return MotionData(
        subjects=tuple(int(s) for s in subjects),
        postures=np.concatenate(post) if post else np.zeros((0, 20)),
        trajectories=tuple(trajs),
        trajectory_subjects=tuple(traj_subj),
        files=tuple(files),
        rate_hz=float(rate_hz),
    )


def file_digest(path: str | os.PathLike) -> str:
    """SHA-256 of a file (hex), for provenance."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()
