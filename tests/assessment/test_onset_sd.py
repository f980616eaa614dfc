"""The reaction time's SD covers the onset method's own error: scored against the true onset of simulated
repetitions (``glove-rehab bench onset-sd``) on seeds the method's factor was not chosen on (0-9)."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from assessment.benchmarks import onset_sd
from assessment.metrics import OnsetSettings
from assessment.metrics.timing import ONSET_SHAPE_ERROR_RAD, onset_method_sd_s


def test_the_methods_sd_is_the_shape_error_over_the_starts_speed():
    assert onset_method_sd_s(0.5) == pytest.approx(ONSET_SHAPE_ERROR_RAD / 0.5)
    assert onset_method_sd_s(2.0) == pytest.approx(onset_method_sd_s(0.5) / 4.0)  # a slower start: less sure
    assert onset_method_sd_s(0.5, 0.0) == 0.0
    assert onset_method_sd_s(0.0) == float("inf")
    assert OnsetSettings().method_error_rad == ONSET_SHAPE_ERROR_RAD
    with pytest.raises(ValueError, match="method_error_rad"):
        OnsetSettings(method_error_rad=-0.1)


@pytest.mark.slow
def test_impaired_onsets_are_covered_with_the_methods_error_and_not_without_it():
    """Impairment 0.5 and 0.85 at 0.25 deg of noise, held-out seeds 20-21 (40 repetitions), and the slow,
    small movement: the noise alone covers under two thirds within 2 SD (the method's error is most of
    the error), with the method's part the shares lie near the targets."""
    seeds = range(20, 22)
    kw = {"impairments": (0.5, 0.85), "noises_deg": (0.25,), "slow_noises_deg": (0.5,)}
    rows = onset_sd.cases(seeds, **kw)
    alone = onset_sd.cases(seeds, error_rad=0.0, **kw)
    assert rows.shape[0] == alone.shape[0] >= 40
    np.testing.assert_array_equal(rows[:, 2], alone[:, 2])  # the SD changes, never the onset
    assert np.all(rows[:, 3] >= alone[:, 3])
    with_method = onset_sd.coverage(rows[:, 2], rows[:, 3])
    noise_only = onset_sd.coverage(alone[:, 2], alone[:, 3])
    assert noise_only["within_2sd"] < 0.65, noise_only
    assert 0.55 <= with_method["within_1sd"] <= 0.85 and with_method["within_2sd"] >= 0.88, with_method


def test_fit_method_sd_recovers_a_known_law():
    rng = np.random.default_rng(3)
    imp = np.repeat([0.0, 0.5, 0.85], 2000)
    speed = np.repeat([10.0, 2.8, 1.2], 2000)  # rad/s, about the starts' at these impairments
    noise = np.full(imp.size, 0.003)
    err = rng.normal(size=imp.size) * np.sqrt(noise**2 + (0.034 / speed) ** 2)
    f = onset_sd.fit_method_sd(imp, err, noise, speed)
    assert f["power"] == 1.0 and f["factor"] == pytest.approx(0.034, rel=0.1)


def test_bench_prints_one_json_object(capsys):
    p = argparse.ArgumentParser()
    onset_sd.add_arguments(p)
    assert onset_sd.run(p.parse_args(["--seeds", "1", "--quick", "--json"])) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["shape_error_rad"] == ONSET_SHAPE_ERROR_RAD and r["seeds"] == [20, 20]
    assert {c["case"] for c in r["by_case"]} == {"impairment 0.50", "impairment 0.85", "20 deg over 2 s"}
    assert r["held_out"]["within_2sd"] > r["held_out_noise_only"]["within_2sd"]


def test_the_sd_grows_with_impairment_as_the_error_does():
    """Healthy and impairment 0.85 at 0.25 deg of noise, held-out seeds 20-24 (50 repetitions each): the
    impaired onsets err about six times as far (slower, smaller, less regular starts), and their SD grows by
    as much (the previous law, a rise squared, grew it by about four, so that healthy onsets were over-covered
    and impaired ones under-covered); each level's errors lie within 2 SD near the target."""
    rows = onset_sd.cases(range(20, 25), impairments=(0.0, 0.85), noises_deg=(0.25,), slow_noises_deg=())
    healthy, impaired = rows[rows[:, 0] == 0.0], rows[rows[:, 0] == 0.85]
    assert healthy.shape[0] >= 45 and impaired.shape[0] >= 45
    err_ratio = np.median(np.abs(impaired[:, 2])) / np.median(np.abs(healthy[:, 2]))
    sd_ratio = np.median(impaired[:, 3]) / np.median(healthy[:, 3])
    assert err_ratio > 4.0, err_ratio
    assert 0.75 <= sd_ratio / err_ratio <= 1.35, (sd_ratio, err_ratio)
    for level in (healthy, impaired):
        c = onset_sd.coverage(level[:, 2], level[:, 3])
        assert 0.58 <= c["within_1sd"] <= 0.85 and c["within_2sd"] >= 0.88, c
