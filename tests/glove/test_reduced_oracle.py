"""The oracles of ``bench reduced-oracle``: what the reduced layout's IMUs show, and how well a prior could
guess the rest."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from glove.benchmarks import reduced_oracle
from glove.hand_model.joints import JOINT_NAMES
from glove.hardware.layouts import layout_segments


def _names(row):
    return {JOINT_NAMES[j] for j in np.flatnonzero(row)}


def test_the_reduced_layout_shows_abductions_and_flexion_sums():
    a = reduced_oracle.observation_matrix(layout_segments("reduced"))
    rows = [_names(r) for r in a]
    assert {"thumb_tmc_flex"} in rows and {"thumb_mcp_flex", "thumb_ip_flex"} in rows
    assert {"index_mcp_flex", "index_pip_flex"} in rows and {"ring_mcp_flex"} in rows
    assert {"ring_mcp_abd"} in rows and not any(n.startswith("little") for r in rows for n in r)
    assert a.shape == (9, 20)
    full = reduced_oracle.observation_matrix(layout_segments("full"))
    assert np.linalg.matrix_rank(full) == 16  # every joint but the DIPs


def test_one_more_imu_splits_one_more_sum(capsys):
    rows = [_names(r) for r in reduced_oracle.observation_matrix(layout_segments("reduced") + ("index_proximal",))]
    assert {"index_mcp_flex"} in rows and {"index_pip_flex"} in rows
    assert {"index_mcp_flex", "index_pip_flex"} not in rows
    p = argparse.ArgumentParser()
    reduced_oracle.add_arguments(p)
    assert reduced_oracle.run(p.parse_args(["--motion-data", ".", "--add-segments", "bogus"])) == 2
    assert "unknown segments bogus" in capsys.readouterr().out


def test_oracles_are_exact_where_the_data_decides():
    rng = np.random.default_rng(0)
    train = rng.normal(size=(500, 20))
    cov = np.cov(train.T)
    eye = np.eye(20)
    exact = reduced_oracle.gaussian_oracle(train.mean(0), cov, eye, train[:5], noise_deg=0.0)
    np.testing.assert_allclose(exact, train[:5], atol=1e-9)  # everything observed exactly: the truth
    np.testing.assert_array_equal(reduced_oracle.nearest_oracle(train, eye, train[:5], 1), train[:5])
    a = reduced_oracle.observation_matrix(layout_segments("reduced"))
    est = reduced_oracle.gaussian_oracle(train.mean(0), cov, a, train[:50], noise_deg=0.0)
    np.testing.assert_allclose(est @ a.T, train[:50] @ a.T, atol=1e-9)  # what the IMUs show is kept exactly
    near = reduced_oracle.gaussian_oracle(train.mean(0), cov, a, train[:50])  # 1 deg allowed: nearly so
    assert np.max(np.abs(near @ a.T - train[:50] @ a.T)) < np.radians(1.0)


@pytest.mark.shared_data
@pytest.mark.slow
def test_no_prior_of_other_hands_reaches_the_target_from_exact_observations(shared_data, capsys):
    p = argparse.ArgumentParser()
    reduced_oracle.add_arguments(p)
    assert reduced_oracle.run(p.parse_args(["--motion-data", str(shared_data / "cyberglove"), "--json"])) == 0
    r = json.loads(capsys.readouterr().out)["oracles"]
    nearest = next(v["median_deg"] for k, v in r.items() if k.startswith("nearest"))
    shipped = r["Gaussian, shipped prior"]["median_deg"]
    own = r["Gaussian, the held-out trajectories themselves"]["median_deg"]
    assert own < r["Gaussian, all five subjects (held-out ones too)"]["median_deg"] < shipped
    assert shipped < r["prior mean (no data)"]["median_deg"]
    assert nearest > 8.0 and shipped > 8.0  # bench reconstruction's target: no prior of other hands
    # The solver reaches what its prior allows: IMU errors, calibration and alignment are not what limits it.
    assert abs(r["the shipped solver from exact orientations"]["median_deg"] - shipped) < 1.0
