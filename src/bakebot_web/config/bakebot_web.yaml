# bakebot-web: the browser view of the graph (talks to it over ROS only).
bakebot_web:
  ros__parameters:
    host: 127.0.0.1          # bind address; keep 127.0.0.1 unless you mean to expose the page
    port: 8765               # TCP port (0 = any free port)
    coverage_dir: ""         # output directory of `akg-coverage CORPUS --out DIR --json` (empty = none)
    recipes_dir: ""          # example recipes (*.txt); empty = the project's recipes/
    camera_topic: /head_camera/rgb/image_raw   # sensor_msgs/Image (rgb8) of the bridge, subscribed while a page is open; "" = none
    plan_service: /bakebot/plan_recipe   # PlanRecipe of the executive (plan before running); "" = none
    plan_timeout_s: 30.0     # s, one plan call
    world_state_service: /pr2/world_state   # WorldState of the bridge for the kitchen view; "" = none
    world_state_period_s: 1.0  # s, kitchen view update period
    parse_timeout_s: 30.0    # s, one /recipe/parse call
    resolve_timeout_s: 5.0   # s, one /akg/resolve_action call
    goal_timeout_s: 10.0     # s, until the ExecuteRecipe goal is accepted
    help_timeout_s: 5.0      # s, one /bakebot/help_response call
    sse_period_s: 0.2        # s, live-progress event period
    robot_period_s: 0.2      # s, robot drawing update period
    max_text_chars: 20000    # characters, longest recipe text accepted
    max_body_bytes: 65536    # bytes, largest request body accepted
