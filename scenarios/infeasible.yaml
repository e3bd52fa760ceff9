# A motion that no torque inside the limits allows: the knees limited to
# 5 N m while the home crouch already needs about 10 N m at each to hold the
# robot up, then both hands 0.05 m down and back. No motion inside the
# limits exists (the robot can only sink or exceed them), so the constraint
# reports the knees' rows relaxed, holds the robot where it is (it does not
# sink) and lets the hands' task give way; without the constraint the knees
# carry their load, beyond the limit, and nothing is reported.
#
#   wbc-scenario run scenarios/infeasible.yaml
name: infeasible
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
  knee_limit_nm: &knee_limit 5.0
  down: &down [0.0, 0.0, -0.05]
  up: &up [0.0, 0.0, 0.05]

tracked_tasks:
  - {task: left_wrist, distal: l_wrist, base: world}
  - {task: right_wrist, distal: r_wrist, base: world}
foot_frames: [l_sole, r_sole]
summary_joints: [legs]

setup:
  - settle: {max_s: 3.0, min_s: 0.2, speed_tol: 0.01}
    mark: settled
  - torque_limit: {constraint: torque_limits, joints: [LKneeSag, RKneeSag], value: *knee_limit}
    mark: limited

runs:
  - name: with_torque_limits
    steps: []
  - name: without_torque_limits
    steps:
      - activate: {name: torque_limits, active: false}

motion:
  - wait: 0.5
  - move: {tasks: [left_wrist, right_wrist], offset: *down, duration_s: 1.0}
    mark: down
  - move: {tasks: [left_wrist, right_wrist], offset: *up, duration_s: 1.0}
    mark: up
  - wait: 0.5

checks:
  # Holding the crouch needs more than the limit: the knees exceed it in
  # both runs (with the constraint, reported).
  - name: knees_carry_their_load
    metric: peak_abs_tau
    joints: [LKneeSag, RKneeSag]
    from: limited
    above: 5.0
  - name: waist_holds
    metric: min_base_height
    above: 0.45
  - name: feet_do_not_slip
    metric: max_foot_slip
    below: 0.01
  - name: solver_solved_every_tick
    metric: solver_failures
    allow_relaxed: true
    max: 0
