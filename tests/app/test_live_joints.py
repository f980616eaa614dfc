"""Live joints: a joint the glove only estimates is drawn in its +/- 1 SD band and named "estimated"."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import Qt

from app.views.live_joints import BAND_POINTS
from glove.hand_model.joints import JOINT_INDEX
from glove.solver.uncertainty import ESTIMATED_SD_RAD

JOINTS = ("index_pip_flex", "index_dip_flex")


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
    qtbot.waitUntil(lambda: view.curves["index_dip_flex"].xData is not None
                    and len(view.curves["index_dip_flex"].xData) > 200, timeout=5000)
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
    # The band is the curve +/- 1 SD (thinned): its upper edge above the curve by the SD, in degrees.
    window.ctx.engine.stop()
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=10000)
    view.refresh(window.ctx.engine.status.snapshot())
    t, a, sd = buf.latest_with_sd(int(float(view.window_combo.currentData()) * 100) + 1)
    bx, by = view.bands[dip].getData()
    n = bx.size // 2
    up = np.interp(bx[:n], t, np.degrees(a[:, JOINT_INDEX[dip]] + sd[:, JOINT_INDEX[dip]]))
    np.testing.assert_allclose(by[:n], up, atol=1e-6)
    assert n <= BAND_POINTS + 1
    screenshot(window, "4-live-joints-estimated")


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
