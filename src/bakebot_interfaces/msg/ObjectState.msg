# One object of the simulated kitchen.
string name
string kind            # "ingredient_bowl", "mixing_bowl", "cookie_sheet", "oven", ...
geometry_msgs/Pose pose          # in the world frame (odom)
geometry_msgs/Pose perceived_pose
bool perceived         # true when perceived_pose comes from the head camera
string[] contents
uint32 particle_count
string holder          # "table", "r_gripper", "oven", ...
