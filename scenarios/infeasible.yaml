# A motion that no torque inside the limits allows: the knees limited to
# 5 N m while the home crouch already needs about 10 N m at each to hold the
# robot up, then both hands 0.05 m down and back. No motion inside the
# limits exists (the robot could only sink, or exceed them). The constraint
# relaxes the knees' rows to what holding the posture needs, names them
# RELAXED in the status (with a fault line saying why) and the robot holds:
# it follows the hands down and comes back up to where it settled, its
# knees at 12 N m; without the constraint the knees reach 16 N m and
# nothing is reported.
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
    stack: ../controllers/config/coman_squat_unguarded.yaml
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
  # Reported as infeasible: the knees' rows relaxed (the status names them
  # RELAXED and says why in its fault line) ...
  - name: knee_rows_reported_relaxed
    runs: [with_torque_limits]
    metric: relaxed_ticks
    joints: [LKneeSag, RKneeSag]
    min: 1
  # ... and the knees still carry the robot, beyond their limit, in both
  # runs: the limit cannot be met.
  - name: knees_above_their_limit
    metric: peak_over_limit
    joints: limited
    above: 1.0
  # The robot holds rather than sinks: the base follows the hands down
  # (about 2 cm) and is back where it settled (0.476 m) at the end.
  - name: waist_follows_the_hands_only
    metric: min_base_height
    above: 0.45
  - name: waist_back_up
    metric: min_base_height
    from: up.end+0.4
    above: 0.47
  - name: feet_do_not_slip
    metric: max_foot_slip
    below: 0.01
  - name: no_self_contact
    metric: self_contacts
    max: 0
  - name: solver_solved_every_tick
    metric: solver_failures
    max: 0

comparisons:
  # Relaxed only as far as holding needs: the knees carry less than they do
  # unconstrained.
  - name: knees_relaxed_only_to_hold
    metric: peak_abs_tau
    joints: [LKneeSag, RKneeSag]
    greater: without_torque_limits
    than: with_torque_limits
