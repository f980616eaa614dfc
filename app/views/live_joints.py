"""Live joints: any of the 20 joints over a scrolling window, in degrees, from the ring buffer.

Drawing is bounded whatever the stream. The timer draws the samples the engine's display clock has reached
(:meth:`app.engine.engine.Engine.shown_rows`: one or two new ones a frame at 100 Hz, paced at the wall
clock's rate, while the engine delivers them 40 ms at a time), so the picture moves on every frame. The
curves and their bands are not redrawn in full each frame: they live in one picture of the plot's own pixels
that scrolls (:class:`app.widgets.scrolling_traces.ScrollingTraces`): each frame shifts it by the pixels
the newest sample moved and draws only the new segments; the whole window is drawn again (thinned to a
lowest and a highest sample per pixel column, :func:`peak_decimate`) only when the picture's geometry
changes (size, ranges, joints, a band shown). The curve and band items hold the pens, the brushes and the
legend's entries and stay empty. The scene keeps no spatial index (the picture and the labels move every
frame, so an index is rebuilt, never used). The vertical range is set here from the samples already in
hand (pyqtgraph's auto-range would bound every curve every frame), in steps of 10 degrees so that it does
not twitch (each step redraws the picture).

The time axis stands still: it reads seconds before now (0 at the right, the newest sample shown). A
scrolling axis re-made its ticks, its grid and their texts on every frame, a third of the frame's cost
under software rendering; the legend is drawn from a cached picture for the same reason. The names at the
curves' ends are spread apart vertically where they would overlap (:mod:`app.widgets.curve_labels`).

Every joint angle comes with its standard deviation (``angles_sd_rad``, carried by the ring buffer). A joint
whose SD over the window shown (its median) exceeds :data:`glove.solver.uncertainty.ESTIMATED_SD_RAD` is an
estimate, not a measurement: its curve is drawn inside a band of +/- 1 SD and its name, at the curve's end
and in the legend, says "estimated" (never the colour alone).

What is drawn is read from the ring buffer's copies: the display's pacing and thinning never change what
is recorded or stored.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QRectF, Qt
from PySide6.QtWidgets import (
    QComboBox,
    QGraphicsItem,
    QGraphicsScene,
    QHBoxLayout,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app import settings as keys
from app.context import AppContext
from app.engine import EngineConfig, StatusSnapshot
from app.plot_look import PlotLook, style_plot, style_text
from app.style import look_notifier
from app.widgets.curve_labels import place_labels
from app.widgets.heading_status import HeadingStatusLabel
from app.widgets.scrolling_traces import ScrollingTraces, peak_decimate
from glove.hand_model.joints import DIGIT_JOINTS, DIGITS, JOINT_INDEX, JOINT_NAMES
from glove.solver.uncertainty import is_estimated

WINDOWS_S = (5.0, 10.0, 30.0, 60.0)
# Colours differ between neighbouring curves, and every curve carries its name at its newest point (and in
# the legend), so none is told apart by colour alone. Solid pens: dashed pens over thousands of points cost
# the GUI thread hundreds of milliseconds a frame.
COLOURS = ("#1f5fbf", "#b00020", "#1b7f3b", "#a15c00", "#6a1b9a", "#00838f", "#37474f", "#ad1457")
STYLES = (Qt.PenStyle.SolidLine, Qt.PenStyle.DashLine, Qt.PenStyle.DotLine, Qt.PenStyle.DashDotLine)
BAND_ALPHA = 50  # of 255: the curves stay readable through the bands
ESTIMATED = QT_TRANSLATE_NOOP("joints", "estimated")
# How often (s of stream time) the window's statistics are worked out again: which joints are estimated (a
# median SD over the window) and the vertical range. Sixty times a second they cost more than the drawing
# and change a few times a minute; a sample beyond the range is clipped for at most this long.
STATS_EVERY_S = 0.1
LABELS_EVERY_S = 0.05  # the names at the curves' ends follow them 20 times a second (see _place_labels)
# The digits' names, marked for translation (context "joints"); the joints' abbreviations (MCP, PIP, DIP, CMC,
# IP) are the clinical ones in every language.
DIGIT_WORDS = {"thumb": QT_TRANSLATE_NOOP("joints", "thumb"), "index": QT_TRANSLATE_NOOP("joints", "index"),
               "middle": QT_TRANSLATE_NOOP("joints", "middle"), "ring": QT_TRANSLATE_NOOP("joints", "ring"),
               "little": QT_TRANSLATE_NOOP("joints", "little")}


def digit_word(digit: str) -> str:
    """A digit's name in the window's language (``index`` -> ``Zeigefinger``); another label as it is."""
    return QCoreApplication.translate("joints", DIGIT_WORDS[digit]) if digit in DIGIT_WORDS else digit


def joint_label(name: str) -> str:
    """``index_mcp_flex`` -> ``index MCP flexion`` (in the window's language)."""
    parts = name.split("_")
    digit, joint = digit_word(parts[0]), parts[1].upper()
    if parts[-1] == "flex":
        return QCoreApplication.translate("joints", "{digit} {joint} flexion").format(digit=digit, joint=joint)
    return QCoreApplication.translate("joints", "{digit} {joint} abduction").format(digit=digit, joint=joint)


def joint_only_label(name: str) -> str:
    """``index_mcp_flex`` -> ``MCP flexion``: a joint under its digit's heading (German digit names are long)."""
    parts = name.split("_")
    if parts[-1] == "flex":
        return QCoreApplication.translate("joints", "{joint} flexion").format(joint=parts[1].upper())
    return QCoreApplication.translate("joints", "{joint} abduction").format(joint=parts[1].upper())


def short_label(name: str) -> str:
    """``index_mcp_flex`` -> ``index MCP``; ``index_mcp_abd`` -> ``index MCP abd``."""
    parts = name.split("_")
    return f"{digit_word(parts[0])} {parts[1].upper()}" + (" abd" if parts[-1] == "abd" else "")


class _Curve(pg.PlotCurveItem):
    """A joint's curve as the legend and the scrolling picture see it: its pen, its name, no data (the
    picture draws the samples), so no bounds for the scene to work out."""

    def boundingRect(self) -> QRectF:
        return QRectF()


class LiveJointsView(QWidget):
    """The live joints page: the chosen joints' angles over a scrolling window, estimated ones in an SD band."""

    title = "Live joints"

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.title = self.tr("Live joints")
        self.ctx = ctx
        self.look = PlotLook.from_settings(ctx.settings)  # the patient's text size and contrast (app.plot_look)
        self.joint_list = QListWidget()
        self.joint_list.setAccessibleName(self.tr("joints to plot"))
        chosen = set(keys.read(ctx.settings, keys.LIVE_JOINTS))
        for digit in DIGITS:
            word = digit_word(digit)
            header = QListWidgetItem(word[:1].upper() + word[1:])
            header.setFlags(Qt.ItemFlag.NoItemFlags)
            f = header.font()
            f.setBold(True)
            header.setFont(f)
            self.joint_list.addItem(header)
            for name in DIGIT_JOINTS[digit]:
                item = QListWidgetItem("   " + joint_only_label(name))  # under its digit's heading
                item.setData(Qt.ItemDataRole.UserRole, name)
                item.setFlags(Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsUserCheckable
                              | Qt.ItemFlag.ItemIsSelectable)
                item.setCheckState(Qt.CheckState.Checked if name in chosen else Qt.CheckState.Unchecked)
                self.joint_list.addItem(item)
        self.joint_list.itemChanged.connect(self._joints_changed)
        self._size_joint_list()
        self.window_combo = QComboBox()
        for w in WINDOWS_S:
            self.window_combo.addItem(self.tr("last {seconds} s").format(seconds=f"{w:.0f}"), w)
        self.window_combo.setCurrentIndex(1)
        self.window_combo.setAccessibleName(self.tr("time window"))
        self.connect_button = QPushButton(self.tr("&Connect the glove"))
        self.connect_button.clicked.connect(self._toggle)
        ctx.engine.started.connect(self._update_button)
        ctx.engine.stopped.connect(lambda _r: self._update_button())
        self.message = QLabel("")
        self.message.setWordWrap(True)  # on two lines rather than the page scrolling sideways at 200 % text
        self.plot = pg.PlotWidget()
        self.plot.setLabel("left", self.tr("angle"), units="°")
        self.plot.setLabel("bottom", self.tr("time before now"), units="s")
        # No clipping to the view: the data handed over are the window shown, and pyqtgraph's clipping
        # ignores the curves' shift (setPos), so it would cut what is shown.
        self.plot.setClipToView(False)
        self.plot.scene().setItemIndexMethod(QGraphicsScene.ItemIndexMethod.NoIndex)
        self.plot.addLegend(offset=(10, 5))
        # Redrawn from a picture unless an entry changes (the curves under it change on every frame).
        self.plot.getPlotItem().legend.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
        style_plot(self.plot, self.look, grid=(True, True))
        look_notifier().changed.connect(self._look_changed)
        self.plot.setMouseEnabled(x=False, y=True)
        self.plot.enableAutoRange(x=False, y=False)
        self._y_range: tuple[float, float] | None = None
        # A drag or wheel on the vertical axis is the user's range: kept until the time window changes.
        self._auto_y = True
        self.plot.getViewBox().sigRangeChangedManually.connect(self._manual_y)
        self.window_combo.currentIndexChanged.connect(self._reset_y)
        self.curves: dict[str, _Curve] = {}
        # What is drawn: every curve and band in one picture that scrolls (the curve and band items above
        # hold the pens, brushes and legend entries, and stay empty).
        self.traces = ScrollingTraces()
        self.plot.addItem(self.traces, ignoreBounds=True)
        self._geometry: tuple | None = None
        top = QHBoxLayout()
        top.addWidget(self.connect_button)
        top.addWidget(QLabel(self.tr("Show:")))
        top.addWidget(self.window_combo)
        top.addWidget(self.message, 1)
        right = QVBoxLayout()
        right.addLayout(top)
        right.addWidget(self.plot, 1)
        self.heading_status = HeadingStatusLabel()  # where the headings come from (app.widgets.heading_status)
        right.addWidget(self.heading_status)
        layout = QHBoxLayout(self)
        layout.addWidget(self.joint_list)
        layout.addLayout(right, 1)
        self._last_written = -1
        self._fix_x()
        self._rebuild_curves()

    def _look_changed(self, text_scale: int, high_contrast: bool) -> None:
        """The patient changed the text size or the contrast: the plot and its curves drawn anew in it."""
        self.look = PlotLook(text_scale, high_contrast)
        self._size_joint_list()
        style_plot(self.plot, self.look, grid=(True, True))
        self._rebuild_curves()
        self._reset_y()

    def _size_joint_list(self) -> None:
        """The joint list as wide as its longest name at the window's text size (at 200 % it was squeezed to a
        few letters a name), at most 300 px times the text scale."""
        widest = self.joint_list.sizeHintForColumn(0) + 2 * self.joint_list.frameWidth()
        scroll_bar = self.joint_list.verticalScrollBar().sizeHint().width()
        self.joint_list.setMaximumWidth(int(300 * self.look.scale))
        self.joint_list.setMinimumWidth(min(widest + scroll_bar + 8, int(300 * self.look.scale)))

    def _manual_y(self, *_args) -> None:
        self._auto_y = False

    def _reset_y(self, *_args) -> None:
        self._auto_y, self._y_range, self._last_written = True, None, -1
        self._fix_x()

    def _fix_x(self) -> None:
        """The time axis for the window chosen: from ``-window`` s to now, and room right of now for the
        longest name at the curves' ends (at least 12 % of the window)."""
        window = float(self.window_combo.currentData())
        widest = max((label.boundingRect().width() for label in getattr(self, "labels", {}).values()), default=0.0)
        plot_px = self.plot.getPlotItem().getViewBox().width()
        room = widest + 8.0
        margin = max(0.12 * window, window * room / max(plot_px - room, 1.0))
        rng = (-window, margin)
        if rng != getattr(self, "_x_range", None):
            self._x_range = rng
            self.plot.setXRange(*rng, padding=0)

    def _fit_y(self, deg: np.ndarray) -> None:
        """Vertical range from the plotted samples (n, k) degrees, rounded out to 10 degrees."""
        if not self._auto_y or deg.size == 0:
            return
        lo, hi = np.nanmin(deg), np.nanmax(deg)
        if not (np.isfinite(lo) and np.isfinite(hi)):
            return
        rng = (10.0 * np.floor((lo - 3.0) / 10.0), 10.0 * np.ceil((hi + 3.0) / 10.0))
        if rng != self._y_range:
            self._y_range = rng
            self.plot.setYRange(*rng, padding=0)

    def selected(self) -> list[str]:
        out = []
        for i in range(self.joint_list.count()):
            item = self.joint_list.item(i)
            name = item.data(Qt.ItemDataRole.UserRole)
            if name and item.checkState() == Qt.CheckState.Checked:
                out.append(name)
        return out

    def _joints_changed(self, _item=None) -> None:
        keys.write(self.ctx.settings, keys.LIVE_JOINTS, self.selected())
        self._rebuild_curves()

    def _rebuild_curves(self) -> None:
        for item in (*self.curves.values(), *getattr(self, "labels", {}).values(),
                     *getattr(self, "bands", {}).values()):
            self.plot.removeItem(item)
        self.curves, self.labels, self.bands, self.estimated = {}, {}, {}, {}
        for k, name in enumerate(self.selected()):
            colour = COLOURS[k % len(COLOURS)]
            band_colour = pg.mkColor(self.look.colour(colour))
            band_colour.setAlpha(BAND_ALPHA)
            band = pg.PlotCurveItem(pen=pg.mkPen(None), brush=pg.mkBrush(band_colour), fillLevel="enclosed",
                                    antialias=False)
            band.setVisible(False)
            self.plot.addItem(band)
            self.bands[name] = band
            # 1 px solid pens at every text size and in high contrast (dark colours there): a wider or dashed
            # line costs twenty curves' frame tens of ms (app.plot_look.LIVE_WIDTH_MOST); the names at the
            # curves' ends, bold and large, tell them apart.
            curve = _Curve(pen=self.look.series_pen(colour, k, styled=False, most_px=1.0), name=joint_label(name),
                           antialias=False)
            self.plot.addItem(curve)
            self.curves[name] = curve
            label = pg.TextItem(short_label(name), anchor=(0, 0.5))
            style_text(label, self.look, colour)
            label.setVisible(False)  # until its curve has an end to stand at (place_labels)
            label.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)  # moved every frame, not re-made
            self.plot.addItem(label)
            self.labels[name] = label
            self.estimated[name] = False
        # The legend's entries are painted from pictures too: the scrolling curves under them repaint their
        # region on every frame, and drawing twenty names' text each time cost more than the curves.
        legend = self.plot.getPlotItem().legend
        for sample, entry in (legend.items if legend is not None else ()):
            sample.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
            entry.item.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
        self._last_written, self._label_px, self._label_t, self._stats_t = -1, None, -np.inf, -np.inf

    def _mark_estimated(self, name: str, estimated: bool) -> None:
        """Name a joint "estimated" (end label, legend) and show its band, or name it plainly."""
        if self.estimated.get(name) == estimated:
            return
        self.estimated[name] = estimated
        word = QCoreApplication.translate("joints", ESTIMATED)
        suffix = " (" + self.tr("{estimated}, band ±1 SD").format(estimated=word) + ")" if estimated else ""
        self.labels[name].setText(short_label(name) + (f" ({word})" if estimated else ""))
        legend = self.plot.getPlotItem().legend
        if legend is not None:
            entry = legend.getLabel(self.curves[name])
            if entry is not None:
                entry.setText(joint_label(name) + suffix)
        self.bands[name].setVisible(estimated)

    def _toggle(self) -> None:
        engine = self.ctx.engine
        if engine.running:
            engine.stop()
        else:
            engine.start(EngineConfig(self.ctx.source_url(reps=40), hand=self.ctx.hand()))

    def _update_button(self) -> None:
        self.connect_button.setText(self.tr("&Disconnect") if self.ctx.engine.running
                                    else self.tr("&Connect the glove"))

    def refresh(self, snap: StatusSnapshot) -> None:
        if snap.link == "connected" and snap.frames and not snap.has_angles:
            self.message.setText(self.tr("⚠ No joint angles: the joint solver is not installed."))
        elif snap.frames and not snap.aligned:
            self.message.setText(self.tr("Keep the hand flat and still: finding the reference pose…"))
        elif not self.ctx.engine.running and self.ctx.engine.angles.written == 0:
            self.message.setText(self.tr("Connect the glove to see its joints."))
        else:
            self.message.setText("")
        self.heading_status.set_status(snap.orientation_status, snap.sensor_segments)
        buf = self.ctx.engine.angles
        vb = self.plot.getPlotItem().getViewBox()
        end = self.ctx.engine.shown_rows()  # the samples the display clock has reached (display only)
        geometry = (vb.width(), vb.height(), tuple(vb.viewRange()[1]))
        if end == self._last_written and geometry == self._geometry:
            return
        new_rows = end - self._last_written if 0 <= self._last_written <= end else end
        self._last_written = end
        window = float(self.window_combo.currentData())
        t, a, sd = buf.latest_with_sd(int(window * 100) + 1, end=end)
        if t.size == 0 or not self.curves:
            self._geometry = None
            self.traces.show(t[:0], np.zeros((0, 0)), [], None, [], [], window, (0.0, 1.0), (0.0, 1.0), (0, 0), 0)
            return
        columns = [JOINT_INDEX[name] for name in self.curves]
        deg = np.degrees(a[:, columns]).T  # (k, n)
        sd_deg = np.degrees(sd[:, columns]).T
        if (new_rows >= t.size or geometry != self._geometry or not t[-1] - self._stats_t < STATS_EVERY_S
                or t[-1] < self._stats_t):
            self._window_stats(deg, sd_deg, sd[:, columns])
            self._stats_t = float(t[-1])
        banded = [self.estimated[name] for name in self.curves]
        x_range, y_range = vb.viewRange()
        self._geometry = (vb.width(), vb.height(), tuple(y_range))
        self.traces.show(t, deg, [c.opts["pen"] for c in self.curves.values()], sd_deg,
                         [b.opts["brush"] for b in self.bands.values()], banded, window, tuple(x_range),
                         tuple(y_range), (vb.width(), vb.height()), new_rows, self.plot.backgroundBrush().color())
        # Once stopped, at the newest sample at once.
        self._place_labels(vb, float(t[-1]) if self.ctx.engine.running else np.inf, [float(row[-1]) for row in deg])

    def _window_stats(self, deg: np.ndarray, sd_deg: np.ndarray, sd_rad: np.ndarray) -> None:
        """Which joints are estimates, and the ranges, from the window's samples ``deg`` (k, n) and their SDs
        ``sd_deg`` (k, n) degrees, ``sd_rad`` (n, k) radians."""
        # A joint is estimated when its typical SD over the window exceeds the threshold (or is unknown).
        typical = np.median(sd_rad, axis=0)  # NaN when any SD is unknown: estimated
        for name, est in zip(self.curves, is_estimated(typical)):
            self._mark_estimated(name, bool(est))
        banded = [self.estimated[name] for name in self.curves]
        bands = [deg] + [np.stack([row - s_row, row + s_row]) for row, s_row, on in zip(deg, sd_deg, banded) if on]
        self._fit_y(np.vstack(bands) if len(bands) > 1 else deg)  # a band in view too
        self._fix_x()  # a name may have grown ("estimated") or the plot changed size

    def _place_labels(self, vb, t_s: float, ends: list[float]) -> None:
        """The names at the curves' ends (newest sample at stream time ``t_s``), moved at most every
        :data:`LABELS_EVERY_S` and only when an end moved by a pixel or more: moving twenty labels costs the
        scene more than drawing the curves (2-3 ms a frame), and a name a frame or two behind its curve's
        end is not seen."""
        px = np.round(np.asarray(ends) / (vb.viewPixelSize()[1] or 1.0))
        if self._label_px is not None and self._label_px.shape == px.shape and (
                0.0 <= t_s - self._label_t < LABELS_EVERY_S
                or np.array_equal(np.nan_to_num(px, nan=-1e9), np.nan_to_num(self._label_px, nan=-1e9))):
            return
        self._label_px, self._label_t = px, t_s
        place_labels(vb, list(self.labels.values()), 0.0, ends)


__all__ = ["LiveJointsView", "JOINT_NAMES", "joint_label", "peak_decimate"]
