# The acceleration-level squat stack whose torque constraint a reference
# may switch off or loosen: for the scenario run that compares without it
# (coman_squat_unguarded.yaml says why this is a file of its own).
extends: coman_squat_acceleration.yaml
references:
  may_deactivate: [torque_limits]
  max_torque_limit_factor: 100  # a limit no torque row reaches (the runs with only the legs' rows)
