"""Both hands in the window: the progress view per hand with the norm it uses."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt

from assessment.session.norms import patient_norms
from assessment.storage import Database
from tests.assessment.test_hand_of_session import store


def seed_two_hands(db_path) -> int:
    """A patient whose left hand is affected: two left sessions around one of the right (unaffected) hand."""
    with Database.open(db_path) as db:
        pid = db.add_patient("Lefty", affected_hand="left")
        store(db, pid, 0, "left", "affected", 130.0)
        right = store(db, pid, 1, "right", "unaffected", 260.0)
        store(db, pid, 2, "left", "affected", 156.0, norms=patient_norms(db, pid, "left", "affected"))
    return right


def test_the_progress_view_trends_each_hand_apart_and_says_its_norm(make_window, qtbot, db_path, screenshot):
    right = seed_two_hands(db_path)
    window = make_window()
    qtbot.waitUntil(lambda: window.start_view.patients.count() == 1, timeout=5000)
    window.start_view.patients.setCurrentRow(0)
    window.show_view(4)
    view = window.progress_view
    qtbot.waitUntil(lambda: view.table.rowCount() == 3, timeout=5000)
    assert view.table.item(0, 2).text() == "range of motion\nleft hand (affected)\nfull glove"
    assert [view.hand_combo.itemText(i) for i in range(view.hand_combo.count())] == [
        "Left hand (affected): 2 sessions", "Right hand (unaffected): 1 session"]
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("tam"))
    curves = {item.name(): np.asarray(item.yData) for item in view.trend_plot.getPlotItem().listDataItems()}
    np.testing.assert_allclose(curves["index (hollow: estimated)"], [50.0, 60.0])  # the left hand's two sessions
    legend = view.trend_legend.text()
    assert f"norm: the unaffected right hand, session {right} (earlier sessions: published norm (260 deg))" in legend
    screenshot(window, "5-progress-per-hand")
    view.hand_combo.setFocus()
    qtbot.keyClick(view.hand_combo, Qt.Key.Key_Down)  # by keyboard: the other hand
    assert view.hand_combo.currentIndex() == 1
    curves = {item.name(): np.asarray(item.yData) for item in view.trend_plot.getPlotItem().listDataItems()}
    np.testing.assert_allclose(curves["index (hollow: estimated)"], [100.0])
    assert "norm: published norm (260 deg)" in view.trend_legend.text()
    view.table.selectRow(2)
    qtbot.waitUntil(lambda: "Session 3" in view.detail_label.text(), timeout=5000)
    assert "left hand (affected)" in view.detail_label.text()
    assert f"Norm: the unaffected right hand, session {right}." in view.detail_label.text()
