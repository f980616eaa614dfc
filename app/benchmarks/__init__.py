"""Benchmarks of the whole program: the GUI (it imports Qt, so it lives in ``app/``, not in
``glove/benchmarks``) and the fault probe (it drives every layer through the command line)."""

BENCHMARKS: dict[str, tuple[str, str]] = {
    "gui": ("app.benchmarks.gui", "GUI frame rate and worst GUI-thread stall while a full glove streams"),
    "startup": ("app.benchmarks.startup", "start-up: wall time and memory of --version, history --json and more"),
    "faults": ("app.benchmarks.faults", "the fault probe: bad options and files through the real command line"),
}
