# The paper's squat (scenarios/squat.yaml) through the hardware bridge: run
# it with the bridge target, which starts wbc-robot-emulator and
# wbc-hwbridge in place of wbc-sim, with the daemon unchanged:
#
#   wbc-scenario run scenarios/squat_bridge.yaml --target bridge [--out DIR]
#       [--emulator-arg=--loss=0.05] ...
#
# The robot is then as a real one is: quantised encoders, noisy joint
# torque, F/T and IMU readings, a link with latency and jitter (loss when
# asked), no base pose (the bridge estimates it), and real time rather than
# lockstep. The checks are the robot's: the leg torques within their limit
# with the constraint and above it without, the waist up, the feet still,
# every tick solved, the hands back. squat.yaml's checks of the torque
# prediction (p95 within 0.3 N m of the next measured torque) and of which
# row binds at the peak are checks of the controller's model against a
# noise-free simulator; against 0.2 N m of torque-sensor noise and a
# 1-2 ms round trip they do not hold (docs/measurements.md has the figures)
# and are not made here.
#
# Times: robot seconds, t = 0 at the first WBC_STATE wbcd answered.
name: squat_bridge
stack: ../controllers/config/coman_squat.yaml
model:
  urdf: ../model/coman/coman.urdf
  srdf: ../model/coman/coman.srdf
  mjcf: ../mjcf/coman_scene.xml
timeout_s: 120
startup_timeout_s: 30
stop_grace_s: 3
daemon_startup_s: 2
settle_filter_s: 0.05   # the sensors' noise, 0.01 rad/s, is the settle's tolerance

# As in squat.yaml, but the hands get 3 s after the motion to come back: the
# trajectory governor slows them while a torque row binds, and measured
# torques with noise bind the rows on more ticks than in simulation.
parameters:
  settle_max_s: &settle_max_s 3.0
  crouch_offset: &crouch_offset [0.0, 0.0, -0.04]
  crouch_s: &crouch_s 0.5
  down_offset: &down_offset [0.0, 0.0, -0.18]
  down_s: &down_s 0.8
  up_offset: &up_offset [0.0, 0.0, 0.18]
  up_s: &up_s 0.8
  after_s: &after_s 3.0
  leg_torque_limit_nm: &leg_limit 20.0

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
  - name: without_torque_limits
    stack: ../controllers/config/coman_squat_unguarded.yaml
    steps:
      - torque_limit: {constraint: torque_limits, joints: [legs], value: *leg_limit}
      - activate: {name: torque_limits, active: false}

motion:
  - move: {tasks: [left_wrist, right_wrist], offset: *down_offset, duration_s: *down_s}
    mark: down
  - move: {tasks: [left_wrist, right_wrist], offset: *up_offset, duration_s: *up_s}
    mark: up
  - wait: *after_s
    mark: after

checks:
  - name: leg_torques_within_21nm
    runs: [with_torque_limits]
    metric: peak_abs_tau
    joints: [legs]
    max: 21.0
  - name: no_row_relaxed
    runs: [with_torque_limits]
    metric: relaxed_ticks
    max: 0
  # The two runs on either side of the same 21 N m: the limit and the
  # sensors' noise. (Through the bridge the unconstrained peak is 22.3 to
  # 23.3 N m; squat.yaml's 22 in the simulator.)
  - name: knee_torque_exceeds_21nm_without
    runs: [without_torque_limits]
    metric: peak_abs_tau
    joints: [LKneeSag, RKneeSag]
    above: 21.0
  - name: waist_above_0_3m
    metric: min_base_height
    above: 0.3
  - name: feet_do_not_slip
    metric: max_foot_slip
    below: 0.01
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
  # Measured joint velocities (noise, a round trip of one or two periods)
  # take the knees past their 0.6 rad/s limit on some ticks at the squat's
  # reversal: there the stack relaxes the velocity limits (its first
  # relaxation stage; the status says "stack relaxed velocity_limits") and
  # keeps the torque rows, which no_row_relaxed and the torque checks hold.
  - name: every_tick_solved_or_relaxed
    metric: solver_failures
    allow_relaxed: true
    max: 0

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
