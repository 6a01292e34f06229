"""bakebot_web: the browser view of the BakeBot-AKG graph (over ROS only)."""
