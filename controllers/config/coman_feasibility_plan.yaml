# wbcd --plan: the planner's check of the hands' references (planner/plan_config.h,
# lcmtypes/plan_check_t.lcm). A reference for left_wrist or right_wrist
# becomes that hand's target (the other hand keeps its latest, at first
# where it is at home); the check is whether the robot can stand still with
# both there, the waist upright, within the contacts, the balance, the legs'
# 20 N m (sigma 0.85, as coman_squat.yaml) and the self-collision margins.
start: home

stack:
  - [left_wrist, right_wrist, waist_upright]
  - [posture]

constraints: [contacts, torque_limits, self_collision]

left_wrist: {type: Position, distal_link: l_wrist}
right_wrist: {type: Position, distal_link: r_wrist}
waist_upright: {type: Orientation, distal_link: Waist}
posture: {type: Posture, weight: 1.0}

contacts:
  type: Contacts
  frames: [l_sole, r_sole]
  friction: 0.6
  cop_x: [-0.065, 0.125]
  cop_y: [-0.045, 0.045]
  min_normal_force: 10.0
  # The robot's joints are position servos: they hold a posture, they do not
  # choose how its weight splits between the feet. With `free` the squat
  # plan's answer loads the feet with 70 N of opposite shear to relieve
  # the knees, which the robot would not reproduce.
  distribution: minimum_norm

torque_limits:
  type: TorqueLimits
  sigma: 0.85
  limits: {legs: 20.0}

self_collision: {type: SelfCollision, margin: 0.005}
