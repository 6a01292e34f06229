"""Fixtures of the multi-node tests: an isolated ROS domain per test and real node processes."""
from __future__ import annotations

import pytest
from graph_testing import Processes, free_domain_id


@pytest.fixture
def ros_domain(monkeypatch):
    """Isolate the test: its own ROS_DOMAIN_ID and discovery on localhost only (inherited by children)."""
    domain = free_domain_id()
    monkeypatch.setenv('ROS_DOMAIN_ID', str(domain))
    monkeypatch.setenv('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    return domain


@pytest.fixture
def processes(tmp_path):
    """Start node processes for a test; all are stopped afterwards."""
    procs = Processes(tmp_path)
    yield procs
    procs.stop_all()


@pytest.fixture
def rclpy_context(ros_domain):
    """An initialized rclpy context for the test process itself."""
    import rclpy
    context = rclpy.context.Context()
    rclpy.init(context=context)
    yield context
    rclpy.try_shutdown(context=context)
