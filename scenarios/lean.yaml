# A lean: both hands 0.20 m forward in 1.5 s and back in
# 1.5 s, with the torso's three joints limited to 8 N m (the legs at their
# 50 N m: the lean is the torso's). Bringing the
# hands forward pitches the torso (WaistSag), whose holding torque grows with
# the lean. With the torque constraint the torso stays within its limit (the
# hips and legs take over the lean), without it the waist goes beyond.
#
#   wbc-scenario run scenarios/lean.yaml
name: lean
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
  torso_limit_nm: &torso_limit 8.0
  lean_s: &lean_s 1.5
  forward: &forward [0.20, 0.0, 0.0]
  back: &back [-0.20, 0.0, 0.0]

tracked_tasks:
  - {task: left_wrist, distal: l_wrist, base: world}
  - {task: right_wrist, distal: r_wrist, base: world}
foot_frames: [l_sole, r_sole]
summary_joints: [torso, legs]

setup:
  - settle: {max_s: 3.0, min_s: 0.2, speed_tol: 0.01}
    mark: settled
  - torque_limit: {constraint: torque_limits, joints: [legs], value: 50.0}
  - torque_limit: {constraint: torque_limits, joints: [torso], value: *torso_limit}

runs:
  - name: with_torque_limits
    steps: []
  - name: without_torque_limits
    stack: ../controllers/config/coman_squat_unguarded.yaml
    steps:
      - activate: {name: torque_limits, active: false}

motion:
  - move: {tasks: [left_wrist, right_wrist], offset: *forward, duration_s: *lean_s}
    mark: lean
  - move: {tasks: [left_wrist, right_wrist], offset: *back, duration_s: *lean_s}
    mark: return
  - wait: 0.5

checks:
  - name: limited_joints_within_5_percent
    runs: [with_torque_limits]
    metric: peak_over_limit
    joints: limited
    max: 1.05
  - name: limited_joints_above_limit_without
    runs: [without_torque_limits]
    metric: peak_over_limit
    joints: limited
    above: 1.0
  - name: no_row_relaxed
    runs: [with_torque_limits]
    metric: relaxed_ticks
    max: 0
  - name: prediction_p95_near_limits
    runs: [with_torque_limits]
    metric: torque_prediction_error
    joints: limited
    statistic: p95
    max: 0.3
  - name: prediction_max_near_limits
    runs: [with_torque_limits]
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
    runs: [without_torque_limits]
    metric: solver_failures
    max: 0
  # At the far point the linear profile reverses the hands' velocity at
  # once. The waist pitches at about its 0.6 rad/s velocity limit (its servo
  # lags, up to 0.75 measured), and holding it within its torque row would
  # need a command faster than that limit: on 40 ticks the stack relaxes
  # the velocity limits (the status says "stack relaxed velocity_limits"),
  # and on 4 more, where half of v_max more is not enough, the torque
  # limits ("stack relaxed torque_limits"); the waist peaks at 0.9 of its
  # limit. Every level solves.
  - name: solves_every_tick
    runs: [with_torque_limits]
    metric: solver_failures
    allow_relaxed: true
    max: 0
