"""Names at the ends of live curves never overlap: the layout itself, and the session and live-joints views
with curves that end together (their labels' bounding rectangles compared on the scene)."""

from __future__ import annotations

import numpy as np

from app.widgets.curve_labels import GAP_PX, spread


def test_spread_keeps_every_name_apart_in_order_and_inside_the_plot():
    rng = np.random.default_rng(3)
    for _ in range(200):
        n = int(rng.integers(1, 21))
        wanted = rng.uniform(-20.0, 420.0, n)
        heights = rng.uniform(10.0, 20.0, n)
        out = spread(wanted, heights, 0.0, 400.0)
        order = np.argsort(wanted, kind="stable")
        o, h = out[order], heights[order]
        assert np.all(np.diff(o) >= 0.5 * (h[:-1] + h[1:]) + GAP_PX - 1e-9)  # apart, and in order
        if np.sum(h) + n * GAP_PX <= 400.0:
            assert np.all(o - 0.5 * h >= -1e-9) and np.all(o + 0.5 * h <= 400.0 + 1e-9)
    # Names that do not overlap stay where their curves end.
    np.testing.assert_allclose(spread(np.array([50.0, 100.0]), 12.0, 0.0, 400.0), [50.0, 100.0])
    # Two that would, move apart symmetrically about where they were wanted.
    np.testing.assert_allclose(spread(np.array([100.0, 104.0]), 12.0, 0.0, 400.0), [95.5, 108.5])


def _overlaps(labels) -> list[tuple[int, int]]:
    rects = [label.sceneBoundingRect() for label in labels]
    return [(i, j) for i in range(len(rects)) for j in range(i + 1, len(rects)) if rects[i].intersects(rects[j])]


def test_the_session_views_curve_names_do_not_overlap_when_the_curves_end_together(make_window, qtbot):
    """"fingers" and "thumb" at the right edge: the thumb's bend ends 1 degree below the fingers'."""
    from glove.hand_model.joints import JOINT_INDEX

    window = make_window()
    window.show_view(2)
    view = window.session_view
    t = np.arange(0.0, 6.0, 0.01)
    a = np.zeros((t.size, 20))
    for name, i in JOINT_INDEX.items():
        if name.endswith("_flex"):
            a[:, i] = np.radians(40.0 + (0.0 if name.startswith("thumb") else 1.0) * np.minimum(t, 1.0))
    window.ctx.engine.angles.extend(t, a)
    window.refresh()
    qtbot.wait(50)
    window.refresh()
    labels = view.curve_labels
    assert [label.toPlainText() for label in labels] == ["fingers", "thumb"]
    assert all(label.isVisible() for label in labels)
    assert _overlaps(labels) == []
    # Each still at its curve's end: the right edge, within a label's height of the curve's last value.
    vb = view.plot.getPlotItem().getViewBox()
    per_px = vb.viewPixelSize()[1]
    for label, end in zip(labels, (41.0, 40.0)):
        assert label.pos().x() == 0.0  # the still axis: seconds before the newest sample
        assert abs(label.pos().y() - end) < label.boundingRect().height() * per_px


def test_the_live_joints_names_do_not_overlap(make_window, qtbot):
    """Twenty joints ending at four values: the names spread into a column, none over another."""
    from PySide6.QtCore import Qt

    window = make_window()
    window.show_view(3)
    view = window.live_view
    for i in range(view.joint_list.count()):
        item = view.joint_list.item(i)
        if item.data(Qt.ItemDataRole.UserRole):
            item.setCheckState(Qt.CheckState.Checked)
    assert len(view.labels) == 20
    t = np.arange(0.0, 10.0, 0.01)
    a = np.tile(np.radians(np.arange(20) // 5 * 20.0), (t.size, 1))
    window.ctx.engine.angles.extend(t, a, np.full_like(a, 0.001))
    window.refresh()
    qtbot.wait(50)
    window.refresh()
    assert _overlaps(list(view.labels.values())) == []
    # ... and every name fits left of the plot's right edge.
    scene_right = view.plot.getPlotItem().getViewBox().sceneBoundingRect().right()
    assert all(label.sceneBoundingRect().right() <= scene_right + 1.0 for label in view.labels.values())
