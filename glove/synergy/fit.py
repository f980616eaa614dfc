"""Fit the synergy model (PCA of postures, DIP curve, solver limits) from CyberGlove data of some subjects."""

from __future__ import annotations

import datetime as _dt
import os

import numpy as np

from glove.hand_model.hand import joint_limits_rad
from glove.hand_model.joints import FINGERS, JOINT_NAMES, indices
from glove.synergy.data import (
    DEFAULT_HELD_OUT_SUBJECTS,
    DEFAULT_RATE_HZ,
    DEFAULT_TRAIN_SUBJECTS,
    MotionData,
    file_digest,
    load_motion_data,
)  # fmt: skip
from glove.synergy.dip import fit_dip_curve
from glove.synergy.model import SynergyModel
from glove.version import __version__

LIMIT_PERCENTILES = (0.1, 99.9)
LIMIT_MARGIN_DEG = 10.0

_PIP = indices(f"{f}_pip_flex" for f in FINGERS)
_DIP = indices(f"{f}_dip_flex" for f in FINGERS)


def solver_limits(samples_rad: np.ndarray) -> np.ndarray:
    """(20, 2) range the solver keeps joints in: the published active range, widened to cover the training
    data's 0.1-99.9th percentiles plus :data:`LIMIT_MARGIN_DEG` (radians).

    Why wider than the published limits: the CyberGlove's calibration puts many real samples past them (ring
    MCP flexion above 100 deg in 36 % of them), and clipping an estimate there only adds error.
    """
    lo, hi = np.percentile(samples_rad, LIMIT_PERCENTILES, axis=0)
    m = np.radians(LIMIT_MARGIN_DEG)
    pub = joint_limits_rad()
    return np.stack([np.minimum(pub[:, 0], lo - m), np.maximum(pub[:, 1], hi + m)], axis=1)


def fit_synergy_arrays(
    samples_rad: np.ndarray,
    n_components: int = 20,
    provenance: dict | None = None,
    extra_rad: np.ndarray | None = None,
    extra_weight: float = 0.0,
) -> SynergyModel:
    """PCA of ``samples_rad`` (N, 20) postures: eigen-decomposition of their covariance.

    Parameters
    ----------
    samples_rad
        The real postures (N, 20) rad. The DIP curve is fitted on them alone (the DIPs of simulated postures
        are the simulator's, not a measurement).
    n_components, provenance
        Components the solver keeps by default; provenance stored with the model.
    extra_rad
        Further postures (M, 20) rad (simulated rehabilitation postures, :mod:`glove.synergy.rehab`), pooled
        with the real ones so that they weigh ``extra_weight`` of the total.
    extra_weight
        Weight of ``extra_rad`` in [0, 1): mean and covariance are those of the mixture
        ``(1 - w) real + w extra``; the solver limits cover both sets.

    Nothing is clipped.
    """
    x = np.asarray(samples_rad, dtype=float)
    if x.ndim != 2 or x.shape[1] != len(JOINT_NAMES) or x.shape[0] < 2 * len(JOINT_NAMES):
        raise ValueError(f"need (N >= 40, 20) postures to fit a synergy model, got shape {x.shape}")
    w = float(extra_weight) if extra_rad is not None else 0.0
    if not 0.0 <= w < 1.0:
        raise ValueError(f"extra_weight must be in [0, 1), got {extra_weight}")
    mu = x.mean(axis=0)
    cov = np.cov(x, rowvar=False)
    limit_samples = x
    if w > 0.0:
        e = np.asarray(extra_rad, dtype=float)
        mu_e, cov_e = e.mean(axis=0), np.cov(e, rowvar=False)
        mix = (1.0 - w) * mu + w * mu_e
        # Second moments of the mixture about its own mean.
        cov = (1.0 - w) * (cov + np.outer(mu - mix, mu - mix)) + w * (cov_e + np.outer(mu_e - mix, mu_e - mix))
        mu = mix
        limit_samples = np.concatenate([x, e])
    var, vec = np.linalg.eigh(cov)
    order = np.argsort(var)[::-1]
    var, vec = np.maximum(var[order], 0.0), vec[:, order]
    # A deterministic sign per component: its largest entry positive.
    vec = vec * np.sign(vec[np.argmax(np.abs(vec), axis=0), np.arange(vec.shape[1])])
    return SynergyModel(
        mean_rad=mu,
        components=vec,
        variances_rad2=var,
        n_components=n_components,
        dip_curve=fit_dip_curve(x[:, _PIP], x[:, _DIP]),
        limits_rad=solver_limits(limit_samples),
        provenance=dict(provenance or {}),
    )


