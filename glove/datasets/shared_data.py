"""Where the shared reference data lives (BROAD trials, CyberGlove recordings): one locator for the code and tests.

``$GLOVE_REHAB_SHARED_DATA`` when set, else ``../shared/data`` beside the repository root (the folder holding
``glove/``). The data is not shipped: code that needs it says where it looked (:func:`expected_shared_data_dir`),
tests that need it are skipped when it is absent (the ``shared_data`` marker of ``tests/conftest.py``).
"""

from __future__ import annotations

import os
from pathlib import Path

#: Environment variable naming the shared data folder (the one holding ``broad/`` and ``cyberglove/``).
SHARED_DATA_ENV = "GLOVE_REHAB_SHARED_DATA"


def expected_shared_data_dir() -> Path:
    """Where the shared data folder is looked for, whether or not it is there."""
    env = os.environ.get(SHARED_DATA_ENV)
    return Path(env) if env else Path(__file__).resolve().parents[3] / "shared" / "data"


def shared_data_dir() -> Path | None:
    """The shared data folder, or None when it is not there."""
    d = expected_shared_data_dir()
    return d if d.is_dir() else None
