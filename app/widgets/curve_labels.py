"""Names written at the ends of live curves, kept apart: two curves ending close together (the fingers' and
the thumb's bend, two joints of one finger) had their names drawn over each other at the plot's right edge.

:func:`spread` is the layout (Qt-free): each name as near its curve's end as it can be while no two overlap
and all stay inside the plot. :func:`place_labels` applies it to pyqtgraph ``TextItem`` s of one anchor.
"""

from __future__ import annotations

import numpy as np

GAP_PX = 1.0  # between two names, beyond their own heights


def spread(wanted: np.ndarray, height: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Positions (N,) for labels wanted at ``wanted`` (N,) along one axis, each ``height`` (N,) long (same
    units, e.g. pixels, the labels all anchored alike), such that neighbours are at least the mean of their
    heights (plus :data:`GAP_PX`) apart, their order is kept, and they stay within ``[lo, hi]`` where the
    span allows (when it does not, they are packed from ``lo``).

    Each label moves as little as the others allow: overlapping labels are merged into clusters centred on
    their wanted positions (the classic pool-adjacent-violators pass), then clusters are pushed inside the
    bounds.
    """
    wanted = np.asarray(wanted, dtype=float)
    height = np.broadcast_to(np.asarray(height, dtype=float), wanted.shape)
    n = wanted.size
    if n == 0:
        return wanted.copy()
    order = np.argsort(wanted, kind="stable")
    w, h = wanted[order], height[order]
    gaps = 0.5 * (h[:-1] + h[1:]) + GAP_PX  # least distance between neighbours i and i + 1
    offset = np.r_[0.0, np.cumsum(gaps)]  # a packed cluster's positions relative to its first label
    # Clusters [start, end, base]: label i of a cluster sits at base + offset[i], base the mean of
    # (wanted - offset) over it (least squares). A cluster overlaps the one below it when its base is lower.
    clusters: list[list[float]] = []
    for i in range(n):
        clusters.append([i, i + 1, w[i] - offset[i]])
        while len(clusters) > 1 and clusters[-1][2] < clusters[-2][2]:
            start, end = int(clusters[-2][0]), int(clusters[-1][1])
            clusters[-2:] = [[start, end, float(np.mean(w[start:end] - offset[start:end]))]]
    out = np.empty(n)
    for start, end, base in clusters:
        out[int(start):int(end)] = base + offset[int(start):int(end)]
    # Inside the bounds: push the whole stack up from lo, then down from hi (lo wins when it cannot fit).
    top_room = hi - 0.5 * h
    bottom_room = lo + 0.5 * h
    for i in range(n - 1, -1, -1):  # from the top down: none above hi, none closer than its gap
        limit = top_room[i] if i == n - 1 else min(top_room[i], out[i + 1] - gaps[i])
        out[i] = min(out[i], limit)
    for i in range(n):  # from the bottom up: none below lo
        limit = bottom_room[i] if i == 0 else max(bottom_room[i], out[i - 1] + gaps[i - 1])
        out[i] = max(out[i], limit)
    result = np.empty(n)
    result[order] = out
    return result


def place_labels(viewbox, labels, x: float, ends_y) -> None:
    """Put ``labels`` (pyqtgraph ``TextItem`` s, one anchor for all) at ``x`` and as near the curves' ends
    ``ends_y`` (data units) as :func:`spread` allows, in ``viewbox``'s current vertical range."""
    if not labels:
        return
    ends = np.asarray(ends_y, dtype=float)
    ok = np.isfinite(ends)
    (y0, y1) = viewbox.viewRange()[1]
    per_px = viewbox.viewPixelSize()[1]  # data units per pixel, vertically
    if not per_px or not np.isfinite(per_px):
        return
    heights = np.array([label.boundingRect().height() for label in labels])  # device pixels: not scaled
    ends = np.where(ok, ends, 0.5 * (y0 + y1))
    # The labels' vertical extent relative to their anchor points is the same for all: spread the anchors,
    # with the bounds moved in by where each label's centre sits from its anchor.
    anchor_y = labels[0].anchor.y() if hasattr(labels[0], "anchor") else 0.5
    centre_shift = (anchor_y - 0.5) * heights  # pixels up from the anchor point to the label's centre
    wanted = ends / per_px + centre_shift
    centres = spread(wanted, heights, y0 / per_px, y1 / per_px)
    for label, centre, shift, good in zip(labels, centres, centre_shift, ok):
        label.setVisible(bool(good))
        y = float((centre - shift) * per_px)
        pos = label.pos()
        if pos.x() != x or abs(pos.y() - y) > 0.25 * per_px:
            label.setPos(x, y)
