"""A patient's progress report as a PDF, for the hand therapist (matplotlib, no Qt).

Every figure comes from :mod:`assessment.summaries` (the same as ``history`` and the progress view).
Pages, A4 portrait:

1. **Sessions**: the patient, the period, how to read the report, then one row per session: date, exercise,
   glove layout, status, success with its 95 % Wilson interval, repetitions with no movement detected
   (counted apart, in no average), mean TAM, and data quality (lost frames, reconnections, time under
   magnetic disturbance);
2. **Progress over time** (dates on the time axis): each finger's TAM as percent of its norm with the ASSH
   bands, success with its interval, each digit's active range, speed and timing; one line per hand (the
   affected hand solid, the other dashed), never one line through both. Estimated points are hollow, and
   said so in the legend;
3. **Latest session, joints and fingers** (of each hand measured, the affected hand first): each joint's
   active range of motion in degrees beside its normal range (the patient's unaffected hand where it was
   measured, else the hand model's published ranges), with its uncertainty; each finger's TAM, ASSH grade
   and the norm it was graded against ("the unaffected right hand, session 12" or the published 260 deg);
4. **Repetitions** (as many pages as needed): the latest session repetition by repetition, then every
   repetition of the earlier sessions that did not succeed, with why.

A patient with a home program gets a page after the sessions: **Home program and adherence**, the program
in force, the programs set, and the adherence per week (:mod:`assessment.programs.report`).

A number whose uncertainty exceeds the documented threshold is printed "about X +/- Y deg (estimated)",
never as a measurement; a session stored without uncertainties says "not recorded".

The report is written in English, German or Spanish (``language``; ``glove-rehab report --language de``): its
headings, tables and plots from the same translation files as the window (:mod:`assessment.translations`,
``translate("Report", ...)``), numbers with the language's decimal separator, dates ISO 8601 in every language.
The phrases of :mod:`assessment.summaries` follow (they translate while :func:`report_figures` draws); what was
stored as a sentence (failure reasons, status messages), the ASSH grade names, the norms' sources and the home
program's section stay English.

Only :class:`matplotlib.figure.Figure` objects are made (never ``pyplot``): nothing global is left open,
and no GUI backend can be picked up; the PDF backend writes the pages. Tables are drawn cell by cell with
their text wrapped to the column, so no text runs into its neighbour or off the page; a table too long
for a page continues on the next.
"""

from __future__ import annotations

import os
import textwrap
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from assessment.metrics import ASSH_GRADES
from assessment.summaries import (
    SessionSummary,
    describe_angle,
    describe_grade,
    describe_norm_source,
    describe_outcome,
    describe_status_message,
    describe_success,
    hands_of,
    patient_history,
)
from assessment.translations import (
    QT_TRANSLATE_NOOP,
    SOURCE_LANGUAGE,
    catalog,
    current_language,
    translate,
    use_language,
)
from assessment.translations import number as _number
from glove.files.private_files import write_private
from glove.hand_model.joints import DIGITS, FINGERS, JOINT_NAMES

A4_IN = (8.27, 11.69)
MARGIN_IN = 0.55
TOP_IN = 0.6  # from the top edge to the title's baseline
FOOT_IN = 0.5  # kept free at the bottom (page number)
DEG = float(np.degrees(1.0))

# Dates stay ISO 8601 (2026-12-15) in every language: a clinical document read across borders, where 05.12.26
# and 12/5/26 are two different days.
def _date(iso: str) -> str:
    return datetime.fromisoformat(iso).strftime("%Y-%m-%d")


def _datetime(iso: str) -> str:
    return datetime.fromisoformat(iso).strftime("%Y-%m-%d %H:%M")


def _fmt(v, fmt: str = "{:.2f}", scale: float = 1.0) -> str:
    return "-" if v is None or not np.isfinite(v) else _number(fmt.format(v * scale))


def _fmt_metric(m: dict, name: str, fmt: str = "{:.2f}", scale: float = 1.0) -> str:
    """A repetition's stored metric with its SD when stored: ``"0.42 ±0.03"``, an estimate ``"~0.42 ±0.30"``."""
    v = m.get(name)
    if v is None:
        return "-"
    text = _fmt(v.value, fmt, scale)
    if v.sd is not None and np.isfinite(v.sd):
        text += " ±" + _fmt(v.sd, fmt, scale)
    return "~" + text if v.estimated else text


def digit_words(digit: str) -> str:
    """A digit's name in the report's language (the window's words: context ``joints``)."""
    return translate("joints", digit) if digit in DIGITS else digit


