"""`bakebot-send TEXT | -f FILE`: publish a recipe on /recipe/text (parsed, then executed by the graph)."""
from __future__ import annotations

import argparse
import sys
import time

from bakebot_commander.cli_common import add_recipe_args, read_recipe


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-send`."""
    parser = argparse.ArgumentParser(prog='bakebot-send', description=__doc__.splitlines()[0])
    add_recipe_args(parser)
    parser.add_argument('--wait-subscribers', type=float, default=5.0,
                        help='seconds to wait for a subscriber (the parser) before publishing')
    opts = parser.parse_args(argv)
    text = read_recipe(opts, parser)

    import rclpy
    from std_msgs.msg import String
    rclpy.init()
    node = rclpy.create_node('bakebot_send')
    try:
        pub = node.create_publisher(String, '/recipe/text', 10)
        deadline = time.monotonic() + opts.wait_subscribers
        while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.05)
        if pub.get_subscription_count() == 0:
            print('bakebot-send: nobody subscribes to /recipe/text (is `bakebot-up` running?)', file=sys.stderr)
            return 2
        pub.publish(String(data=text))
        # give DDS a moment to deliver before the process exits
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.05)
        print(f'published {len(text)} characters on /recipe/text')
        return 0
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
