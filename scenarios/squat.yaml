# The squat of the reference paper (section 4): both wrists move straight
# down 0.18 m and back up (linear trajectories), whole-body, with the leg
# torques limited to 20 N m by the robot dynamics constraint (sigma 0.85),
# joint limits and joint velocity limits 0.6 rad/s. Two runs: with the
# torque constraint and without it (deactivated at t = 0).
#
#   wbc-scenario squat [--out DIR] [--lcm-url URL]
#   wbc-scenario run scenarios/squat.yaml ...
#
# sigma, the velocity limits and the 20 N m leg limits live in the daemon's
# stack file (stack: below); the run with the constraint sets the 20 N m
# again with a torque_limit step so the scenario does not depend on it.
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
# down-and-up profile. Chosen: a 4 cm crouch first (its knees carry 12 N m of
# the 17 the bottom needs, so the squat itself is quick), then 0.18 m down in
# 0.8 s and up in 0.8 s. The paper gives the distance, not the speed.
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
    steps:
      - torque_limit: {constraint: torque_limits, joints: [legs], value: *leg_limit}
      - torque_limit: {constraint: torque_limits, joints: [torso, arms], value: *free_limit}
      - activate: {name: torque_limits, active: true}
  - name: without_torque_limits
    steps:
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
  - name: leg_torques_within_limit
    runs: [with_torque_limits, only_leg_rows]
    metric: peak_abs_tau
    joints: [legs]
    from: down
    max: 21.0
  - name: knee_torque_exceeds_limit
    runs: [without_torque_limits]
    metric: peak_abs_tau
    joints: [LKneeSag, RKneeSag]
    from: down
    above: 22.0
  - name: waist_above_0_3m
    metric: min_base_height
    above: 0.3
  - name: feet_do_not_slip
    metric: max_foot_slip
    below: 0.01
  - name: solver_solved_every_tick
    metric: solver_failures
    max: 0

comparisons:
  # The constraint trades tracking for torque (the paper's Fig. 4). On the
  # way down both runs lag their reference alike (13 mm): the joint velocity
  # limits (0.6 rad/s) bind there, not the torques. The torque constraint
  # acts from the reversal at the bottom on: it slows the push back up. The
  # window starts 0.1 s after the bottom, where the lag of the descent has
  # become the overshoot of the reversal, which peaks there (measured: 9.2 mm
  # with the constraint, 7.9 mm without); from 0.15 to 0.75 s after the
  # bottom the constrained hand stays 2.0-5.6 mm further behind, and in the
  # last 0.15 s of the way up both lag alike (within 0.5 mm).
  - name: hand_error_leaving_bottom_larger_with_constraint
    metric: peak_abs_task_z_error
    task: left_wrist
    from: down.end+0.1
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
  - file: cartesian_error.png
    title: "Left hand z error (reference - measured): with (solid) and without (dashed)"
    ylabel: "z error [m]"
    solid: with_torque_limits
    dashed: without_torque_limits
    panels:
      - {title: "left_wrist", columns: [left_wrist_z_err]}
