"""Joint solvers: joint angles (N, 20) from IMU segment orientations relative to the palm.

:func:`solver_for_layout` picks :class:`FullLayoutSolver` when every joint but the DIPs lies between two IMUs
(decomposition of relative orientations) and otherwise MAP inverse kinematics in the synergy subspace: under
the shipped mixture of a grasp and a rehabilitation prior (:class:`MixtureSolver`), or :class:`SynergySolver`
under one given model. All expose ``solve((N, S, 3, 3)) -> (N, 20)``, ``step((S, 3, 3)) -> (20,)`` with the
same numbers, and ``reset()``; ``solve_with_sd``/``step_with_sd`` also give each angle's 1-SD uncertainty
(:mod:`glove.solver.uncertainty`, ``docs/joint-uncertainty.md``).
"""

from __future__ import annotations

from glove.hand_model.hand import Hand
from glove.solver.full import FullLayoutSolver, covers_all_joints
from glove.solver.mixture import SD_SCALES, MixtureSolver
from glove.solver.synergy_solver import DEFAULT_NOISE_DEG, SynergySolver
from glove.synergy.model import SynergyModel


def solver_for_layout(
    hand: Hand, sensor_segments, model: SynergyModel | None = None, noise_deg: float = DEFAULT_NOISE_DEG, **kwargs
):
    """The joint solver for a layout: full decomposition when possible, else synergy-subspace IK.

    ``kwargs`` go to the chosen class (``dip=`` for both; ``n_components=``, ``warm_start=`` ... for the IK).
    With ``model=None`` a reduced layout gets the shipped mixture (``resources/synergy_model.json`` and
    ``resources/synergy_rehab_model.json``); with a model, that model alone.
    ``noise_deg`` is the RMS orientation error of each IMU in degrees.
    """
    if covers_all_joints(sensor_segments):
        return FullLayoutSolver(hand, sensor_segments, model=model, noise_deg=noise_deg, **kwargs)
    if model is None:
        from glove.synergy.model import load_rehab_model, load_synergy_model

        rehab = load_rehab_model()
        w = float(rehab.provenance["mixture_weight"])
        kwargs.setdefault("sd_scales", SD_SCALES)
        return MixtureSolver(hand, sensor_segments, [load_synergy_model(), rehab], [1.0 - w, w],
                             noise_deg=noise_deg, **kwargs)
    return SynergySolver(hand, sensor_segments, model=model, noise_deg=noise_deg, **kwargs)


def load_compiled_code(hand: Hand, sensor_segments) -> None:
    """Load the compiled kernels the layout's solver runs on, before a live session needs them.

    numba loads a kernel from its cache at the kernel's first call (up to about a second for the reduced layout's
    solver, ``docs/orientation.md``), paid on the first frame solved. In a live session that first frame comes
    when the reference pose is found, with seconds of frames waiting behind it, which then reach the recorder
    that much later (and are lost if the process is killed meanwhile). Solving one posture with a throwaway
    solver of the same kind moves that cost before the session starts; the session's own solver keeps its state
    untouched.
    """
    import numpy as np

    solver = solver_for_layout(hand, sensor_segments)
    rotations = np.broadcast_to(np.eye(3), (1, len(tuple(sensor_segments)), 3, 3)).copy()
    if hasattr(solver, "solve_with_sd"):
        solver.solve_with_sd(rotations)
    else:
        solver.solve(rotations)


__all__ = ["FullLayoutSolver", "MixtureSolver", "SynergySolver", "solver_for_layout", "covers_all_joints",
           "load_compiled_code", "DEFAULT_NOISE_DEG"]