def joint_words(name: str) -> str:
    """``index_mcp_flex`` -> ``index MCP flexion`` (``abd``: abduction), in the report's language."""
    parts = name.split("_")
    digit, joint = digit_words(parts[0]), parts[1].upper()
    if parts[-1] == "flex":
        return translate("joints", "{digit} {joint} flexion").format(digit=digit, joint=joint)
    return translate("joints", "{digit} {joint} abduction").format(digit=digit, joint=joint)


def exercise_words(protocol: str) -> str:
    """A protocol in a few words (the window's words: context ``ProgressView``); another by its name."""
    words = {"fist_clench": "fist clench", "index_point": "index point", "range_of_motion": "range of motion"}
    return translate("ProgressView", words[protocol]) if protocol in words else protocol.replace("_", " ")


# --- drawing tables -------------------------------------------------------------------------------------


@dataclass
class Page:
    """A figure being filled from the top: ``y_in`` is the next free height, from the top edge."""

    fig: object
    y_in: float

    @property
    def free_in(self) -> float:
        return A4_IN[1] - FOOT_IN - self.y_in

    def text(self, s: str, size: float = 9, weight: str = "normal", color: str = "black", gap: float = 0.06,
             width_in: float | None = None) -> None:
        """A paragraph wrapped to the page width (or ``width_in``), from the left margin."""
        width = width_in or (A4_IN[0] - 2 * MARGIN_IN)
        lines = _wrap(s, width, size)
        self.fig.text(MARGIN_IN / A4_IN[0], 1 - self.y_in / A4_IN[1], "\n".join(lines),
                      fontsize=size, weight=weight, color=color, va="top", ha="left", linespacing=1.25)
        self.y_in += len(lines) * _line_in(size) * 1.25 + gap


def _line_in(size: float) -> float:
    return size / 72.0


def _wrap(text: str, width_in: float, size: float) -> list[str]:
    # DejaVu Sans averages about 0.5 em a character in running text; 0.55 leaves room for wide ones (m, W, bold).
    chars = max(4, int(width_in * 72.0 / (0.55 * size)))
    out = []
    for para in str(text).split("\n"):
        out += textwrap.wrap(para, chars, break_long_words=True) or [""]
    return out


def _table(page: Page, header: list[str], rows: list[list[str]], widths_in: list[float], size: float = 7.5,
           shade: list[bool] | None = None) -> list[list[str]]:
    """Draw ``rows`` under ``header`` on ``page`` from ``page.y_in``; returns the rows that did not fit.

    Every cell is wrapped to its column; a row is as tall as its tallest cell. ``shade[i]`` greys row i
    (e.g. a repetition that did not succeed), so the reader finds them without reading every row.
    """
    from matplotlib.patches import Rectangle

    fig = page.fig
    W, H = A4_IN
    pad = 0.04
    line = _line_in(size) * 1.22

    def draw_row(cells, y, bold=False, fill=None):
        wrapped = [_wrap(c, w - 2 * pad, size) for c, w in zip(cells, widths_in)]
        h = max(len(x) for x in wrapped) * line + 2 * pad
        if y + h > H - FOOT_IN:
            return None
        x = MARGIN_IN
        if fill:
            fig.add_artist(Rectangle((x / W, 1 - (y + h) / H), sum(widths_in) / W, h / H, transform=fig.transFigure,
                                     facecolor=fill, edgecolor="none", zorder=0))
        for lines, w in zip(wrapped, widths_in):
            fig.text((x + pad) / W, 1 - (y + pad) / H, "\n".join(lines), fontsize=size, va="top", ha="left",
                     weight="bold" if bold else "normal", linespacing=1.22)
            x += w
        fig.add_artist(_hline(y + h, widths_in, "#b0b8c0" if not bold else "#405060"))
        return y + h

    y = draw_row(header, page.y_in, bold=True, fill="#dde6f0")
    if y is None:
        return rows
    for i, r in enumerate(rows):
        fill = "#f3f0e8" if shade is not None and shade[i] else None
        nxt = draw_row(r, y, fill=fill)
        if nxt is None:
            page.y_in = y + 0.1
            return rows[i:]
        y = nxt
    page.y_in = y + 0.15
    return []


def _hline(y_in: float, widths_in: list[float], color: str):
    from matplotlib.lines import Line2D

    W, H = A4_IN
    return Line2D([MARGIN_IN / W, (MARGIN_IN + sum(widths_in)) / W], [1 - y_in / H] * 2, color=color, lw=0.5)


