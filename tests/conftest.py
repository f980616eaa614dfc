"""Test tiers for the whole suite: one skip for the shared reference data, and the ``slow`` marker.

- ``@pytest.mark.shared_data``: the test reads ``../shared/data`` (BROAD trials, CyberGlove recordings,
  located by :func:`glove.datasets.shared_data.shared_data_dir`). When the folder is absent every such test is skipped
  with one reason, and nothing at collection needs it (``GLOVE_REHAB_SHARED_DATA=/nonexistent pytest
  --collect-only`` collects the whole suite). The ``shared_data`` fixture gives the folder.
- ``@pytest.mark.slow``: the test takes over about 10 s on one core; ``-m "not slow"`` leaves those out.

The markers are declared in ``pyproject.toml`` (``--strict-markers``).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from glove.datasets.shared_data import SHARED_DATA_ENV, expected_shared_data_dir, shared_data_dir


def _shared_data_reason() -> str:
    return f"the shared reference data is absent ({expected_shared_data_dir()}; set {SHARED_DATA_ENV} to its folder)"


def pytest_collection_modifyitems(config, items):
    if shared_data_dir() is not None:
        return
    skip = pytest.mark.skip(reason=_shared_data_reason())
    for item in items:
        if item.get_closest_marker("shared_data") is not None:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """The shared reference data folder (the test is skipped, with the one reason, when it is absent)."""
    d = shared_data_dir()
    if d is None:
        pytest.skip(_shared_data_reason())
    return d
