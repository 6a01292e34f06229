"""Make the test folder importable (fixtures, fake nodes)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def pytest_configure(config):
    """Markers of the executive's node tests."""
    config.addinivalue_line('markers', 'no_services: the node test starts without the fake parser/reasoner')
