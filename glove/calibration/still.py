"""When a glove is still: the thresholds shared by the session's calibration and the wizard's live steps.

Still detection (model choices): in a :data:`STILL_WINDOW_S` window every IMU's rate varies by less than
:data:`STILL_GYR_RAD_S` (rms about its window mean, so an unknown bias does not count) and its specific force
by less than :data:`STILL_ACC_M_S2`. A slow smooth turn also varies little within a window, so once the first
still period has given each gyroscope's bias, later periods must also turn slower than
:data:`STILL_RATE_RAD_S`. One copy of these figures: :mod:`glove.calibration.session` finds the steps in a
whole recording with them, :mod:`glove.calibration.wizard_steps` follows the same steps live.
"""

STILL_WINDOW_S = 0.5
STILL_GYR_RAD_S = 0.03
STILL_ACC_M_S2 = 0.15
STILL_RATE_RAD_S = 0.05
MIN_STILL_S = 1.5
EDGE_S = 0.3  # dropped at both ends of a still period, where the hand settles
