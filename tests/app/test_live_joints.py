"""Live joints: a joint the glove only estimates is drawn in its +/- 1 SD band and named "estimated"; the
scrolling picture draws the newest sample and what was measured, and drawing never changes the ring buffer."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QPointF, Qt

from glove.hand_model.joints import JOINT_INDEX
from glove.solver.uncertainty import ESTIMATED_SD_RAD

JOINTS = ("index_pip_flex", "index_dip_flex")


def drawn(view, name: str, t_s: float, angles_rad) -> bool:
    """The curve of joint ``name`` passes within a pixel of its sample (``t_s``, ``angles_rad`` (20,))."""
    colour = view.curves[name].opts["pen"].color().rgb() & 0xFFFFFF
    near = view.traces.colours_at(t_s, float(np.degrees(angles_rad[JOINT_INDEX[name]])), 1)
    return colour in {c & 0xFFFFFF for c in near if c >> 24 == 0xFF}


def choose(view, names) -> None:
    for i in range(view.joint_list.count()):
        item = view.joint_list.item(i)
        name = item.data(Qt.ItemDataRole.UserRole)
        if name:
            item.setCheckState(Qt.CheckState.Checked if name in names else Qt.CheckState.Unchecked)


@pytest.mark.slow  # about 11 s under xvfb (measured with --durations=10)
def test_estimated_joints_get_a_band_and_say_so(make_window, qtbot, screenshot):
    window = make_window(sim_speed="1")  # the full glove: PIPs measured, DIPs from the coupling
    window.show_view(3)
    view = window.live_view
    choose(view, JOINTS)
    assert list(view.curves) == list(JOINTS)
    view._toggle()
    buf = window.ctx.engine.angles
    qtbot.waitUntil(lambda: buf.written > 400, timeout=20000)
    qtbot.waitUntil(lambda: view._last_written > 200, timeout=5000)
    pip, dip = JOINTS
    _, _, sd = buf.latest_with_sd()
    # The pipeline's own SDs: the PIP measured, the DIP an estimate.
    assert np.median(sd[:, JOINT_INDEX[pip]]) < ESTIMATED_SD_RAD < np.median(sd[:, JOINT_INDEX[dip]])
    assert view.estimated == {pip: False, dip: True}
    assert view.labels[dip].toPlainText().endswith("(estimated)") and "estimated" not in view.labels[pip].toPlainText()
    legend = view.plot.getPlotItem().legend
    assert "estimated" in legend.getLabel(view.curves[dip]).text
    assert "estimated" not in legend.getLabel(view.curves[pip]).text
    assert view.bands[dip].isVisible() and not view.bands[pip].isVisible()
    # Stopped: the newest sample is drawn, on the curve's own pixel, inside the DIP's band (the band's
    # colour blended under it a little above the curve by its SD).
    window.ctx.engine.stop()
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=10000)
    view.refresh(window.ctx.engine.status.snapshot())
    assert view._last_written == buf.written
    t, a, sd = buf.latest_with_sd(1)
    for name in JOINTS:
        assert drawn(view, name, t[-1], a[-1]), name
    above = np.degrees(a[-1, JOINT_INDEX[dip]] + 0.5 * sd[-1, JOINT_INDEX[dip]])
    (band,) = view.traces.colours_at(t[-1] - 0.05, above, 0)
    ends = np.degrees(a[-1, [JOINT_INDEX[n] for n in JOINTS]])
    free = max((view._y_range[0] + 1.0, view._y_range[1] - 1.0), key=lambda y: np.abs(ends - y).min())
    (plain,) = view.traces.colours_at(t[-1] - 0.05, free, 0)
    assert plain == view.plot.backgroundBrush().color().rgba()  # far from both curves: the plot's background
    assert band != plain and band & 0xFFFFFF not in {view.curves[n].opts["pen"].color().rgb() & 0xFFFFFF
                                                    for n in JOINTS}  # the band's translucent fill
    screenshot(window, "4-live-joints-estimated")


def test_the_scrolling_picture_draws_every_newest_sample_and_leaves_the_ring_buffer_alone(make_window, qtbot):
    """Without a stream: samples written a frame's worth at a time, each frame draws the newest sample where it
    belongs (incrementally, not the whole window again), and the buffer's rows stay as written."""
    window = make_window()
    window.timer.stop()
    window.show_view(3)
    view = window.live_view
    choose(view, JOINTS)
    buf = window.ctx.engine.angles
    rng = np.random.default_rng(3)
    written = []

    def write(n: int) -> None:
        t0 = len(written) * 0.01
        t = t0 + np.arange(n) * 0.01
        base = np.where(np.arange(20) % 2 == 0, 20.0, 70.0)  # the two joints' curves apart (none drawn over the other)
        a = np.radians(base + np.cumsum(rng.normal(0, 0.5, (n, 20)), axis=0) + 5 * np.sin(t)[:, None])
        buf.extend(t, a, np.full_like(a, 0.01))
        written.extend(zip(t, a))

    write(800)
    view.refresh(window.ctx.engine.status.snapshot())
    full = view.traces.full_redraws
    for k in range(40):
        write(1 + k % 2)
        view.refresh(window.ctx.engine.status.snapshot())
        assert view._last_written == buf.written  # the engine stopped: the newest sample shown
        t, a = buf.latest(1)
        for name in JOINTS:
            assert drawn(view, name, t[-1], a[-1]), (k, name)
    assert view.traces.full_redraws - full <= 2  # a frame draws its new segments (the range may step once)
    # Fifteen seconds more, a quarter of a second a frame: the picture's ring of columns goes round more
    # than once (more than the 10 s window), and every newest sample is still drawn where it belongs.
    bases = set()
    for k in range(60):
        write(25)
        view.refresh(window.ctx.engine.status.snapshot())
        bases.add(view.traces._base)
        t, a = buf.latest(1)
        for name in JOINTS:
            assert drawn(view, name, t[-1], a[-1]), (k, name)
    assert len(bases) > 1
    # What reaches the screen: the ring painted in its two parts, the newest samples at their places on the
    # still axis, and samples every half second of most of the window before them.
    shot = view.plot.grab().toImage()
    vb = view.plot.getPlotItem().getViewBox()
    t_all, a_all = buf.latest()
    assert view.traces._left_col != view.traces._base  # the window's left edge is not the image's: two parts
    for back_s in np.arange(0.1, 7.0, 0.5):  # (at 0 s the name at the end begins; the legend is at 8-10 s)
        i = t_all.size - 1 - int(round(back_s * 100))
        for name in JOINTS:
            where = vb.mapViewToDevice(QPointF(-back_s, float(np.degrees(a_all[i, JOINT_INDEX[name]]))))
            colour = view.curves[name].opts["pen"].color().rgb() & 0xFFFFFF
            near = {shot.pixel(int(where.x()) + dx, int(where.y()) + dy) & 0xFFFFFF
                    for dx in range(-2, 3) for dy in range(-2, 3)}
            assert colour in near, (back_s, name)
    t, a = buf.latest()
    np.testing.assert_array_equal(t, [w[0] for w in written][-t.size:])
    np.testing.assert_array_equal(a, np.array([w[1] for w in written])[-t.size:])


def test_peak_decimation_keeps_every_extreme_and_bounds_the_points():
    from app.views.live_joints import peak_decimate

    rng = np.random.default_rng(5)
    t = np.arange(6001) * 0.01  # a 60 s window at 100 Hz
    values = np.cumsum(rng.normal(size=(3, t.size)), axis=1)
    values[1, 1234] = 500.0  # a one-sample spike must survive
    td, vd = peak_decimate(t, values, 1800)
    assert td.size == vd.shape[1] <= 1800
    np.testing.assert_allclose(vd.max(axis=1), values.max(axis=1))
    np.testing.assert_allclose(vd.min(axis=1), values.min(axis=1))
    assert np.all(np.diff(td) >= 0) and td[0] == t[0] and td[-1] == t[-1]
    # Few samples: untouched.
    same_t, same_v = peak_decimate(t[:500], values[:, :500], 1800)
    np.testing.assert_array_equal(same_t, t[:500])
    np.testing.assert_array_equal(same_v, values[:, :500])
