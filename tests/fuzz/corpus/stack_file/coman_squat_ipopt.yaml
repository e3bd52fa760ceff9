# The squat stack (coman_squat.yaml) on the ipopt back-end. A tick takes a few
# ms there (wbc-bench; docs/measurements.md): run it in lockstep; at 1 kHz it
# cannot keep up in real time, and a slower --rate would need a control_dt
# to match.
extends: coman_squat.yaml
solver_options: {back_end: ipopt}
