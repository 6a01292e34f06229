"""The process supervisor of bakebot-up: respawn with back-off, clean stop, no orphans."""
import os
import signal
import subprocess
import sys
import textwrap
import time

from bakebot_bringup.supervisor import BackoffPolicy, ProcessSpec, Supervisor


def _py(code: str) -> list[str]:
    return [sys.executable, '-c', textwrap.dedent(code)]


SLEEPER = _py("""
    import signal, sys, time
    signal.signal(signal.SIGINT, lambda *a: sys.exit(0))
    while True:
        time.sleep(0.05)
""")


def test_backoff_doubles_on_quick_crashes_and_resets_after_a_stable_run():
    policy = BackoffPolicy(initial_s=0.5, max_s=4.0, stable_after_s=10.0)
    delays = [0.0]
    for _ in range(5):
        delays.append(policy.next_delay(delays[-1], ran_for_s=0.1))
    assert delays[1:] == [0.5, 1.0, 2.0, 4.0, 4.0]
    assert policy.next_delay(4.0, ran_for_s=11.0) == 0.5


def test_a_dying_child_is_respawned_and_all_stop_cleanly(tmp_path):
    crasher = _py("import time; time.sleep(0.2); raise SystemExit(3)")
    sup = Supervisor([ProcessSpec('sleeper', SLEEPER), ProcessSpec('crasher', crasher)],
                     policy=BackoffPolicy(initial_s=0.1, max_s=0.2), log_dir=tmp_path)
    sup.start()
    deadline = time.monotonic() + 10
    while sup.restarts('crasher') < 2 and time.monotonic() < deadline:
        sup.poll()
        time.sleep(0.02)
    assert sup.restarts('crasher') >= 2
    assert 3 in sup.exit_codes()['crasher']
    assert sup.pid('sleeper') is not None
    codes = sup.stop(timeout_s=5.0, order=['not_started', 'crasher'])
    assert codes['sleeper'] == 0
    assert sup.pid('sleeper') is None
    assert (tmp_path / 'sleeper.log').exists()


def test_a_child_ignoring_sigint_is_killed_after_the_timeout():
    stubborn = _py("""
        import signal, time
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        time.sleep(60)
    """)
    sup = Supervisor([ProcessSpec('stubborn', stubborn, respawn=False)])
    sup.start()
    time.sleep(0.3)
    t0 = time.monotonic()
    codes = sup.stop(timeout_s=1.0)
    assert codes['stubborn'] == -signal.SIGKILL
    assert time.monotonic() - t0 < 5.0


def test_children_die_when_the_supervisor_is_killed(tmp_path):
    pid_file = tmp_path / 'child.pid'
    child_code = f'import os, time; open({str(pid_file)!r}, "w").write(str(os.getpid())); time.sleep(60)'
    runner = _py(f"""
        import sys, time
        sys.path[:0] = {sys.path!r}
        from bakebot_bringup.supervisor import ProcessSpec, Supervisor
        child = [sys.executable, '-c', {child_code!r}]
        sup = Supervisor([ProcessSpec('child', child)])
        sup.start()
        while True:
            sup.poll(); time.sleep(0.05)
    """)
    proc = subprocess.Popen(runner)
    deadline = time.monotonic() + 10
    while not pid_file.exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    child_pid = int(pid_file.read_text())
    proc.kill()
    proc.wait()
    deadline = time.monotonic() + 5
    alive = True
    while alive and time.monotonic() < deadline:
        try:
            os.kill(child_pid, 0)
            with open(f'/proc/{child_pid}/stat') as fh:
                alive = fh.read().split()[2] != 'Z'
        except (ProcessLookupError, FileNotFoundError):
            alive = False
        time.sleep(0.05)
    assert not alive, 'child outlived a SIGKILLed supervisor'


def test_children_stop_one_after_the_other_in_the_given_order(tmp_path):
    def recorder_of(name):
        return _py(f"""
            import signal, sys, time
            def stop(*_):
                open({str(tmp_path)!r} + '/{name}', 'w').write(repr(time.monotonic()))
                time.sleep(0.3)   # a node that takes a moment to stop
                sys.exit(0)
            signal.signal(signal.SIGINT, stop)
            while True:
                time.sleep(0.05)
        """)
    sup = Supervisor([ProcessSpec(n, recorder_of(n), respawn=False) for n in ('recorder', 'executive', 'bridge')])
    sup.start()
    time.sleep(1.0)
    codes = sup.stop(timeout_s=5.0, order=['executive', 'bridge'])
    assert codes == {'executive': 0, 'bridge': 0, 'recorder': 0}
    stopped = {n: float((tmp_path / n).read_text()) for n in codes}
    assert stopped['executive'] + 0.3 <= stopped['bridge'] and stopped['bridge'] + 0.3 <= stopped['recorder']


def test_a_child_started_while_sigint_is_ignored_still_stops_on_sigint():
    """bakebot-up ignores further Ctrl-Cs once stopping; its children must not inherit that (SIG_IGN survives exec)."""
    plain = _py("import time; time.sleep(30)")   # Python's default SIGINT handling
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        sup = Supervisor([ProcessSpec('plain', plain, respawn=False)])
        sup.start()
    finally:
        signal.signal(signal.SIGINT, previous)
    time.sleep(0.5)
    codes = sup.stop(timeout_s=3.0)
    assert codes['plain'] == -signal.SIGINT   # SIGINT ended it: no SIGKILL needed
