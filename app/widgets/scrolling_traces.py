"""Curves over a time axis that stands still, drawn once into a picture that scrolls (an oscilloscope's trace).

The live joints view redrew twenty curves of a thousand points each, and their SD bands, on every frame:
under software rendering that was most of an 8-12 ms frame, twice the 4.2 ms a 60 Hz, 25 % budget allows.
But from one frame to the next only one or two samples are new at 100 Hz. :class:`ScrollingTraces` keeps the
curves in an image of the plot's own pixels: each frame it shifts the image left by the whole pixels the
newest sample's time moved and draws only the segments from the previous newest sample to the new ones.
The image is a ring of pixel columns (the column a time falls in is its column modulo the width), so a
shift moves no pixel: it clears the columns that fall out of the window, which become the ones coming in,
and the image is painted in its two parts. The whole window is drawn again (from the samples given) only when
the picture's geometry changes: the view's size or ranges, the curves chosen, their pens, a band shown or
hidden, or a gap in the samples (a new stream).

It draws what it is given and changes nothing: the samples it receives are the ring buffer's copies.
Coordinates: x is seconds before the newest sample (0 at the newest), y the curves' own unit; the item sits
in a pyqtgraph ViewBox and paints the image 1:1 onto the view's pixels (no scaling, no smoothing).
"""

from __future__ import annotations

import math

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QImage, QPainter, QPolygonF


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


def _polygon(x: np.ndarray, y: np.ndarray) -> QPolygonF:
    """A QPolygonF of points (x, y) (n,), filled from numpy in one copy."""
    poly = pg.functions.create_qpolygonf(x.size)
    arr = pg.functions.ndarray_from_qpolygonf(poly)
    arr[:, 0], arr[:, 1] = x, y
    return poly


