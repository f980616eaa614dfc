"""The look of the plots (pyqtgraph) at the patient's text size and contrast: fonts, pens, background.

The Qt widgets follow :mod:`app.style`'s style sheet; pyqtgraph draws its axes, ticks, legends and texts
itself and ignores it. :class:`PlotLook` gives every plot of the window the same answers from the same two
settings (``UI_TEXT_SCALE``, ``UI_HIGH_CONTRAST``): tick and axis label fonts that grow with the text, line
widths that grow with it, and in high contrast black on white, thick lines and curves told apart by their
line style (and, where they have points, their markers) as well as by their names, never by colour alone.

In high contrast every colour of the normal look is drawn as its dark twin (:data:`HC_TWINS`): the app's
blue, its main curves' colour, as black, and the others as very dark colours of the same hue (each at least
9:1 against white, WCAG's AAA asks 7:1), so that a colour still adds a cue but carries none alone.
:func:`style_plot` applies a look to a ``PlotWidget`` (axes, grid, legend); the views call it once when
they build their plots and again when the patient changes the look (:func:`app.style.look_notifier`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtGui import QColor, QFont, QFontMetrics, QPen

from app.style import BASE_PT, text_scale_percent

TICK_PT = 11  # tick values at 100 % text (pyqtgraph's default is about 9 pt: too small for a patient)
AXIS_LABEL_PT = BASE_PT  # the axis' name ("angle (°)"), the size of the window's text
LEGEND_PT = 12
CURVE_LABEL_PT = BASE_PT  # a curve's name at its newest point
BACKGROUND = "#ffffff"
FOREGROUND = "#404040"  # axes and ticks on the normal look (pyqtgraph's grey is too pale on white)
HC_FOREGROUND = "#000000"
# High contrast: each colour of the normal look as black or a very dark one of its hue (contrast to white >= 9:1).
HC_TWINS = {"#1f5fbf": "#000000", "#b00020": "#7a0000", "#1b7f3b": "#004d1a", "#a15c00": "#5d3a00",
            "#6a1b9a": "#4a148c", "#00838f": "#003d40", "#37474f": "#00308f", "#ad1457": "#6a0035"}
HC_COLOURS = tuple(dict.fromkeys(HC_TWINS.values()))
# Line styles, cycled with the colours where curves are told apart (the live view's 20 joints too many for
# styles alone: their names stand at their ends).
LINE_STYLES = (Qt.PenStyle.SolidLine, Qt.PenStyle.DashLine, Qt.PenStyle.DotLine, Qt.PenStyle.DashDotLine)
HC_WIDTH_GAIN = 1.5  # high-contrast lines are half as thick again (and at least 2 px)
# Live curves (redrawn every frame) grow at most to this factor of their 100 % width: Qt's raster engine draws
# a 1 px line on a fast path and strokes any wider one, 2 curves of 1200 points costing ~1 ms at 1 px, ~20 ms
# at 2-4 px and ~40 ms at 12 px (measured offscreen: QWidget.render of a PlotWidget). So the exercise's and the game's
# thick-and-thin curves grow by half at most, keeping their 2:1, and the live view's 1 px curves stay 1 px.
LIVE_WIDTH_MOST = 1.5
HC_GRID_ALPHA = 0.45  # of the grid lines (0-1): seen on white, still behind the curves


@dataclass(frozen=True)
class PlotLook:
    """The plots' look for a text size of ``text_scale`` percent (100-200) and ``high_contrast`` or not."""

    text_scale: int = 100
    high_contrast: bool = False

    @classmethod
    def from_settings(cls, settings) -> PlotLook:
        """The look the patient chose in ``settings`` (read as :func:`app.style.apply_settings_style` does)."""
        from app import settings as keys

        return cls(text_scale_percent(keys.read(settings, keys.UI_TEXT_SCALE)),
                   bool(keys.read(settings, keys.UI_HIGH_CONTRAST)))

    @property
    def scale(self) -> float:
        """The text size as a factor (1.0-2.0)."""
        return text_scale_percent(self.text_scale) / 100.0

    def pt(self, size_pt: float) -> int:
        """A font size ``size_pt`` (pt at 100 %) at this look's text size, pt."""
        return int(round(size_pt * self.scale))

    def font(self, size_pt: float, bold: bool = False) -> QFont:
        """A font of ``size_pt`` pt (at 100 %) scaled with the text; bold always in high contrast."""
        f = QFont()
        f.setPointSize(self.pt(size_pt))
        f.setBold(bold or self.high_contrast)
        return f

    @property
    def background(self) -> str:
        return BACKGROUND

    @property
    def foreground(self) -> str:
        """Axes, ticks, their texts and the texts drawn in the plot when they carry no colour of their own."""
        return HC_FOREGROUND if self.high_contrast else FOREGROUND

    def colour(self, colour: str) -> str:
        """The colour to draw for the ``colour`` of the normal look: itself, or in high contrast its dark twin
        (:data:`HC_TWINS`; black for a colour without one: greys, white)."""
        if not self.high_contrast:
            return colour
        return HC_TWINS.get(QColor(colour).name(), HC_FOREGROUND)

    def width(self, width_px: float, most_px: float | None = None) -> float:
        """A line ``width_px`` px wide at 100 % normal, at this text size (and thicker in high contrast), px, at
        most ``most_px`` (a curve redrawn every frame: a wide line costs the frame in proportion, see
        :data:`LIVE_WIDTH_MOST`)."""
        w = width_px * self.scale
        w = max(2.0, w * HC_WIDTH_GAIN) if self.high_contrast else w
        return w if most_px is None else min(w, max(most_px, width_px))

    def pen(self, colour: str, width_px: float = 1.0, style: Qt.PenStyle = Qt.PenStyle.SolidLine,
            most_px: float | None = None) -> QPen:
        """A pen: ``colour`` (see :meth:`colour`), ``width_px`` scaled (:meth:`width`, at most ``most_px``),
        ``style``."""
        return pg.mkPen(self.colour(colour), width=self.width(width_px, most_px), style=style)

    def series_pen(self, colour: str, k: int, width_px: float = 1.0, styled: bool = True,
                   most_px: float | None = None) -> QPen:
        """The pen of the ``k``-th of several curves: in high contrast also the ``k``-th of :data:`LINE_STYLES`
        when ``styled`` (solid for the first), so that neighbours differ in more than colour. ``styled=False``
        keeps a solid pen where a dashed one costs too much to draw every frame (the names at the curves'
        ends tell them apart there)."""
        style = LINE_STYLES[k % len(LINE_STYLES)] if (styled and self.high_contrast) else Qt.PenStyle.SolidLine
        return self.pen(colour, width_px, style, most_px)

    @property
    def grid_alpha(self) -> float:
        return HC_GRID_ALPHA if self.high_contrast else 0.2

    def symbol_size(self, size_px: float) -> float:
        """A marker ``size_px`` px at 100 % normal, scaled with the text (a third bigger in high contrast)."""
        return size_px * self.scale * (1.3 if self.high_contrast else 1.0)