def fit_synergy(
    motion_dir: str | os.PathLike,
    subjects=DEFAULT_TRAIN_SUBJECTS,
    held_out=DEFAULT_HELD_OUT_SUBJECTS,
    rate_hz: float = DEFAULT_RATE_HZ,
    n_components: int = 20,
    data: MotionData | None = None,
) -> SynergyModel:
    """Fit the model from the posture databases and reach-and-grasp trials of ``subjects``.

    Parameters
    ----------
    motion_dir
        Folder of the CyberGlove CSV files (or its parent).
    subjects
        Training subjects; ``held_out`` are only recorded in the provenance (kept for evaluation).
    rate_hz
        The reach-and-grasp trials are resampled at this rate, so each second of motion weighs the same.
    n_components
        Components the solver's subspace keeps by default.
    data
        Already loaded training data (skips reading ``motion_dir``).
    """
    if set(subjects) & set(held_out):
        raise ValueError(f"subjects {sorted(set(subjects) & set(held_out))} are both training and held out")
    d = data if data is not None else load_motion_data(motion_dir, subjects, rate_hz)
    samples = np.concatenate([d.postures, *d.trajectories]) if d.trajectories else d.postures
    evr_model = fit_synergy_arrays(samples, n_components)
    cum = np.cumsum(evr_model.explained_variance_ratio)
    provenance = {
        "source": ("West & Hogan CyberGlove recordings, doi:10.5281/zenodo.14532969 "
                   "(mapped by glove.datasets.cyberglove)"),
        "training_subjects": [f"s{s}" for s in d.subjects],
        "held_out_subjects": [f"s{s}" for s in held_out],
        "files": [{"name": p.name, "sha256": file_digest(p)} for p in d.files],
        "n_postures": int(d.postures.shape[0]),
        "n_trajectory_samples": int(sum(t.shape[0] for t in d.trajectories)),
        "n_trajectories": len(d.trajectories),
        "trajectory_rate_hz": d.rate_hz,
        "samples": "posture database rows and reach-and-grasp repetitions resampled at trajectory_rate_hz, pooled",
        "n_components": int(n_components),
        "variance_explained": {str(k): round(float(cum[k - 1]), 6) for k in (1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20)},
        "components_for_90_percent": int(np.searchsorted(cum, 0.90) + 1),
        "components_for_95_percent": int(np.searchsorted(cum, 0.95) + 1),
        "clipping_rule": "none: samples kept as recorded (past the published joint limits too)",
        "limits_rule": (
            f"published active range (resources/hand_model.json) widened to the training data's "
            f"{LIMIT_PERCENTILES[0]}-{LIMIT_PERCENTILES[1]} percentiles +- {LIMIT_MARGIN_DEG:g} deg"
        ),
        "dip_curve_rule": "median DIP per 5-deg PIP bin (>= 5 samples), made non-decreasing, linear beyond the ends",
        "date": _dt.date.today().isoformat(),
        "code_version": __version__,
        "fitted_by": "glove.synergy.fit.fit_synergy",
    }
    return SynergyModel(
        mean_rad=evr_model.mean_rad,
        components=evr_model.components,
        variances_rad2=evr_model.variances_rad2,
        n_components=evr_model.n_components,
        dip_curve=evr_model.dip_curve,
        limits_rad=evr_model.limits_rad,
        provenance=provenance,
    )


def fit_rehab_model(
    n_patients: int = 30,
    mixture_weight: float = 0.01,
    max_impairment: float = 1.0,
    seed_base: int | None = None,
    n_components: int = 20,
) -> SynergyModel:
    """The rehabilitation component of the reduced layout's prior: a Gaussian of the protocol gestures of
    ``n_patients`` simulated training patients (:func:`glove.synergy.rehab.rehab_postures`).

    Parameters
    ----------
    n_patients
        Training patients (seeds from :data:`glove.synergy.rehab.TRAIN_SEED_BASE`, or ``seed_base``).
    mixture_weight
        The component's weight beside the grasp model in :class:`glove.solver.mixture.MixtureSolver`,
        stored in the provenance (chosen by cross-validation, ``resources/layout_optimisation.md``).
    max_impairment
        Impairments are spread evenly over ``[0, max_impairment]``.
    n_components
        Components the solver keeps by default.
    """
    from glove.synergy.rehab import DEFAULT_SUBSAMPLE, REHAB_GESTURES, TRAIN_SEED_BASE, rehab_postures

    if not 0.0 < mixture_weight < 1.0:
        raise ValueError(f"mixture_weight must be in (0, 1), got {mixture_weight}")
    base = TRAIN_SEED_BASE if seed_base is None else int(seed_base)
    x = rehab_postures(n_patients, seed_base=base, max_impairment=max_impairment)
    m = fit_synergy_arrays(x, n_components)
    cum = np.cumsum(m.explained_variance_ratio)
    provenance = {
        "source": "simulated patients of glove.motion (scripted protocol sessions), glove.synergy.rehab.rehab_postures",
        "gestures": list(REHAB_GESTURES),
        "n_patients": int(n_patients),
        "patient_seeds": f"{base} + k, k < {n_patients * len(REHAB_GESTURES)} "
                         f"(evaluations use seeds below {TRAIN_SEED_BASE})",
        "impairment": f"spread evenly over [0, {max_impairment:g}]",
        "samples": f"whole sessions (reference, rest, movement, hold, release), "
                   f"every {DEFAULT_SUBSAMPLE}th frame at 100 Hz",
        "n_samples": int(x.shape[0]),
        "mixture_weight": float(mixture_weight),
        "mixture_weight_rule": "leave-one-subject-out over the CyberGlove training subjects and validation "
                               "patients of the training seed range (resources/layout_optimisation.md)",
        "variance_explained": {str(k): round(float(cum[k - 1]), 6) for k in (1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20)},
        "dip_curve_rule": "fitted on the simulator's DIPs; unused: the solver's DIPs follow glove.synergy.dip",
        "date": _dt.date.today().isoformat(),
        "code_version": __version__,
        "fitted_by": "glove.synergy.fit.fit_rehab_model",
    }
    return SynergyModel(mean_rad=m.mean_rad, components=m.components, variances_rad2=m.variances_rad2,
                        n_components=m.n_components, dip_curve=m.dip_curve, limits_rad=m.limits_rad,
                        provenance=provenance)
