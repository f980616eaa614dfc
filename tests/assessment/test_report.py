"""The PDF report on a seeded database: what each page says (read from the figures before they are saved),
and the PDF itself."""

from __future__ import annotations

import re
import shutil
import subprocess

import matplotlib.dates as mdates
import numpy as np
import pytest

from assessment.report import report_figures, write_report
from assessment.storage import Database
from tests.assessment import report_seed as seed


def page_text(fig) -> str:
    """Every string drawn on a figure: figure texts, axes titles, labels, tick labels, legends, annotations."""
    parts = [t.get_text() for t in fig.texts]
    for ax in fig.axes:
        parts += [ax.get_title(loc="left"), ax.get_title(), ax.get_ylabel(), ax.get_xlabel()]
        parts += [t.get_text() for t in ax.texts]
        legend = ax.get_legend()
        if legend is not None:
            parts += [t.get_text() for t in legend.get_texts()]
    return " ".join(" ".join(p.split()) for p in parts)  # wrapped lines read as one


@pytest.fixture(scope="module")
def seeded(tmp_path_factory):
    path = tmp_path_factory.mktemp("report") / "seed.db"
    seed.seed(path)
    return path


@pytest.fixture(scope="module")
def pages(seeded):
    with Database.open(seeded) as db:
        return report_figures(db, seed.PATIENT)


def test_the_sessions_page_lists_dates_layouts_success_and_quality(pages):
    text = page_text(pages[0])
    for s in range(len(seed.DAYS)):
        assert seed.session_date(s).strftime("%Y-%m-%d %H:%M") in text
    assert "reduced (6 IMUs)" in text and "full (12 IMUs)" in text
    assert "3 of 5 (60 %, 95 % CI 23-88 %); 1 without movement" in text
    assert "30 lost frames (0.3 s), 1 reconnections, 12 s magnetic disturbance" in text
    assert "incomplete: the glove stream ended before the protocol did" in text
    assert "~54 %" in text  # the reduced glove's little finger is estimated
    assert "Wilson score interval" in text and "not recorded" in text


def test_the_progress_page_has_dates_on_its_time_axis(pages):
    fig = pages[1]
    text = page_text(fig)
    assert "Total Active Motion per finger" in text and "95 % CI" in text and "Hollow points: estimated" in text
    bottom = fig.axes[3]
    assert isinstance(bottom.xaxis.get_major_formatter(), mdates.ConciseDateFormatter)
    lo, hi = bottom.get_xlim()
    first, last = mdates.date2num(seed.session_date(0)), mdates.date2num(seed.session_date(5))
    assert lo < first and last < hi and hi - lo < (last - first) * 1.5
    assert bottom.get_xlabel() == "session date"


def test_the_latest_session_page_puts_joints_beside_their_norms(pages):
    text = page_text(pages[2])
    assert "Latest session: 2026-11-09 09:30 UTC" in text and "reduced layout (6 IMUs)" in text
    # Measured: value and SD; estimated: "about", never as a measurement.
    from assessment.metrics.norms import joint_norms

    pip = joint_norms()["index_pip_flex"]
    assert (f"index PIP flexion {seed.arom_deg(5, 'index_pip_flex'):.0f} +/- 2 deg {np.degrees(pip.min_rad):.0f} to "
            f"{np.degrees(pip.max_rad):.0f} (arc {np.degrees(pip.arc_rad):.0f})") in text
    assert pip.source.split(",")[0] in text and "no published norm" in text and "Sources of the norms" in text
    assert f"index DIP flexion about {seed.arom_deg(5, 'index_dip_flex'):.0f} +/- 12 deg (estimated)" in text
    assert "little about 172 +/- 12 deg (estimated) 66 % fair" in text
    assert "index 213 +/- 2 deg 82 % good " + seed.UNAFFECTED_NORM in text
    assert "Data quality: 200 frames stored, 0 lost (0.0 s), 0 reconnections" in text


def test_the_repetition_pages_say_why_each_failed(pages):
    text = " ".join(page_text(p) for p in pages[3:])
    assert "5 fist clench no movement detected" in text
    assert text.count(f"not successful: {seed.REASON}") == sum(o.count("n") for o in seed.OUTCOMES[1:5])
    assert "not successful: reason not recorded" in text  # the session stored before v5
    assert f"page {len(pages)} of {len(pages)}" in text


def test_the_repetition_pages_show_each_timing_with_its_sd_and_mark_estimates(pages):
    text = " ".join(page_text(p) for p in pages[3:])
    # The latest session (reduced glove): reaction 0.50 s +/- 30 ms, peak speed 200 deg/s an estimate.
    assert f"0.50 ±{seed.REACTION_SD_S:.2f}" in text
    assert f"~200 ±{seed.SPEED_SD_DEG_S:.0f}" in text
    assert "reached %" in text


def test_an_old_session_says_not_recorded(tmp_path):
    path = tmp_path / "old.db"
    seed.seed(path)
    with Database.open(path) as db:
        pid = db.patient_id(seed.PATIENT)
        # Only the first session (stored as before schema v5) stays.
        for info in db.sessions(pid)[1:]:
            with db.transaction() as c:
                c.execute("DELETE FROM sessions WHERE id = ?", (info.id,))
        figs = report_figures(db, seed.PATIENT)
    text = page_text(figs[2])
    assert f"index DIP flexion {seed.arom_deg(0, 'index_dip_flex'):.0f} deg (SD not recorded)" in text
    assert "published norm (260 deg)" in text and "(grading not recorded)" in text


def test_the_pdf_has_every_page(seeded, tmp_path, pages):
    with Database.open(seeded) as db:
        out = write_report(db, seed.PATIENT, tmp_path / "r.pdf")
    body = out.read_bytes()
    assert body[:5] == b"%PDF-" and len(re.findall(rb"/Type\s*/Page(?!s)", body)) == len(pages) == 4
    if shutil.which("pdftotext"):
        text = subprocess.run(["pdftotext", "-layout", str(out), "-"], capture_output=True, text=True,
                              check=True).stdout
        # The failure reason wraps in its cell: its second line.
        assert "about 172 +/- 12 deg (estimated)" in text and "gesture: 0.4 s (at least 1.0 s)" in text


@pytest.mark.parametrize("umask", [0o022, 0o000])
def test_the_pdf_and_the_folders_made_for_it_are_private_under_any_umask(seeded, tmp_path, umask):
    """Issue 14: the report was 0644 (0666 under umask 000), written through a fixed .NAME.tmp, its new
    folders 0755; every patient file is 0600 and every folder the program creates 0700."""
    import os

    out = tmp_path / "new" / "deeper" / "report.pdf"
    mine = tmp_path / "mine"
    mine.mkdir()
    os.chmod(mine, 0o755)
    old = os.umask(umask)
    try:
        with Database.open(seeded) as db:
            write_report(db, seed.PATIENT, out)
            write_report(db, seed.PATIENT, mine / "r.pdf")
    finally:
        os.umask(old)
    assert out.stat().st_mode & 0o777 == 0o600
    assert (out.parent.stat().st_mode & 0o777, out.parent.parent.stat().st_mode & 0o777) == (0o700, 0o700)
    assert out.read_bytes().startswith(b"%PDF") and sorted(p.name for p in out.parent.iterdir()) == ["report.pdf"]
    assert mine.stat().st_mode & 0o777 == 0o755  # a folder that was there is the user's: left as it was
    assert (mine / "r.pdf").stat().st_mode & 0o777 == 0o600
