"""Make the test folder importable (the bridge node helpers of the node tests)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
