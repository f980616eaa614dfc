"""Benchmarks of the assessment layer (``glove-rehab bench ...``; listed as in :mod:`glove.benchmarks`)."""

BENCHMARKS: dict[str, tuple[str, str]] = {
    "adherence": ("assessment.benchmarks.adherence", "time to count a year of home-program sessions into weeks"),
    "gestures": ("assessment.benchmarks.gestures", "gesture recognition accuracy and confusion, both layouts"),
    "metrics": ("assessment.benchmarks.metrics", "onset, TAM and movement-end errors of the metrics under noise"),
    "onset-sd": ("assessment.benchmarks.onset_sd", "coverage of the reaction time's SD against the true onset"),
    "kill": ("assessment.benchmarks.kill_probe", "seconds of a guided session lost to kill -9, integrity after it"),
    "clinic": ("assessment.benchmarks.clinic", "clinic server: overview p95, one upload, 20 homes at once"),
    "game": ("assessment.benchmarks.game", "the notes game's difficulty, cross-validated on simulated patients"),
}
