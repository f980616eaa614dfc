"""Live joints: any of the 20 joints over a scrolling window, in degrees, from the ring buffer.

Drawing is bounded whatever the stream: the timer copies only the window shown (so nothing is left to clip
to the view), the curves are thinned to one lowest and one highest sample per pixel column
(:func:`peak_decimate`, all joints in one numpy pass, the extremes of a fast movement kept), and nothing is
drawn when no new sample came. Each curve is a bare ``PlotCurveItem`` (a ``PlotDataItem``'s own downsampling
and bookkeeping cost more than its drawing, twenty times a frame), and the scene keeps no spatial index
(every curve's bounds change on every frame, so an index is rebuilt, never used). With 20 curves pyqtgraph's
own auto-range (the bounds of every curve, every frame) cost more than the drawing, so the vertical range is
set here from the samples already in hand, in steps of 10 degrees so that it does not twitch; the finite
check is skipped when the window holds no missing sample.

The time axis stands still: it reads seconds before now (0 at the right, the newest sample), and each curve
and band is drawn shifted by the newest sample's time (``setPos``) while its data keep their own times.
A scrolling axis re-made its ticks, its grid and their texts on every frame, a third of the frame's cost
under software rendering; the legend is drawn from a cached picture for the same reason. The names at the
curves' ends are spread apart vertically where they would overlap (:mod:`app.widgets.curve_labels`).

Every joint angle comes with its standard deviation (``angles_sd_rad``, carried by the ring buffer). A joint
whose SD over the window shown (its median) exceeds :data:`glove.solver.uncertainty.ESTIMATED_SD_RAD` is an
estimate, not a measurement: its curve is drawn inside a band of +/- 1 SD and its name, at the curve's end
and in the legend, says "estimated" (never the colour alone). The band is one filled polygon per joint,
thinned to at most :data:`BAND_POINTS` points a side (an SD changes slowly; the curve itself keeps every
sample), so that estimated joints cost the frame little more than measured ones.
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
from app.widgets.curve_labels import place_labels
from app.widgets.heading_status import HeadingStatusLabel
from glove.hand_model.joints import DIGIT_JOINTS, DIGITS, JOINT_INDEX, JOINT_NAMES
from glove.solver.uncertainty import is_estimated

WINDOWS_S = (5.0, 10.0, 30.0, 60.0)
# Colours differ between neighbouring curves, and every curve carries its name at its newest point (and in
# the legend), so none is told apart by colour alone. Solid pens: dashed pens over thousands of points cost
# the GUI thread hundreds of milliseconds a frame.
COLOURS = ("#1f5fbf", "#b00020", "#1b7f3b", "#a15c00", "#6a1b9a", "#00838f", "#37474f", "#ad1457")
STYLES = (Qt.PenStyle.SolidLine, Qt.PenStyle.DashLine, Qt.PenStyle.DotLine, Qt.PenStyle.DashDotLine)
BAND_POINTS = 150  # most points per side of an SD band (one per 67 ms of a 10 s window)
BAND_ALPHA = 50  # of 255: the curves stay readable through the bands
ESTIMATED = QT_TRANSLATE_NOOP("joints", "estimated")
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


def peak_decimate(t: np.ndarray, values: np.ndarray, max_points: int) -> tuple[np.ndarray, np.ndarray]:
    """At most about ``max_points`` samples of curves ``values`` (k, n) over times ``t`` (n,): where there
    are more, each run of ``ds`` samples gives its lowest and its highest value (at the run's first and last
    time), so that a curve drawn from them covers the same vertical extent per pixel column; the samples
    after the last whole run are kept as they are. Returns ``(t (m,), values (k, m))``."""
    n = t.size
    if n <= max_points or max_points < 4:
        return t, values
    ds = -(-n // (max_points // 2))  # ceil
    m = n // ds
    whole = values[:, : m * ds].reshape(values.shape[0], m, ds)
    pairs = np.empty((values.shape[0], m, 2))
    pairs[:, :, 0] = whole.min(axis=2)
    pairs[:, :, 1] = whole.max(axis=2)
    runs = t[: m * ds].reshape(m, ds)[:, [0, -1]]
    return np.r_[runs.ravel(), t[m * ds:]], np.hstack([pairs.reshape(values.shape[0], 2 * m), values[:, m * ds:]])


class _Curve(pg.PlotCurveItem):
    """A joint's curve whose bounding rectangle the view gives (every curve's extent from one numpy pass
    over the window) instead of pyqtgraph working it out from the data, with pixel padding, several times
    a frame per curve (a fifth of the live view's frame)."""

    _extent = QRectF()

    def set_extent(self, x0: float, x1: float, y0: float, y1: float) -> None:
        """The data's extent (data units), before :meth:`setData`."""
        self.prepareGeometryChange()  # the old extent repainted too
        pad_x, pad_y = 0.01 * (x1 - x0) + 1e-6, 0.02 * (y1 - y0) + 0.5  # the pen's width, in data units
        self._extent = QRectF(x0 - pad_x, y0 - pad_y, x1 - x0 + 2 * pad_x, y1 - y0 + 2 * pad_y)

    def boundingRect(self) -> QRectF:
        return self._extent


class LiveJointsView(QWidget):
    """The live joints page: the chosen joints' angles over a scrolling window, estimated ones in an SD band."""

    title = "Live joints"

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.title = self.tr("Live joints")
        self.ctx = ctx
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
        self.joint_list.setMaximumWidth(300)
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
        self.plot = pg.PlotWidget()
        self.plot.setBackground("w")
        self.plot.setLabel("left", self.tr("angle"), units="°")
        self.plot.setLabel("bottom", self.tr("time before now"), units="s")
        self.plot.showGrid(x=True, y=True, alpha=0.2)
        # No clipping to the view: the data handed over are the window shown, and pyqtgraph's clipping
        # ignores the curves' shift (setPos), so it would cut what is shown.
        self.plot.setClipToView(False)
        self.plot.scene().setItemIndexMethod(QGraphicsScene.ItemIndexMethod.NoIndex)
        self.plot.addLegend(offset=(10, 5))
        # Redrawn from a picture unless an entry changes (the curves under it change on every frame).
        self.plot.getPlotItem().legend.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
        self.plot.setMouseEnabled(x=False, y=True)
        self.plot.enableAutoRange(x=False, y=False)
        self._y_range: tuple[float, float] | None = None
        # A drag or wheel on the vertical axis is the user's range: kept until the time window changes.
        self._auto_y = True
        self.plot.getViewBox().sigRangeChangedManually.connect(self._manual_y)
        self.window_combo.currentIndexChanged.connect(self._reset_y)
        self.curves: dict[str, _Curve] = {}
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
            band_colour = pg.mkColor(colour)
            band_colour.setAlpha(BAND_ALPHA)
            band = pg.PlotCurveItem(pen=pg.mkPen(None), brush=pg.mkBrush(band_colour), fillLevel="enclosed",
                                    antialias=False)
            band.setVisible(False)
            self.plot.addItem(band)
            self.bands[name] = band
            curve = _Curve(pen=pg.mkPen(colour, width=1), name=joint_label(name), antialias=False)
            self.plot.addItem(curve)
            self.curves[name] = curve
            label = pg.TextItem(short_label(name), color=colour, anchor=(0, 0.5))
            label.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)  # moved every frame, not re-made
            self.plot.addItem(label)
            self.labels[name] = label
            self.estimated[name] = False
        self._last_written = -1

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
        if buf.written == self._last_written:
            return
        self._last_written = buf.written
        window = float(self.window_combo.currentData())
        t, a, sd = buf.latest_with_sd(int(window * 100) + 1)
        if t.size == 0:
            for curve in (*self.curves.values(), *self.bands.values()):
                curve.setData([], [])
            return
        if not self.curves:
            return
        columns = [JOINT_INDEX[name] for name in self.curves]
        # One contiguous (k, n) block: each curve gets a contiguous row, as pyqtgraph's fast path wants.
        deg = np.ascontiguousarray(np.degrees(a[:, columns]).T)
        finite = bool(np.isfinite(deg).all())
        sd_deg = np.degrees(sd[:, columns]).T
        # A joint is estimated when its typical SD over the window exceeds the threshold (or is unknown).
        typical = np.median(sd[:, columns], axis=0)  # NaN when any SD is unknown: estimated
        step = max(1, -(-t.size // BAND_POINTS))  # ceil: at most BAND_POINTS (+ the newest) a side
        now = float(t[-1])
        ends = []
        t_drawn, deg_drawn = peak_decimate(t, deg, 2 * max(1, int(self.plot.getPlotItem().getViewBox().width())))
        with np.errstate(invalid="ignore"):  # an all-NaN joint: no extent, nothing drawn
            lows, highs = np.nanmin(deg, axis=1), np.nanmax(deg, axis=1)
        for row, drawn, s_row, est, low, high, (name, curve) in zip(deg, deg_drawn, sd_deg, is_estimated(typical),
                                                                   lows, highs, self.curves.items()):
            curve.set_extent(float(t[0]), float(t[-1]), float(low), float(high))
            curve.setData(t_drawn, drawn, skipFiniteCheck=finite)
            curve.setPos(-now, 0.0)  # drawn against the still axis: seconds before now
            ends.append(float(row[-1]))
            self._mark_estimated(name, bool(est))
            if est:
                self._draw_band(name, t, row, s_row, step)
                self.bands[name].setPos(-now, 0.0)
        bands = [deg] + [np.stack([row - s_row, row + s_row]) for row, s_row, (name, _c) in
                         zip(deg, sd_deg, self.curves.items()) if self.estimated[name]]
        self._fit_y(np.vstack(bands) if len(bands) > 1 else deg)  # a band in view too
        self._fix_x()  # a name may have grown ("estimated") or the plot changed size
        place_labels(self.plot.getPlotItem().getViewBox(), list(self.labels.values()), 0.0, ends)

    def _draw_band(self, name: str, t: np.ndarray, deg: np.ndarray, sd_deg: np.ndarray, step: int) -> None:
        """The +/- 1 SD band of one joint as one closed polygon, thinned to every ``step``-th sample (the last
        sample always in)."""
        idx = np.r_[np.arange(0, t.size - 1, step), t.size - 1]
        ok = np.isfinite(deg[idx]) & np.isfinite(sd_deg[idx])
        idx = idx[ok]
        if idx.size < 2:
            self.bands[name].setData([], [])
            return
        x, y, s = t[idx], deg[idx], sd_deg[idx]
        self.bands[name].setData(np.r_[x, x[::-1]], np.r_[y + s, (y - s)[::-1]])


__all__ = ["LiveJointsView", "JOINT_NAMES", "joint_label"]
