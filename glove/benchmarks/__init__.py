"""Benchmarks behind ``glove-rehab bench NAME``: commands that print measured figures, never timed tests.

Each module listed in :data:`BENCHMARKS` exposes ``add_arguments(parser)`` and ``run(args) -> int``; the
assessment and app layers list theirs the same way, and ``app/cli.py`` puts them all under ``bench``.
"""

# name -> (module of the benchmark, one-line help)
BENCHMARKS: dict[str, tuple[str, str]] = {
    "decoder": ("glove.benchmarks.decoder", "wire-protocol decoder frames/s beside the 100 Hz x 12-IMU requirement"),
    "simulate": ("glove.benchmarks.simulation", "time to simulate one minute of a glove at 100 Hz"),
    "orientation": ("glove.benchmarks.orientation", "orientation RMSE on the BROAD trials, beside open filters"),
    "throughput": ("glove.benchmarks.throughput", "IMU-samples/s of the orientation filter for a 12-IMU glove"),
    "reconstruction": ("glove.benchmarks.reconstruction", "joint-angle RMSE against ground truth, both layouts"),
    "disturbance": ("glove.benchmarks.disturbance",
                    "joint-angle RMSE with a phone, a magnet, a watch, a steel table, or no calibration"),
    "uncertainty": ("glove.benchmarks.uncertainty", "calibration of the joint angles' SDs, both layouts"),
    "solvers": ("glove.benchmarks.solvers", "per-joint RMSE of every joint solver from true orientations"),
    "rehab-postures": ("glove.benchmarks.rehab_postures",
                       "peak flexion per finger on protocol gestures of held-out simulated patients"),
    "magscreen": ("glove.benchmarks.mag_screen", "fraction of real BROAD frames the magnetometer screen flags"),
    "prior-cv": ("glove.benchmarks.prior_cv", "cross-validation of the reduced layout's prior (choice of the mixture)"),
    "reduced-oracle": ("glove.benchmarks.reduced_oracle",
                       "how well any prior could guess what the reduced layout's IMUs do not show"),
}
