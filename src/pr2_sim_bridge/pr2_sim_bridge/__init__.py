"""PyBullet PR2 kitchen: Pinocchio IK, OMPL planning, perception and baking motion primitives."""
