"""The joint solver, when the installed engine has one (``glove.solver``); otherwise none.

Without a solver the pipeline stops at segment orientations and the GUI says that joint angles are not
available: it never invents them.
"""

from __future__ import annotations

import importlib
import importlib.util
import logging

from glove.hand_model.hand import Hand
from glove.hardware.device import GloveInfo

log = logging.getLogger(__name__)


def make_solver(glove: GloveInfo, hand: Hand):
    """A solver for ``glove`` on ``hand`` (``step``/``solve`` as :class:`glove.pipeline.Pipeline` wants), or None."""
    try:
        if importlib.util.find_spec("glove.solver") is None:
            return None
        module = importlib.import_module("glove.solver")
    except ImportError:
        return None
    factory = getattr(module, "solver_for_layout", None)
    if factory is None:
        return None
    solver = factory(hand, glove.sensor_segments)
    # A live stream: load the compiled kernels now, not on the first frame solved (see the function).
    load = getattr(module, "load_compiled_code", None)
    if load is not None:
        load(hand, glove.sensor_segments)
    return solver
