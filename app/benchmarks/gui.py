"""``glove-rehab bench gui``: the GUI's frame rate, worst GUI-thread stall, GUI-thread CPU and view-switch
pause while a full glove streams.

The simulated full glove (12 IMUs) streams at 100 Hz in real time through the whole engine (pipeline with
the joint solver, ring buffer) while the window shows, in turn, the live joints view with all 20 joints
plotted and a guided session (protocol runner, recorder writing SQLite, 3D hand, curves). Measured on the
GUI thread:

- frame rate: the window's frame-timer redraws per second, and the window's repaints per second (Qt's
  update requests delivered to it and to its native children, one per pass of the event loop: what
  reached the screen, the timer's redraws coalesced), and the 3D hand's own GL window's beside them;
- stall: a 5 ms probe timer's longest gap beyond its interval, i.e. the longest time the GUI thread could
  not react to input, and its 99th percentile (on a machine whose cores are shared, the worst gap is as
  often the operating system's scheduling as the program's);
- CPU: the GUI thread's own CPU time (``time.thread_time`` on it) over the wall time, in % of one core, and
  the whole program's (``time.process_time``: the engine's worker, and Mesa's threads that rasterise the 3D
  hand under software OpenGL, which the GUI thread waits for but does not count);
- cost of a frame: the GUI thread's CPU time for one frame of the view that shows new samples and the
  repaint it causes (median and 95th percentile of 60; a tree whose display is paced is measured on its
  real frames, a frame's time apart; an older tree, which redrew the whole window for every new sample,
  made to redraw in full each time); the figure that a loaded machine inflates least, unlike the rates
  above. At 60 frames/s a
  frame may cost 1000 / 60 * 25 % = 4.2 ms for the GUI thread to stay under a quarter of a core (the 3D
  hand's own OpenGL window is drawn apart and is not in this figure);
- cost of a frame without a stream: the same, on made-up samples written into the ring buffer before each
  frame, no engine running (:func:`synthetic_frame_cost_ms`): the same input for every tree and no other
  thread of the program at work, so the steadiest figure on a shared machine;
- the 3D hand: wall time of posing it and drawing it once (``set_angles`` on a changing posture, then its
  OpenGL framebuffer rendered and read back), median of 60, in the guided session's view;
- view switch: with the session still streaming, the window switches between every ordered pair of its
  views (the navigation buttons' :meth:`MainWindow.show_view`); the pause is the time from the switch until
  the new view is laid out and painted (the events the switch posted processed), worst and median.

Targets (issue 18 and issue 17): 60 frames/s, no stall over 17 ms, the GUI thread under 25 % of a core,
a view switch under 50 ms.

``--against REV`` measures the tree of git revision ``REV`` of this checkout beside this one, each in a
fresh process running *this* module's measurement (so both are measured the same way), one after the
other: on a shared machine the ratio is what counts. ``--gather-ms MS`` makes the engine hand over a chunk
of frames every MS ms instead of its own 40: the window can show at most one new picture per chunk, so this
weighs repaints per second against GUI-thread time (``docs/gui-performance.md``).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from glove.cli.options import bounded_float, bounded_int

ROOT = Path(__file__).resolve().parents[2]  # the checkout this module belongs to
TARGET_FPS = 60.0
TARGET_STALL_MS = 17.0
TARGET_CPU_PERCENT = 25.0
TARGET_SWITCH_MS = 50.0
TARGET_FRAME_MS = 1000.0 / TARGET_FPS * TARGET_CPU_PERCENT / 100.0
FRAME_COST_FRAMES = 60
SYNTHETIC_FRAMES = 120
PROBE_MS = 5
SETTLE_MS = 150  # between two measured switches: the previous view's deferred work done
_TIMEOUT_S = 900.0


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seconds", type=bounded_float(0.0, 3600.0, low_open=True), default=10.0,
                   help="seconds measured per view (default 10)")
    p.add_argument("--layout", choices=("full", "reduced"), default="full", help="simulated glove layout")
    p.add_argument("--against", metavar="REV", help="also measure the git revision REV of this checkout")
    p.add_argument("--gather-ms", type=bounded_float(1.0, 1000.0), default=None,
                   help="the engine's chunk: ms of frames gathered per pipeline call (default: the engine's own, "
                        "40; the GUI gets one new picture per chunk; a tree without this setting ignores it)")
    p.add_argument("--sessions", type=bounded_int(0, 100), default=3,
                   help="sessions the patient already has (recorded first with session --headless on the simulator, "
                        "so that the progress view has a history to load and replay; default 3)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def measure(seconds: float = 10.0, layout: str = "full", gather_ms: float | None = None, sessions: int = 0) -> dict:
    """Run the window against a real-time simulated glove; the figures per view and of the view switches."""
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6.QtCore import QCoreApplication, QElapsedTimer, QEvent, QEventLoop, QObject, QTimer
    from PySide6.QtWidgets import QApplication, QWidget

    from app.context import AppContext
    from app.gui import prepare_qt
    from app.main_window import MainWindow
    from app.settings import open_settings
    from app.style import apply_style
    from assessment.storage import Database

    if QApplication.instance() is None:
        prepare_qt()
    app = QApplication.instance() or QApplication([])
    apply_style(app)
    results = {"platform": app.platformName(), "layout": layout, "seconds_per_view": seconds, "views": {}}
    with tempfile.TemporaryDirectory() as tmp:
        db_path = Path(tmp) / "bench.sqlite3"
        if sessions:
            from app.benchmarks.startup import PATIENT, make_database

            make_database(db_path, sessions, reps=2)  # the real command, on the simulator at full speed
        with Database.open(db_path) as db:
            pid = db.patient_id(PATIENT) if sessions else db.add_patient("Benchmark")
        results["sessions_before"] = sessions
        ctx = AppContext(open_settings(Path(tmp) / "settings.ini"), db_path, sim_speed="1")
        ctx.set_source("sim", sim_layout=layout)
        if gather_ms is not None:
            ctx.engine.gather_s = gather_ms / 1000.0
        results["gather_ms"] = gather_ms
        window = MainWindow(ctx)
        window.resize(1280, 800)
        window.show()
        ctx.set_patient(pid, PATIENT if sessions else "Benchmark")
        results["frame_timer_hz"] = 1000.0 / max(1, window.timer.interval())
        frames = {"n": 0, "painted": 0, "hand": 0}
        original = window.refresh

        def counted_refresh():
            frames["n"] += 1
            original()

        window.timer.timeout.disconnect()
        window.timer.timeout.connect(counted_refresh)

        paint_clock = QElapsedTimer()
        paint_clock.start()
        passes = {"window": -1}

        class RepaintCounter(QObject):
            """Counts the pictures that reached the screen: the update requests of the window and of its
            native children (the 3D hand's GL container makes its neighbours native windows, which get
            their own), those of one pass of the event loop (the same millisecond) counted once."""

            def eventFilter(self, obj, event):
                if event.type() == QEvent.Type.UpdateRequest and isinstance(obj, QWidget) and obj.window() is window:
                    now = paint_clock.elapsed()
                    if now != passes["window"]:
                        frames["painted"] += 1
                    passes["window"] = now
                return False

        counter = RepaintCounter()
        app.installEventFilter(counter)
        # The 3D hand's own GL window: the pictures it renders (its update requests and swaps are more).
        gl = getattr(window.session_view.hand_view, "gl", None)
        if gl is not None:
            real_paint = type(gl).paintGL

            def counted_paint(self, *args, **kwargs):
                frames["hand"] += 1
                return real_paint(self, *args, **kwargs)

            type(gl).paintGL = counted_paint  # the class is the one window's own (hand3d._gl_window_class)

        def wait_for_angles(loop: QEventLoop) -> None:
            # The reference pose takes its seconds before joint angles flow.
            deadline = time.monotonic() + 30.0
            while ctx.engine.angles.written == 0 and time.monotonic() < deadline:
                QTimer.singleShot(20, loop.quit)  # waits without spinning (the machine is shared)
                loop.exec()

        def run_view(name: str, start) -> None:
            start()
            loop = QEventLoop()
            wait_for_angles(loop)
            worst = {"gap_ms": 0.0}
            gaps = []
            clock = QElapsedTimer()
            clock.start()
            last = {"t": clock.elapsed()}

            def probe():
                now = clock.elapsed()
                worst["gap_ms"] = max(worst["gap_ms"], now - last["t"] - PROBE_MS)
                gaps.append(now - last["t"] - PROBE_MS)
                last["t"] = now

            probe_timer = QTimer()
            probe_timer.setInterval(PROBE_MS)
            probe_timer.timeout.connect(probe)
            frames["n"], frames["painted"], frames["hand"] = 0, 0, 0
            written0 = ctx.engine.angles.written
            t0, cpu0, proc0 = time.monotonic(), time.thread_time(), time.process_time()
            probe_timer.start()
            QTimer.singleShot(int(seconds * 1000), loop.quit)
            loop.exec()
            probe_timer.stop()
            elapsed, cpu, proc = time.monotonic() - t0, time.thread_time() - cpu0, time.process_time() - proc0
            cost = frame_cost_ms(window)
            results["views"][name] = {
                "frame_cost_ms": cost[0], "frame_cost_p95_ms": cost[1],
                "fps": frames["n"] / elapsed, "repaints_per_s": frames["painted"] / elapsed,
                "hand_repaints_per_s": frames["hand"] / elapsed,
                "worst_stall_ms": max(0.0, worst["gap_ms"]),
                # inclusive: with few gaps the exclusive default can extrapolate above the worst one
                "stall_p99_ms": (max(0.0, float(statistics.quantiles(gaps, n=100, method="inclusive")[98]))
                                 if len(gaps) > 1 else 0.0),
                "gui_cpu_percent": 100.0 * cpu / elapsed,
                "process_cpu_percent": 100.0 * proc / elapsed,
                "samples_per_s": (ctx.engine.angles.written - written0) / elapsed,
                "dropped_frames": ctx.engine.status.snapshot().dropped,
            }

        def all_joints():
            for i in range(window.live_view.joint_list.count()):
                item = window.live_view.joint_list.item(i)
                if item.data(256):
                    item.setCheckState(item.checkState().Checked)
            window.show_view(3)

        def live():
            all_joints()
            window.live_view._toggle()

        all_joints()
        results["synthetic_frame_ms"] = {"live_joints_20": synthetic_frame_cost_ms(window)}
        window.show_view(2)
        results["synthetic_frame_ms"]["guided_session"] = synthetic_frame_cost_ms(window)

        def session():
            ctx.engine.stop()
            window.show_view(2)
            window.session_view.reps_spin.setValue(50)  # still running through the view switches below
            window.session_view.start_session()

        run_view("live_joints_20", live)
        run_view("guided_session", session)
        results["hand3d_frame_ms"] = hand_frame_ms(window.session_view.hand_view)
        results["view_switch"] = measure_view_switches(app, window)
        app.removeEventFilter(counter)
        window.close()
        # Gone before its context and database folder are (and before a caller's QApplication is).
        window.deleteLater()
        QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
        app.processEvents()
    v = results["views"].values()
    results["fps_min"] = min(x["fps"] for x in v)
    results["worst_stall_ms"] = max(x["worst_stall_ms"] for x in v)
    results["gui_cpu_percent_max"] = max(x["gui_cpu_percent"] for x in v)
    results["frame_cost_ms_max"] = max(x["frame_cost_ms"] for x in v)
    results["streamed"] = all(x["samples_per_s"] > 50.0 for x in v)  # the glove really streamed meanwhile
    results["meets_targets"] = (results["streamed"] and results["fps_min"] >= 0.97 * TARGET_FPS
                                and results["worst_stall_ms"] <= TARGET_STALL_MS
                                and results["gui_cpu_percent_max"] <= TARGET_CPU_PERCENT
                                and results["view_switch"]["worst_ms"] <= TARGET_SWITCH_MS)
    return results


def frame_cost_ms(window, frames: int = FRAME_COST_FRAMES) -> tuple[float, float]:
    """(median, 95th percentile) GUI-thread CPU ms of one frame of the window's view that shows new samples
    and the repaint it causes (the events it posted processed), the frame timer held meanwhile.

    A tree whose engine paces the display (``Engine.shown_rows``) is measured on its real frames: a frame's
    time apart (not measured), each frame draws the samples the display clock reached. An older tree
    redrew the whole window from the ring buffer on every frame with a new sample, so it is made to do so
    each time (its ``_last_written`` forgotten)."""
    import numpy as np
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance()
    view = window.current_view()
    paced = hasattr(window.ctx.engine, "shown_rows")
    window.timer.stop()
    costs = []
    try:
        for _ in range(frames):
            if paced:
                time.sleep(1.0 / TARGET_FPS)  # a frame's worth of samples comes due
            elif hasattr(view, "_last_written"):
                view._last_written = -1  # redraw from the ring buffer even when no sample came since the last frame
            c0 = time.thread_time()
            window.refresh()
            app.processEvents()  # the scene's dirty items, then the window's update request: the paint
            app.processEvents()
            costs.append(1000.0 * (time.thread_time() - c0))
    finally:
        window.timer.start()
    return float(np.median(costs)), float(np.percentile(costs, 95))


def synthetic_frame_cost_ms(window, frames: int = SYNTHETIC_FRAMES) -> tuple[float, float]:
    """(median, 95th percentile) GUI-thread CPU ms of a frame of the window's view, and of the repaint it
    causes, with no stream: the ring buffer filled with a minute of made-up joint angles (every joint moving,
    five of them with an SD that makes them estimates), then one or two samples written before each frame
    (100 Hz at 60 frames/s). The same input for every tree and no other thread at work: the steadiest figure
    of this benchmark on a shared machine. No stream runs, so a paced tree draws everything on every frame
    (the names at the curves' ends and the 3D hand too)."""
    import numpy as np
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance()
    buf = window.ctx.engine.angles
    written = {"n": 0}

    def write(n: int) -> None:
        t = (written["n"] + np.arange(n)) * 0.01
        a = np.radians(30.0 + 30.0 * np.sin(t[:, None] * (1.0 + np.arange(20)) / 5.0))
        sd = np.full_like(a, 0.01)
        sd[:, 3::4] = 0.3
        buf.extend(t, a, sd)
        written["n"] += n

    window.timer.stop()
    costs = []
    try:
        for _ in range(5):
            app.processEvents()
        write(6000)
        for k in range(30 + frames):
            write(1 if k % 3 else 2)
            c0 = time.thread_time()
            window.refresh()
            app.processEvents()
            app.processEvents()
            if k >= 30:
                costs.append(1000.0 * (time.thread_time() - c0))
    finally:
        buf.clear()
        window.timer.start()
    return float(np.median(costs)), float(np.percentile(costs, 95))


def hand_frame_ms(view, frames: int = FRAME_COST_FRAMES) -> float | None:
    """Median wall ms of posing the 3D hand and rendering it once (``None`` without OpenGL)."""
    import numpy as np

    from glove.hand_model.joints import JOINT_NAMES

    if not getattr(view, "uses_opengl", False):
        return None
    flex = np.array([n.endswith("_flex") for n in JOINT_NAMES], dtype=float)
    view.grab_image()
    times = []
    for k in range(frames):
        t0 = time.perf_counter()
        view.set_angles(np.radians(40.0 + 35.0 * np.sin(k / 8.0)) * flex)
        view.grab_image()
        times.append(1000.0 * (time.perf_counter() - t0))
    return float(np.median(times))


def measure_view_switches(app, window) -> dict:
    """Pause (ms) of switching from every view to every other one while the engine streams."""
    from PySide6.QtCore import QEventLoop, QTimer

    def settle(ms: int) -> None:
        loop = QEventLoop()
        QTimer.singleShot(ms, loop.quit)
        loop.exec()

    n = len(window.views)
    # Every view shown once first: the first show of a page lays it out from nothing (a start-up cost,
    # not a switch).
    for i in range(n):
        window.show_view(i)
        settle(SETTLE_MS)
    pauses = {}
    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            window.show_view(i)
            settle(SETTLE_MS)
            t0 = time.perf_counter()
            window.show_view(j)
            # Everything the switch posted (layout, the new page's paint, a GL window's expose) done.
            app.processEvents()
            app.processEvents()
            pauses[f"{window.views[i].title} -> {window.views[j].title}"] = 1000.0 * (time.perf_counter() - t0)
    worst = max(pauses, key=pauses.get)
    return {"median_ms": statistics.median(pauses.values()), "worst_ms": pauses[worst], "worst_pair": worst,
            "pairs": pauses}


def _measure_in_child(tree: Path, seconds: float, layout: str, gather_ms: float | None = None,
                      sessions: int = 0) -> dict:
    """:func:`measure` in a fresh Python process on the code of ``tree`` (this module's measurement, loaded
    from its file, so that an older tree is measured the same way)."""
    code = ("import importlib.util, json, sys\n"
            f"spec = importlib.util.spec_from_file_location('_bench_gui', {str(Path(__file__))!r})\n"
            "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m)\n"
            f"print('RESULT' + json.dumps(m.measure({seconds!r}, {layout!r}, {gather_ms!r}, {sessions!r})))\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = subprocess.run([sys.executable, "-c", code], cwd=tree, env=env, check=True, capture_output=True,
                         text=True, timeout=_TIMEOUT_S).stdout
    return json.loads(next(line for line in out.splitlines() if line.startswith("RESULT"))[len("RESULT"):])


def measure_against(rev: str, seconds: float, layout: str, gather_ms: float | None = None, sessions: int = 0) -> dict:
    """The figures of the tree at git revision ``rev`` and of this checkout, each in its own process."""
    from app.benchmarks.startup import extract_revision

    with tempfile.TemporaryDirectory(prefix="glove-rehab-gui-") as tmp:
        tree = extract_revision(rev, Path(tmp))
        return {rev: _measure_in_child(tree, seconds, layout, gather_ms, sessions),
                "now": _measure_in_child(ROOT, seconds, layout, gather_ms, sessions)}


def _row(name: str, x: dict) -> str:
    repaints = f" ({x['repaints_per_s']:4.1f} repaints/s)" if "repaints_per_s" in x else ""
    if x.get("hand_repaints_per_s"):
        repaints += f" (3D hand {x['hand_repaints_per_s']:4.1f}/s)"
    p99 = f" (p99 {x['stall_p99_ms']:4.1f})" if "stall_p99_ms" in x else ""
    return (f"  {name:<16} {x['fps']:5.1f} frames/s{repaints}   worst stall {x['worst_stall_ms']:5.1f} ms{p99}   "
            f"GUI thread {x['gui_cpu_percent']:5.1f} % of a core"
            + (f" (whole program {x['process_cpu_percent']:5.1f} %)" if "process_cpu_percent" in x else "")
            + f"   {x['samples_per_s']:5.1f} joint samples/s   "
            f"dropped {x['dropped_frames']}"
            + (f"\n  {'':<16} a frame costs the GUI thread {x['frame_cost_ms']:5.2f} ms "
               f"(95th percentile {x['frame_cost_p95_ms']:5.2f} ms)" if "frame_cost_ms" in x else ""))


def _print_one(r: dict, label: str) -> None:
    gather = f", engine chunks of {r['gather_ms']:g} ms" if r.get("gather_ms") else ""
    print(f"{label}: frame timer {r.get('frame_timer_hz', 0):.0f} Hz{gather}")
    for name, x in r["views"].items():
        print(_row(name, x))
    for name, (median, p95) in r.get("synthetic_frame_ms", {}).items():
        print(f"  {name:<16} a frame without a stream (the same made-up samples for every tree) costs the GUI "
              f"thread {median:5.2f} ms (95th percentile {p95:5.2f} ms)")
    if r.get("hand3d_frame_ms") is not None:
        print(f"  3D hand          posed and drawn in {r['hand3d_frame_ms']:5.2f} ms (median)")
    s = r["view_switch"]
    print(f"  view switch      median {s['median_ms']:5.1f} ms   worst {s['worst_ms']:5.1f} ms "
          f"({s['worst_pair']}, {len(s['pairs'])} switches)")
    if not r["streamed"]:
        print("  the simulated glove did not stream joint angles: the figures do not measure anything")


def run(args: argparse.Namespace) -> int:
    if args.against:
        both = measure_against(args.against, args.seconds, args.layout, args.gather_ms, args.sessions)
        r = both["now"]
    else:
        both, r = None, measure(args.seconds, args.layout, args.gather_ms, args.sessions)
    if args.json:
        print(json.dumps(both if both is not None else r, indent=1))
        return 0
    print(f"GUI benchmark: simulated {r['layout']} glove at 100 Hz, real time, Qt platform {r['platform']}, "
          f"{r['seconds_per_view']:g} s per view, the patient with {r.get('sessions_before', 0)} sessions before")
    if both is not None:
        _print_one(both[args.against], f"at {args.against}")
    _print_one(r, "now")
    if both is not None:
        old = both[args.against]
        print(f"ratio (at {args.against} / now): worst stall "
              f"{old['worst_stall_ms'] / max(r['worst_stall_ms'], 0.1):.2f}x, GUI CPU "
              f"{old['gui_cpu_percent_max'] / max(r['gui_cpu_percent_max'], 0.1):.2f}x, worst view switch "
              f"{old['view_switch']['worst_ms'] / max(r['view_switch']['worst_ms'], 0.1):.2f}x, frame cost "
              f"{old['frame_cost_ms_max'] / max(r['frame_cost_ms_max'], 0.01):.2f}x")
        if "synthetic_frame_ms" in old and "synthetic_frame_ms" in r:
            print("ratio of the frame without a stream (at {} / now): {}".format(args.against, ", ".join(
                f"{name} {old['synthetic_frame_ms'][name][0] / max(r['synthetic_frame_ms'][name][0], 0.01):.2f}x"
                for name in r["synthetic_frame_ms"])))
    print(f"targets: >= {TARGET_FPS:.0f} frames/s, no stall > {TARGET_STALL_MS:.0f} ms, GUI thread <= "
          f"{TARGET_CPU_PERCENT:.0f} % of a core (a frame <= {TARGET_FRAME_MS:.1f} ms), view switch <= "
          f"{TARGET_SWITCH_MS:.0f} ms: "
          f"{'met' if r['meets_targets'] else 'NOT met'}")
    return 0 if r["meets_targets"] else 1
