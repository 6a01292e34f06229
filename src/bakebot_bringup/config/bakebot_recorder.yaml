bakebot_recorder:
  ros__parameters:
    bag_dir: bags            # one bag per recipe execution: <bag_dir>/<recipe_id>/ (MCAP storage)
    topics: [/recipe/text, /recipe/parsed, /recipe/verbs, /bakebot/status, /bakebot/help_request,
             /joint_states, /robot_description]
    types: [std_msgs/msg/String, bakebot_interfaces/msg/ParsedRecipe, bakebot_interfaces/msg/ActionVerb,
            bakebot_interfaces/msg/ExecutionStatus, bakebot_interfaces/msg/HelpRequest,
            sensor_msgs/msg/JointState, std_msgs/msg/String]
    flush_period_s: 0.5      # s: a SIGKILL loses at most this much
    linger_s: 1.0            # s: keep recording after the terminal status
    preroll_s: 3.0           # s: messages kept from before an execution starts (the recipe text)
    single_bag: ""           # non-empty: record everything into this one bag
    diagnostics_period_s: 1.0  # s: /diagnostics with received, written, lost, write errors, last error
