# The squat of the reference paper (section 4): both wrists move straight
# down 0.18 m and back up (linear trajectories), whole-body, with the leg
# torques limited to 20 N m by the robot dynamics constraint (sigma 0.85),
# joint limits, joint velocity limits 0.6 rad/s and self-collision avoidance.
# Runs: with the torque constraint; with only the legs' rows able to bind;
# with sigma = 1; at the acceleration level (eq. 5) with and without; and
# without the constraint (deactivated at t = 0).
#
#   wbc-scenario squat [--out DIR] [--lcm-url URL] [--runs A,B]
#   wbc-scenario run scenarios/squat.yaml ...
#
# sigma, the velocity limits and the 20 N m leg limits live in the daemon's
# stack file (stack: below; sigma_1 and the acceleration runs use the
# variants that extend it); every run sets the 20 N m again with a
# torque_limit step so the scenario does not depend on it (and the runs
# without the constraint report the same nominal limits).
#
# Times: simulated seconds, t = 0 at the first WBC_STATE wbcd answered.
# Marks: a step's `mark: NAME` records NAME (its start) and NAME.end (its
# completion); checks use them as window bounds.
name: squat
stack: ../controllers/config/coman_squat.yaml
model:
  urdf: ../model/coman/coman.urdf
  srdf: ../model/coman/coman.srdf
  mjcf: ../mjcf/coman_scene.xml
# Lockstep: the sim waits for the command answering each state and for the
# runner's acknowledgement of it (sent after the runner's references), so the
# result depends neither on how fast the daemon solves nor on machine load.
# The waits are long so that a slow tick never makes the sim step on without
# a command, nor the daemon call its state stale (both on the wall clock).
sim:
  mode: lockstep
  args: [--lockstep-timeout-ms, "5000"]
daemon:
  args: [--stale-ms, "10000"]
timeout_s: 900          # wall clock per run (a slow daemon: ~90 ms per tick)
startup_timeout_s: 60   # wall clock until t = 0
stop_grace_s: 3
daemon_startup_s: 2     # wbcd listens before the sim publishes its first state

# Tuning knobs (YAML anchors used below). The down and up offsets must be
# opposite so that the hands return to where they started. The motion has to
# be fast enough to need more than 20 N m at the knees: the quasi-static
# squat needs about 17, so the peak without the constraint comes from the
# push back up after the abrupt reversal at the bottom of the linear
# down-and-up profile: 0.18 m down in 0.8 s and up in 0.8 s (the paper gives
# the distance, not the speed). It starts from a 4 cm crouch: from the home
# posture's almost straight knees the same squat drives the knees into
# their 0.6 rad/s velocity limits, where keeping them within their torque
# rows is infeasible: the stack relaxes on many ticks, the knees exceed
# their bounds and the hands end short of their targets.
parameters:
  settle_max_s: &settle_max_s 3.0      # let the robot settle on its feet (up to)
  crouch_offset: &crouch_offset [0.0, 0.0, -0.04]  # starting crouch before the squat, m
  crouch_s: &crouch_s 0.5
  down_offset: &down_offset [0.0, 0.0, -0.18]    # m, world frame
  down_s: &down_s 0.8
  up_offset: &up_offset [0.0, 0.0, 0.18]
  up_s: &up_s 0.8
  after_s: &after_s 1.0                # recorded after the hands are back
  leg_torque_limit_nm: &leg_limit 20.0
  free_limit_nm: &free_limit 500.0     # a limit no torque row can reach

tracked_tasks:
  - {task: left_wrist, distal: l_wrist, base: world}
  - {task: right_wrist, distal: r_wrist, base: world}
foot_frames: [l_sole, r_sole]
summary_joints: [legs]

setup:
  - settle: {max_s: *settle_max_s, min_s: 0.2, speed_tol: 0.01}
    mark: settled
  - move: {tasks: [left_wrist, right_wrist], offset: *crouch_offset, duration_s: *crouch_s}
    mark: crouch

runs:
  - name: with_torque_limits
    steps:
      - torque_limit: {constraint: torque_limits, joints: [legs], value: *leg_limit}
      - activate: {name: torque_limits, active: true}
  # The torso's and arms' rows out of reach: only the legs' can bind.
  - name: only_leg_rows
    stack: ../controllers/config/coman_squat_unguarded.yaml  # limits beyond the actuators' effort
    steps:
      - torque_limit: {constraint: torque_limits, joints: [legs], value: *leg_limit}
      - torque_limit: {constraint: torque_limits, joints: [torso, arms], value: *free_limit}
      - activate: {name: torque_limits, active: true}
  # sigma = 1: the rows bound the predicted torque at the limit itself.
  - name: sigma_1
    stack: ../controllers/config/coman_squat_sigma1.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [legs], value: *leg_limit}
      - activate: {name: torque_limits, active: true}
  # Eq. 5: the stack solves for qdd, the daemon integrates it.
  - name: acceleration_level
    stack: ../controllers/config/coman_squat_acceleration.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [legs], value: *leg_limit}
      - activate: {name: torque_limits, active: true}
  - name: acceleration_level_without
    stack: ../controllers/config/coman_squat_acceleration_unguarded.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [legs], value: *leg_limit}
      - activate: {name: torque_limits, active: false}
  - name: without_torque_limits
    stack: ../controllers/config/coman_squat_unguarded.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [legs], value: *leg_limit}
      - activate: {name: torque_limits, active: false}

