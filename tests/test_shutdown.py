"""Clean shutdown of the whole graph: three stops, the two ways people stop it (the bench makes 40).

`bakebot-up` stopped with Ctrl-C twice, and the nodes run the way `ros2 launch` runs them (one process group:
Ctrl-C reaches every node, then launch sends each its own SIGINT), once idle and once while a recipe runs.
Every node must exit 0 by itself, with no traceback or `terminate called` in its log.
`bakebot-shutdown-bench --rounds 20` makes 20 stops each way.
"""
import random

import pytest

from bakebot_bringup.shutdown_bench import stop_bakebot_up, stop_launch_group
from bakebot_bringup.up import load_config

pytestmark = pytest.mark.integration


@pytest.mark.parametrize('mode,busy', [('bakebot-up', False), ('launch-group', False), ('launch-group', True)])
def test_the_whole_graph_stops_cleanly(tmp_path, ros_domain, mode, busy):
    config_dir = None   # each node's params file from its own package (bakebot_config.find_config)
    cfg = load_config(config_dir)
    rng = random.Random(7)
    if mode == 'bakebot-up':
        outcome = stop_bakebot_up(tmp_path, cfg, rng, busy, 0)
    else:
        outcome = stop_launch_group(tmp_path, cfg, config_dir, rng, busy, 0)
    assert not outcome.error, outcome
    assert set(outcome.exit_codes) >= {'recipe_parser', 'akg_reasoner', 'pr2_sim_bridge', 'bakebot_executive',
                                       'bakebot_recorder'}
    assert outcome.clean, f'not clean: {outcome.failing_nodes()} (logs in {tmp_path / "logs"})'
