# pr2_sim_bridge: the simulated PR2 (PyBullet kitchen, perception, baking primitives)
pr2_sim_bridge:
  ros__parameters:
    kitchen_config: ""                 # kitchen layout file; "" = pr2_sim_bridge/config/kitchen.yaml
    gui: false                         # PyBullet GUI (needs a display); headless by default
    joint_state_rate_hz: 50.0          # /joint_states publish rate, Hz
    camera_rate_hz: 2.0                # head camera topics, Hz (0 = off); rendered only with subscribers
    publish_point_cloud: true          # /head_camera/points (PointCloud2, world frame)
    point_cloud_stride: 2              # every n-th point of the depth image
    world_frame: odom                  # frame of object poses and of the point cloud
    publish_tf: true                   # /tf + /tf_static: odom -> base_footprint -> links, kitchen objects
    tf_robot_links: true               # the links too (false when robot_state_publisher publishes them)
    checkpoint_path: ""                # world checkpoint after every primitive ("" = <ROS log dir>/pr2_sim_bridge/world_domain<ROS_DOMAIN_ID>.json)
    planner: RRTConnect                # OMPL planner of the arm motions
    second_collision_check: coal       # every planned path re-checked by coal on the URDF meshes (none = off)
    second_check_step_m: 0.01          # coal samples: largest arm point motion between two, m
    second_check_step_deg: 1.0         # ... and largest joint motion, deg
    diagnostics_period_s: 1.0          # /diagnostics period, s (0 = off)
    rtf_window_s: 10.0                 # wall-time window of the real-time factor on /diagnostics, s
    # primitive checks and defaults (see pr2_sim_bridge.primitives.Settings)
    min_pour_transfer: 0.9             # fraction of a bowl that must reach the destination
    min_mix_containment: 0.97          # fraction that must stay in the bowl while mixing
    min_scrape_transfer: 0.85          # fraction of the batter that must reach the sheet
    default_pouring_angle_rad: 0.7854  # AKG angle when none is given (lip below horizontal), rad
    default_pouring_duration_s: 3.0    # s (as the executive's default_pouring_duration_s)
    default_radius_fraction: 0.7       # mixing radius (the blade's centre) / bowl radius (AKG orbital motion 0.7)
    mix_wall_clearance_m: 0.004        # the blade's outer edge stays this far off the bowl's wall, m
    default_repetitions: 10            # mixing circles when none is given (as the executive's default_mix_repetitions)
    grasp_tolerance_m: 0.012           # tool point vs. the real rim when the fingers close, m
    perception_gate_m: 0.08            # largest distance cluster <-> expected layout position, m
    bowl_error_target_m: 0.01          # perception target (reported), m
    handle_error_target_m: 0.02        # perception target (reported), m
    lift_height_m: 0.12                # m
    carry_clearance_m: 0.07            # bowl bottom above the destination rim while pouring, m
    pour_aim_offset_m: 0.035           # bowl axis offset against the pouring direction, m
    max_preheat_s: 3600.0              # s
    min_temperature_c: 50.0            # degC
    max_temperature_c: 290.0           # degC
    scrape_tilt_deg: 165.0             # the mixing bowl is turned over the sheet this far, deg
    scrape_shakes: 6                   # shakes to dislodge sticky batter
    door_open_push_rad: 0.9            # the arm pulls the door this far, gravity does the rest, rad
    wait_max_s: 86400.0                # longest wait/cool/refrigerate, s
