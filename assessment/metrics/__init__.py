"""Clinical metrics of hand function from joint angles (SI units in, SI units out).

Modules, one metric family each (formulas and references in each docstring and in ``docs/metrics.md``):
:mod:`~assessment.metrics.speed` (angular velocity, movement speed), :mod:`~assessment.metrics.timing`
(movement onset and end, reaction and movement time, peak speed), :mod:`~assessment.metrics.sparc`
(smoothness), :mod:`~assessment.metrics.range_of_motion` (active range of motion, Total Active Motion, ASSH
grade), :mod:`~assessment.metrics.hold` (hold stability), :mod:`~assessment.metrics.individuation`
(finger individuation), :mod:`~assessment.metrics.success` (success of a repetition, success rate),
:mod:`~assessment.metrics.plateau` (the posture held on a plateau, which ranges are read from),
:mod:`~assessment.metrics.estimated` (when a value is an estimate, not a measurement) and
:mod:`~assessment.metrics.repetition` (a repetition segmented and measured).
"""

# sparc is a function named as its module: imported now, before the submodule could be bound to the name
# (glove.lazy_exports). It needs numpy alone.
from assessment.metrics.sparc import sparc
from glove.lazy_exports import lazy_exports

# Everything else is imported at first use: speed and repetition import scipy, estimated the joint solver's
# package; ``history`` needs the success rate and the norms alone.
__getattr__, __dir__ = lazy_exports(__name__, {
    "assessment.metrics.estimated": ("ESTIMATED_SD_RAD", "is_estimated"),
    "assessment.metrics.hold": ("HoldStability", "hold_stability"),
    "assessment.metrics.individuation": ("finger_flexion", "individuation_index"),
    "assessment.metrics.plateau": ("HeldPosture", "held_posture"),
    "assessment.metrics.range_of_motion": (
        "ASSH_GRADES", "PUBLISHED_NORM", "TAM_NORM_DEG", "TAM_NORM_RAD", "FingerTAM", "JointRange", "TamNorm",
        "active_range", "assh_grade", "range_from_postures", "tam_all_fingers", "tam_from_ranges",
        "total_active_motion", "unaffected_hand_norms",
    ),
    "assessment.metrics.repetition": ("OUTCOMES", "RepetitionResult", "RepetitionTask", "analyse_repetition"),
    "assessment.metrics.speed": ("angular_velocity", "lowpass", "movement_speed"),
    "assessment.metrics.success": ("SuccessCriteria", "SuccessRate", "attainment", "is_success", "success_rate"),
    "assessment.metrics.timing": ("Movement", "OnsetSettings", "detect_movements", "reaction_time_s"),
})

__all__ = [
    "ASSH_GRADES", "ESTIMATED_SD_RAD", "OUTCOMES", "PUBLISHED_NORM", "TAM_NORM_DEG", "TAM_NORM_RAD", "FingerTAM",
    "HeldPosture", "HoldStability", "JointRange", "Movement", "OnsetSettings", "RepetitionResult", "RepetitionTask",
    "SuccessCriteria", "SuccessRate", "TamNorm", "active_range", "analyse_repetition", "angular_velocity",
    "assh_grade", "attainment", "detect_movements", "finger_flexion", "held_posture", "hold_stability",
    "individuation_index", "is_estimated", "is_success", "lowpass", "movement_speed", "range_from_postures",
    "reaction_time_s", "sparc", "success_rate", "tam_all_fingers", "tam_from_ranges", "total_active_motion",
    "unaffected_hand_norms",
]
