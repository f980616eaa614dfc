"""The reaction time's SD covers the onset method's own error: scored against the true onset of simulated
repetitions (``glove-rehab bench onset-sd``) on seeds the method's factor was not chosen on (0-9)."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from assessment.benchmarks import onset_sd
from assessment.metrics import OnsetSettings
from assessment.metrics.timing import ONSET_METHOD_SD_PER_RISE2, onset_method_sd_s


def test_the_methods_sd_grows_with_the_square_of_the_rise():
    assert onset_method_sd_s(0.5) == pytest.approx(ONSET_METHOD_SD_PER_RISE2 * 0.25)
    assert onset_method_sd_s(0.5, 0.0) == 0.0
    assert OnsetSettings().method_sd_per_rise2 == ONSET_METHOD_SD_PER_RISE2
    with pytest.raises(ValueError, match="method_sd_per_rise2"):
        OnsetSettings(method_sd_per_rise2=-0.1)


@pytest.mark.slow
def test_impaired_onsets_are_covered_with_the_methods_error_and_not_without_it():
    """Impairment 0.5 and 0.85 at 0.25 deg of noise, held-out seeds 20-21 (40 repetitions), and the slow,
    small movement: the noise alone covers under two thirds within 2 SD (the method's error is most of
    the error), with the method's part the shares lie near the targets."""
    seeds = range(20, 22)
    kw = {"impairments": (0.5, 0.85), "noises_deg": (0.25,), "slow_noises_deg": (0.5,)}
    rows = onset_sd.cases(seeds, **kw)
    alone = onset_sd.cases(seeds, per_rise2=0.0, **kw)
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
    rise = np.repeat([0.25, 0.4, 0.55], 2000)
    noise = np.full(imp.size, 0.003)
    err = rng.normal(size=imp.size) * np.sqrt(noise**2 + (0.07 * rise**2) ** 2)
    f = onset_sd.fit_method_sd(imp, err, noise, rise)
    assert f["power"] == 2 and f["factor"] == pytest.approx(0.07, rel=0.1)


def test_bench_prints_one_json_object(capsys):
    p = argparse.ArgumentParser()
    onset_sd.add_arguments(p)
    assert onset_sd.run(p.parse_args(["--seeds", "1", "--quick", "--json"])) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["per_rise2"] == ONSET_METHOD_SD_PER_RISE2 and r["seeds"] == [20, 20]
    assert {c["case"] for c in r["by_case"]} == {"impairment 0.50", "impairment 0.85", "20 deg over 2 s"}
    assert r["held_out"]["within_2sd"] > r["held_out_noise_only"]["within_2sd"]