class ScrollingTraces(pg.GraphicsObject):
    """Curves (and filled bands about them) over the last ``window_s`` seconds, scrolled as time goes on.

    Call :meth:`show` on every frame with the samples of the window; it draws the new ones (or everything,
    when the picture's geometry changed) and asks for a repaint.
    """

    def __init__(self):
        super().__init__()
        self.setFlag(self.GraphicsItemFlag.ItemUsesExtendedStyleOption)
        self._image = QImage()
        self._key: tuple | None = None  # the geometry the image was drawn for
        self._left_col = 0  # the stream-time column (time * px/s) at the window's left edge
        self._base = 0  # the stream-time column of the image's column 0 (0 <= left - base < width)
        self._last_t = math.nan  # the newest sample drawn (s, stream time)
        self._last_y: np.ndarray | None = None  # its values (k,)
        self._rect = QRectF()
        self._x0 = 0.0  # where the image's column 0 is drawn (s before the newest sample)
        self._pps = self._ppu = 1.0  # pixels per second, per unit of y
        self._y1 = 0.0
        self._background = QColor(Qt.GlobalColor.transparent)
        self.full_redraws = 0  # how often the whole window was drawn (tests, benchmarks)

    # --- geometry ------------------------------------------------------------------------------------

    def boundingRect(self) -> QRectF:
        return self._rect

    def _columns(self, t: float) -> float:
        return t * self._pps

    def _xy(self, t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Image pixel coordinates of samples at stream times ``t`` with values ``y``; x from 0 to twice the
        width (the ring's column is x modulo the width)."""
        return t * self._pps - self._base, (self._y1 - y) * self._ppu

    # --- drawing -------------------------------------------------------------------------------------

    def show(self, t: np.ndarray, values: np.ndarray, pens: list, half: np.ndarray | None, brushes: list,
             banded: list[bool], window_s: float, x_range: tuple[float, float], y_range: tuple[float, float],
             size_px: tuple[float, float], new_rows: int, background: QColor | None = None) -> bool:
        """Draw the window's samples: times ``t`` (n,) s, ``values`` (k, n), bands of half-width ``half`` (k, n)
        (None: no band) where ``banded``; the view's ranges and its size in pixels; ``new_rows`` the samples
        at the end of ``t`` not given before (all when the stream restarted); ``background`` the plot's
        colour when it is opaque (the picture is then copied onto the view, not blended: cheaper; None:
        transparent). True when the whole window was drawn again."""
        w_px, h_px = size_px
        bg = QColor(Qt.GlobalColor.transparent) if background is None or background.alpha() < 255 else background
        key = (window_s, x_range, y_range, int(w_px), int(h_px), tuple(banded), bg.rgba(),
               tuple((p.color().rgba(), p.widthF()) for p in pens), tuple(b.color().rgba() for b in brushes))
        if t.size == 0 or w_px < 2 or h_px < 2:
            self._key, self._last_y = None, None
            self._image = QImage()
            self.update()
            return False
        # Everything again when the geometry changed or the new samples do not follow the newest one drawn.
        full = (key != self._key or self._last_y is None or self._last_y.size != values.shape[0]
                or new_rows >= t.size or float(t[-1 - new_rows]) != self._last_t)
        if full:
            self._redraw(key, t, values, pens, half, brushes, banded, window_s, x_range, y_range, size_px, bg)
        elif new_rows > 0:
            self._extend(t, values, pens, half, brushes, banded, window_s, new_rows)
        # Drawn against the still axis: the image's column 0 at its time before the newest sample, which
        # moves by less than a pixel within the bounds given at the redraw (so the scene is not told of new
        # bounds on every frame, only asked to repaint them).
        self._x0 = self._left_col / self._pps - float(t[-1])
        if full:
            self.prepareGeometryChange()
            pad = 2.0 / self._pps
            self._rect = QRectF(-window_s - pad, y_range[0], self._image.width() / self._pps + pad,
                                y_range[1] - y_range[0])
        self.update()
        return full

    def _redraw(self, key, t, values, pens, half, brushes, banded, window_s, x_range, y_range, size_px, bg) -> None:
        w_px, h_px = size_px
        self._key = key
        self._pps = w_px / (x_range[1] - x_range[0])
        self._ppu = h_px / (y_range[1] - y_range[0])
        self._y1 = y_range[1]
        width, height = int(math.ceil(window_s * self._pps)) + 2, int(math.ceil(h_px))
        fmt = QImage.Format.Format_RGB32 if bg.alpha() == 255 else QImage.Format.Format_ARGB32_Premultiplied
        if self._image.width() != width or self._image.height() != height or self._image.format() != fmt:
            self._image = QImage(width, height, fmt)
        self._image.fill(bg)
        self._background = bg
        self._left_col = self._base = int(math.floor(self._columns(float(t[-1]) - window_s)))
        # Thinned to a lowest and a highest sample per pixel column (a 60 s window holds 6,000 samples); the
        # bands drawn from every sample (they are drawn again this rarely).
        self._paint_segments(t, values, pens, half, brushes, banded, max_points=2 * width)
        self.full_redraws += 1

    def _extend(self, t, values, pens, half, brushes, banded, window_s, new_rows) -> None:
        left = int(math.floor(self._columns(float(t[-1]) - window_s)))
        width = self._image.width()
        shift = min(left - self._left_col, width)
        if shift > 0:
            # The columns leaving the window on the left are those entering it on the right: cleared.
            p = QPainter(self._image)
            p.setCompositionMode(QPainter.CompositionMode.CompositionMode_Source)
            start = (self._left_col - self._base) % width
            for a, b in ((start, min(start + shift, width)), (0, max(0, start + shift - width))):
                if b > a:
                    p.fillRect(a, 0, b - a, self._image.height(), self._background)
            p.end()
            self._left_col = left
            if self._left_col - self._base >= width:
                self._base += width * ((self._left_col - self._base) // width)
        k0 = t.size - new_rows - 1  # the previous newest sample: the new segments start there
        self._paint_segments(t[k0:], values[:, k0:], pens, None if half is None else half[:, k0:], brushes, banded)

    def _paint_segments(self, t, values, pens, half, brushes, banded, max_points: int = 0) -> None:
        """Bands, then curves, through samples ``t`` (m,) / ``values`` (k, m) (the curves thinned to about
        ``max_points`` when that is positive); NaN samples break a curve. Segments past the ring's end are
        drawn again one width to the left (the ring's start)."""
        width = self._image.width()
        x = t * self._pps - self._base
        shifts = [s for s, needed in ((0.0, x.min() < width), (-float(width), x.max() >= width)) if needed]
        tc, curves = peak_decimate(t, values, max_points) if max_points else (t, values)
        xc = x if tc is t else tc * self._pps - self._base
        ys = (self._y1 - curves) * self._ppu  # (k, m): every curve in one pass
        p = QPainter(self._image)
        try:
            p.setRenderHint(QPainter.RenderHint.Antialiasing, False)
            for dx in shifts:
                p.resetTransform()
                p.translate(dx, 0.0)
                p.setPen(Qt.PenStyle.NoPen)
                if half is not None:
                    for row, hrow, brush, on in zip(values, half, brushes, banded):
                        if on:
                            ok = np.isfinite(row) & np.isfinite(hrow)
                            for a, b in _runs(ok):
                                up = (self._y1 - row[a:b] - hrow[a:b]) * self._ppu
                                low = (self._y1 - row[a:b] + hrow[a:b]) * self._ppu
                                p.setBrush(brush)
                                p.drawPolygon(_polygon(np.r_[x[a:b], x[a:b][::-1]], np.r_[up, low[::-1]]))
                p.setBrush(Qt.BrushStyle.NoBrush)
                for y, pen in zip(ys, pens):
                    p.setPen(pen)
                    for a, b in _runs(np.isfinite(y)):
                        p.drawPolyline(_polygon(xc[a:b], y[a:b]))
        finally:
            p.end()
        self._last_t = float(t[-1])
        self._last_y = values[:, -1].copy()

    def paint(self, p: QPainter, _opt, _widget) -> None:
        if self._image.isNull():
            return
        # 1:1 onto the view's pixels: the window's left edge mapped to the device, then the ring drawn
        # unscaled in its two parts, from the window's left edge to the image's end, then from its start.
        corner = p.transform().map(QPointF(self._x0, self._y1))
        x, y = round(corner.x()), round(corner.y())
        width, height = self._image.width(), self._image.height()
        start = (self._left_col - self._base) % width
        p.save()
        p.resetTransform()
        p.drawImage(QRectF(x, y, width - start, height), self._image, QRectF(start, 0, width - start, height))
        if start:
            p.drawImage(QRectF(x + width - start, y, start, height), self._image, QRectF(0, 0, start, height))
        p.restore()

    def colours_at(self, t_s: float, y: float, radius_px: int = 1) -> set[int]:
        """The image's ARGB values within ``radius_px`` pixels of stream time ``t_s`` and value ``y`` (a line's
        end pixel depends on the rasteriser's rounding; tests)."""
        x, yy = self._xy(np.array([t_s]), np.array([y]))
        i0, j0 = int(math.floor(x[0])), int(math.floor(yy[0]))  # pixel (i, j) covers [i, i + 1) x [j, j + 1)
        out = set()
        if self._image.isNull():
            return out
        width = self._image.width()
        for i in range(i0 - radius_px, i0 + radius_px + 1):
            for j in range(j0 - radius_px, j0 + radius_px + 1):
                if 0 <= i - (self._left_col - self._base) < width and 0 <= j < self._image.height():
                    out.add(self._image.pixel(i % width, j))
        return out


def _runs(ok: np.ndarray) -> list[tuple[int, int]]:
    """The ``[a, b)`` runs of True in ``ok`` with at least two samples (a segment needs two ends)."""
    if ok.all():
        return [(0, ok.size)] if ok.size >= 2 else []
    edges = np.flatnonzero(np.diff(np.r_[False, ok, False].astype(np.int8)))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2]) if b - a >= 2]
