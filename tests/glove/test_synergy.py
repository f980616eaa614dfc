"""Synergy model: PCA, DIP curve, conditional, the shipped file's provenance, refitting from the shared data."""

import json

import numpy as np
import pytest

from glove.datasets.shared_data import shared_data_dir
from glove.hand_model.joints import FINGERS, JOINT_NAMES, indices
from glove.synergy import DIP_COUPLING, SynergyModel, fit_dip_curve, fit_synergy, fit_synergy_arrays, load_synergy_model
from glove.synergy.model import read_synergy_model

PIP = indices(f"{f}_pip_flex" for f in FINGERS)
DIP = indices(f"{f}_dip_flex" for f in FINGERS)


def _synthetic(n=4000, seed=0):
    rng = np.random.default_rng(seed)
    q, _ = np.linalg.qr(rng.normal(size=(20, 20)))
    sd = np.geomspace(0.6, 0.01, 20)
    x = rng.normal(size=(n, 20)) * sd @ q.T + 0.3
    return x, q, sd


def test_pca_recovers_known_directions_and_variances():
    x, q, sd = _synthetic(20000)
    m = fit_synergy_arrays(x)
    np.testing.assert_allclose(m.mean_rad, 0.3, atol=0.02)
    np.testing.assert_allclose(np.sqrt(m.variances_rad2[:5]), sd[:5], rtol=0.03)
    # The leading directions match up to sign.
    np.testing.assert_allclose(np.abs(np.sum(m.components[:, :3] * q[:, :3], axis=0)), 1.0, atol=1e-3)
    assert np.all(np.diff(m.variances_rad2) <= 0)
    np.testing.assert_allclose(m.explained_variance_ratio.sum(), 1.0)


def test_theta_alpha_round_trip_and_truncation():
    x, _, _ = _synthetic()
    m = fit_synergy_arrays(x, n_components=6)
    np.testing.assert_allclose(m.to_theta(m.to_alpha(x[:10], 20)), x[:10], atol=1e-12)
    assert m.subspace().shape == (20, 6)
    assert m.to_alpha(x[:3]).shape == (3, 6)
    # The truncated covariance is the rank-6 part of the full one.
    assert np.linalg.matrix_rank(m.covariance()) == 6
    np.testing.assert_allclose(m.covariance(20), np.cov(x, rowvar=False), atol=1e-10)


def test_conditional_is_the_gaussian_conditional():
    x, _, _ = _synthetic()
    m = fit_synergy_arrays(x)
    c, mu = m.covariance(20), m.mean_rad
    obs = [JOINT_NAMES[i] for i in (0, 4, 6)]
    v = x[:5, [0, 4, 6]]
    expected = mu + (v - mu[[0, 4, 6]]) @ np.linalg.solve(c[np.ix_([0, 4, 6], [0, 4, 6])], c[[0, 4, 6]])
    np.testing.assert_allclose(m.conditional(obs, v), expected, atol=1e-8)
    # Conditioning on every joint returns the values themselves.
    np.testing.assert_allclose(m.conditional(JOINT_NAMES, x[:5]), x[:5], atol=1e-5)


def test_dip_curve_fits_a_monotone_law_and_its_slope():
    rng = np.random.default_rng(1)
    pip = rng.uniform(-0.1, 1.8, (5000, 4))
    law = lambda p: 0.4 * np.maximum(p - 0.5, 0.0) ** 1.5  # noqa: E731
    curve = fit_dip_curve(pip, law(pip))
    p = np.linspace(0.0, 1.7, 200)
    for f in FINGERS:
        assert np.all(np.diff(curve.dip_knots_rad[f]) >= 0)
        np.testing.assert_allclose(curve(f, p), law(p), atol=np.radians(0.5))
        h = 1e-6
        mid = 0.5 * (curve.pip_knots_rad[f][3] + curve.pip_knots_rad[f][4])
        fd = (curve(f, mid + h) - curve(f, mid - h)) / (2 * h)
        np.testing.assert_allclose(curve.slope(f, np.array([mid]))[0], fd, rtol=1e-6)
        # Beyond the end knots it continues linearly.
        x = curve.pip_knots_rad[f]
        assert curve(f, x[-1] + 0.2) > curve(f, x[-1])


def test_model_file_round_trip(tmp_path):
    x, _, _ = _synthetic()
    m = fit_synergy_arrays(x, n_components=7, provenance={"note": "test"})
    path = m.save(tmp_path / "model.json")
    back = read_synergy_model(path)
    np.testing.assert_allclose(back.components, m.components)
    np.testing.assert_allclose(back.mean_rad, m.mean_rad)
    assert back.n_components == 7 and back.provenance == {"note": "test"}
    bad = json.loads(path.read_text())
    bad["format"] = "something else"
    with pytest.raises(ValueError, match="not a synergy model"):
        SynergyModel.from_dict(bad)


