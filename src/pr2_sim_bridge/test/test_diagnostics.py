"""The bridge's /diagnostics: goal counts, last error, real-time factors (plain Python, no ROS, no physics)."""
from pr2_sim_bridge.diagnostics import OK, WARN, BridgeDiagnostics


class Fake:
    """A wall clock and a sim clock the test moves by hand."""
    def __init__(self):
        self.wall = 100.0
        self.sim = 0.0

    def advance_clock(self, seconds):   # a wait: much simulated time in little wall time
        self.sim += seconds
        self.wall += seconds / 1000.0


def test_counts_and_last_error():
    f = Fake()
    d = BridgeDiagnostics(lambda: f.sim, clock=lambda: f.wall)
    for _ in range(4):
        d.goal_received()
    d.goal_refused('pour', 'busy')
    assert d.level()[0] == WARN
    for outcome in ('succeeded', 'canceled', 'failed'):
        d.goal_started('mix')
        d.goal_ended('mix', outcome, 'nothing to mix in mixing_bowl' if outcome == 'failed' else '')
    v = dict(d.values())
    assert (v['goals_received'], v['goals_done'], v['goals_refused'], v['goals_failed'], v['goals_canceled']) == \
        ('4', '1', '1', '1', '1')
    assert v['last_error'] == 'mix failed: nothing to mix in mixing_bowl' and v['running'] == ''
    assert d.level()[0] == WARN
    d.goal_started('pour')
    assert dict(d.values())['running'] == 'pour' and d.level()[0] == WARN   # until a goal ends well
    d.goal_ended('pour', 'succeeded')
    d.goal_started('mix')
    assert d.level() == (OK, 'running mix')


def test_motion_rtf_leaves_the_waits_out_as_pr2_bench_rtf():
    f = Fake()
    d = BridgeDiagnostics(lambda: f.sim, clock=lambda: f.wall)
    advance = d.timed_wait(f.advance_clock)
    d.goal_started('bake')
    f.sim += 4.0        # motions: 4 s simulated in 2 s wall
    f.wall += 2.0
    advance(600.0)      # the bake itself: 600 s in 0.6 s wall
    d.goal_ended('bake', 'succeeded')
    v = dict(d.values())
    assert float(v['rtf_motion']) == 2.0 and float(v['rtf_motion_last_goal']) == 2.0
    assert float(v['motion_sim_s']) == 4.0 and float(v['motion_wall_s']) == 2.0
    assert float(v['rtf_waits']) == 1000.0


def test_window_rtf_over_the_last_samples_idle_time_included():
    f = Fake()
    d = BridgeDiagnostics(lambda: f.sim, window_s=10.0, clock=lambda: f.wall)
    assert dict(d.values())['rtf_window'] == ''          # one sample is no window yet
    for _ in range(20):   # 20 s of wall time: the sim runs at 3x for 10 s, then idles
        d.sample()
        f.wall += 1.0
        f.sim += 3.0 if f.wall <= 110.0 else 0.0
    d.sample()
    rtf, span = d.window_rtf()
    assert 10.0 <= span <= 11.0 and rtf < 0.5          # only the idle part is left in the window
    f.sim += 5.0
    f.wall += 1.0
    d.sample()
    rtf, span = d.window_rtf()
    assert abs(rtf - 5.0 / span) < 1e-9


def test_a_clock_reset_is_no_motion_and_restarts_the_window():
    f = Fake()
    d = BridgeDiagnostics(lambda: f.sim, clock=lambda: f.wall)
    f.sim = 300.0
    d.sample()
    d.goal_started('mise_en_place')
    f.sim, f.wall = 0.4, f.wall + 1.0       # the kitchen (and its clock) set up again
    d.goal_ended('mise_en_place', 'succeeded')
    d.sample()
    assert dict(d.values())['rtf_motion'] == '' and d.window_rtf() == (None, 0.0)
