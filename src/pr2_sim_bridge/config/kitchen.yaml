# The simulated kitchen of pr2_sim_bridge (world frame "odom": x forward from the robot's table pose, y left, z up).
# Units: m, rad, s, kg, degC (REP-103). Read by pr2_sim_bridge.world.KitchenConfig.
physics:
  time_step_s: 0.008333          # fixed physics step (120 Hz)
  solver_iterations: 10
  gravity_m_s2: -9.81
  joint_snapshot_period_s: 0.01  # how often (wall) the joint snapshot for /joint_states is refreshed

robot:
  torso_lift_m: 0.15
  oven_torso_lift_m: 0.30        # higher at the oven: the elbows clear the open door
  head_pan_rad: 0.0
  head_tilt_rad: 0.75            # head camera looking down at the table
  table_base_xy: [-0.05, 0.0]     # nominal base pose in front of the preparation table
  oven_base_xy: [-0.25, 2.2]     # open-loop drive goal in front of the oven (servoed on the handle)
  oven_insert_base_x: -0.05      # closer in to slide the sheet in / out
  fridge_torso_lift_m: 0.30      # as at the oven (same door)
  fridge_base_xy: [-0.25, 2.95]  # in front of the fridge (servoed on its handle)
  fridge_insert_base_x: -0.05
  base_speed_m_s: 0.6
  aisle_x_m: -0.45               # base x of the aisle: carrying past an appliance, the base backs off to here first
  base_yaw_rad: 0.0
  arm_speed_rad_s: 1.5           # joint-space execution speed cap (below the URDF limits)
  gripper_open: 0.45             # finger joint angle when open
  gripper_closed: 0.02
  # tucked-ish arm configurations used as "home" (r_shoulder_pan ... r_wrist_roll; left mirrored)
  r_arm_home: [-1.4, 0.9, -1.2, -2.1, 0.0, -1.0, 0.0]
  l_arm_home: [1.4, 0.9, 1.2, -2.1, 0.0, -1.0, 0.0]

camera:
  width_px: 320
  height_px: 240
  fov_deg: 62.0
  near_m: 0.1
  far_m: 4.0
  mount_offset_m: [0.07, 0.0, 0.11]   # camera origin in head_tilt_link

table:
  center_xy: [0.85, -0.1]
  size_m: [0.8, 3.0]
  height_m: 0.72

counter:                          # second surface, beyond the table's left end: cooling rack, toaster oven, fridge
  center_xy: [0.85, 2.375]
  size_m: [0.6, 1.95]
  height_m: 0.72

cooling_rack:                     # cool: the sheet rests here while the time passes
  position_xy: [0.66, 1.70]
  size_m: [0.26, 0.34]
  height_m: 0.025
  wires: 7

particles:
  radius_m: 0.009
  mass_kg: 0.003
  per_bowl: 40
  lateral_friction: 0.5
  rolling_friction: 0.0005

mixing:                          # "mixed" = the mixing index of the bowl's particles passed threshold (pr2_sim_bridge.mixing)
  index: neighbour               # neighbour (k nearest neighbours of another ingredient vs a random mix) | lacey (cells)
  threshold: 0.85                # 0 segregated, 1 random mixture; a mix passes at or above this (a pour leaves ~0.80)
  neighbours: 6                  # k of the neighbour index
  cell_m: 0.03                   # lacey: cubic cells in the bowl frame
  min_per_cell: 3                # lacey: cells with fewer particles are left out
  max_extra_rounds: 4            # more rounds of the same circles while the index is below the threshold
  alternate: true                # circles alternate direction each repetition (one-way circles swirl the bowl round as one body)
  radii: [1.0, 0.5]              # fractions of the circle's radius, one per repetition in turn: the small one sweeps the centre
  orbit_small: 0.5               # orbital (and folding) motion: the small circle's radius / the path's radius
  orbit_circles: 1.5             # ... and small circles per turn of its centre round the bowl
  blade_yaw: fixed               # fixed: the grasp's world yaw | tangent: the face turns normal to the motion (pr2-bench mixing: no better, ~1.6x the CPU)

ingredient_bowl:
  inner_radius_m: 0.055
  wall_height_m: 0.06
  wall_thickness_m: 0.006
  floor_thickness_m: 0.012
  flange_width_m: 0.03
  flange_thickness_m: 0.006
  segments: 12
  mass_kg: 0.25

