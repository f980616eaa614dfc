"""The hand model: joint and segment names, a hand's measures, its kinematic chains, and left versus right.

:mod:`~glove.hand_model.joints` names the 20 degrees of freedom and the segments an IMU can sit on,
:mod:`~glove.hand_model.hand` holds a hand's lengths and limits, :mod:`~glove.hand_model.kinematics` its
Denavit-Hartenberg chains, and :mod:`~glove.hand_model.handedness` the mirror between a right and a left hand.
"""