def _new_page(title: str, subtitle: str = "") -> Page:
    from matplotlib.figure import Figure

    page = Page(Figure(figsize=A4_IN), TOP_IN - 0.2)
    page.text(title, size=15, weight="bold", gap=0.02)
    if subtitle:
        page.text(subtitle, size=9, color="0.3", gap=0.12)
    return page


# --- pages ----------------------------------------------------------------------------------------------

def how_to_read() -> str:
    """The first page's note on reading the report, in the report's language."""
    grades = ", ".join(translate("Report", "{grade} from {percent} %").format(grade=translate("grades", g),
                                                                               percent=f"{lo:.0f}")
                       for lo, g in ASSH_GRADES if lo > 0)
    return translate("Report", "How to read this report. Success counts the repetitions where a movement was "
                     "detected; the range after it is the 95 % confidence interval of the success rate (Wilson "
                     "score interval), wide when there are few repetitions. Repetitions with no movement detected "
                     "are counted apart and enter no average. TAM (Total Active Motion, MCP + PIP + DIP flexion "
                     "minus extension deficits) is a percentage of the norm named beside it; ASSH grades: "
                     "{grades}, {poor} below. A number shown as \"about X +/- Y deg (estimated)\" or marked ~ is an "
                     "estimate: its uncertainty (one standard deviation) exceeds the threshold at which the glove "
                     "measures that joint; do not read it as a measurement. Sessions recorded before uncertainties "
                     "were stored say \"{not_recorded}\".").format(
        grades=grades, poor=translate("grades", "poor"), not_recorded=translate("summaries", "not recorded"))


HOW_TO_READ = how_to_read()  # in English, as it was (the report draws :func:`how_to_read` in its language)


def _session_rows(sessions: list[SessionSummary]) -> tuple[list[list[str]], list[bool]]:
    rows, shade = [], []
    for s in sessions:
        tam = _fmt(s.mean_tam_percent, "{:.0f} %")
        if any(f.tam.estimated for f in s.fingers.values()):
            tam = "~" + tam
        q = s.quality
        quality = translate("Report", "{lost} lost frames ({seconds} s), {reconnections} reconnections, "
                            "{magnetic} s magnetic disturbance").format(
            lost=q.lost_frames, seconds=_number(f"{q.lost_s:.1f}"), reconnections=q.reconnections,
            magnetic=f"{q.magnetic_disturbance_s:.0f}")
        if s.info.status != "complete":
            why = describe_status_message(s.info.status_message) or translate("Report", "ended early")
            quality = f"{_status(s.info.status)}: {why}. " + quality
        rows.append([_datetime(s.info.started_utc), f"{exercise_words(s.info.protocol)}, {s.hand_words}",
                     translate("Report", "{layout} ({n} IMUs)").format(layout=_layout(s.layout),
                                                                         n=s.info.glove.n_imus),
                     describe_success(s.success), tam,
                     ("⚠ " if q.warnings else "") + quality])
        shade.append(bool(q.warnings))
    return rows, shade


def _sessions_pages(patient: str, sessions: list[SessionSummary], generated: str) -> list[Page]:
    if sessions:
        period = translate("Report", "{first} to {last}").format(first=_date(sessions[0].info.started_utc),
                                                                last=_date(sessions[-1].info.started_utc))
    else:
        period = translate("Report", "no sessions yet")
    page = _new_page(translate("Report", "Glove Rehab progress report: {patient}").format(patient=patient),
                     translate("Report", "{n} session(s), {period} (times UTC). Generated {generated}.").format(
                         n=len(sessions), period=period, generated=generated))
    page.text(how_to_read(), size=8, color="0.15", gap=0.2)
    pages = [page]
    if not sessions:
        page.text(translate("Report", "No sessions recorded yet."), size=10)
        return pages
    page.text(translate("Report", "Sessions"), size=11, weight="bold")
    header = [translate("Report", "date (UTC)"), translate("Report", "exercise, hand"),
              translate("Report", "glove layout"), translate("Report", "success (95 % CI)"),
              translate("Report", "mean TAM"), translate("Report", "data quality")]
    widths = [0.95, 1.1, 0.85, 1.55, 0.7, 2.02]
    rows, shade = _session_rows(sessions)
    left = _table(page, header, rows, widths, shade=shade)
    while left:
        page = _new_page(translate("Report", "Sessions (continued)"))
        pages.append(page)
        done = len(rows) - len(left)
        left = _table(page, header, left, widths, shade=shade[done:])
    page.text(translate("Report", "Shaded: a session with a data-quality warning (frames lost, the glove "
                        "reconnected, more than a second of magnetic disturbance, or ended early)."),
              size=7.5, color="0.3")
    return pages


