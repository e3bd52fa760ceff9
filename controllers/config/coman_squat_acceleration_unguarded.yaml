# The acceleration-level squat stack whose torque constraint a reference
# may switch off: for the scenario run that compares without it
# (coman_squat_unguarded.yaml says why this is a file of its own).
extends: coman_squat_acceleration.yaml
references:
  may_deactivate: [torque_limits]
