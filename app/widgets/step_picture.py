"""Pictures of the calibration steps, drawn with QPainter (no image files): what the hand should do."""

from __future__ import annotations

import math

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QPainter, QPainterPath, QPen
from PySide6.QtWidgets import QSizePolicy, QWidget

SKIN = QColor("#e8c4a0")
OUTLINE = QColor("#5a4030")
TABLE = QColor("#8d6e63")
ARROW = QColor("#1f5fbf")


def _hand(p: QPainter, cx: float, cy: float, size: float, angle_deg: float = 0.0) -> None:
    """A hand seen from above, fingers pointing up, centred at (cx, cy), ``size`` tall, turned ``angle_deg``."""
    p.save()
    p.translate(cx, cy)
    p.rotate(angle_deg)
    s = size / 100.0
    p.setPen(QPen(OUTLINE, max(1.5, 2 * s)))
    p.setBrush(SKIN)
    p.drawRoundedRect(QRectF(-22 * s, -5 * s, 44 * s, 45 * s), 10 * s, 10 * s)  # palm
    for x, length in ((-17, 34), (-6, 40), (5, 38), (16, 30)):
        p.drawRoundedRect(QRectF((x - 4.5) * s, (-5 - length) * s, 9 * s, (length + 8) * s), 4.5 * s, 4.5 * s)
    p.save()
    p.translate(-22 * s, 20 * s)
    p.rotate(-40)
    p.drawRoundedRect(QRectF(-5 * s, -28 * s, 10 * s, 30 * s), 5 * s, 5 * s)  # thumb
    p.restore()
    p.restore()


def _arrow(p: QPainter, a: QPointF, b: QPointF) -> None:
    p.setPen(QPen(ARROW, 4, Qt.PenStyle.SolidLine, Qt.PenCapStyle.RoundCap))
    p.drawLine(a, b)
    ang = math.atan2(b.y() - a.y(), b.x() - a.x())
    for d in (2.6, -2.6):
        p.drawLine(b, QPointF(b.x() + 14 * math.cos(ang + d), b.y() + 14 * math.sin(ang + d)))


class StepPicture(QWidget):
    """A picture of one calibration step: ``still``, ``poses``, ``figure_eight`` or ``reference``."""

    def __init__(self, step: str, parent: QWidget | None = None):
        super().__init__(parent)
        self.step = step
        self.setMinimumSize(220, 160)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Expanding)

    def set_step(self, step: str) -> None:
        self.step = step
        self.update()

    def paintEvent(self, _event) -> None:
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        w, h = self.width(), self.height()
        p.fillRect(self.rect(), QColor("#fbfbf8"))
        size = min(w, h) * 0.75
        if self.step in ("still", "reference"):
            p.setPen(QPen(TABLE, 6))
            p.drawLine(QPointF(w * 0.1, h * 0.88), QPointF(w * 0.9, h * 0.88))
            _hand(p, w / 2, h * 0.48, size)
            if self.step == "reference":
                p.setPen(QPen(QColor("#1b7f3b"), 4))
                p.drawLine(QPointF(w * 0.72, h * 0.2), QPointF(w * 0.76, h * 0.26))
                p.drawLine(QPointF(w * 0.76, h * 0.26), QPointF(w * 0.84, h * 0.12))
        elif self.step == "poses":
            labels = (0, 180, 90, -90, 0, 180)
            for k, angle in enumerate(labels):
                cx = w * (0.2 + 0.3 * (k % 3))
                cy = h * (0.3 + 0.45 * (k // 3))
                _hand(p, cx, cy, size * 0.38, angle)
            p.setPen(QPen(OUTLINE, 1))
            p.drawText(QRectF(0, h - 22, w, 20), Qt.AlignmentFlag.AlignCenter, self.tr("six poses, each held still"))
        elif self.step == "figure_eight":
            path = QPainterPath()
            for i in range(121):
                t = 2 * math.pi * i / 120
                x = w / 2 + w * 0.36 * math.sin(t)
                y = h / 2 + h * 0.3 * math.sin(t) * math.cos(t)
                path.moveTo(x, y) if i == 0 else path.lineTo(x, y)
            p.setPen(QPen(ARROW, 5, Qt.PenStyle.DashLine))
            p.drawPath(path)
            _arrow(p, QPointF(w * 0.62, h * 0.62), QPointF(w * 0.74, h * 0.64))
            _hand(p, w / 2, h / 2, size * 0.45, 20)
        p.end()