def _progress_page(sessions: list[SessionSummary]):
    import matplotlib.dates as mdates
    from matplotlib.figure import Figure

    from assessment.summaries import trend_series

    fig = Figure(figsize=A4_IN)
    fig.text(MARGIN_IN / A4_IN[0], 1 - TOP_IN / A4_IN[1], translate("Report", "Progress over time"), fontsize=15,
             weight="bold")
    fig.text(MARGIN_IN / A4_IN[0], 1 - (TOP_IN + 0.22) / A4_IN[1],
             translate("Report", "One point per session, at its date. Hollow points: estimated (see page 1)."),
             fontsize=9, color="0.3")
    dates = [s.started.replace(tzinfo=None) if s.started.tzinfo is None else
             s.started.astimezone(timezone.utc).replace(tzinfo=None) for s in sessions]
    x = mdates.date2num(dates)
    axes = fig.subplots(4, 1, sharex=True)
    fig.subplots_adjust(left=0.11, right=0.80, top=0.885, bottom=0.095, hspace=0.45)
    span = (x.max() - x.min()) if x.size > 1 else 0.0
    # Sessions on one day (a therapist may run two exercises) spread by the hour; weeks apart by the day.
    pad = max(0.04 * span, 1.0 if span > 2.0 else 0.05)

    # One line per hand: the affected hand solid, the other dashed; the legend names the hand when there are two.
    hands = hands_of(sessions)
    styles = {h: ("-", "--", ":")[k] for k, h in enumerate(hands)}
    words = {h: next(s.hand_words for s in sessions if s.hand == h) for h in hands}

    line_words = (translate("Report", "solid"), translate("Report", "dashed"), translate("Report", "dotted"))

    def per_hand(label: str, h: str) -> str:
        return label if len(hands) < 2 else f"{label}, {h}"

    if len(hands) > 1:  # which line is which hand, in words under the title
        fig.text(MARGIN_IN / A4_IN[0], 1 - (TOP_IN + 0.42) / A4_IN[1],
                 "; ".join(f"{line_words[k]}: {words[h]}" for k, h in enumerate(hands)) + ".",
                 fontsize=9, color="0.3")

    def points(ax, xv, yv, est, label, marker, color, ls="-"):
        ok = np.isfinite(yv)
        if not ok.any():
            return
        ax.plot(xv[ok], yv[ok], color=color, lw=1.2, ls=ls)
        ax.plot(xv[ok & ~est], yv[ok & ~est], ls="none", marker=marker, ms=4.5, color=color)
        ax.plot(xv[ok & est], yv[ok & est], ls="none", marker=marker, ms=5, mfc="white", mec=color)
        ax.plot([], [], color=color, lw=1.2, ls=ls, marker=marker, ms=4.5, label=label)  # the legend's entry

    # TAM per finger, ASSH bands.
    ax = axes[0]
    bounds = sorted(lo for lo, _ in ASSH_GRADES) + [130.0]
    shades = ["#f6dede", "#f6eede", "#eef6de", "#def6e4"]
    names = [translate("grades", g) for _, g in sorted(ASSH_GRADES)]
    for lo, hi, c, g in zip(bounds[:-1], bounds[1:], shades, names):
        ax.axhspan(lo, hi, color=c, lw=0)
        ax.text(1.01, (lo + min(hi, 130)) / 2 / 130, g, transform=ax.transAxes, fontsize=7, va="center", color="0.35")
    for h in hands:
        tam = trend_series(sessions, "tam", hand=h)
        for k, f in enumerate(FINGERS):
            est = np.array([bool(s.fingers[f].tam.estimated) if f in s.fingers else False for s in sessions])
            points(ax, x, tam[f], est, per_hand(digit_words(f), h), "osd^"[k], f"C{k}", styles[h])
    ax.set_ylabel(translate("Report", "TAM, % of norm"))
    ax.set_ylim(0, 130)
    ax.set_title(translate("Report", "Total Active Motion per finger (ASSH grade bands)"), fontsize=9, loc="left")
    if ax.get_legend_handles_labels()[1]:  # a patient with no measured session yet has none
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.11, 1.0), frameon=False)

    # Success with its interval.
    ax = axes[1]
    for k, h in enumerate(hands):
        mine = np.array([s.hand == h for s in sessions])
        rate = np.array([100 * s.success.rate if s.success.attempts else np.nan for s in sessions])
        lo = np.array([100 * s.success.low if s.success.attempts else np.nan for s in sessions])
        hi = np.array([100 * s.success.high if s.success.attempts else np.nan for s in sessions])
        ok = np.isfinite(rate) & mine
        if not ok.any():
            continue
        # (clipped at 0: at k = n the interval's upper end may round a hair below the rate)
        yerr = np.maximum(0.0, [rate[ok] - lo[ok], hi[ok] - rate[ok]])
        ax.errorbar(x[ok], rate[ok], yerr=yerr, fmt="o", ms=4, capsize=3, color=f"C{k}")
        ax.plot(x[ok], rate[ok], color=f"C{k}", lw=1.2, ls=styles[h], marker="o", ms=4,
                label=per_hand(translate("Report", "successful\n(95 % CI)"), h))
    nomove = np.array([s.success.no_movement for s in sessions])
    for xi, n in zip(x, nomove):
        if n:
            ax.annotate(translate("Report", "{n} no mvt").format(n=n), (xi, 3), fontsize=6.5, ha="center",
                        color="C3")
    ax.set_ylabel(translate("Report", "% of repetitions\nwith movement"))
    ax.set_ylim(0, 105)
    ax.set_title(translate("Report", "Success (repetitions with no movement counted apart, red)"), fontsize=9,
                 loc="left")
    if ax.get_legend_handles_labels()[1]:  # a patient with no measured session yet has none
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)

    # Active range per digit.
    ax = axes[2]
    for h in hands:
        arom = trend_series(sessions, "arom", hand=h)
        for k, d in enumerate(DIGITS):
            flex = [j for j in JOINT_NAMES if j.startswith(d) and j.endswith("_flex")]
            est = np.array([any(s.joints[j].arom.estimated for j in flex if j in s.joints) for s in sessions])
            points(ax, x, arom[d], est, per_hand(digit_words(d), h), "osd^v"[k], f"C{k}", styles[h])
    ax.set_ylabel(translate("Report", "mean AROM of\nflexion joints, °"))
    ax.set_title(translate("Report", "Active range of motion per digit, mean of its flexion joints (hollow: one "
                           "of them estimated)"), fontsize=9, loc="left")
    if ax.get_legend_handles_labels()[1]:  # a patient with no measured session yet has none
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_ylim(bottom=0)

    # Speed and timing.
    ax = axes[3]
    ax2 = ax.twinx()
    none = np.zeros(len(x), bool)
    for h in hands:
        mine = np.array([s.hand == h for s in sessions])
        points(ax, x, trend_series(sessions, "reaction", hand=h)["mean of repetitions"], none,
               per_hand(translate("Report", "reaction time, s"), h), "o", "C0", styles[h])
        mt = np.array([s.rep_means.get("movement_time_s", np.nan) if m else np.nan for s, m in zip(sessions, mine)])
        points(ax, x, mt, none, per_hand(translate("Report", "movement time, s"), h), "s", "C2", styles[h])
        points(ax2, x, trend_series(sessions, "peak_speed", hand=h)["mean of repetitions"], none,
               per_hand(translate("Report", "peak speed, °/s (right axis)"), h), "d", "C3", styles[h])
    ax.set_ylabel(translate("Report", "s (mean)"))
    ax.set_ylim(bottom=0)
    ax2.set_ylabel(translate("Report", "peak speed, °/s"), color="C3")
    ax2.set_ylim(bottom=0)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="lower left", framealpha=0.85)
    ax.set_title(translate("Report", "Speed and timing (means over repetitions with movement)"), fontsize=9,
                 loc="left")

    locator = mdates.AutoDateLocator(minticks=3, maxticks=8)
    ax.xaxis.set_major_locator(locator)
    # Day and month at each tick, the year (and the day, when the ticks are hours) once at the axis' corner.
    if current_language() == SOURCE_LANGUAGE:
        ax.xaxis.set_major_formatter(mdates.ConciseDateFormatter(
            locator, formats=["%Y", "%b", "%d %b", "%H:%M", "%H:%M", "%S.%f"],
            zero_formats=["", "%Y", "%b %Y", "%d %b", "%H:%M", "%H:%M"],
            offset_formats=["", "%Y", "%Y", "%d %b %Y", "%d %b %Y", "%d %b %Y %H:%M"]))
    else:  # in numbers (matplotlib's month names are English): day.month, month.year
        ax.xaxis.set_major_formatter(mdates.ConciseDateFormatter(
            locator, formats=["%Y", "%m.%Y", "%d.%m.", "%H:%M", "%H:%M", "%S.%f"],
            zero_formats=["", "%Y", "%m.%Y", "%d.%m.", "%H:%M", "%H:%M"],
            offset_formats=["", "%Y", "%Y", "%d.%m.%Y", "%d.%m.%Y", "%d.%m.%Y %H:%M"]))
    ax.set_xlim(x.min() - pad, x.max() + pad)
    ax.set_xlabel(translate("Report", "session date"))
    if current_language() != SOURCE_LANGUAGE:
        _decimal_ticks(list(axes) + [ax2])
    for a in axes:
        a.grid(axis="y", alpha=0.3)
        a.tick_params(labelsize=7.5)
    ax2.tick_params(labelsize=7.5)
    return fig


