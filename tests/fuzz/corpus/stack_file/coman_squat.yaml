# The squat of the reference paper (section 4): both hands move down in the
# world while the feet stay on the floor, under joint limits, joint velocity
# limits of 0.6 rad/s and the robot dynamics constraint with the legs' torque
# limited to 20 N m (from 50), sigma = 0.85, F/T wrenches at the ankles
# filtered with alpha = 0.9. Velocity level, dT = 1 ms, open-loop integration.
# Format: controllers/config/stack_loader.h.
# regularisation is the damping of every level's least squares (eps ||x||^2,
# damped least squares with lambda^2 = 0.01), 1e-2 because at the default
# 1e-6 and at 1e-3 the squat's bottom, where the hands' reference is faster
# than the 0.6 rad/s joints allow, made the shoulders' lateral and yaw
# joints dither between +-0.6 rad/s from one tick to the next (a period-2
# cycle, with many active-set iterations every other tick).
solver_options:
  back_end: active-set
  regularisation: 1.0e-2
  control_dt: 0.001
  level: velocity
  kinematic_state: open_loop

stack:
  - [left_foot, right_foot]
  - [left_wrist, right_wrist, waist_orientation, com_xy]
  - [postural]

constraints: [joint_limits, velocity_limits, self_collision, torque_limits]

# The servo gains sent with every command. The leg pitch joints carry the
# squat: kp 2000 / kd 20 (wbc-sim runs its servos at 2 kHz; the constrained
# legs stay inside their 20 N m, docs/measurements.md). More damping lets
# them overshoot: with the servos at 4 kHz, kd 40 took them past 20 N m
# where kd 15-25 did not. The other joints keep the defaults, 20 / 0.02 per
# N m of effort (1000 / 1 on the 50 N m joints, XBot's gains).
command_gains:
  LHipSag: {kp: 2000, kd: 20}
  RHipSag: {kp: 2000, kd: 20}
  LKneeSag: {kp: 2000, kd: 20}
  RKneeSag: {kp: 2000, kd: 20}
  LAnkSag: {kp: 2000, kd: 20}
  RAnkSag: {kp: 2000, kd: 20}

# Level 0: the feet stay where they are (drift pulled back towards the pose
# captured at start-up).
left_foot: {type: Contact, distal_link: l_sole, lambda: 0.1}
right_foot: {type: Contact, distal_link: r_sole, lambda: 0.1}

# Level 1: hand positions in the world (the paper moves them 0.18 m down in
# world z), the waist kept upright, the CoM kept over the feet.
left_wrist: {type: Cartesian, distal_link: l_wrist, base_link: world, lambda: 0.05, weight: 1.0, indices: [0, 1, 2]}
right_wrist: {type: Cartesian, distal_link: r_wrist, base_link: world, lambda: 0.05, weight: 1.0, indices: [0, 1, 2]}
waist_orientation: {type: Cartesian, distal_link: Waist, base_link: world, lambda: 0.1, weight: 1.0, indices: [3, 4, 5]}
com_xy: {type: Com, lambda: 0.1, weight: 1.0, indices: [0, 1]}

# Level 2: the rest of the redundancy goes back to the home posture.
postural: {type: Postural, lambda: 0.05, target: home}

joint_limits: {type: JointLimits, gain: 1.0}
self_collision: {type: SelfCollisionAvoidance}
velocity_limits: {type: JointVelocityLimits, limit: 0.6}
torque_limits:
  type: TorqueLimits
  sigma: 0.85
  alpha: 0.9
  contacts: [l_leg_ft, r_leg_ft]
  limits: {legs: 20.0}
