"""Progress, for the therapist: a patient's sessions over time, trends, and any session in detail.

Every figure comes from :mod:`assessment.summaries` (the same as ``history`` and the PDF report). The
sessions table gives each session's date, glove layout, success with its 95 % Wilson interval (repetitions
with no movement counted apart) and data quality; the trend is plotted against the sessions' dates, with
the success interval as error bars, the normal range beside a joint's active range, and estimated values
hollow and named so in the legend (never told by colour alone). The detail shows a session's repetitions
with why each failed one failed, each joint's active range beside its normal range and each finger's TAM,
grade and norm, and replays the recorded joint angles in the 3D hand (a slider, or Play), drawn as the hand
the session measured.

Trends are per hand (the hand combo above the trend: the affected hand first): a left and a right hand are
never one line. The trend's legend and a session's detail say which norm the TAMs were taken against ("norm:
the unaffected right hand, session 12" or the published norm).

The history and a session's recorded curves are read in background jobs.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QDateTime, Qt, QTimer, QTimeZone
from PySide6.QtWidgets import (
    QAbstractItemView,
    QComboBox,
    QFileDialog,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QSlider,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from app import data
from app.background import run_in_background
from app.context import AppContext
from app.engine import StatusSnapshot
from app.i18n import current_language, number
from app.plot_look import TICK_PT, PlotLook, style_plot
from app.style import look_notifier
from app.views.live_joints import digit_word, joint_label
from app.views.session import closing_deg
from app.widgets.adherence_table import AdherenceTable
from app.widgets.hand3d import Hand3DView
from assessment.metrics.norms import joint_norms
from assessment.report import gesture_words
from assessment.summaries import (
    TRENDS,
    SessionSummary,
    describe_angle,
    describe_game,
    describe_grade,
    describe_norm_source,
    describe_outcome,
    describe_success,
    hands_of,
    trend_series,
)
from glove.hand_model.joints import FINGERS, JOINT_NAMES

# Words marked here are translated where shown (context "ProgressView", :func:`_tr`).
STATUS_MARKS = {"complete": "✔ " + QT_TRANSLATE_NOOP("ProgressView", "complete"),
                "incomplete": "■ " + QT_TRANSLATE_NOOP("ProgressView", "incomplete"),
                "failed": "✖ " + QT_TRANSLATE_NOOP("ProgressView", "failed"),
                "recording": "● " + QT_TRANSLATE_NOOP("ProgressView", "recording")}
SYMBOL_MARKS = {"o": "●", "s": "■", "t": "▼", "d": "◆", "+": "✚"}  # the legend under the trend, in text
SYMBOLS = ("o", "s", "t", "d", "+")
STYLES = (Qt.PenStyle.SolidLine, Qt.PenStyle.DashLine, Qt.PenStyle.DotLine, Qt.PenStyle.DashDotLine,
          Qt.PenStyle.SolidLine)
COLOURS = ("#1f5fbf", "#b00020", "#1b7f3b", "#a15c00", "#6a1b9a")
NORM_COLOUR = "#1b7f3b"  # the norm lines and the cues' "go" lines (dashed, and named)
# Headers over two lines where that keeps a column narrow; the last column takes what is left and wraps.
SESSION_COLUMNS = (
    "#",
    QT_TRANSLATE_NOOP("ProgressView", "Date\n(UTC)"),
    QT_TRANSLATE_NOOP("ProgressView", "Exercise\n(hand, glove)"),
    QT_TRANSLATE_NOOP("ProgressView", "Status"),
    QT_TRANSLATE_NOOP("ProgressView", "Reached\n(95 % CI)"),
    QT_TRANSLATE_NOOP("ProgressView", "TAM\n%"),
    QT_TRANSLATE_NOOP("ProgressView", "Data\nquality"),
)
REP_COLUMNS = (
    QT_TRANSLATE_NOOP("ProgressView", "Rep"),
    QT_TRANSLATE_NOOP("ProgressView", "Gesture"),
    QT_TRANSLATE_NOOP("ProgressView", "Outcome"),
    QT_TRANSLATE_NOOP("ProgressView", "Reaction\n(s)"),
    QT_TRANSLATE_NOOP("ProgressView", "Go at\n(s)"),
    QT_TRANSLATE_NOOP("ProgressView", "Onset\n(s)"),
    QT_TRANSLATE_NOOP("ProgressView", "Peak\n(s)"),
)


def _angle_cell(v) -> str:
    r"""An angle in a narrow table cell: ``"72 ± 2°"``, an estimate on two lines (``"≈72 ± 9°\nestimated"``), so
    its row is as tall as its text whatever width the column is given (the words of :func:`describe_angle`)."""
    text = describe_angle(v)
    if text == "-" or v is None:
        return text
    x, sd = number(np.degrees(v.value), 0), None if v.sd is None else number(np.degrees(v.sd), 0)
    if sd is None:
        return f"{x}°\n" + _tr("SD not recorded")
    return f"≈{x} ± {sd}°\n" + _tr("estimated") if v.estimated else f"{x} ± {sd}°"


JOINT_COLUMNS = (
    QT_TRANSLATE_NOOP("ProgressView", "Joint"),
    QT_TRANSLATE_NOOP("ProgressView", "Active range\n(± 1 SD)"),
    QT_TRANSLATE_NOOP("ProgressView", "Normal active\nrange (°)"),
    QT_TRANSLATE_NOOP("ProgressView", "Of normal\narc"),
)
FINGER_COLUMNS = (
    QT_TRANSLATE_NOOP("ProgressView", "Finger"),
    QT_TRANSLATE_NOOP("ProgressView", "TAM (± 1 SD)"),
    QT_TRANSLATE_NOOP("ProgressView", "Of\nnorm"),
    QT_TRANSLATE_NOOP("ProgressView", "ASSH grade"),
    QT_TRANSLATE_NOOP("ProgressView", "Norm used"),
)


def _reaction_cell(v, fallback_s) -> str:
    r"""A reaction time with its SD when stored (``"0.42 ± 0.03 s"``; an estimate ``"≈0.42 ± 0.30 s\nestimated"``),
    else the onset minus the cue, s."""
    if v is None or v.sd is None:
        return _fmt(v.value if v is not None else fallback_s, 2)
    text = f"{number(v.value, 2)} ± {number(v.sd, 2)} s"
    return f"≈{text}\n" + _tr("estimated") if v.estimated else text


ESTIMATED_NOTE = QT_TRANSLATE_NOOP("ProgressView", "hollow: estimated")
# The shipped protocols in a few words, for the narrow table cells (their titles are sentences).
EXERCISE_WORDS = {"fist_clench": QT_TRANSLATE_NOOP("ProgressView", "fist clench"),
                  "index_point": QT_TRANSLATE_NOOP("ProgressView", "index point"),
                  "range_of_motion": QT_TRANSLATE_NOOP("ProgressView", "range of motion")}


def _tr(text: str) -> str:
    """``text`` (marked in context ``ProgressView``) in the window's language."""
    return QCoreApplication.translate("ProgressView", text)