def test_shipped_model_has_its_provenance():
    m = load_synergy_model()
    p = m.provenance
    assert p["training_subjects"] == ["s1", "s2", "s3"]
    assert p["held_out_subjects"] == ["s4", "s5"]
    names = [f["name"] for f in p["files"]]
    assert "manipulation_postures_s1.csv" in names and all(len(f["sha256"]) == 64 for f in p["files"])
    assert not any("_s4" in n or "_s5" in n for n in names)
    for key in ("n_components", "variance_explained", "clipping_rule", "limits_rule", "date", "code_version"):
        assert key in p
    assert p["n_components"] == m.n_components
    # Paper: 3-6 components restore about 90 % of hand movement; here 6 reach it.
    assert 0.85 < p["variance_explained"]["6"] < 0.95
    assert p["components_for_90_percent"] <= 6
    # The solver's range contains the published one.
    from glove.hand_model.hand import joint_limits_rad

    pub = joint_limits_rad()
    assert np.all(m.limits_rad[:, 0] <= pub[:, 0]) and np.all(m.limits_rad[:, 1] >= pub[:, 1])


@pytest.mark.shared_data
def test_refit_from_the_shared_data_reproduces_the_shipped_model():
    m = fit_synergy(shared_data_dir())
    shipped = load_synergy_model()
    np.testing.assert_allclose(m.mean_rad, shipped.mean_rad, atol=1e-9)
    np.testing.assert_allclose(m.variances_rad2, shipped.variances_rad2, rtol=1e-6)
    assert [f["sha256"] for f in m.provenance["files"]] == [f["sha256"] for f in shipped.provenance["files"]]


@pytest.mark.shared_data
def test_dip_curve_on_held_out_subjects_beats_the_papers_coupling():
    from glove.synergy.data import load_motion_data

    test = np.concatenate(load_motion_data(shared_data_dir(), (4, 5), postures=False).trajectories)
    m = load_synergy_model()
    curve = np.stack([m.dip_curve(f, test[:, p]) for f, p in zip(FINGERS, PIP)], axis=1)
    rmse = lambda e: np.degrees(np.sqrt(np.mean(e**2, axis=0)))  # noqa: E731
    assert np.all(rmse(curve - test[:, DIP]) < 1.0)  # measured 0.2-0.3 deg
    assert np.all(rmse(DIP_COUPLING * test[:, PIP] - test[:, DIP]) > 15.0)  # measured 23-28 deg


@pytest.mark.shared_data
def test_fit_synergy_command_writes_a_model(tmp_path):
    from app.cli import main

    out = tmp_path / "m.json"
    assert main(["fit-synergy", "--motion-data", str(shared_data_dir()), "--subjects", "2", "--held-out", "4", "--out",
                 str(out)]) == 0
    m = read_synergy_model(out)
    assert m.provenance["training_subjects"] == ["s2"]
    assert m.provenance["held_out_subjects"] == ["s4"]
    rehab = read_synergy_model(tmp_path / "m_rehab.json")  # beside --out, not over the shipped one
    assert rehab.provenance["fitted_by"] == "glove.synergy.fit.fit_rehab_model"


def test_training_and_held_out_subjects_must_differ(tmp_path):
    with pytest.raises(ValueError, match="both training and held out"):
        fit_synergy(tmp_path, subjects=(1, 2), held_out=(2,))


def test_dip_follows_the_published_coupling_of_active_motion():
    from glove.synergy import DIP_COUPLING_SD_RAD, dip_from_pip, dip_sd_rad

    pip = np.radians([0.0, 30.0, 90.0, 105.0])
    for f in FINGERS:
        np.testing.assert_allclose(dip_from_pip(f, pip), pip * 2.0 / 3.0)  # Rijpkema & Girard 1991
        sd = dip_sd_rad(f, pip)
        assert sd.shape == pip.shape
        # Roda-Sales et al. 2022: 9 deg mean absolute error at best, as a Gaussian SD.
        np.testing.assert_allclose(np.degrees(sd), 9.0 * np.sqrt(np.pi / 2.0))
    assert np.degrees(DIP_COUPLING_SD_RAD) > 10.0
    with pytest.raises(ValueError, match="finger"):
        dip_from_pip("thumb", pip)
    with pytest.raises(ValueError, match="finger"):
        dip_sd_rad("wrist", pip)