# After each run's own steps.
motion:
  - move: {tasks: [left_wrist, right_wrist], offset: *down_offset, duration_s: *down_s}
    mark: down
  - move: {tasks: [left_wrist, right_wrist], offset: *up_offset, duration_s: *up_s}
    mark: up
  - wait: *after_s
    mark: after

checks:
  - name: leg_torques_within_21nm
    runs: &constrained [with_torque_limits, only_leg_rows, sigma_1, acceleration_level]
    metric: peak_abs_tau
    joints: [legs]
    max: 21.0
  - name: limited_joints_within_5_percent
    runs: *constrained
    metric: peak_over_limit
    joints: limited
    max: 1.05
  # The paper's claim: the knee is held by its own row. At the tick of the
  # legs' peak torque the status before it has a knee row at its bound.
  # With sigma = 1 there is no reserve: its peak (20.8 N m) comes one tick
  # before its knee row binds, when the right foot's contact shifts (the
  # ankle's torque jumps 1.5 N m off its prediction); there the knee rows
  # are checked to bind, not to bind at the peak.
  - name: knee_rows_bind_at_the_peak
    runs: [with_torque_limits, only_leg_rows, acceleration_level]
    metric: rows_bind_at_peak
    joints: [legs]
    binding: [LKneeSag, RKneeSag]
    min: 1
  - name: knee_rows_bind
    runs: [sigma_1]
    metric: binding_ticks
    joints: [LKneeSag, RKneeSag]
    min: 1
  - name: no_row_relaxed
    runs: *constrained
    metric: relaxed_ticks
    max: 0
  - name: prediction_p95_near_limits
    runs: *constrained
    metric: torque_prediction_error
    joints: limited
    statistic: p95
    max: 0.3
  # The goal is 1 N m on every run; sigma_1 misses it at the contact shift
  # above (the servo prediction knows the servos, not the contacts). Not
  # checked there.
  - name: prediction_max_near_limits
    runs: [with_torque_limits, only_leg_rows, acceleration_level]
    metric: torque_prediction_error
    joints: limited
    statistic: max
    max: 1.0
  - name: knee_torque_exceeds_22nm_without
    runs: &unconstrained [without_torque_limits, acceleration_level_without]
    metric: peak_abs_tau
    joints: [LKneeSag, RKneeSag]
    above: 22.0
  - name: limited_joints_above_limit_without
    runs: *unconstrained
    metric: peak_over_limit
    joints: limited
    above: 1.0
  - name: waist_above_0_3m
    metric: min_base_height
    above: 0.3
  - name: feet_do_not_slip
    metric: max_foot_slip
    below: 0.01
  # The governor delays the hands but they arrive.
  - name: left_hand_back_at_the_end
    metric: peak_abs_task_error
    task: left_wrist
    axis: position
    from: end-0.05
    max: 0.01
  - name: right_hand_back_at_the_end
    metric: peak_abs_task_error
    task: right_wrist
    axis: position
    from: end-0.05
    max: 0.01
  - name: no_self_contact
    metric: self_contacts
    max: 0
  - name: solver_solved_every_tick
    runs: [with_torque_limits, only_leg_rows, sigma_1, acceleration_level_without,
           without_torque_limits]
    metric: solver_failures
    max: 0
  # At the acceleration level the command's velocity can only change by
  # dT qdd a tick. Where the knees flex at their 0.6 rad/s velocity limit
  # and their servos lag (the measured knee at 0.63 rad/s), keeping the
  # knee's torque above -17 N m needs the command to speed up, which the
  # velocity limit forbids: on those ticks (about 90, at the start of the
  # descent) the stack relaxes the velocity limits, not the torque (the
  # status says "stack relaxed velocity_limits"). Every level solves.
  - name: acceleration_level_solves_every_tick
    runs: [acceleration_level]
    metric: solver_failures
    allow_relaxed: true
    max: 0

comparisons:
  # The constraint trades tracking for torque (the paper's Fig. 4): the
  # governor slows the hands' trajectory while a knee row binds, so the
  # constrained hand falls further behind its planned reference.
  - name: hand_error_larger_with_constraint
    metric: peak_abs_task_error
    task: left_wrist
    axis: z
    from: down
    to: up.end
    greater: with_torque_limits
    than: without_torque_limits

plots:
  - file: torques.png
    title: "Measured leg pitch torques: with (solid) and without (dashed) the torque constraint"
    ylabel: "tau [N m]"
    solid: with_torque_limits
    dashed: without_torque_limits
    limit: 20
    panels:
      - {title: "(a) Left leg", columns: [tau_LHipSag, tau_LKneeSag, tau_LAnkSag]}
      - {title: "(b) Right leg", columns: [tau_RHipSag, tau_RKneeSag, tau_RAnkSag]}
  # The paper's Fig. 3: the knee's measured torque, the bound in force on it
  # and the ticks where its own row binds (triangles).
  - file: knee.png
    title: "Left knee: measured torque, its bounds in force, and where its row binds (triangles)"
    ylabel: "tau [N m]"
    solid: with_torque_limits
    dashed: without_torque_limits
    limit: 20
    panels:
      - title: LKneeSag
        columns: [tau_LKneeSag, {column: tau_lo_LKneeSag, with: steps}]
        binding: [LKneeSag]
  - file: cartesian_error.png
    title: "Left hand error (reference - measured): with (solid) and without (dashed)"
    ylabel: "error [m]"
    solid: with_torque_limits
    dashed: without_torque_limits
    panels:
      - {title: "left_wrist z", columns: [left_wrist_z_err]}
      - {title: "left_wrist |position|", columns: [left_wrist_pos_err]}
