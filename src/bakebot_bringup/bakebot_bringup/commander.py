"""Compatibility: the commander lives in bakebot_commander."""
from bakebot_commander.commander import BakebotCommander, TaskState  # noqa: F401