def _decimal_ticks(axes) -> None:
    """The value axes' tick labels with the report language's decimal separator (matplotlib writes a point)."""
    from matplotlib.ticker import FuncFormatter

    sep = _number(".")  # now: the labels are drawn when the PDF is written, later
    for a in axes:
        a.yaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}".replace(".", sep)))


def _status(status: str) -> str:
    """A session's status in the report's language (the window's words, context ``ProgressView``)."""
    known = ("complete", "incomplete", "failed", "recording")
    return translate("ProgressView", status) if status in known else status


def _layout(layout: str) -> str:
    """A glove layout in the report's language."""
    return {"full": translate("Report", "full"), "reduced": translate("Report", "reduced")}.get(layout, layout)


def _joint_rows(s: SessionSummary) -> tuple[list[list[str]], list[bool]]:
    rows, shade = [], []
    for j in JOINT_NAMES:
        a = s.joints.get(j)
        if a is None:
            continue
        rows.append([joint_words(j), describe_angle(a.arom), a.describe_norm(), _fmt(a.percent_of_normal, "{:.0f} %"),
                     "-" if a.norm is None else _norm_source_words(a.norm.source)])
        shade.append(bool(a.arom.estimated))
    return rows, shade


def _finger_rows(s: SessionSummary) -> tuple[list[list[str]], list[bool]]:
    rows, shade = [], []
    for f in FINGERS:
        t = s.fingers.get(f)
        if t is None:
            continue
        rows.append([digit_words(f), describe_angle(t.tam), _fmt(t.percent_of_normal, "{:.0f} %"), describe_grade(t),
                     describe_norm_source(t.norm_source)])
        shade.append(bool(t.tam.estimated))
    return rows, shade


