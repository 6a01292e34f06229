# Source this file (bash or zsh) to put the BakeBot-AKG venv, the built colcon workspace and the
# project's commands on the path:  source env.sh
# It does not install anything; `make setup` (scripts/setup.sh) does.
if [ -n "${BASH_SOURCE[0]:-}" ]; then _bb_here="${BASH_SOURCE[0]}"; else _bb_here="${(%):-%x}"; fi
BAKEBOT_ROOT="$(cd "$(dirname "$_bb_here")" && pwd)"
export BAKEBOT_ROOT
unset _bb_here
if [ ! -x "$BAKEBOT_ROOT/.venv/bin/python" ] || [ ! -f "$BAKEBOT_ROOT/ros2_ws/install/setup.bash" ]; then
  echo "env.sh: the project is not set up yet; run 'make setup' (or scripts/setup.sh) first" >&2
  return 1 2>/dev/null || exit 1
fi
export VIRTUAL_ENV="$BAKEBOT_ROOT/.venv"
case ":$PATH:" in *":$VIRTUAL_ENV/bin:"*) ;; *) export PATH="$VIRTUAL_ENV/bin:$PATH" ;; esac
# The Jazzy wheels install their ament index and CMake configs into the venv prefix.
case ":${AMENT_PREFIX_PATH:-}:" in *":$VIRTUAL_ENV:"*) ;; *) export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;; esac
case ":${CMAKE_PREFIX_PATH:-}:" in *":$VIRTUAL_ENV:"*) ;; *) export CMAKE_PREFIX_PATH="$VIRTUAL_ENV${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}" ;; esac
export COLCON_TRACE="${COLCON_TRACE:-}"
# shellcheck disable=SC1091
. "$BAKEBOT_ROOT/ros2_ws/install/local_setup.bash" 2>/dev/null || . "$BAKEBOT_ROOT/ros2_ws/install/local_setup.sh"
# Console scripts of the ament_python packages live in install/<pkg>/lib/<pkg> (the `ros2 run` layout).
for _bb_d in "$BAKEBOT_ROOT"/ros2_ws/install/*/lib/*/; do
  _bb_d="${_bb_d%/}"
  [ -d "$_bb_d" ] && [ "$(basename "$_bb_d")" != "python3.11" ] || continue
  case ":$PATH:" in *":$_bb_d:"*) ;; *) PATH="$_bb_d:$PATH" ;; esac
done
unset _bb_d
export PATH
# No empty entries in PATH-like variables (an empty entry means "the current directory" to the loaders).
for _bb_v in PATH LD_LIBRARY_PATH PYTHONPATH AMENT_PREFIX_PATH CMAKE_PREFIX_PATH COLCON_PREFIX_PATH PKG_CONFIG_PATH; do
  eval "_bb_in=\"\${$_bb_v:-}\""
  case ":$_bb_in:" in *::*) ;; *) continue ;; esac
  _bb_in="$_bb_in:"; _bb_out=""
  while [ -n "$_bb_in" ]; do
    _bb_e="${_bb_in%%:*}"; _bb_in="${_bb_in#*:}"
    [ -n "$_bb_e" ] && _bb_out="${_bb_out:+$_bb_out:}$_bb_e"
  done
  if [ -n "$_bb_out" ]; then eval "export $_bb_v=\"\$_bb_out\""; else unset "$_bb_v"; fi
done
unset _bb_v _bb_in _bb_out _bb_e
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
export NLTK_DATA="$VIRTUAL_ENV/nltk_data"
# A params file is its package's own (src/<package>/config); BAKEBOT_CONFIG_DIR, if you set it, is a directory of
# edited copies used first (bakebot_config.find_config).
export PYTHONUNBUFFERED=1