def _label_style(look: PlotLook, size_pt: int) -> dict[str, str]:
    return {"color": look.foreground, "font-size": f"{size_pt}pt",
            "font-weight": "bold" if look.high_contrast else "normal"}


def fit_axis_label(axis: pg.AxisItem, look: PlotLook) -> None:
    """A vertical axis' name no longer than its axis: at the look's size (:data:`AXIS_LABEL_PT` scaled) where
    it fits, else as large as fits, down to its size at 100 % text (a plot a few lines high at 200 % text cut
    "bend (°)" to "bend (")."""
    if axis.orientation not in ("left", "right") or not axis.label.isVisible():
        return
    room = axis.size().height()
    size_pt = look.pt(AXIS_LABEL_PT)
    while True:
        style = _label_style(look, size_pt)
        if style != axis.labelStyle:
            axis.labelStyle = style
            axis._updateLabel()  # noqa: SLF001 - pyqtgraph re-renders the label only through this
        if room <= 0 or size_pt <= AXIS_LABEL_PT or axis.label.boundingRect().width() <= room:
            return
        size_pt -= 1


def style_axes(plot_item: pg.PlotItem, look: PlotLook) -> None:
    """The axes of ``plot_item``: tick font, axis label font and colour, axis and text pens (the label's
    text is kept: only its style changes); a vertical axis' name kept within its height as the plot is
    resized (:func:`fit_axis_label`)."""
    tick_font = look.font(TICK_PT)
    for name in ("left", "bottom", "right", "top"):
        axis = plot_item.getAxis(name)
        axis.setPen(pg.mkPen(look.foreground, width=2 if look.high_contrast else 1))
        axis.setTextPen(look.foreground)
        axis.setTickFont(tick_font)
        # Room for the larger tick values from the start (pyqtgraph reserves it for its default font, and grows
        # it only once it has drawn them: a first picture had the axis' name over its values).
        metrics = QFontMetrics(tick_font)
        axis.setStyle(tickTextOffset=int(round(4 * look.scale)), tickLength=int(round(-5 * look.scale)),
                      tickTextHeight=metrics.height(), tickTextWidth=metrics.horizontalAdvance("-100"))
        axis.labelStyle = _label_style(look, look.pt(AXIS_LABEL_PT))
        axis._updateLabel()  # noqa: SLF001 - pyqtgraph re-renders the label only through this
        axis.picture = None
        fit_axis_label(axis, look)
        if axis.orientation in ("bottom", "top"):
            # pyqtgraph counts 80 % of the name's height, enough at its own 9 pt; at 26 pt the name covered the
            # values above it. The whole of it, with the values' height at this font.
            label_h = axis.label.boundingRect().height() if axis.label.isVisible() else 0.0
            axis.setHeight(int(np.ceil(metrics.height() + axis.style["tickTextOffset"][1] + label_h)))
    viewbox = plot_item.getViewBox()
    previous = getattr(plot_item, "_glove_rehab_fit", None)
    if previous is not None:
        viewbox.sigResized.disconnect(previous)

    def refit(*_args) -> None:
        for side in ("left", "right"):
            fit_axis_label(plot_item.getAxis(side), look)

    plot_item._glove_rehab_fit = refit  # the look's own refit; the next look replaces it
    viewbox.sigResized.connect(refit)


