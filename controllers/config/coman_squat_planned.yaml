# The squat stack (coman_squat.yaml) made to execute a planned squat
# (scenarios/planned_squat.yaml): it holds what the squat's plan
# (coman_squat_plan.yaml) holds, so that the loop reaches the plan's posture
# rather than one of its own at the same depth.
#   - The waist's position as a task beside the hands (the plan's answer
#     gives it; with its height alone the base drifted 5 cm forward and the
#     knees bent less), and the torso's joints at home (the plan keeps them
#     there).
#   - The CoM's x and y below, with the posture: the plan places the CoM
#     where the balanced wrenches put it, which the first CoM target does not
#     know.
#   - The static rows' reserve at 5 % (not 30 %): a slow squat needs little
#     braking, and at 30 % the loop stops where the knees hold 11.9 N m,
#     far short of the plan's 17.
extends: coman_squat.yaml
stack:
  - [left_foot, right_foot]
  - [left_wrist, right_wrist, waist_orientation, waist_position, torso]
  - [com_xy, postural]
waist_position: {type: Cartesian, distal_link: Waist, base_link: world, lambda: 0.05, weight: 1.0, indices: [0, 1, 2]}
# WaistLat, WaistSag, WaistYaw: the first three joints in URDF order.
torso: {type: Postural, lambda: 0.1, weight: 1.0, indices: [0, 1, 2], target: home}
torque_limits: {static_margin: 0.05}
