# scenarios/squat.yaml, faster: 0.18 m down in 0.6 s and up in 0.6 s
# (0.3 m/s at the hands against the squat's 0.225). Faster than the legs'
# 17 N m let the robot follow: with the constraint the trajectory governor
# slows the hands while the knee rows bind.
#
#   wbc-scenario run scenarios/squat_fast.yaml [--out DIR] [--lcm-url URL]
#
# Like squat.yaml (whose comments explain the set-up), every run sets the
# legs' 20 N m again with a torque_limit step.
name: squat_fast
stack: ../controllers/config/coman_squat.yaml
model:
  urdf: ../model/coman/coman.urdf
  srdf: ../model/coman/coman.srdf
  mjcf: ../mjcf/coman_scene.xml
# Lockstep, as scenarios/squat.yaml explains.
sim:
  mode: lockstep
  args: [--lockstep-timeout-ms, "5000"]
daemon:
  args: [--stale-ms, "10000"]
timeout_s: 900          # wall clock per run (a slow daemon: ~90 ms per tick)
startup_timeout_s: 60   # wall clock until t = 0
stop_grace_s: 3
daemon_startup_s: 2     # wbcd listens before the sim publishes its first state

# The squat.yaml motion and crouch at 0.6 s a way.
parameters:
  settle_max_s: &settle_max_s 3.0      # let the robot settle on its feet (up to)
  crouch_offset: &crouch_offset [0.0, 0.0, -0.04]  # starting crouch before the squat, m
  crouch_s: &crouch_s 0.5
  down_offset: &down_offset [0.0, 0.0, -0.18]    # m, world frame
  down_s: &down_s 0.6
  up_offset: &up_offset [0.0, 0.0, 0.18]
  up_s: &up_s 0.6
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
  - name: limited_joints_within_5_percent
    runs: [with_torque_limits, only_leg_rows]
    metric: peak_over_limit
    joints: limited
    max: 1.05
  - name: limited_joints_above_limit_without
    runs: [without_torque_limits]
    metric: peak_over_limit
    joints: limited
    above: 1.0
  - name: no_row_relaxed
    runs: [with_torque_limits, only_leg_rows]
    metric: relaxed_ticks
    max: 0
  - name: prediction_p95_near_limits
    runs: [with_torque_limits, only_leg_rows]
    metric: torque_prediction_error
    joints: limited
    statistic: p95
    max: 0.3
  - name: prediction_max_near_limits
    runs: [with_torque_limits, only_leg_rows]
    metric: torque_prediction_error
    joints: limited
    statistic: max
    max: 1.0
  - name: waist_up
    metric: min_base_height
    above: 0.3
  - name: feet_do_not_slip
    metric: max_foot_slip
    below: 0.01
  - name: no_self_contact
    metric: self_contacts
    max: 0
  - name: solver_solved_every_tick
    metric: solver_failures
    max: 0
