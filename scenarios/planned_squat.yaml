# The deepest squat the planner allows at 20 N m, executed slowly by the
# real-time loop, and one 10 % deeper refused before it runs.
#
# The runner solves the squat's plan first (plan: below, the one wbc-plan
# --config controllers/config/coman_squat_plan.yaml prints: the hands 0.18 m
# down, the waist and torso upright, the waist as low as the legs' 20 N m
# with sigma 0.85 allow). A `planned: F` step then takes its target F of the
# way from the plan's start (`home`) to its answer: the frame's position for
# a move_to, every joint for a posture.
#
# wbcd runs the squat stack with the waist's position and the torso as
# tasks (coman_squat_planned.yaml) and --plan-gate: the hands' and the
# waist's references, sent together, wait for the planner's check
# (coman_squat_check_plan.yaml: can the robot hold still there within the
# same limits?) and run only when it finds them feasible.
#
#   planned: the hands to the plan's, the waist to 0.98 of the plan's depth
#     (at the plan's depth itself the check's least squares lands within
#     1.6 mm of the targets, short of the 1 mm a met target needs: the
#     deepest squat is the edge of what is feasible), in 6 s. The torque
#     constraint holds the knees at its bound on the way down (its static
#     rows keep 5 % in reserve, coman_squat_planned.yaml), and the waist
#     stops within a centimetre of its target.
#   deeper: the same with the waist 1.1 of the plan's depth: the planner
#     finds it infeasible, wbcd refuses the three references, and the robot
#     does not move.
#
#   wbc-scenario run scenarios/planned_squat.yaml [--out DIR] [--runs A,B]
name: planned_squat
stack: ../controllers/config/coman_squat_planned.yaml
plan: ../controllers/config/coman_squat_plan.yaml
model:
  urdf: ../model/coman/coman.urdf
  srdf: ../model/coman/coman.srdf
  mjcf: ../mjcf/coman_scene.xml
sim:
  mode: lockstep
  args: [--lockstep-timeout-ms, "5000"]
daemon:
  plan: ../controllers/config/coman_squat_check_plan.yaml   # wbcd --plan
  args: [--stale-ms, "10000", --plan-gate]
timeout_s: 600
startup_timeout_s: 60
stop_grace_s: 3
daemon_startup_s: 2

parameters:
  move_s: &move_s 6.0
  hold_s: &hold_s 3.0

tracked_tasks:
  - {task: left_wrist, distal: l_wrist, base: world}
  - {task: right_wrist, distal: r_wrist, base: world}
  - {task: waist_position, distal: Waist, base: world}
foot_frames: [l_sole, r_sole]
summary_joints: [legs]

setup:
  - settle: {max_s: 3.0, min_s: 0.2, speed_tol: 0.01}
    mark: settled
  - torque_limit: {constraint: torque_limits, joints: [legs], value: 20.0}
  - posture: {task: postural, planned: 1.0}

runs:
  - name: planned
    steps:
      - move_to: {task: left_wrist, planned: 1.0, duration_s: *move_s, wait: false}
      - move_to: {task: right_wrist, planned: 1.0, duration_s: *move_s, wait: false}
      - move_to: {task: waist_position, planned: 0.98, duration_s: *move_s}
        mark: down
      - wait: *hold_s
        mark: bottom
  - name: deeper
    steps:
      - move_to: {task: left_wrist, planned: 1.0, duration_s: *move_s, wait: false}
      - move_to: {task: right_wrist, planned: 1.0, duration_s: *move_s, wait: false}
      - move_to: {task: waist_position, planned: 1.1, duration_s: *move_s}
        mark: down
      - wait: *hold_s
        mark: bottom

checks:
  - name: leg_torques_within_the_limit
    metric: peak_abs_tau
    joints: [legs]
    max: 20.0
  - name: no_reference_refused
    runs: [planned]
    metric: refused_references
    max: 0
  - name: knee_rows_bind
    runs: [planned]
    metric: binding_ticks
    joints: [LKneeSag, RKneeSag]
    rows: any
    min: 1
  # Two seconds into the hold: the gate's check starts the motion late by
  # its solve, on the wall clock while the lockstep sim steps on (about 0.3
  # s of simulated time on an idle machine, more under load), and the hands
  # then converge within 2 mm.
  - name: waist_within_1cm_of_its_target
    runs: [planned]
    metric: peak_abs_task_error
    task: waist_position
    axis: z
    from: bottom+2.0
    max: 0.01
  - name: left_hand_within_5mm_of_its_target
    runs: [planned]
    metric: peak_abs_task_error
    task: left_wrist
    axis: position
    from: bottom+2.0
    max: 0.005
  - name: right_hand_within_5mm_of_its_target
    runs: [planned]
    metric: peak_abs_task_error
    task: right_wrist
    axis: position
    from: bottom+2.0
    max: 0.005
  - name: deeper_waist_refused
    runs: [deeper]
    metric: refused_references
    task: waist_position
    min: 1
  - name: deeper_does_not_move
    runs: [deeper]
    metric: min_base_height
    above: 0.45
  - name: no_row_relaxed
    metric: relaxed_ticks
    max: 0
  - name: feet_do_not_slip
    metric: max_foot_slip
    below: 0.01
  - name: no_self_contact
    metric: self_contacts
    max: 0
  - name: solver_solved_every_tick
    metric: solver_failures
    max: 0
