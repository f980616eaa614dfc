"""``bench gui`` measures what it says: the window streamed, every figure present and plausible, every
ordered pair of views switched."""

from __future__ import annotations

import pytest


@pytest.mark.slow
def test_bench_gui_reports_rates_stalls_cpu_frame_cost_and_view_switches(qapp, settings_path):
    from app.benchmarks.gui import TARGET_FRAME_MS, measure

    r = measure(seconds=1.0)
    assert r["streamed"], r
    assert r["frame_timer_hz"] >= 60.0
    names = {p.split(" -> ")[0] for p in r["view_switch"]["pairs"]}
    n_views = len(names)
    assert n_views >= 6 and {"Start", "Exercise", "Progress", "Game"} <= names  # every view of the window
    assert len(r["view_switch"]["pairs"]) == n_views * (n_views - 1)
    assert 0.0 < r["view_switch"]["median_ms"] <= r["view_switch"]["worst_ms"] < 5000.0
    for name, x in r["views"].items():
        assert x["fps"] > 5.0 and x["repaints_per_s"] > 1.0, (name, x)
        assert 0.0 < r["synthetic_frame_ms"][name][0] <= r["synthetic_frame_ms"][name][1]
        assert x["gui_cpu_percent"] <= x["process_cpu_percent"]
        assert 0.0 <= x["stall_p99_ms"] <= x["worst_stall_ms"]
        assert 0.0 < x["gui_cpu_percent"] < 100.0
        assert 0.0 < x["frame_cost_ms"] <= x["frame_cost_p95_ms"]
    # The session view's frame (curves and the hand's pose) fits the 60 Hz budget with room to spare even
    # on a loaded test machine; the twenty-curve live view is the one that does not (see the bench's notes).
    assert r["views"]["guided_session"]["frame_cost_ms"] < 3.0 * TARGET_FRAME_MS
    # The session's 3D hand is drawn while it streams (its own GL window's pictures counted apart).
    assert 1.0 < r["views"]["guided_session"]["hand_repaints_per_s"] <= 1.05 * r["frame_timer_hz"]
