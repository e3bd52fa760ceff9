# The squat stack whose torque constraint a reference may switch off, or
# loosen beyond the actuators' effort: for the scenario runs that compare
# the robot with and without it (the paper's experiment). Every other stack refuses that reference; a stack
# for a robot leaves may_deactivate out.
extends: coman_squat.yaml
references:
  may_deactivate: [torque_limits]
  max_torque_limit_factor: 100  # a limit no torque row reaches (the runs with only the legs' rows)