mixing_bowl:
  position_xy: [0.60, 0.0]
  inner_radius_m: 0.10
  wall_height_m: 0.09
  wall_thickness_m: 0.006
  floor_thickness_m: 0.02
  flange_width_m: 0.03
  flange_thickness_m: 0.006
  segments: 15
  mass_kg: 0.6

# labelled ingredient bowls: a grid of slots on the right part of the table, filled in order
ingredient_grid:
  origin_xy: [0.58, -0.28]       # slot 0
  row_step_m: [0.22, 0.0]        # next row (further from the robot)
  col_step_m: [0.0, -0.22]       # next column (to the right)
  rows: 1                        # one row: a back row would be reached over the front bowls
  cols: 6

pantry:                          # bowls of a mise en place beyond the table's slots wait here (not simulated:
  origin_xy: [1.40, -0.28]       # set out on a freed slot when poured); /pr2/world_state lists them at these
  step_m: [0.0, -0.22]           # nominal places, a row beyond the table's far edge, holder "pantry"

cookie_sheet:
  position_xy: [0.62, 0.42]
  size_m: [0.22, 0.30]           # x depth, y width
  rim_height_m: 0.015
  lip_height_m: 0.04             # the near edge carries a raised lip (handle) for the gripper
  thickness_m: 0.006
  mass_kg: 0.4

cutting_board:
  position_xy: [0.62, 0.85]
  size_m: [0.2, 0.28, 0.02]

knife:
  position_xy: [0.60, 1.07]
  blade_m: [0.012, 0.002, 0.10]
  handle_m: [0.02, 0.02, 0.10]

spatula:
  position_xy: [0.47, -0.19]
  blade_m: [0.045, 0.004, 0.06]
  handle_m: [0.02, 0.02, 0.16]

utensil_stand_height_m: 0.05    # spatula / knife hang upright from a small stand

discard_bin:                     # beside the right end of the table
  position_xy: [0.55, -1.8]
  size_m: [0.3, 0.3, 0.55]

oven:
  front_x_m: 0.56                # x of the oven front face (door plane when closed), at the counter edge
  center_y_m: 2.2
  outer_m: [0.40, 0.50, 0.30]    # depth (x), width (y), height (z)
  feet_m: 0.03                   # the oven stands on feet: the open door clears the counter
  wall_m: 0.02
  rack_m: 0.03                   # the rack the sheet slides on, above the open door
  door_thickness_m: 0.02
  door_mass_kg: 0.8
  door_friction_nm: 0.6          # holds a nearly closed door; past ~30 deg it falls open
  door_open_min_rad: 1.2         # "open" when at least this angle
  door_closed_max_rad: 0.06      # "closed" when at most this angle
  door_max_rad: 1.62
  handle_height_m: 0.24          # above the hinge
  handle_offset_m: 0.04          # protrudes in front of the door
  handle_width_m: 0.28
  # thermal model: C dT/dt = P u - h (T - T_amb)
  ambient_c: 22.0
  heater_power_w: 1500.0
  heat_capacity_j_per_k: 2500.0
  loss_closed_w_per_k: 4.0
  loss_open_w_per_k: 25.0
  preheat_tolerance_c: 3.0
  thermostat_hysteresis_c: 2.0
  bake_min_fraction_of_setpoint: 0.9

# refrigerate: a counter-top fridge with a drop-down door (opened, loaded and shut like the oven)
fridge:
  front_x_m: 0.56
  center_y_m: 2.95
  outer_m: [0.40, 0.50, 0.30]
  feet_m: 0.03
  wall_m: 0.02
  rack_m: 0.03
  door_thickness_m: 0.02
  door_mass_kg: 0.8
  door_friction_nm: 0.6
  door_open_min_rad: 1.2
  door_closed_max_rad: 0.06
  door_max_rad: 1.62
  handle_height_m: 0.24
  handle_offset_m: 0.04
  handle_width_m: 0.28
  inside_c: 4.0                  # reported temperature of what is inside (no thermal model)

# cuttable ingredients are small solid bodies placed on the cutting board by mise_en_place
solid_ingredient:
  size_m: [0.08, 0.06, 0.05]
  board_offsets_y_m: [0.0, -0.09, 0.09]   # places on the board (y from its centre): every solid of a mise en place
  mass_kg: 0.15
