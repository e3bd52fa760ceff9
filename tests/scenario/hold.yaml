# Test scenario for wbc-scenario itself (tests/scenario/CMakeLists.txt):
# the real wbc-sim with tests/scenario/hold_daemon (which only holds) in
# place of wbcd. The robot stands at `home` under the sim's joint PD; the
# runner records, sends references (which the hold daemon ignores) and
# evaluates base height, foot slip, solver status and the daemon's stand-in
# torque status.
name: hold
stack: ../../controllers/config/coman_squat.yaml   # passed to the daemon, unread
model:
  urdf: ../../model/coman/coman.urdf
  srdf: ../../model/coman/coman.srdf
  mjcf: ../../mjcf/coman_scene.xml
# Long lockstep waits: on a loaded machine a 100 ms wait can pass without a
# command, and that tick would have no status.
sim: {mode: lockstep, args: [--lockstep-timeout-ms, "5000"]}
timeout_s: 120
startup_timeout_s: 30
daemon_startup_s: 0.5
tracked_tasks:
  - {task: left_wrist, distal: l_wrist}
summary_joints: [LKneeSag, RKneeSag]
runs:
  - name: stand
    steps:
      # Under the sim's joint PD alone the robot sways (a 0.55 s period,
      # up to 0.09 rad/s at the ankles after 0.1 s, slowly decaying): still
      # to 0.15 rad/s, not to 0.01.
      - settle: {max_s: 0.5, min_s: 0.1, speed_tol: 0.15}
        mark: settled
      - move: {tasks: [left_wrist], offset: [0, 0, -0.05], duration_s: 0.5}
        mark: down
      - wait: 0.2
checks:
  - {name: waist_above_0_3m, metric: min_base_height, above: 0.3}
  - {name: feet_do_not_slip, metric: max_foot_slip, below: 0.01}
  - {name: solver_solved_every_tick, metric: solver_failures, max: 0}
  # The hold daemon ignores the move, so the hand lags its reference by the
  # whole 0.05 m at the end of it: this check must fail (ctest WILL_FAIL run).
  - {name: hand_follows, metric: peak_abs_task_error, task: left_wrist, axis: z, from: down, below: 0.01}
  # The hold daemon's stand-in torque status (knees limited to 15 N m, the
  # rest at their URDF effort): the knees stand at about 0.8 of it.
  - {name: knees_within_limit, metric: peak_over_limit, joints: limited, max: 1.05}
  - {name: no_self_contact, metric: self_contacts, max: 0}
  - {name: trajectories_as_planned, metric: min_trajectory_rate, min: 1}
plots:
  - file: knees.png
    solid: stand
    ylabel: "tau [N m]"
    limit: 20
    panels:
      - title: knees
        columns: [tau_LKneeSag, tau_RKneeSag, {column: tau_hi_LKneeSag, with: steps},
                  {column: tau_pred_LKneeSag, with: points}]
        binding: [LKneeSag]
