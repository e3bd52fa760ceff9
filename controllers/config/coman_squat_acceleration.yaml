# The squat stack (coman_squat.yaml) at the acceleration level, eq. (5): the
# stack solves for qdd, the daemon integrates v_d += qdd dT, q_d += v_d dT,
# the tasks track with kp / kd (task_rows.h) instead of lambda.
extends: coman_squat.yaml
solver_options: {level: acceleration}
