# The install test's scenario (tests/install/install_test.cmake replaces
# <data> with the installed data directory): the installed wbc-scenario
# starts the installed wbcd and wbc-sim on the installed stack and model; the
# left hand moves 3 cm down in 0.2 s and follows.
name: installed_reach
stack: <data>/controllers/config/coman_squat.yaml
model:
  urdf: <data>/model/coman/coman.urdf
  srdf: <data>/model/coman/coman.srdf
  mjcf: <data>/mjcf/coman_scene.xml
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
