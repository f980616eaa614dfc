"""``bench throughput --against REV``: ratios of the figures both sides have, and a clear error for a bad REV."""

import pytest

from glove.benchmarks.against import AgainstError, checkout, print_side_by_side, speedups


def _result(batch, p99):
    return {"imu_samples_per_s": {"batch_numba": batch},
            "pipeline": {"reduced": {"batch_frames_per_s": 2 * batch, "live_latency_ms": {"median": 1.0, "p99": p99}}}}


def test_speedups_are_better_now_over_before_for_rates_and_latencies():
    r = speedups(_result(300.0, 2.0), _result(100.0, 8.0))
    assert r["orientation batch, numba (IMU-samples/s)"] == pytest.approx(3.0)
    assert r["reduced batch (frames/s)"] == pytest.approx(3.0)
    assert r["reduced live p99 (ms)"] == pytest.approx(4.0)  # a quarter of the latency: 4x better
    assert r["reduced live median (ms)"] == pytest.approx(1.0)
    assert "full batch (frames/s)" not in r  # a figure one side lacks is left out


def test_side_by_side_prints_each_figure_with_its_ratio(capsys):
    before = {**_result(100.0, 8.0), "rev": "HEAD~1", "commit": "0123456789abcdef"}
    print_side_by_side(_result(300.0, 2.0), before)
    out = capsys.readouterr().out
    assert "HEAD~1 (0123456789)" in out
    assert "4.00x" in out and "3.00x" in out


def test_an_unknown_revision_is_refused():
    with pytest.raises(AgainstError, match="not a commit"):
        checkout("no-such-revision-anywhere")