def style_legend(legend: pg.LegendItem | None, look: PlotLook) -> None:
    """The legend's text size and colour, and a white frame that hides what is drawn under it."""
    if legend is None:
        return
    legend.setLabelTextSize(f"{look.pt(LEGEND_PT)}pt")
    legend.setLabelTextColor(look.foreground)
    for _sample, label in legend.items:  # the entries already there: their text laid out again at that size
        label.setText(label.text)
    legend.setBrush(pg.mkBrush(255, 255, 255, 255 if look.high_contrast else 220))
    legend.setPen(pg.mkPen(look.foreground, width=2) if look.high_contrast else pg.mkPen(None))
    legend.updateSize()


def style_plot(plot: pg.PlotWidget, look: PlotLook, grid: tuple[bool, bool] = (False, True)) -> None:
    """``plot`` in ``look``: background, axes (:func:`style_axes`), the grid (``grid``: x, y) and the legend."""
    plot.setBackground(look.background)
    item = plot.getPlotItem()
    style_axes(item, look)
    x, y = grid
    if x or y:
        plot.showGrid(x=x, y=y, alpha=look.grid_alpha)
    style_legend(item.legend, look)


def style_text(item: pg.TextItem, look: PlotLook, colour: str, size_pt: float = CURVE_LABEL_PT) -> None:
    """A text drawn in a plot (a curve's name, "now"): its font scaled with the text, its colour
    :meth:`PlotLook.colour` (its dark twin in high contrast)."""
    item.setFont(look.font(size_pt))
    item.setColor(QColor(look.colour(colour)))


__all__ = ["PlotLook", "style_plot", "style_axes", "style_legend", "style_text", "HC_COLOURS", "HC_TWINS",
           "LINE_STYLES"]
