"""The progress view on a database with known figures: trends per finger and per joint."""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg

from assessment.storage import Database
from glove.hand_model.joints import DIGIT_JOINTS, JOINT_NAMES
from glove.hardware.device import GloveInfo
from glove.hardware.layouts import layout_segments

# Three sessions whose active range grows: joint j of session s has (10 + j + 5 s) degrees.
N_SESSIONS = 3


def arom_deg(session: int, joint: str) -> float:
    return 10.0 + JOINT_NAMES.index(joint) + 5.0 * session


def seed_sessions(db_path, name: str = "Trend Patient") -> int:
    glove = GloveInfo("SEED-1", "test", "full", layout_segments("full"), 100.0)
    with Database.open(db_path) as db:
        pid = db.add_patient(name)
        for s in range(N_SESSIONS):
            sid = db.start_session(pid, glove, "range_of_motion")
            for joint in JOINT_NAMES:
                db.add_metric(sid, "arom_rad", float(np.radians(arom_deg(s, joint))), "rad", subject=joint)
            db.set_status(sid, "complete")
    return pid


def plotted(view) -> dict[str, np.ndarray]:
    return {item.name(): np.asarray(item.yData) for item in view.trend_plot.getPlotItem().listDataItems()}


def test_the_active_range_trend_is_per_finger_or_per_joint(make_window, qtbot, db_path, screenshot):
    seed_sessions(db_path)
    window = make_window()
    qtbot.waitUntil(lambda: window.start_view.patients.count() == 1, timeout=5000)
    window.start_view.patients.setCurrentRow(0)
    window.show_view(4)
    view = window.progress_view
    qtbot.waitUntil(lambda: view.table.rowCount() == N_SESSIONS, timeout=5000)

    # The joint choice only applies to the active range.
    assert not view.joint_combo.isEnabled()
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("arom"))
    assert view.joint_combo.isEnabled() and view.joint_combo.count() == 1 + len(JOINT_NAMES)

    # Each finger: the mean of its flexion joints.
    curves = plotted(view)
    assert set(curves) == set(DIGIT_JOINTS)
    flex = [j for j in DIGIT_JOINTS["ring"] if j.endswith("_flex")]
    np.testing.assert_allclose(curves["ring"], [np.mean([arom_deg(s, j) for j in flex]) for s in range(N_SESSIONS)])

    # Any one of the 20 joints, abduction included, in degrees.
    for joint in ("thumb_tmc_abd", "middle_pip_flex", "little_dip_flex"):
        view.joint_combo.setCurrentIndex(view.joint_combo.findData(joint))
        curves = plotted(view)
        assert list(curves) == [view.joint_combo.currentText()], curves
        np.testing.assert_allclose(curves[view.joint_combo.currentText()],
                                   [arom_deg(s, joint) for s in range(N_SESSIONS)],
                                   rtol=1e-6)
    assert view.trend_plot.getPlotItem().getAxis("left").labelText == "°"
    screenshot(window, "5-progress-joint-trend")

    # Another trend ignores the joint chosen.
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("tam"))
    assert not view.joint_combo.isEnabled()


def test_the_progress_view_reads_like_the_report(make_window, qtbot, db_path, screenshot):
    """Six seeded sessions over five weeks: dates, layout, success with its interval, quality, estimated values
    hollow and named, the success interval and a joint's normal range on the trend, reasons in the detail."""
    from tests.assessment import report_seed as seed

    seed.seed(db_path)
    window = make_window()
    qtbot.waitUntil(lambda: window.start_view.patients.count() == 1, timeout=5000)
    window.start_view.patients.setCurrentRow(0)
    window.show_view(4)
    view = window.progress_view
    n = len(seed.DAYS)
    qtbot.waitUntil(lambda: view.table.rowCount() == n, timeout=5000)
    cells = [[view.table.item(i, j).text() for j in range(view.table.columnCount())] for i in range(n)]
    from app.i18n import short_date

    # The date in the locale's short format (the time under it).
    assert [c[1].split("\n")[0] for c in cells] == [short_date(seed.session_date(s)) for s in range(n)]
    assert cells[1][2] == "fist clench\nfull glove" and cells[1][4] == "3 of 5\n23–88 %\n1 no movement"
    assert cells[2][5].startswith("~") and "estimated" in cells[2][5]
    assert "30 frames lost" in cells[3][6] and cells[2][6] == "✔ good"

    # The trend: sessions at their dates; estimated points hollow and named so.
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("tam"))
    items = view.trend_plot.getPlotItem().listDataItems()
    little = next(i for i in items if i.name().startswith("little"))
    assert "estimated" in little.name() and "estimated" not in next(i for i in items if i.name() == "index").name()
    assert "little" in view.trend_legend.text() and "hollow: estimated (not a measurement)" in view.trend_legend.text()
    np.testing.assert_allclose(little.xData, [seed.session_date(s).timestamp() for s in range(n)])
    hollow = [b.color().name() == "#ffffff" for b in little.opts["symbolBrush"]]
    assert hollow == [seed.LAYOUTS[s] == "reduced" and s > 0 for s in range(n)]
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("success"))
    assert any(isinstance(i, pg.ErrorBarItem) for i in view.trend_plot.getPlotItem().items)
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("arom"))
    view.joint_combo.setCurrentIndex(view.joint_combo.findData("index_pip_flex"))
    norms = [i for i in view.trend_plot.getPlotItem().items if isinstance(i, pg.InfiniteLine)]
    assert len(norms) == 1 and "normal arc" in norms[0].label.toPlainText()

    # The latest session in detail.
    qtbot.waitUntil(lambda: view.detail is not None and view.reps_table.rowCount() == len(seed.OUTCOMES[-1]),
                    timeout=5000)
    view.table.selectRow(2)
    qtbot.waitUntil(lambda: view.detail is not None and view.detail.info.id == view.rows[2].session_id, timeout=5000)
    assert seed.REASON in view.reps_table.item(3, 2).text()
    # Session 3 (reduced glove): each reaction time with its stored SD.
    assert view.reps_table.item(0, 3).text() == f"{seed.reaction_s(2, 0):.2f} ± {seed.REACTION_SD_S:.2f} s"
    joints = {view.joints_table.item(i, 0).text(): [view.joints_table.item(i, j).text() for j in range(4)]
              for i in range(view.joints_table.rowCount())}
    assert joints["index DIP flexion"][1].startswith("≈") and joints["index DIP flexion"][1].endswith("\nestimated")
    assert joints["index PIP flexion"][2] == view.detail.summary.joints["index_pip_flex"].describe_norm()
    assert joints["index MCP abduction"][2] == "no published norm"
    fingers = [view.fingers_table.item(i, 3).text() for i in range(view.fingers_table.rowCount())]
    assert fingers == ["fair", "fair", "fair", "poor"]
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("tam"))
    view.detail_tabs.setCurrentIndex(0)
    screenshot(window, "5-progress-report-trend")
    view.detail_tabs.setCurrentIndex(1)
    screenshot(window, "5-progress-report-repetitions")
    view.detail_tabs.setCurrentIndex(2)
    screenshot(window, "5-progress-report-joints")
