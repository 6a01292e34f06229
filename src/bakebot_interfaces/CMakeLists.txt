cmake_minimum_required(VERSION 3.8)
project(bakebot_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/ActionArgument.msg"
  "msg/ActionVerb.msg"
  "msg/RecipeSentence.msg"
  "msg/ParsedRecipe.msg"
  "msg/ActionParameter.msg"
  "msg/StepOutcome.msg"
  "msg/ExecutionStatus.msg"
  "msg/HelpRequest.msg"
  "msg/ObjectState.msg"
  "msg/QueryRow.msg"
  "msg/PlannedAction.msg"
  "msg/PlannedSentence.msg"
  "srv/ParseRecipe.srv"
  "srv/ResolveAction.srv"
  "srv/QueryGraph.srv"
  "srv/HelpResponse.srv"
  "srv/WorldState.srv"
  "srv/PlanRecipe.srv"
  "action/ExecuteRecipe.action"
  "action/RunPrimitive.action"
  DEPENDENCIES std_msgs geometry_msgs builtin_interfaces
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
