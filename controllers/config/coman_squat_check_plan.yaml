# wbcd --plan for the planned squat (scenarios/planned_squat.yaml, stack
# coman_squat_planned.yaml): can the robot hold still with its hands and its
# waist's height at the references' goals, within the squat plan's limits
# (coman_squat_plan.yaml: the legs at 20 N m, sigma 0.85, the waist upright,
# the torso at home)? The Position tasks are named as the stack's tasks
# they check; each starts at its frame's position at `home`, and a reference
# moves it. The waist is checked for its height only: the squat's depth.
start: home

stack:
  - [left_wrist, right_wrist, waist_position, waist_upright, torso]
  - [posture]

constraints: [contacts, torque_limits, self_collision]

left_wrist: {type: Position, distal_link: l_wrist}
right_wrist: {type: Position, distal_link: r_wrist}
waist_position: {type: Position, distal_link: Waist, indices: [2]}
waist_upright: {type: Orientation, distal_link: Waist}
torso: {type: Posture, joints: [torso]}
posture: {type: Posture, weight: 1.0}

contacts:
  type: Contacts
  frames: [l_sole, r_sole]
  friction: 0.6
  cop_x: [-0.065, 0.125]
  cop_y: [-0.045, 0.045]
  min_normal_force: 10.0
  distribution: minimum_norm

torque_limits:
  type: TorqueLimits
  sigma: 0.85
  limits: {legs: 20.0}

self_collision: {type: SelfCollision, margin: 0.005}
