"""The ranges a simulated session's options may take, in one place for ``Scenario``, ``sim://`` and the CLI.

Plain constants (no numpy), so the command line can state them in ``--help`` without importing the simulator.
Each is a closed interval ``(low, high)``.
"""

from __future__ import annotations

MAX_REPS = 500
"""Repetitions of one gesture in one session or simulation (a long therapy block is 50-100; 500 fist clenches
are about 40 minutes of simulated motion)."""
REPS_RANGE = (1, MAX_REPS)
SEED_RANGE = (0, 2**32 - 1)
"""numpy's seeds."""
HAND_LENGTH_RANGE_MM = (100.0, 260.0)
"""Wrist crease to middle fingertip: the hand model's range (``glove.hand_model.hand.hand_from_size``)."""
HAND_BREADTH_RANGE_MM = (40.0, 140.0)
"""Across the knuckles: the hand model's range."""
IMPAIRMENT_RANGE = (0.0, 1.0)
RATE_RANGE_HZ = (20.0, 1000.0)
"""Sample rates the simulator produces: the glove's 100 Hz, the paper's 50 Hz, BROAD's 285.7 Hz."""
REFERENCE_RANGE_S = (0.0, 60.0)
"""The still reference pose at the start. The pipeline needs half a second of it and refuses a recording
with less; a shorter one is still simulated, to test exactly that."""
FRAME_DROP_RANGE = (0.0, 0.5)
REPETITION_RANGE = (0, 1000)
"""Which repetition of a CyberGlove trial file."""
SOURCE_DISTANCE_RANGE_CM = (2.0, 100.0)
"""Distance of a simulated magnetic source (phone, laptop, magnet) from the palm's IMU: from touching the glove
(2 cm, where a small magnet already saturates nothing but the point-dipole model is at its limit) to across the
table (1 m, where a phone adds 0.2 µT)."""
ERROR_RATE_RANGE = (0.0, 1.0)
"""Fraction of a cued patient's repetitions done wrong (another gesture, or only part of the way)."""
REACTION_RANGE_S = (0.05, 5.0)
"""A cued patient's nominal healthy reaction time to a "go" cue (impairment slows it further)."""
MOVEMENT_RANGE_S = (0.1, 10.0)
"""A cued patient's nominal healthy movement time to the target posture (impairment slows it further)."""
