# The squat stack (coman_squat.yaml) with sigma = 1: the torque rows bound
# the legs' torques at their 20 N m themselves, with no reserve.
extends: coman_squat.yaml
torque_limits: {sigma: 1.0}
