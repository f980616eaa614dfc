"""The default filter on the real BROAD recordings (optical ground truth), and the benchmark commands."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pytest

from glove.benchmarks import broad, orientation, throughput
from glove.datasets.shared_data import expected_shared_data_dir
from glove.orientation import OrientationFilter

# Where the trials are looked for; the tests that read them are marked shared_data (skipped when absent).
BROAD_DIR = expected_shared_data_dir() / "broad"
#: The issue's target for the mean total RMSE over the shared trials, deg.
MEAN_TOTAL_BOUND_DEG = 3.5
#: No single trial may fail badly, whatever the mean, deg.
TRIAL_TOTAL_BOUND_DEG = 8.0



@pytest.fixture(scope="module")
def broad_stack() -> tuple[list, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """All trials side by side as the sensors of one glove (padded with their last sample; they do not interact)."""
    trials = [broad.load_trial(p) for p in broad.trial_paths(BROAD_DIR)]
    n = max(len(t.gyr_rad_s) for t in trials)

    def padded(a: np.ndarray) -> np.ndarray:
        return np.concatenate((a, np.repeat(a[-1:], n - len(a), axis=0)))

    stack = lambda key: np.stack([padded(getattr(t, key)) for t in trials], axis=1)  # noqa: E731
    return trials, (stack("gyr_rad_s"), stack("acc_m_s2"), stack("mag_uT"))


@pytest.fixture(scope="module")
def broad_scores(broad_stack) -> dict[str, float]:
    """Total RMSE per trial of the default filter (default backend), all trials run at once."""
    trials, inputs = broad_stack
    q = OrientationFilter(len(trials), trials[0].rate_hz).run(*inputs).quaternion
    return {t.name: broad.score(q[: len(t.gyr_rad_s), i], t).total_deg for i, t in enumerate(trials)}


@pytest.mark.shared_data
def test_mean_total_rmse_on_broad_meets_the_target(broad_scores):
    mean = float(np.mean(list(broad_scores.values())))
    assert mean <= MEAN_TOTAL_BOUND_DEG, broad_scores
    assert max(broad_scores.values()) <= TRIAL_TOTAL_BOUND_DEG, broad_scores


@pytest.mark.shared_data
def test_side_by_side_run_equals_a_single_trial_run(broad_scores):
    # The fixture's shortcut is only valid if sensors are independent: check it on one trial.
    path = broad.trial_paths(BROAD_DIR)[0]
    trial = broad.load_trial(path)
    from glove.orientation import estimate

    alone = broad.score(estimate(trial.gyr_rad_s, trial.acc_m_s2, trial.mag_uT, trial.rate_hz), trial)
    assert alone.total_deg == pytest.approx(broad_scores[trial.name], abs=1e-9)


@pytest.mark.shared_data
def test_numba_and_numpy_backends_agree_on_broad(broad_stack):
    pytest.importorskip("numba")
    trials, inputs = broad_stack
    runs = {b: OrientationFilter(len(trials), trials[0].rate_hz, backend=b).run(*inputs) for b in ("numba", "numpy")}
    np.testing.assert_allclose(runs["numba"].quaternion, runs["numpy"].quaternion, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(runs["numba"].status, runs["numpy"].status)


def _fake_trial(folder: Path, name: str, n: int = 600) -> None:
    """A tiny BROAD-format trial of a sensor at rest (truth identity, field north and down)."""
    np.savez(
        folder / f"{name}.npz",
        sampling_rate_hz=np.array(285.71),
        gyr_rad_s=np.zeros((n, 3), np.float32),
        acc_m_s2=np.tile(np.float32([0.0, 0.0, 9.81]), (n, 1)),
        mag_uT=np.tile(np.float32([0.0, 18.0, -45.0]), (n, 1)),
        opt_quat_wxyz=np.tile([1.0, 0.0, 0.0, 0.0], (n, 1)),
        movement=np.arange(n) > n // 2,
    )


def test_bench_orientation_scores_and_prints(tmp_path, capsys):
    _fake_trial(tmp_path, "a_still")
    parser = argparse.ArgumentParser()
    orientation.add_arguments(parser)
    assert orientation.run(parser.parse_args(["--data", str(tmp_path), "--no-reference", "--json"])) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["rate_hz"] == pytest.approx(285.71 / 3)
    assert result["trials"]["a_still"]["ours"]["total_deg"] < 0.01
    assert orientation.run(parser.parse_args(["--data", str(tmp_path), "--no-reference"])) == 0
    table = capsys.readouterr().out
    assert "a_still" in table and "mean of 1 trials" in table
    assert orientation.run(parser.parse_args(["--data", str(tmp_path / "none")])) == 2


@pytest.mark.slow  # 76-86 s (measured with --durations=30 on the shared 2-core machine)
def test_bench_throughput_reports_positive_rates(capsys):
    parser = argparse.ArgumentParser()
    throughput.add_arguments(parser)
    # A short session for the whole pipeline (its 10 minutes by default are the benchmark's, not a test's).
    args = parser.parse_args(["--seconds", "0.5", "--sensors", "2", "--repeat", "1", "--pipeline-minutes", "0.5",
                              "--json"])
    assert throughput.run(args) == 0
    out = json.loads(capsys.readouterr().out)
    rates = out["imu_samples_per_s"]
    assert rates["batch"] > 0 and rates["per_frame"] > 0


def test_bench_commands_are_registered():
    from app.cli import build_parser

    argv = ["bench", "orientation", "--data", "x", "--decimation", "1"]
    args = build_parser(argv).parse_args(argv)
    assert args.func is orientation.run and args.decimation == 1
    assert build_parser(["bench", "throughput"]).parse_args(["bench", "throughput"]).func is throughput.run


# -- cross-validation: settings chosen on some trials, scored on the others ------------------------------------

from glove.benchmarks import crossval, reference_filters  # noqa: E402


def test_cross_validation_scores_each_trial_with_settings_chosen_without_it():
    # (C=2, T=3): candidate 0 is best on trials 0 and 1, candidate 1 only on trial 2.
    table = np.zeros((2, 3, 3))
    table[:, :, 0] = [[1.0, 1.0, 9.0], [2.0, 2.0, 0.5]]
    table[:, :, 1:] = table[:, :, :1]
    cv = crossval.cross_validate(table, crossval.folds_leave_one_out(["a", "b", "c"]), "loto")
    # Holding out trial 0: on trials 1 and 2 candidate 0 means 5.0, candidate 1 means 1.25 -> candidate 1 scores 2.0.
    assert cv.chosen.tolist() == [1, 1, 0]
    np.testing.assert_allclose(cv.held_out_deg[:, 0], [2.0, 2.0, 9.0])
    assert cv.mean_deg[0] == pytest.approx(13.0 / 3)
    # The in-sample best (candidate 1, mean 1.5) looks far better than what the procedure achieves.
    assert table[:, :, 0].mean(axis=1).min() < cv.mean_deg[0]
    with pytest.raises(ValueError, match="cover"):
        crossval.cross_validate(table, [np.array([0])], "partial")


def test_trial_groups_follow_the_kind_of_motion_or_disturbance():
    names = ["01_undisturbed_slow_rotation_A", "15_undisturbed_fast_translation_A", "21_undisturbed_fast_combined",
             "24_disturbed_tapping_A", "28_disturbed_stationary_magnet_A", "32_disturbed_attached_magnet_1cm"]
    assert [crossval.trial_group(n) for n in names] == [
        "rotation", "translation", "combined", "tapping", "magnet", "magnet"]
    folds = crossval.folds_by_group(names)
    assert sorted(np.concatenate(folds).tolist()) == list(range(6)) and len(folds) == 5


def test_bench_orientation_reports_the_cross_validated_figure(tmp_path, capsys):
    for name in ("a_still_rotation", "b_still_translation", "c_still_magnet"):
        _fake_trial(tmp_path, name)
    cv = orientation.cross_validated(tmp_path, 3, False, ekf_grid={"acc_noise_rad_sqrt_s": (0.015, 0.03)})
    entry = cv["filters"]["ours"]
    assert entry["candidates"] == 2 and set(cv["schemes"]) == {"leave-one-trial-out", "leave-one-group-out"}
    assert entry["leave-one-trial-out"]["total_deg"] < 0.05  # a still sensor: any candidate is right
    assert set(entry["chosen"]["leave-one-trial-out"]) == {"a_still_rotation", "b_still_translation", "c_still_magnet"}
    assert "Cross-validated" in orientation.format_cv(cv)
    one = tmp_path / "one"
    one.mkdir()
    _fake_trial(one, "alone")
    assert orientation.cross_validated(one, 3, False)["filters"] == {}


@pytest.mark.shared_data
@pytest.mark.slow  # 19-27 s: every fold of the cross-validation, ours and VQF
def test_default_filter_beats_vqf_on_the_cross_validated_figure():
    pytest.importorskip("vqf")
    cv = orientation.cross_validated(BROAD_DIR, broad.DEFAULT_DECIMATION, True)
    ours, vqf = cv["filters"]["ours"], cv["filters"]["vqf"]
    for scheme in cv["schemes"]:
        # Held-out figures, both filters tuned the same way, and VQF at its own defaults.
        assert ours[scheme]["total_deg"] < vqf[scheme]["total_deg"], cv
        assert ours[scheme]["total_deg"] < cv["untuned"]["vqf"]["total_deg"], cv
    # The published defaults are what the procedure picks on all trials.
    from glove.orientation import DEFAULT_SETTINGS

    assert ours["chosen_on_all"] == crossval.describe(DEFAULT_SETTINGS, crossval.EKF_GRID)
    assert set(reference_filters.VQF_GRID) <= set(vqf["chosen_on_all"])