def _status(status: str) -> str:
    """A session's status: its mark and its word, translated (an unknown status as stored)."""
    mark = STATUS_MARKS.get(status)
    return mark[:2] + _tr(mark[2:]) if mark else status


def _fmt(x, digits=1) -> str:
    return "—" if x is None or not np.isfinite(x) else number(x, digits)


def _when(iso_utc: str, sep: str = "\n") -> str:
    """A stored UTC time (ISO 8601) as the locale writes a short date and time, in UTC as the table says."""
    when = QDateTime.fromString(iso_utc[:19], "yyyy-MM-ddTHH:mm:ss")
    when.setTimeZone(QTimeZone.utc())
    from PySide6.QtCore import QLocale

    locale = QLocale()
    return (locale.toString(when.date(), QLocale.FormatType.ShortFormat) + sep
            + locale.toString(when.time(), QLocale.FormatType.ShortFormat))


class ProgressView(QWidget):
    """The progress page: a patient's sessions, their trends, and one session in detail with its replay."""

    title = "Progress"

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.title = self.tr("Progress")
        self.ctx = ctx
        self.rows: list[SessionSummary] = []
        self.detail: data.SessionDetail | None = None
        self.heading = QLabel(self.tr("Progress"))
        self.heading.setObjectName("heading")
        self.message = QLabel("")
        self.message.setWordWrap(True)
        self.reload_button = QPushButton(self.tr("&Reload"))
        self.reload_button.clicked.connect(self.reload)
        self.export_button = QPushButton(self.tr("&Export session…"))
        self.export_button.clicked.connect(self.export_session)
        self.report_button = QPushButton(self.tr("PDF &report…"))
        self.report_button.clicked.connect(self.write_report)
        top = QHBoxLayout()
        top.addWidget(self.heading)
        top.addStretch(1)
        for b in (self.reload_button, self.export_button, self.report_button):
            top.addWidget(b)

        self.table = QTableWidget(0, len(SESSION_COLUMNS))
        self.table.setHorizontalHeaderLabels([_tr(c) for c in SESSION_COLUMNS])
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.verticalHeader().setVisible(False)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setSectionResizeMode(len(SESSION_COLUMNS) - 1, QHeaderView.ResizeMode.Stretch)
        self.table.setWordWrap(True)
        self.table.setAccessibleName(self.tr("sessions"))
        self.table.itemSelectionChanged.connect(self._session_selected)

        self.trend_combo = QComboBox()
        for key, (title, unit) in TRENDS.items():
            title, unit = QCoreApplication.translate("summaries", title), QCoreApplication.translate("summaries", unit)
            self.trend_combo.addItem(f"{title}" + (f" ({unit})" if unit else ""), key)
        self.trend_combo.setAccessibleName(self.tr("trend"))
        # Narrow enough that the sessions table keeps every column, data quality included, in view.
        self.trend_combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.trend_combo.setMinimumContentsLength(24)
        self.trend_combo.currentIndexChanged.connect(self._plot_trend)
        # Active range per finger (the mean of its flexion joints) or of any one of the 20 joints.
        self.joint_combo = QComboBox()
        self.joint_combo.addItem(self.tr("Each finger (mean of its flexion joints)"), None)
        for name in JOINT_NAMES:
            self.joint_combo.addItem(joint_label(name), name)
        self.joint_combo.setAccessibleName(self.tr("joint of the active range trend"))
        self.joint_combo.currentIndexChanged.connect(self._plot_trend)
        self.joint_combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.joint_combo.setMinimumContentsLength(16)
        self.joint_label = QLabel(self.tr("&Joint:"))
        self.joint_label.setContentsMargins(4, 0, 0, 0)  # the J's hook stays clear of the splitter
        self.joint_label.setBuddy(self.joint_combo)
        # Which hand's trend: one line per hand, never one through both.
        self.hand_combo = QComboBox()
        self.hand_combo.setAccessibleName(self.tr("hand of the trend"))
        self.hand_combo.currentIndexChanged.connect(self._plot_trend)
        self.hand_label = QLabel(self.tr("Han&d:"))
        self.hand_label.setContentsMargins(4, 0, 0, 0)
        self.hand_label.setBuddy(self.hand_combo)
        # Sessions at their dates (UTC, as the table and the report give them).
        self.look = PlotLook.from_settings(ctx.settings)  # the patient's text size and contrast (app.plot_look)
        self.trend_plot = pg.PlotWidget(axisItems={"bottom": pg.DateAxisItem(orientation="bottom", utcOffset=0)})
        self.trend_plot.setLabel("bottom", self.tr("session date"))
        style_plot(self.trend_plot, self.look)
        # The legend under the plot, in words and symbols: inside, it hid the points of so small a plot.
        self.trend_legend = QLabel("")
        self.trend_legend.setWordWrap(True)
        self.trend_legend.setTextFormat(Qt.TextFormat.RichText)
        self.trend_legend.setAccessibleName(self.tr("trend legend"))
        trend_box = QVBoxLayout()
        trend_box.addWidget(self.trend_combo)
        hand_row = QHBoxLayout()
        hand_row.addWidget(self.hand_label)
        hand_row.addWidget(self.hand_combo, 1)
        trend_box.addLayout(hand_row)
        joint_row = QHBoxLayout()
        joint_row.addWidget(self.joint_label)
        joint_row.addWidget(self.joint_combo, 1)
        trend_box.addLayout(joint_row)
        trend_box.addWidget(self.trend_plot, 1)
        trend_box.addWidget(self.trend_legend)
        trend_w = QWidget()
        trend_w.setLayout(trend_box)

        # --- detail ---
        self.detail_label = QLabel(self.tr("Choose a session above to see it in detail."))
        self.detail_label.setWordWrap(True)
        self.reps_table = QTableWidget(0, len(REP_COLUMNS))
        self.reps_table.setHorizontalHeaderLabels([_tr(c) for c in REP_COLUMNS])
        self.reps_table.verticalHeader().setVisible(False)
        self.reps_table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.reps_table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.reps_table.horizontalHeader().setSectionResizeMode(2, QHeaderView.ResizeMode.Stretch)
        self.reps_table.setWordWrap(True)
        self.reps_table.setAccessibleName(self.tr("repetitions"))
        self.joints_table = self._detail_table(JOINT_COLUMNS, self.tr("active range per joint"), stretch=0)
        self.fingers_table = self._detail_table(FINGER_COLUMNS, self.tr("total active motion per finger"), stretch=4)
        self.curve_plot = pg.PlotWidget()
        self.curve_plot.setLabel("left", self.tr("flexion"), units="°")
        self.curve_plot.setLabel("bottom", self.tr("time"), units="s")
        self.curve_plot.addLegend(offset=(10, 5))
        self.curve_plot.setClipToView(True)
        self.curve_plot.setDownsampling(auto=True, mode="peak")
        self.fingers_curve = self.curve_plot.plot(name=self.tr("fingers (solid)"))
        self.thumb_curve = self.curve_plot.plot(name=self.tr("thumb (dashed)"))
        self.cursor = pg.InfiniteLine(angle=90)
        self.curve_plot.addItem(self.cursor)
        self._cue_lines: list = []
        self._style_curve_plot()
        self.hand_view = Hand3DView(ctx.hand(), high_contrast=self.look.high_contrast)
        ctx.patient_changed.connect(lambda *_: self.hand_view.set_hand(ctx.hand()))  # the patient's own size
        look_notifier().changed.connect(self._look_changed)
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setAccessibleName(self.tr("replay position"))
        self.slider.valueChanged.connect(self._replay_at)
        self.play_button = QPushButton(self.tr("▶ &Play"))
        self.play_button.clicked.connect(self.toggle_play)
        self.replay_timer = QTimer(self)
        self.replay_timer.setInterval(40)
        self.replay_timer.timeout.connect(self._replay_step)
        replay_row = QHBoxLayout()
        replay_row.addWidget(self.play_button)
        replay_row.addWidget(self.slider, 1)
        hand_box = QVBoxLayout()
        hand_box.addWidget(self.hand_view, 1)
        hand_box.addLayout(replay_row)
        hand_w = QWidget()
        hand_w.setLayout(hand_box)
        # The sessions table keeps the whole width (every column, data quality included, in view); the trend
        # over sessions and the chosen session's figures share the tabs below it.
        self.detail_tabs = QTabWidget()
        self.detail_tabs.addTab(trend_w, self.tr("&Trend"))
        self.detail_tabs.addTab(self.reps_table, self.tr("Repetitio&ns"))
        self.detail_tabs.addTab(self.joints_table, self.tr("R&anges"))
        self.detail_tabs.addTab(self.fingers_table, self.tr("&Fingers"))
        self.detail_tabs.addTab(self.curve_plot, self.tr("&Curves"))
        self.detail_tabs.addTab(AdherenceTable(ctx), self.tr("A&dherence"))  # the home program, week by week
        for k, tip in enumerate((self.tr("each figure over the sessions, at their dates"),
                                 self.tr("the session's repetitions, with why each failed one failed"),
                                 self.tr("each joint's active range beside its normal range"),
                                 self.tr("each finger's total active motion, ASSH grade and the norm used"),
                                 self.tr("the session's recorded curves"))):
            self.detail_tabs.setTabToolTip(k, tip)
        curves_box = QVBoxLayout()
        curves_box.addWidget(self.detail_label)
        curves_box.addWidget(self.detail_tabs, 1)
        curves_w = QWidget()
        curves_w.setLayout(curves_box)
        lower = QSplitter(Qt.Orientation.Horizontal)
        lower.addWidget(curves_w)
        lower.addWidget(hand_w)
        lower.setSizes([680, 420])
        split = QSplitter(Qt.Orientation.Vertical)
        split.addWidget(self.table)
        split.addWidget(lower)
        split.setSizes([300, 450])
        layout = QVBoxLayout(self)
        layout.addLayout(top)
        layout.addWidget(self.message)
        layout.addWidget(split, 1)
        ctx.patient_changed.connect(lambda *_: self.reload())
        self._loading = False

    @staticmethod
    def _detail_table(columns, name: str, stretch: int) -> QTableWidget:
        t = QTableWidget(0, len(columns))
        t.setHorizontalHeaderLabels([_tr(c) for c in columns])
        t.verticalHeader().setVisible(False)
        t.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        t.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        t.horizontalHeader().setSectionResizeMode(stretch, QHeaderView.ResizeMode.Stretch)
        t.setWordWrap(True)
        t.setAccessibleName(name)
        return t

    # --- loading ---------------------------------------------------------------------------------------

    def shown(self) -> None:
        self.reload()

    def reload(self) -> None:
        pid = self.ctx.patient_id
        self.heading.setText(self.tr("Progress: {name}").format(name=self.ctx.patient_name) if pid is not None
                             else self.tr("Progress"))
        if pid is None:
            self._show_rows([])
            self.message.setText(self.tr("Choose a patient on the Start page."))
            return
        self._loading = True
        run_in_background(lambda: data.patient_history(self.ctx.db_path, pid), self._show_rows, self._error,
                          context=self)

    def _error(self, message: str) -> None:
        self._loading = False
        self.message.setText(f"✖ {message}")

    def _show_rows(self, rows: list[SessionSummary]) -> None:
        self._loading = False
        self.rows = rows
        selected = self.selected_session_id()
        self.table.blockSignals(True)
        self.table.setRowCount(len(rows))
        for i, r in enumerate(rows):
            tam = _fmt(r.mean_tam_percent, 0)
            if any(f.tam.estimated for f in r.fingers.values()):
                tam = f"~{tam}\n" + self.tr("estimated")
            s = r.success
            reached = (self.tr("{ok} of {n}").format(ok=s.successes, n=s.attempts)
                       + f"\n{number(100 * s.low, 0)}–{number(100 * s.high, 0)} %" if s.attempts
                       else self.tr("no movement"))
            if s.no_movement and s.attempts:
                reached += "\n" + self.tr("{n} no movement").format(n=s.no_movement)
            q = r.quality.warnings
            layout = {"full": self.tr("full glove"), "reduced": self.tr("reduced glove")}.get(
                r.layout, f"{r.layout} glove")
            cells = (str(i + 1), _when(r.info.started_utc),
                     f"{self._exercise(r.info.protocol)}\n" + (f"★ {describe_game(r)}\n" if r.game else "")
                     + (f"{r.hand_words}\n" if r.hand != "unknown" else "")
                     + layout,
                     _status(r.info.status),
                     reached, tam, ("⚠ " + "; ".join(q)) if q else "✔ " + self.tr("good"))
            for j, text in enumerate(cells):
                item = QTableWidgetItem(text)
                item.setData(Qt.ItemDataRole.UserRole, r.info.id)
                self.table.setItem(i, j, item)
        self.table.blockSignals(False)
        self.table.resizeRowsToContents()  # a long data-quality note wraps onto more lines
        warnings = sum(1 for r in rows if r.quality.warnings)
        self.message.setText("" if not rows else self._sessions(len(rows))
                             + ("; ⚠ " + self.tr("{n} with data-quality warnings").format(n=warnings)
                                if warnings else ""))
        if not rows and self.ctx.patient_id is not None:
            self.message.setText(self.tr("No sessions yet for this patient."))
        self._fill_hands(rows)
        self._plot_trend()
        ids = [r.info.id for r in rows]
        if rows:
            row = ids.index(selected) if selected in ids else len(rows) - 1
            self.table.selectRow(row)

    def _sessions(self, n: int) -> str:
        return self.tr("1 session") if n == 1 else self.tr("{n} sessions").format(n=n)

    @staticmethod
    def _exercise(protocol: str) -> str:
        """An exercise in a few words (the table's cells are narrow), translated; another protocol by its name."""
        words = EXERCISE_WORDS.get(protocol)
        return _tr(words) if words else protocol.replace("_", " ")

    def selected_session_id(self) -> int | None:
        items = self.table.selectedItems()
        return None if not items else int(items[0].data(Qt.ItemDataRole.UserRole))

    # --- trend -----------------------------------------------------------------------------------------

    def _fill_hands(self, rows: list[SessionSummary]) -> None:
        """The hands the patient's sessions measured, the affected one first; the choice kept across reloads."""
        chosen = self.hand_combo.currentData()
        self.hand_combo.blockSignals(True)
        self.hand_combo.clear()
        for h in hands_of(rows):
            words = next(r.hand_words for r in rows if r.hand == h)
            n = sum(1 for r in rows if r.hand == h)
            self.hand_combo.addItem(f"{words[0].upper()}{words[1:]}: {self._sessions(n)}", h)
        i = self.hand_combo.findData(chosen)
        self.hand_combo.setCurrentIndex(max(i, 0))
        self.hand_combo.blockSignals(False)
        self.hand_combo.setEnabled(self.hand_combo.count() > 1)
        self.hand_label.setEnabled(self.hand_combo.count() > 1)

    def trend_rows(self) -> tuple[list[SessionSummary], str | None]:
        """(the sessions of the hand chosen for the trend, that hand)."""
        hand = self.hand_combo.currentData()
        return [r for r in self.rows if hand is None or r.hand == hand], hand

    def _style_curve_plot(self) -> None:
        """The recorded curves' plot in :attr:`look`: fonts, background, the two curves' and the cursor's pens."""
        look = self.look
        style_plot(self.curve_plot, look, grid=(False, False))
        self.fingers_curve.setPen(look.pen("#1f5fbf", 2))
        self.thumb_curve.setPen(look.pen("#a15c00", 2, Qt.PenStyle.DashLine))
        self.cursor.setPen(look.pen("#444444", 1))

    def _look_changed(self, text_scale: int, high_contrast: bool) -> None:
        """The patient changed the text size or the contrast: both plots and the hand drawn anew in it."""
        self.look = PlotLook(text_scale, high_contrast)
        style_plot(self.trend_plot, self.look)
        self._style_curve_plot()
        self.hand_view.set_high_contrast(high_contrast)
        self._plot_trend()

    def _plot_trend(self) -> None:
        look = self.look
        self.trend_plot.clear()
        legend: list[str] = []
        key = str(self.trend_combo.currentData())
        title, unit = (QCoreApplication.translate("summaries", t) for t in TRENDS[key])
        per_joint = key == "arom"
        self.joint_combo.setEnabled(per_joint)
        self.joint_label.setEnabled(per_joint)
        joint = self.joint_combo.currentData() if per_joint else None
        # The combo above names the trend; the axis carries its unit (a long title was cut off).
        self.trend_plot.setLabel("left", "%" if TRENDS[key][1] == "% of normal" else (unit or title))
        self.trend_legend.setText("")
        rows, _hand = self.trend_rows()
        if not rows:
            return
        x = np.array([r.started.timestamp() for r in rows])
        top, any_estimated = 0.0, False
        estimated = self._estimated(rows, key, joint)
        for k, (label, v) in enumerate(trend_series(rows, key, joint).items()):
            ok = np.isfinite(v)
            if not ok.any():
                continue
            raw = COLOURS[k % 5]
            colour = look.colour(raw)  # its dark twin in high contrast (the pens take the normal one: look.pen)
            est = estimated.get(label, np.zeros(len(x), bool))[ok]
            # Estimated points hollow (and the legend says so): never a measurement, not by colour alone.
            brushes = [pg.mkBrush("w") if e else pg.mkBrush(colour) for e in est]
            name = joint_label(label) if joint else digit_word(label)
            if est.any():
                name += f" ({_tr(ESTIMATED_NOTE)})"
            pen = look.pen(raw, 2, STYLES[k % 5])
            self.trend_plot.plot(x[ok], v[ok], pen=pen, symbol=SYMBOLS[k % 5], symbolSize=look.symbol_size(10),
                                 symbolBrush=brushes, symbolPen=look.pen(raw, 2), name=name)
            shown = joint_label(label) if joint else digit_word(label)
            legend.append(f'<span style="color:{colour}">{SYMBOL_MARKS[SYMBOLS[k % 5]]}</span>&nbsp;{shown}')
            any_estimated = any_estimated or bool(est.any())
            top = max(top, float(np.max(v[ok])))
        if key == "success":
            # The 95 % Wilson interval of each session's success rate.
            lo = np.array([100 * r.success.low if r.success.attempts else np.nan for r in rows])
            hi = np.array([100 * r.success.high if r.success.attempts else np.nan for r in rows])
            v = trend_series(rows, key)["reached"]
            ok = np.isfinite(v)
            if ok.any():
                bars = pg.ErrorBarItem(x=x[ok], y=v[ok], top=np.maximum(0.0, hi[ok] - v[ok]),
                                       bottom=np.maximum(0.0, v[ok] - lo[ok]), beam=0.0,
                                       pen=look.pen(COLOURS[0], 1))
                self.trend_plot.addItem(bars)
                legend.append("│ " + self.tr("95 % interval"))
        jn = joint_norms().get(joint) if key == "arom" and joint is not None else None
        own = [r.joints[joint].norm for r in rows if key == "arom" and joint in r.joints
               and r.joints[joint].norm is not None and r.joints[joint].norm.source.startswith("the unaffected")]
        jn = own[-1] if own else jn  # the patient's unaffected hand, where it was measured
        if jn is not None:
            arc = float(np.degrees(jn.arc_rad))
            norm = pg.InfiniteLine(arc, angle=0, pen=look.pen(NORM_COLOUR, 1, Qt.PenStyle.DashLine),
                                   label=self.tr("normal arc {deg}°").format(deg=number(arc, 0)),
                                   labelOpts={"position": 0.1, "color": look.colour(NORM_COLOUR)})
            norm.label.setFont(look.font(TICK_PT))
            self.trend_plot.addItem(norm)
            legend.append(f'<span style="color:{look.colour(NORM_COLOUR)}">- -</span>&nbsp;'
                          + self.tr("normal arc {deg}°").format(deg=number(arc, 0))
                          + f" ({describe_norm_source(jn.source)})")
            top = max(top, arc)
        elif key == "arom" and joint is not None:
            legend.append(self.tr("no published norm for this joint"))
        if key == "tam":
            norm = pg.InfiniteLine(100.0, angle=0, pen=look.pen(NORM_COLOUR, 1, Qt.PenStyle.DashLine),
                                   label=self.tr("norm"),
                                   labelOpts={"position": 0.06, "color": look.colour(NORM_COLOUR)})
            norm.label.setFont(look.font(TICK_PT))
            self.trend_plot.addItem(norm)
            top = max(top, 100.0)
            measured = [r for r in rows if r.fingers]
            if measured:  # which norm the percentages are of: the latest session's, and the others' when not it
                used = [describe_norm_source(r.norm) for r in measured]
                others = sorted(set(used[:-1]) - {used[-1]})
                legend.append(self.tr("norm: {norm}").format(norm=used[-1]) + (
                    " " + self.tr("(earlier sessions: {norms})").format(norms="; ".join(others)) if others else ""))
        self._date_ticks(x)
        day = 86400.0
        pad = max(2 * day, 0.1 * (x.max() - x.min()))  # room for the outer dates' labels
        self.trend_plot.setXRange(x.min() - pad, x.max() + pad, padding=0)
        if key in ("tam", "arom", "success") and top > 0:  # from zero, the norm line in view
            self.trend_plot.setYRange(0.0, 1.12 * top, padding=0)
        else:
            self.trend_plot.enableAutoRange(axis="y")
        if any_estimated:
            legend.append(f"○ {_tr(ESTIMATED_NOTE)} " + self.tr("(not a measurement)"))
        self.trend_legend.setText("&nbsp;&nbsp; ".join(legend))

    def _date_ticks(self, x: np.ndarray) -> None:
        """Ticks at the sessions' dates (UTC): every session a minor tick, at most six labelled "05 Oct" ("Jan
        2027" style where the year changes; the table gives each full date)."""
        from datetime import datetime, timezone

        step = max(1, int(np.ceil(len(x) / 6)))
        major, year = [], None
        for t in x[::step]:
            d = datetime.fromtimestamp(float(t), timezone.utc)
            # Month names in the window's language (QLocale), not the C library's.
            from PySide6.QtCore import QDate, QLocale

            day = QDate(d.year, d.month, d.day)
            major.append((float(t), QLocale().toString(day, "dd MMM" if year in (None, d.year) else "MMM yyyy")))
            year = d.year
        self.trend_plot.getAxis("bottom").setTicks([major, [(float(t), "") for t in x]])

    @staticmethod
    def _estimated(rows: list[SessionSummary], key: str, joint: str | None) -> dict[str, np.ndarray]:
        """Per series label, which sessions' values are estimated (bool per session)."""
        if key == "tam":
            return {f: np.array([bool(r.fingers[f].tam.estimated) if f in r.fingers else False for r in rows])
                    for f in FINGERS}
        if key == "arom" and joint is not None:
            return {joint: np.array([bool(r.joints[joint].arom.estimated) if joint in r.joints else False
                                     for r in rows])}
        if key == "arom":
            from glove.hand_model.joints import DIGIT_JOINTS

            return {d: np.array([any(r.joints[j].arom.estimated for j in DIGIT_JOINTS[d] if j.endswith("_flex")
                                     and j in r.joints) for r in rows]) for d in DIGIT_JOINTS}
        return {}

    # --- detail ----------------------------------------------------------------------------------------

    def _session_selected(self) -> None:
        sid = self.selected_session_id()
        if sid is None:
            return
        run_in_background(lambda: data.session_detail(self.ctx.db_path, sid), self._show_detail, self._error,
                          context=self)

    def _show_detail(self, d: data.SessionDetail) -> None:
        self.detail = d
        info = d.info
        # The replay draws the hand the session measured (a session before hands had a side: a right hand).
        self.hand_view.set_hand(self.ctx.hand().with_side(info.hand if info.hand in ("left", "right") else "right"))
        duration = (self.tr("{seconds} s of joint angles").format(seconds=number(d.t_s[-1] - d.t_s[0], 0))
                    if d.t_s.size else self.tr("no joint angles recorded"))
        summary = d.summary
        q = summary.quality
        warn = q.warnings
        layout = {"full": self.tr("full glove"), "reduced": self.tr("reduced glove")}.get(
            info.layout, f"{info.layout} glove")
        self.detail_label.setText(
            self.tr("Session {id}, {when} UTC: {exercise}, {hand}, {layout} ({n} IMUs), {duration}.").format(
                id=info.id, when=_when(info.started_utc, " "), exercise=self._exercise(info.protocol),
                hand=summary.hand_words, layout=layout, n=info.glove.n_imus, duration=duration) + " "
            + (self.tr("Norm: {norm}.").format(norm=describe_norm_source(summary.norm))
                + " " if summary.fingers else "")
            + (self.tr("Game: {game}.").format(game=describe_game(summary)) + " " if summary.game else "")
            + self.tr("Success: {success}.").format(success=describe_success(summary.success)) + " "
            + self.tr("Data: {lost} frames lost, {reconnections} reconnections, {seconds} s magnetic "
                      "disturbance").format(lost=q.lost_frames, reconnections=q.reconnections,
                                            seconds=number(q.magnetic_disturbance_s, 0))
            + " " + ("⚠ " + "; ".join(warn) if warn else "✔ " + self.tr("good")))
        self.reps_table.setRowCount(len(summary.repetitions))
        marks = {"success": "✔ ", "not_successful": "✖ ", "no_movement": "○ "}
        for i, r in enumerate(summary.repetitions):
            reaction = (r.onset_s - r.cue_s) if r.onset_s is not None else None
            cells = (str(r.index + 1), gesture_words(r.gesture), marks[r.outcome] + describe_outcome(r),
                     _reaction_cell(r.metrics.get("reaction_time_s"), reaction), _fmt(r.cue_s, 1),
                     _fmt(r.onset_s, 2), _fmt(r.peak_s, 2))
            for j, text in enumerate(cells):
                self.reps_table.setItem(i, j, QTableWidgetItem(text))
        self.reps_table.resizeRowsToContents()
        self._fill(self.joints_table, [
            (joint_label(j), _angle_cell(a.arom), a.describe_norm(), _fmt(a.percent_of_normal, 0) + " %")
            for j, a in summary.joints.items()])
        self._fill(self.fingers_table, [
            (digit_word(f), _angle_cell(t.tam), _fmt(t.percent_of_normal, 0) + " %", describe_grade(t),
             describe_norm_source(t.norm_source))
            for f, t in summary.fingers.items()])
        for line in self._cue_lines:
            self.curve_plot.removeItem(line)
        self._cue_lines = []
        if d.t_s.size:
            fingers, thumb = closing_deg(d.angles_rad)
            self.fingers_curve.setData(d.t_s, fingers)
            self.thumb_curve.setData(d.t_s, thumb)
            for t, kind, payload in d.events:
                if kind == "cue" and payload.get("step") == "go":
                    line = pg.InfiniteLine(t, angle=90, pen=self.look.pen(NORM_COLOUR, 1, Qt.PenStyle.DashLine),
                                           label="go", labelOpts={"position": 0.95,
                                                                  "color": self.look.colour(NORM_COLOUR)})
                    line.label.setFont(self.look.font(TICK_PT))
                    self.curve_plot.addItem(line)
                    self._cue_lines.append(line)
            self.slider.setRange(0, d.t_s.size - 1)
            self.slider.setValue(0)
            self._replay_at(0)
        else:
            self.fingers_curve.setData([], [])
            self.thumb_curve.setData([], [])
            self.slider.setRange(0, 0)

    @staticmethod
    def _fill(table: QTableWidget, rows) -> None:
        table.setRowCount(len(rows))
        for i, cells in enumerate(rows):
            for j, text in enumerate(cells):
                table.setItem(i, j, QTableWidgetItem(text))
        table.resizeRowsToContents()

    def _replay_at(self, i: int) -> None:
        d = self.detail
        if d is None or not d.t_s.size:
            return
        i = max(0, min(int(i), d.t_s.size - 1))
        self.hand_view.set_angles(d.angles_rad[i])
        self.cursor.setValue(float(d.t_s[i]))
        self.hand_view.set_caption(self.tr("Replay: {seconds} s").format(seconds=number(d.t_s[i], 1)))

    def toggle_play(self) -> None:
        if self.replay_timer.isActive():
            self.replay_timer.stop()
            self.play_button.setText(self.tr("▶ &Play"))
        elif self.detail is not None and self.detail.t_s.size:
            if self.slider.value() >= self.slider.maximum():
                self.slider.setValue(0)
            self.replay_timer.start()
            self.play_button.setText(self.tr("■ &Pause"))

    def _replay_step(self) -> None:
        step = max(1, int(round(self.replay_timer.interval() / 1000
                                * (self.detail.info.rate_hz if self.detail else 100))))
        value = self.slider.value() + step
        if value >= self.slider.maximum():
            value = self.slider.maximum()
            self.toggle_play()
        self.slider.setValue(value)

    # --- export and report -----------------------------------------------------------------------------

    def export_session(self, out_dir: str | None = None) -> None:
        sid = self.selected_session_id()
        if sid is None:
            self.message.setText(self.tr("Choose a session to export."))
            return
        if not out_dir:
            out_dir = QFileDialog.getExistingDirectory(self, self.tr("Export the session into"))
            if not out_dir:
                return
        run_in_background(lambda: data.export_session_files(self.ctx.db_path, sid, Path(out_dir)),
                          lambda paths: self.message.setText("✔ " + self.tr("Exported: {files}").format(
                              files=", ".join(str(p.name) for p in paths.values()))),
                          self._error, context=self)

    def write_report(self, path: str | None = None) -> None:
        if self.ctx.patient_id is None:
            return
        if not path:
            path, _ = QFileDialog.getSaveFileName(self, self.tr("Save the progress report"),
                                                  f"{self.ctx.patient_name}.pdf", "PDF (*.pdf)")
            if not path:
                return
        # The report of ``glove-rehab report`` (matplotlib drawing onto its PDF backend, no Qt), in a pool
        # thread: a few seconds of drawing never hold up the window.
        name, db_path = self.ctx.patient_name, self.ctx.db_path
        self.report_button.setEnabled(False)
        self.message.setText(self.tr("Writing the report…"))

        def done(p) -> None:
            self.report_button.setEnabled(True)
            self.message.setText("✔ " + self.tr("Report written: {path}").format(path=p))

        def failed(message: str) -> None:
            self.report_button.setEnabled(True)
            self._error(self.tr("The report could not be written: {reason}").format(reason=message))

        language = current_language()  # the window's: the report reads as the view does
        run_in_background(lambda: data.write_progress_report(db_path, name, Path(path), language), done, failed,
                          context=self)

    def refresh(self, _snap: StatusSnapshot) -> None:
        pass