def _latest_pages(s: SessionSummary) -> list[Page]:
    info = s.info
    q = s.quality
    when = _datetime(info.started_utc)
    title = (translate("Report", "Latest session of the {hand}: {when} UTC").format(hand=s.hand_words, when=when)
             if s.hand in ("left", "right") else translate("Report", "Latest session: {when} UTC").format(when=when))
    page = _new_page(title, translate("Report", "{exercise}, {status}; glove {serial}, {layout} layout ({n} IMUs). "
                                      "Success: {success}. Norm: {norm}.").format(
        exercise=exercise_words(info.protocol), status=_status(info.status), serial=info.glove.serial_number,
        layout=_layout(s.layout), n=info.glove.n_imus, success=describe_success(s.success),
        norm=describe_norm_source(s.norm)))
    page.text(translate("Report", "Data quality: {frames} frames stored, {lost} lost ({seconds} s), {reconnections} "
                        "reconnections, {magnetic} s under magnetic disturbance").format(
        frames=q.frames, lost=q.lost_frames, seconds=_number(f"{q.lost_s:.1f}"), reconnections=q.reconnections,
        magnetic=_number(f"{q.magnetic_disturbance_s:.1f}"))
              + (". ⚠ " + "; ".join(q.warnings) if q.warnings else translate("Report", ": good.")), size=8.5, gap=0.2)
    pages = [page]
    page.text(translate("Report", "Active range of motion per joint"), size=11, weight="bold")
    page.text(translate("Report", "Arc between the most flexed and the most extended posture the patient held, "
                        "beside the joint's published average normal active range (negative: hyperextension; where "
                        "a source gives only the total arc, the arc), or the arc of the patient's unaffected hand "
                        "where it was measured (norm source). Shaded: estimated."), size=7.5, color="0.3")
    rows, shade = _joint_rows(s)
    if rows:
        header = [translate("Report", "joint"), translate("Report", "active range (+/- 1 SD)"),
                  translate("Report", "normal active range, deg"), translate("Report", "of normal arc"),
                  translate("Report", "norm source")]
        widths = [1.55, 1.95, 1.5, 0.72, 1.45]  # room for "the unaffected right hand, session 12"
        left = _table(page, header, rows, widths, shade=shade)
        while left:
            page = _new_page(translate("Report", "Active range of motion per joint (continued)"))
            pages.append(page)
            left = _table(page, header, left, widths, shade=shade[len(rows) - len(left):])
        cited = sorted({a.norm.source for a in s.joints.values()
                        if a.norm is not None and not _own_norm(a.norm.source)})
        if cited:
            sources = _citations()
            page.text(translate("Report", "Sources of the norms:") + " " + "; ".join(
                f"{_source_key(c)} ({c.partition(',')[2].strip()}): {_reference(sources.get(_source_key(c), c))}"
                for c in cited) + ".", size=7, color="0.3", gap=0.15)
    else:
        page.text(translate("Report", "No active range recorded in this session."), size=9, gap=0.2)
    if page.free_in < 2.0:
        page = _new_page(translate("Report", "Latest session (continued)"))
        pages.append(page)
    page.text(translate("Report", "Total Active Motion and ASSH grade per finger"), size=11, weight="bold")
    rows, shade = _finger_rows(s)
    if rows:
        _table(page, [translate("Report", "finger"), translate("Report", "TAM (+/- 1 SD)"),
                      translate("Report", "of norm"), translate("Report", "ASSH grade"),
                      translate("Report", "norm used")], rows, [1.0, 2.1, 0.65, 1.8, 1.62], shade=shade)
    else:
        page.text(translate("Report", "No TAM stored for this session (TAM is taken in the exercises that close the "
                            "fist)."), size=9)
    return pages


