"""Fixtures and rules for every test of the repository (tests/ and the package tests).

- ``ros_domain``: a free ROS domain for the test (leased, see tests/graph_testing.py), set in the
  environment for the test only (children inherit it); ``processes``: a process group per test;
  ``rclpy_context``: an rclpy context on the test's domain.
- A test that uses one of them is an ``integration`` test (marked here, at collection).
- In a run without integration tests (``make test-unit``: ``-m "not integration"``) a test that
  starts DDS anyway (rclpy.init, or a ``--ros-args`` process) fails and says to mark it.
"""
from __future__ import annotations

import subprocess

import pytest

from graph_testing import Processes, lease_domain

INTEGRATION_FIXTURES = frozenset({'ros_domain', 'processes', 'rclpy_context'})


def pytest_collection_modifyitems(config, items):
    """Mark every test that uses a process/DDS fixture as integration."""
    for item in items:
        if INTEGRATION_FIXTURES & set(getattr(item, 'fixturenames', ())):
            item.add_marker(pytest.mark.integration)


def _unit_run(config) -> bool:
    expr = (config.getoption('markexpr', '') or '').replace(' ', '')
    return 'notintegration' in expr


def _refuse(what: str):
    raise RuntimeError(f'{what} in a unit-test run: this test starts DDS, mark it @pytest.mark.integration')


def pytest_configure(config):
    """In unit runs, make DDS in the test process or a ROS node child an error."""
    if not _unit_run(config):
        return
    try:
        import rclpy
    except ImportError:
        return
    rclpy.init = lambda *a, **k: _refuse('rclpy.init()')
    popen_init = subprocess.Popen.__init__

    def guarded(self, args, *a, **k):
        argv = [str(x) for x in args] if isinstance(args, (list, tuple)) else [str(args)]
        if any('--ros-args' in x for x in argv):
            _refuse(f'starting the ROS node {" ".join(argv[:4])}')
        popen_init(self, args, *a, **k)
    subprocess.Popen.__init__ = guarded


@pytest.fixture
def ros_domain(monkeypatch):
    """A ROS_DOMAIN_ID of its own and discovery on localhost only, for this test (inherited by children)."""
    with lease_domain() as lease:
        monkeypatch.setenv('ROS_DOMAIN_ID', str(lease.id))
        monkeypatch.setenv('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
        yield lease.id


@pytest.fixture
def processes(tmp_path):
    """Start node processes for a test; all are stopped afterwards."""
    procs = Processes(tmp_path)
    yield procs
    procs.stop_all()


@pytest.fixture
def rclpy_context(ros_domain):
    """An initialized rclpy context for the test process itself, on the test's domain."""
    import rclpy
    context = rclpy.context.Context()
    rclpy.init(context=context, domain_id=ros_domain)
    yield context
    rclpy.try_shutdown(context=context)
