# The paper's squat as a static plan (wbc-plan; format: planner/plan_config.h):
# the feet where they stand at `home`, the legs' torques limited to 20 N m
# with sigma = 0.85 (as coman_squat.yaml), the hands 0.18 m below where they
# start (the squat's targets), the waist upright (as the squat's
# waist_orientation) and the torso's joints at home, then the waist as low as
# those limits allow, then the posture closest to home. (Without the upright
# waist and torso the lowest squat folds the torso over the knees, where
# their static torque is small, and stops at the joint limits instead.)
start: home

stack:
  - [left_wrist, right_wrist, waist_upright, torso]
  - [waist_height]
  - [posture]

constraints: [contacts, torque_limits, self_collision]

left_wrist: {type: Position, distal_link: l_wrist, offset: [0.0, 0.0, -0.18]}
right_wrist: {type: Position, distal_link: r_wrist, offset: [0.0, 0.0, -0.18]}
waist_upright: {type: Orientation, distal_link: Waist}
torso: {type: Posture, joints: [torso]}
waist_height: {type: Lowest, distal_link: Waist}
posture: {type: Posture, weight: 1.0}

# The soles' support boxes in the sole frames (the foot boxes, 5 mm in from
# their edges), the floor's friction with margin.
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
