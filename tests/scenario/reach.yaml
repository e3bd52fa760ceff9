# Test scenario for the reproducibility of wbc-scenario's lockstep runs
# (tests/scenario/scenario_process_test.cc): the real wbcd on the squat
# stack and the real wbc-sim. The left hand moves 3 cm down in 0.2 s; the
# runner sends that reference while handling one state and acknowledges the
# state (wbc-sim --lockstep-ack), so two runs record the same numbers
# whatever the machine's load.
name: reach
stack: ../../controllers/config/coman_squat.yaml
model:
  urdf: ../../model/coman/coman.urdf
  srdf: ../../model/coman/coman.srdf
  mjcf: ../../mjcf/coman_scene.xml
sim: {mode: lockstep, args: [--lockstep-timeout-ms, "5000"]}
daemon: {args: [--stale-ms, "10000"]}
timeout_s: 120
startup_timeout_s: 30
daemon_startup_s: 0.5
tracked_tasks:
  - {task: left_wrist, distal: l_wrist, base: world}
runs:
  - name: reach
    steps:
      - settle: {max_s: 2.0, min_s: 0.1, speed_tol: 0.01}
      - move: {tasks: [left_wrist], offset: [0, 0, -0.03], duration_s: 0.2}
        mark: down
      - wait: 0.1
checks:
  - {name: hand_follows, metric: peak_abs_task_error, task: left_wrist, axis: z, from: down, below: 0.01}
