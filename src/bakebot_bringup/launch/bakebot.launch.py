"""Launch the whole BakeBot-AKG graph on a full ROS 2 Jazzy install: `ros2 launch bakebot_bringup bakebot.launch.py`.

The same nodes, names and params files as `bakebot-up` (bakebot_bringup/config/bringup.yaml), with respawn like
it. Each node reads its own package's params file (`share/<package>/config/<node>.yaml`, found by
`bakebot_config.find_config`); `config_dir:=DIR` (or $BAKEBOT_CONFIG_DIR) puts the copies DIR has first.
`use_robot_state_publisher:=true` starts ROS 2's robot_state_publisher on the bridge's URDF for the robot's
links on /tf and /tf_static; the bridge then publishes only odom -> base_footprint and the kitchen objects.
"""
from bakebot_config import find_config
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def _not(value):
    """'true' <-> 'false' of a launch argument."""
    from launch.substitutions import PythonExpression
    return PythonExpression(["'false' if '", value, "'.lower() == 'true' else 'true'"])


def _if_recording(value, record):
    """`value` when record:=true, else '' (the executive then names no bag it would not find)."""
    from launch.substitutions import PythonExpression
    return PythonExpression(["'", value, "' if '", record, "'.lower() == 'true' else ''"])


def _robot_state_publisher(context):
    """robot_state_publisher on the URDF the bridge simulates (mesh paths made absolute, as it publishes)."""
    from launch_ros.actions import Node as ExternalNode   # ROS 2's own node, not one of bakebot-up's
    from pr2_sim_bridge.world import find_pr2_urdf, urdf_with_mesh_paths
    return [ExternalNode(package='robot_state_publisher', executable='robot_state_publisher',
                 name='robot_state_publisher', respawn=True, respawn_delay=1.0, output='screen',
                 parameters=[{'robot_description': urdf_with_mesh_paths(find_pr2_urdf(), 'file://')}])]


def _nodes(context):
    """Parser, reasoner, bridge, executive, recorder and web view, each with its package's params file."""
    override = LaunchConfiguration('config_dir').perform(context) or None
    gui = LaunchConfiguration('gui')
    bag_dir = LaunchConfiguration('bag_dir')
    record = LaunchConfiguration('record')
    web = LaunchConfiguration('web')
    use_rsp = LaunchConfiguration('use_robot_state_publisher')

    def params(package, name):
        return str(find_config(package, f'{name}.yaml', override=override))

    return [
        Node(package='recipe_parser', executable='recipe_parser', name='recipe_parser',
             parameters=[params('recipe_parser', 'recipe_parser')], respawn=True, respawn_delay=1.0,
             output='screen'),
        Node(package='akg_reasoner', executable='akg_reasoner', name='akg_reasoner',
             parameters=[params('akg_reasoner', 'akg_reasoner')], respawn=True, respawn_delay=1.0, output='screen'),
        Node(package='pr2_sim_bridge', executable='pr2_sim_bridge', name='pr2_sim_bridge',
             parameters=[params('pr2_sim_bridge', 'pr2_sim_bridge'), {'gui': gui},
                         {'tf_robot_links': _not(use_rsp)}],
             respawn=True, respawn_delay=1.0, output='screen'),
        OpaqueFunction(function=_robot_state_publisher, condition=IfCondition(use_rsp)),
        Node(package='bakebot_executive', executable='bakebot_executive', name='bakebot_executive',
             parameters=[params('bakebot_executive', 'bakebot_executive'),
                         {'bag_dir': _if_recording(bag_dir, record)}],
             respawn=True, respawn_delay=1.0, output='screen'),
        Node(package='bakebot_bringup', executable='bakebot-record', name='bakebot_recorder',
             parameters=[params('bakebot_bringup', 'bakebot_recorder'), {'bag_dir': bag_dir}],
             respawn=True, respawn_delay=1.0,
             condition=IfCondition(record), output='screen'),
        Node(package='bakebot_web', executable='bakebot-web', name='bakebot_web',
             parameters=[params('bakebot_web', 'bakebot_web')], respawn=True, respawn_delay=1.0,
             condition=IfCondition(web), output='screen'),
    ]


def generate_launch_description():
    """The launch arguments, then the nodes (their params files are resolved once config_dir is known)."""
    return LaunchDescription([
        DeclareLaunchArgument('config_dir', default_value='',
                              description="a directory of params files used instead of the packages' own"),
        DeclareLaunchArgument('gui', default_value='false', description='open the PyBullet GUI'),
        DeclareLaunchArgument('bag_dir', default_value='bags',
                              description='one rosbag2 (MCAP) per execution goes here'),
        DeclareLaunchArgument('record', default_value='true', description='start the recorder'),
        DeclareLaunchArgument('web', default_value='false', description='start the web view on 127.0.0.1'),
        DeclareLaunchArgument('use_robot_state_publisher', default_value='false',
                              description="robot links on /tf from robot_state_publisher instead of the bridge"),
        OpaqueFunction(function=_nodes),
    ])
