# Reaches with one hand, forward (0.15 m forward, 0.10 m up) and sideways
# (0.15 m out, 0.10 m up), each in 1 s and back in 1 s, with that arm's seven
# joints limited to 4 N m (their effort is 50 and 5 N m): the shoulder holding
# the arm out needs about 5 N m (forward: LShSag; sideways: LShLat). With the
# torque constraint the arm's torques stay within 4 N m (the static rows stop
# the arm where holding it would need more, and the rest of the body brings
# the hand on), without it they go beyond. Each reach is a pair of runs.
#
#   wbc-scenario run scenarios/reach.yaml [--runs forward_left,forward_left_free]
name: reach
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
timeout_s: 900
startup_timeout_s: 60
stop_grace_s: 3
daemon_startup_s: 2

parameters:
  arm_limit_nm: &arm_limit 4.0
  reach_s: &reach_s 1.0
  forward: &forward [0.15, 0.0, 0.10]
  back: &back [-0.15, 0.0, -0.10]
  out_left: &out_left [0.0, 0.15, 0.10]
  in_left: &in_left [0.0, -0.15, -0.10]
  out_right: &out_right [0.0, -0.15, 0.10]
  in_right: &in_right [0.0, 0.15, -0.10]

tracked_tasks:
  - {task: left_wrist, distal: l_wrist, base: world}
  - {task: right_wrist, distal: r_wrist, base: world}
foot_frames: [l_sole, r_sole]
summary_joints: [arms]

setup:
  - settle: {max_s: 3.0, min_s: 0.2, speed_tol: 0.01}
    mark: settled

runs:
  - name: forward_left
    steps:
      - torque_limit: {constraint: torque_limits, joints: [left_arm], value: *arm_limit}
      - move: {tasks: [left_wrist], offset: *forward, duration_s: *reach_s}
        mark: reach
      - move: {tasks: [left_wrist], offset: *back, duration_s: *reach_s}
        mark: return
      - wait: 0.5
  - name: forward_left_free
    stack: ../controllers/config/coman_squat_unguarded.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [left_arm], value: *arm_limit}
      - activate: {name: torque_limits, active: false}
      - move: {tasks: [left_wrist], offset: *forward, duration_s: *reach_s}
        mark: reach
      - move: {tasks: [left_wrist], offset: *back, duration_s: *reach_s}
        mark: return
      - wait: 0.5
  - name: forward_right
    steps:
      - torque_limit: {constraint: torque_limits, joints: [right_arm], value: *arm_limit}
      - move: {tasks: [right_wrist], offset: *forward, duration_s: *reach_s}
        mark: reach
      - move: {tasks: [right_wrist], offset: *back, duration_s: *reach_s}
        mark: return
      - wait: 0.5
  - name: forward_right_free
    stack: ../controllers/config/coman_squat_unguarded.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [right_arm], value: *arm_limit}
      - activate: {name: torque_limits, active: false}
      - move: {tasks: [right_wrist], offset: *forward, duration_s: *reach_s}
        mark: reach
      - move: {tasks: [right_wrist], offset: *back, duration_s: *reach_s}
        mark: return
      - wait: 0.5
  - name: side_left
    steps:
      - torque_limit: {constraint: torque_limits, joints: [left_arm], value: *arm_limit}
      - move: {tasks: [left_wrist], offset: *out_left, duration_s: *reach_s}
        mark: reach
      - move: {tasks: [left_wrist], offset: *in_left, duration_s: *reach_s}
        mark: return
      - wait: 0.5
  - name: side_left_free
    stack: ../controllers/config/coman_squat_unguarded.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [left_arm], value: *arm_limit}
      - activate: {name: torque_limits, active: false}
      - move: {tasks: [left_wrist], offset: *out_left, duration_s: *reach_s}
        mark: reach
      - move: {tasks: [left_wrist], offset: *in_left, duration_s: *reach_s}
        mark: return
      - wait: 0.5
  - name: side_right
    steps:
      - torque_limit: {constraint: torque_limits, joints: [right_arm], value: *arm_limit}
      - move: {tasks: [right_wrist], offset: *out_right, duration_s: *reach_s}
        mark: reach
      - move: {tasks: [right_wrist], offset: *in_right, duration_s: *reach_s}
        mark: return
      - wait: 0.5
  - name: side_right_free
    stack: ../controllers/config/coman_squat_unguarded.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [right_arm], value: *arm_limit}
      - activate: {name: torque_limits, active: false}
      - move: {tasks: [right_wrist], offset: *out_right, duration_s: *reach_s}
        mark: reach
      - move: {tasks: [right_wrist], offset: *in_right, duration_s: *reach_s}
        mark: return
      - wait: 0.5

checks:
  - name: limited_arm_within_5_percent
    runs: &constrained [forward_left, forward_right, side_left, side_right]
    metric: peak_over_limit
    joints: limited
    max: 1.05
  - name: limited_arm_above_limit_without
    runs: &free [forward_left_free, forward_right_free, side_left_free, side_right_free]
    metric: peak_over_limit
    joints: limited
    above: 1.0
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
  - name: prediction_max_near_limits
    runs: *constrained
    metric: torque_prediction_error
    joints: limited
    statistic: max
    max: 1.0
  - name: waist_up
    metric: min_base_height
    above: 0.4
  - name: feet_do_not_slip
    metric: max_foot_slip
    below: 0.01
  - name: no_self_contact
    metric: self_contacts
    max: 0
  - name: solver_solved_every_tick
    runs: [forward_left, forward_right, forward_left_free, forward_right_free, side_left_free,
           side_right_free]
    metric: solver_failures
    max: 0
  # Sideways, the arm comes back down with gravity at about its shoulder's
  # 0.6 rad/s velocity limit while the shoulder holds the arm's weight near
  # its torque bound; braking the servo's overshoot back to the limit would
  # need more than the bound. On those ticks (about 45) the stack relaxes
  # the velocity limits, not the torque (the status says "stack relaxed
  # velocity_limits"). Every level solves.
  - name: solves_every_tick
    runs: [side_left, side_right]
    metric: solver_failures
    allow_relaxed: true
    max: 0
