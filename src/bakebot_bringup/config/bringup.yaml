# bakebot-up: the processes of the graph (the launch-less twin of launch/bakebot.launch.py).
# Each node runs as `<package prefix>/lib/<package>/<executable> --ros-args --params-file config/<params_file>`.
bakebot_up:
  nodes:
    - {name: recipe_parser, package: recipe_parser, executable: recipe_parser, params_file: recipe_parser.yaml}
    - {name: akg_reasoner, package: akg_reasoner, executable: akg_reasoner, params_file: akg_reasoner.yaml}
    - {name: pr2_sim_bridge, package: pr2_sim_bridge, executable: pr2_sim_bridge, params_file: pr2_sim_bridge.yaml}
    - {name: bakebot_executive, package: bakebot_executive, executable: bakebot_executive, params_file: bakebot_executive.yaml}
    - {name: bakebot_recorder, package: bakebot_bringup, executable: bakebot-record, params_file: bakebot_recorder.yaml}
    # started only with `bakebot-up --web` (http://127.0.0.1:8765/)
    - {name: bakebot_web, package: bakebot_web, executable: bakebot-web, params_file: bakebot_web.yaml, optional: web}
  # stop order: the executive first (it cancels the robot), the recorder last (it records the end)
  stop_order: [bakebot_web, bakebot_executive, pr2_sim_bridge, recipe_parser, akg_reasoner, bakebot_recorder]
  respawn: true
  respawn_initial_delay_s: 1.0
  respawn_max_delay_s: 10.0
  respawn_stable_after_s: 30.0
  shutdown_timeout_s: 10.0
  ready_timeout_s: 120.0
  # what must answer (a matched server, not just a name in the graph) before the graph counts as up;
  # only checked for the nodes started
  ready:
    - {name: /recipe/parse, type: bakebot_interfaces/srv/ParseRecipe, kind: service, node: recipe_parser}
    - {name: /akg/resolve_action, type: bakebot_interfaces/srv/ResolveAction, kind: service, node: akg_reasoner}
    - {name: /pr2/world_state, type: bakebot_interfaces/srv/WorldState, kind: service, node: pr2_sim_bridge}
    - {name: /pr2/run_primitive, type: bakebot_interfaces/action/RunPrimitive, kind: action, node: pr2_sim_bridge}
    - {name: /bakebot/help_response, type: bakebot_interfaces/srv/HelpResponse, kind: service, node: bakebot_executive}
    - {name: /bakebot/execute_recipe, type: bakebot_interfaces/action/ExecuteRecipe, kind: action, node: bakebot_executive}
