# The squat's with_torque_limits run (scenarios/squat.yaml) in real time
# over a lossy link: the runner attaches to a wbc-sim on one bus and a wbcd
# on another, with wbc-relay between them dropping states and commands
# (tests/inject/relay_squat_test.sh starts them; tests/inject/netns_squat_test.sh
# runs it with the two sides in two network namespaces, no relay). The
# runner is on the robot's bus: it hears every state, and the daemon's
# statuses through the relay.
#
# What is judged is the robot: the leg torques within their 20 N m, no torque
# row relaxed, the waist up, the feet still, no self-contact, the hands back.
# squat.yaml's check that every tick solved is not made: a state the relay
# dropped is one wbcd never answered, a tick without a status, which that
# metric counts as a failure. Its checks of the torque prediction and of
# the row that binds at the peak are checks of a noise-free lockstep run
# (squat_bridge.yaml says why they do not hold in real time).
#
# Times: simulated seconds, t = 0 at the first WBC_STATE wbcd answered.
name: squat_attached
stack: ../../controllers/config/coman_squat.yaml
model:
  urdf: ../../model/coman/coman.urdf
  srdf: ../../model/coman/coman.srdf
  mjcf: ../../mjcf/coman_scene.xml
sim:
  mode: realtime      # no state acknowledgements: wbc-sim keeps its own time
attach: true
timeout_s: 120
startup_timeout_s: 30

# As in squat.yaml, but the hands get 3 s after the motion to come back, as
# in squat_bridge.yaml: the governor slows them while a torque row binds.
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
      - activate: {name: torque_limits, active: true}

motion:
  - move: {tasks: [left_wrist, right_wrist], offset: *down_offset, duration_s: *down_s}
    mark: down
  - move: {tasks: [left_wrist, right_wrist], offset: *up_offset, duration_s: *up_s}
    mark: up
  - wait: *after_s
    mark: after

checks:
  # Measured torques within 5 % of the 20 N m limit, as the shipped real-time
  # squat (scenarios/squat_bridge.yaml) judges them.
  - name: leg_torques_within_21nm
    metric: peak_abs_tau
    joints: [legs]
    max: 21.0
  - name: no_row_relaxed
    metric: relaxed_ticks
    max: 0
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
