"""The synergy model: PCA of natural hand postures, theta = M alpha + mu (paper eq. 26).

A :class:`SynergyModel` holds the mean posture ``mu`` (20,), every principal direction ``M`` (20, 20) with its
variance, the DIP(PIP) curve of the posture database (:mod:`glove.synergy.dip`), the joint range the solver
keeps to, and the provenance of the fit. The same numbers are a Gaussian posture prior
``theta ~ N(mu, M diag(var) M^T)``; :meth:`SynergyModel.conditional` conditions it on measured joints.

The shipped model is ``resources/synergy_model.json`` (:func:`load_synergy_model`); ``glove-rehab
fit-synergy`` refits it (:mod:`glove.synergy.fit`).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

import resources
from glove.hand_model.joints import JOINT_NAMES, N_JOINTS, indices
from glove.synergy.dip import DipCurve

MODEL_RESOURCE = "synergy_model.json"
REHAB_MODEL_RESOURCE = "synergy_rehab_model.json"
FORMAT = "glove-rehab synergy model 1"


@dataclass(frozen=True)
class SynergyModel:
    """PCA of hand postures over the 20 joints of :data:`glove.hand_model.joints.JOINT_NAMES` (radians).

    Attributes
    ----------
    mean_rad : np.ndarray, shape (20,)
        Mean posture ``mu``.
    components : np.ndarray, shape (20, 20)
        Principal directions ``M`` as orthonormal columns, by decreasing variance.
    variances_rad2 : np.ndarray, shape (20,)
        Variance of the training postures along each column of ``components`` (rad^2).
    n_components : int
        How many components the subspace keeps by default (:attr:`subspace`).
    dip_curve : DipCurve
        DIP flexion as a function of PIP flexion, per finger.
    limits_rad : np.ndarray, shape (20, 2)
        Range the solver keeps each joint in: the published active range widened to the training data's
        range (the CyberGlove data go past the published limits; see the provenance's ``limits_rule``).
    provenance : dict
        Subjects, files, sample counts, variance explained, clipping rule, date, code version.
    """

    mean_rad: np.ndarray
    components: np.ndarray
    variances_rad2: np.ndarray
    n_components: int
    dip_curve: DipCurve
    limits_rad: np.ndarray
    provenance: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name, shape in (("mean_rad", (N_JOINTS,)), ("components", (N_JOINTS, N_JOINTS)),
                            ("variances_rad2", (N_JOINTS,)), ("limits_rad", (N_JOINTS, 2))):  # fmt: skip
            a = np.asarray(getattr(self, name), dtype=float)
            if a.shape != shape:
                raise ValueError(f"SynergyModel.{name} must have shape {shape}, got {a.shape}")
            object.__setattr__(self, name, a)
        if not 1 <= int(self.n_components) <= N_JOINTS:
            raise ValueError(f"n_components must be 1..{N_JOINTS}, got {self.n_components}")
        if not np.allclose(self.components.T @ self.components, np.eye(N_JOINTS), atol=1e-6):
            raise ValueError("SynergyModel.components must be orthonormal columns")

    @property
    def joint_names(self) -> tuple[str, ...]:
        return JOINT_NAMES

    @property
    def explained_variance_ratio(self) -> np.ndarray:
        """(20,) fraction of the total variance along each component."""
        return self.variances_rad2 / self.variances_rad2.sum()

    def subspace(self, n_components: int | None = None) -> np.ndarray:
        """``M`` (20, K): the first K principal directions (default :attr:`n_components`)."""
        return self.components[:, : self._k(n_components)]

    def to_theta(self, alpha: np.ndarray) -> np.ndarray:
        """Postures ``theta = M alpha + mu`` (..., 20) rad from subspace coordinates ``alpha`` (..., K)."""
        a = np.asarray(alpha, dtype=float)
        return a @ self.components[:, : a.shape[-1]].T + self.mean_rad

    def to_alpha(self, theta: np.ndarray, n_components: int | None = None) -> np.ndarray:
        """Least-squares subspace coordinates ``alpha = M^T (theta - mu)`` (..., K) of postures (..., 20)."""
        return (np.asarray(theta, dtype=float) - self.mean_rad) @ self.subspace(n_components)

    def covariance(self, n_components: int | None = None) -> np.ndarray:
        """(20, 20) covariance of the Gaussian prior kept to K components, rad^2 (K = 20: the full sample one)."""
        m = self.subspace(n_components)
        return (m * self.variances_rad2[: m.shape[1]]) @ m.T

    def conditional(self, measured, values_rad: np.ndarray, noise_rad: float = 0.0) -> np.ndarray:
        """Mean posture (N, 20) given measured joints: the Gaussian prior conditioned on ``values_rad``.

        Parameters
        ----------
        measured : sequence of str
            Names of the measured joints (M of them).
        values_rad : np.ndarray, shape (N, M) or (M,)
            Their values, radians.
        noise_rad
            Standard deviation of the measurement of each, radians (0: exact).
        """
        idx = indices(measured)
        v = np.atleast_2d(np.asarray(values_rad, dtype=float))
        c = self.covariance(N_JOINTS)
        s = c[np.ix_(idx, idx)] + (noise_rad**2 + 1e-12) * np.eye(len(idx))
        gain = np.linalg.solve(s, c[idx]).T  # (20, M)
        return self.mean_rad + (v - self.mean_rad[idx]) @ gain.T

    def _k(self, n_components: int | None) -> int:
        k = self.n_components if n_components is None else int(n_components)
        if not 1 <= k <= N_JOINTS:
            raise ValueError(f"n_components must be 1..{N_JOINTS}, got {k}")
        return k

    # --- files ---------------------------------------------------------------------------------------------

    def to_dict(self) -> dict:
        return {
            "format": FORMAT,
            "joint_names": list(JOINT_NAMES),
            "units": "radians (variances rad^2); *_deg fields degrees",
            "n_components": int(self.n_components),
            "mean_rad": self.mean_rad.tolist(),
            "components": self.components.tolist(),
            "variances_rad2": self.variances_rad2.tolist(),
            "explained_variance_ratio": self.explained_variance_ratio.round(6).tolist(),
            "limits_deg": np.degrees(self.limits_rad).round(3).tolist(),
            "dip_curve": self.dip_curve.to_dict(),
            "provenance": self.provenance,
        }

    @staticmethod
    def from_dict(d: dict) -> "SynergyModel":
        if d.get("format") != FORMAT:
            raise ValueError(f"not a synergy model file (format {d.get('format')!r}, expected {FORMAT!r})")
        if tuple(d["joint_names"]) != JOINT_NAMES:
            raise ValueError("synergy model joint_names differ from glove.hand_model.joints.JOINT_NAMES")
        return SynergyModel(
            mean_rad=np.asarray(d["mean_rad"], dtype=float),
            components=np.asarray(d["components"], dtype=float),
            variances_rad2=np.asarray(d["variances_rad2"], dtype=float),
            n_components=int(d["n_components"]),
            dip_curve=DipCurve.from_dict(d["dip_curve"]),
            limits_rad=np.radians(np.asarray(d["limits_deg"], dtype=float)),
            provenance=dict(d.get("provenance", {})),
        )

    def save(self, path: str | os.PathLike) -> Path:
        """Write the model as JSON (atomically: a temporary file renamed over ``path``)."""
        p = Path(path)
        tmp = p.with_name(p.name + ".tmp")
        tmp.write_text(json.dumps(self.to_dict(), indent=1) + "\n", encoding="utf-8")
        os.replace(tmp, p)
        return p


def read_synergy_model(path: str | os.PathLike) -> SynergyModel:
    """Read a model written by :meth:`SynergyModel.save`."""
    with open(path, encoding="utf-8") as f:
        return SynergyModel.from_dict(json.load(f))


@lru_cache(maxsize=1)
def load_synergy_model() -> SynergyModel:
    """The shipped model, ``resources/synergy_model.json`` (cached)."""
    return SynergyModel.from_dict(resources.load_json(MODEL_RESOURCE))


@lru_cache(maxsize=1)
def load_rehab_model() -> SynergyModel:
    """The shipped rehabilitation component of the reduced layout's prior, ``resources/synergy_rehab_model.json``
    (cached): a Gaussian of the protocol gestures as simulated training patients perform them
    (:mod:`glove.synergy.rehab`). Its ``provenance["mixture_weight"]`` is its weight beside
    :func:`load_synergy_model` in :class:`glove.solver.mixture.MixtureSolver`."""
    return SynergyModel.from_dict(resources.load_json(REHAB_MODEL_RESOURCE))