def _citations() -> dict[str, str]:
    """The hand model's sources by key (``aaos1965``: the full reference)."""
    import resources

    return dict(resources.load_json("hand_model.json").get("sources", {}))


def _own_norm(source: str) -> bool:
    """Whether a norm is the patient's own unaffected hand (not a published source)."""
    return source.startswith("the unaffected ")


def _norm_source_words(source: str) -> str:
    """A norm's source as the table shows it: the patient's own hand whole, a published one by its key."""
    return describe_norm_source(source) if _own_norm(source) else _source_key(source)


def _source_key(source: str) -> str:
    """``"aaos1965, table of average ranges"`` -> ``"aaos1965"`` (the key of the hand model's sources)."""
    return source.split(",")[0].strip()


def _reference(text: str) -> str:
    """A source's reference up to its year (the notes after it are for the project, not the report)."""
    import re

    m = re.match(r"^(.*?\b(?:19|20)\d\d)\b", text)
    return m.group(1) if m else text


def _rep_row(s: SessionSummary, r, with_date: bool) -> list[str]:
    m = r.metrics
    rec = "-" if r.recognised is None else f"{gesture_words(r.recognised)} ({100 * r.confidence:.0f} %)"
    row = [str(r.index + 1), gesture_words(r.gesture), describe_outcome(r), rec,
           _fmt_metric(m, "reaction_time_s"), _fmt_metric(m, "peak_speed_rad_s", "{:.0f}", DEG),
           _fmt_metric(m, "attainment", "{:.0f}", 100.0), _fmt(m["hold_s"].value if "hold_s" in m else None, "{:.1f}")]
    return ([_date(s.info.started_utc)] if with_date else []) + row


GESTURE_WORDS = {"fist_clench": QT_TRANSLATE_NOOP("Report", "fist clench"),
                 "index_point": QT_TRANSLATE_NOOP("Report", "index point"),
                 "open_hand": QT_TRANSLATE_NOOP("Report", "open hand"),
                 "pinch": QT_TRANSLATE_NOOP("Report", "pinch"),
                 "thumbs_up": QT_TRANSLATE_NOOP("Report", "thumbs up"),
                 "rest": QT_TRANSLATE_NOOP("Report", "rest")}


def gesture_words(gesture: str) -> str:
    """A gesture in words of the report's language; another by its name."""
    return translate("Report", GESTURE_WORDS[gesture]) if gesture in GESTURE_WORDS else gesture.replace("_", " ")


def _repetition_pages(sessions: list[SessionSummary]) -> list[Page]:
    latest = sessions[-1]
    page = _new_page(translate("Report", "Repetitions"),
                     translate("Report", "Shaded: not successful or no movement detected, with why. ±: one SD; "
                               "~: an estimate (see page 1)."))
    pages = [page]
    header = [translate("Report", "rep"), translate("Report", "gesture"), translate("Report", "outcome"),
              translate("Report", "recognised (confidence)"), translate("Report", "reaction s"),
              translate("Report", "peak °/s"), translate("Report", "reached %"), translate("Report", "hold s")]
    widths = [0.35, 0.9, 2.45, 1.08, 0.72, 0.64, 0.55, 0.45]

    def fill(title, hdr, rows, shade, w):
        nonlocal page
        if page.free_in < 1.0:
            page = _new_page(translate("Report", "Repetitions (continued)"))
            pages.append(page)
        page.text(title, size=11, weight="bold")
        left = _table(page, hdr, rows, w, shade=shade)
        while left:
            page = _new_page(translate("Report", "Repetitions (continued)"))
            pages.append(page)
            left = _table(page, hdr, left, w, shade=shade[len(rows) - len(left):])

    reps = latest.repetitions
    if reps:
        fill(translate("Report", "Latest session, {when}: every repetition").format(
            when=_datetime(latest.info.started_utc)), header,
             [_rep_row(latest, r, False) for r in reps], [not r.success for r in reps], widths)
    else:
        page.text(translate("Report", "The latest session has no repetition."), size=9)
    earlier = [(s, r) for s in sessions[:-1] for r in s.failed]
    if earlier:
        earlier = earlier[::-1]  # newest first
        fill(translate("Report", "Earlier sessions: repetitions that did not succeed, newest first"),
             [translate("Report", "date")] + header,
             [_rep_row(s, r, True) for s, r in earlier], [True] * len(earlier),
             [0.8] + [0.3, 0.8, 2.35, 0.92, 0.72, 0.64, 0.52, 0.4])
    return pages


def _program_pages(section) -> list[Page]:
    from assessment.programs.report import PROGRAM_HEADER, WEEK_HEADER

    page = _new_page(translate("Report", "Home program and adherence"))
    pages = [page]
    for paragraph in section.summary:
        page.text(paragraph, size=8.5, gap=0.12)
    for title, header, rows, widths in (
            (translate("Report", "Programs set"), [translate("programs", h) for h in PROGRAM_HEADER],
             section.programs, [0.8, 0.8, 2.97, 1.3, 1.3]),
            (translate("Report", "Adherence per week"), [translate("programs", h) for h in WEEK_HEADER],
             section.weeks, [1.0, 1.6, 0.9, 1.4, 2.27])):
        page.text(title, size=11, weight="bold")
        left = _table(page, header, rows, widths)
        while left:
            page = _new_page(translate("Report", "{title} (continued)").format(title=title))
            pages.append(page)
            left = _table(page, header, left, widths)
    return pages


def report_figures(db, patient: str, language: str = SOURCE_LANGUAGE) -> list:
    """The report's pages as :class:`matplotlib.figure.Figure` objects (``ValueError``: no such patient), in
    ``language`` (a code of :data:`assessment.translations.LANGUAGES`: its texts, numbers and dates)."""
    with use_language(language):  # the summaries' words too (assessment.summaries translates them)
        return _report_figures(db, patient)


def _report_figures(db, patient: str) -> list:
    from assessment.programs.report import program_section

    sessions = patient_history(db, patient)
    generated = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    pages = [p.fig for p in _sessions_pages(patient, sessions, generated)]
    section = program_section(db, patient)
    if section is not None:
        pages += [p.fig for p in _program_pages(section)]
    if sessions:
        pages.append(_progress_page(sessions))
        for hand in hands_of(sessions):  # the latest session of each hand, the affected hand first
            pages += [p.fig for p in _latest_pages([s for s in sessions if s.hand == hand][-1])]
        pages += [p.fig for p in _repetition_pages(sessions)]
    for k, fig in enumerate(pages):
        fig.text(0.5, 0.25 / A4_IN[1], translate("Report", "{patient}, page {k} of {n}").format(
            patient=patient, k=k + 1, n=len(pages)), fontsize=7, ha="center", color="0.4")
    return pages


def write_report(db, patient: str, out: str | os.PathLike, language: str = SOURCE_LANGUAGE) -> Path:
    """Write the progress report of ``patient`` to the PDF ``out`` in ``language``; returns its path.

    Raises ``ValueError`` when there is no such patient.
    """
    # Figure objects drawn straight onto the PDF backend: no backend is selected, so a GUI process that
    # uses matplotlib elsewhere keeps its own, and no window toolkit is ever loaded here.
    from matplotlib.backends.backend_pdf import PdfPages

    pages = report_figures(db, patient, language)
    title = catalog(language).translate("Report", "Glove Rehab progress report: {patient}").format(patient=patient)

    def write(f) -> None:
        with PdfPages(f, metadata={"Title": title,
                                   "Creator": "glove-rehab"}) as pdf:
            for fig in pages:
                pdf.savefig(fig)

    # Like every patient file: atomic, and readable by the user only (0600 whatever the umask).
    dest = write_private(out, write)
    return dest
