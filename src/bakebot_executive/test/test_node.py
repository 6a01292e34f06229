"""Node tests: the REAL bakebot_executive process against a fake bridge and fake parser/reasoner nodes.

Each test has a ROS domain of its own (the ros_domain fixture), every wait has a deadline, processes
die in finally.
"""
import os
import signal
import time

from node_harness import Client, Graph, wait_until
import pytest

pytestmark = pytest.mark.integration


@pytest.fixture
def graph(tmp_path, request, ros_domain):
    domain = ros_domain
    g = Graph(tmp_path, domain)
    client = None
    try:
        if 'no_services' not in request.keywords:
            g.start_services()
        client = Client(domain)
        yield g, client
    finally:
        if client is not None:
            client.close()
        codes = g.stop()
    assert codes.get('executive') in (0, 2, None), f'executive exit code {codes}'


def test_recipe_with_help_skip_feedback_and_status(graph):
    g, c = graph
    g.start_bridge('--primitive-s', '0.05', '--fail', 'pour:1')
    g.start_executive('help_timeout_s:=30.0')
    h = c.send('Add butter. Chop walnuts. Beat it.', 'node-help')
    assert h is not None and h.accepted, g.log('executive')
    assert wait_until(lambda: c.helps, 30), g.log('executive')
    q = c.helps[0]
    assert q.recipe_id == 'node-help' and q.step_index == 2 and 'chop walnuts' in q.question
    assert c.answer('maybe').accepted is False
    t_skip = time.monotonic()
    r = c.answer('skip')
    assert r.accepted, r.message
    res = c.result(h, 30)
    t_done = time.monotonic()
    assert res is not None
    result = res.result
    # the skipped help step means the dish is not the recipe's: done with deviations, not done
    assert result.success and result.outcome == 'done_with_deviations', result.message
    assert 'sentences not executed: 2' in result.message
    assert [s.outcome for s in result.steps] == ['succeeded', 'succeeded', 'skipped', 'succeeded']
    assert result.steps[1].attempts == 2  # the scripted pour failure -> replanned with the next grasp
    assert result.bag_path.endswith(os.path.join('bags', 'node-help'))
    states = c.states('node-help')
    # one final status, after the end-of-recipe comparison
    assert states[0] == 'parsing' and 'waiting_for_help' in states and 'done' not in states
    assert states[-1] == 'done_with_deviations' and states.count('done_with_deviations') == 1
    assert len(c.feedback) >= 4 and {f.step_total for f in c.feedback} == {4}
    pours = [ln for ln in g.log('bridge').splitlines() if ln.startswith('GOAL pour')]
    assert 'grasp_orientation=12' in pours[0] and 'grasp_orientation=3' in pours[1]
    assert 'pouring_angle_max=0.7854' in pours[0]
    wavs = list((g.log_dir / 'log' / 'speech').glob('node-help_step2_*.wav'))  # spoken with espeak-ng (wav mode)
    assert wavs and wavs[0].read_bytes()[:4] == b'RIFF'
    print(f'MEASURED skip -> recipe done: {t_done - t_skip:.2f} s')


def test_a_pour_that_never_reached_the_bowl_ends_done_with_deviations_naming_it(graph):
    g, c = graph
    g.start_bridge('--primitive-s', '0.05', '--lose', 'sugar')    # reports the sugar poured, but it is not
    g.start_executive()
    h = c.send('Add butter. Add sugar. Beat it.', 'node-verify')
    assert h is not None and h.accepted, g.log('executive')
    res = c.result(h, 30)
    assert res is not None, g.log('executive')
    r = res.result
    assert [s.outcome for s in r.steps] == ['succeeded'] * 4, r.message
    assert r.outcome == 'done_with_deviations' and 'the dish differs from the plan: the mixing bowl should hold ' \
        'butter, sugar but holds butter' in r.message, r.message
    assert c.states('node-verify')[-1] == 'done_with_deviations' and 'done' not in c.states('node-verify')


def test_bridge_killed_mid_primitive_reports_within_10s_and_resumes(graph):
    g, c = graph
    g.start_bridge('--primitive-s', '4.0')
    g.start_executive('unavailable_wait_s:=60.0', 'availability_poll_s:=0.2')
    h = c.send('Add butter. Beat it.', 'node-kill')
    assert h is not None and h.accepted
    assert wait_until(lambda: 'GOAL pour' in g.log('bridge'), 30), g.log('executive')
    time.sleep(0.5)
    t_kill = time.monotonic()
    g.kill('bridge', signal.SIGKILL)
    # the silence is reported at once; the goal is given up when another bridge takes over
    hit = wait_until(lambda: c.find_status(lambda m: m.state == 'paused' and 'silent' in m.message), 15)
    assert hit, (c.states(), g.log('executive'))
    detect_s = hit[0] - t_kill
    assert detect_s < 10.0
    g.start_bridge('--primitive-s', '0.05')
    t_back = time.monotonic()
    res = c.result(h, 60)
    assert res is not None and res.result.success, (res and res.result.message, g.log('executive'))
    resumed = c.find_status(lambda m: m.message.startswith('resumed'))
    assert resumed
    # the restarted bridge lost the bowls: the replanner restocked before pouring
    assert 'GOAL mise_en_place' in g.log('bridge').split('READY')[-1]
    print(f'MEASURED bridge SIGKILL -> failure reported on /bakebot/status: {detect_s:.2f} s; '
          f'bridge back -> resumed: {resumed[0] - t_back:.2f} s')


def test_cancel_mid_primitive_cancels_the_bridge_goal(graph):
    g, c = graph
    g.start_bridge('--primitive-s', '6.0')
    g.start_executive()
    h = c.send('Add butter. Beat it. Add sugar.', 'node-cancel')
    assert h is not None and h.accepted
    assert wait_until(lambda: 'GOAL mise_en_place' in g.log('bridge'), 30)
    time.sleep(0.5)
    t0 = time.monotonic()
    h.cancel_goal_async()
    res = c.result(h, 20)
    t_res = time.monotonic() - t0
    assert res is not None
    from action_msgs.msg import GoalStatus
    assert res.status == GoalStatus.STATUS_CANCELED and res.result.outcome == 'canceled'
    assert all(s.outcome == 'canceled' for s in res.result.steps)
    assert 'CANCELED mise_en_place' in g.log('bridge')
    assert wait_until(lambda: c.states('node-cancel')[-1:] == ['canceled'], 5)
    # the executive is free again: the next recipe runs
    h2 = c.send('Add sugar.', 'node-after-cancel')
    assert h2.accepted
    print(f'MEASURED cancel -> canceled result: {t_res:.2f} s')
    h2.cancel_goal_async()
    c.result(h2, 20)


@pytest.mark.no_services
def test_missing_parser_and_reasoner_pause_then_resume(graph):
    g, c = graph
    g.start_bridge('--primitive-s', '0.05')
    g.start_executive('unavailable_wait_s:=60.0', 'availability_poll_s:=0.2', 'server_wait_s:=1.0')
    t0 = time.monotonic()
    h = c.send('Add butter. Beat it.', 'node-noparser')
    assert h is not None and h.accepted
    hit = wait_until(lambda: c.find_status(lambda m: m.state == 'paused' and 'the parser' in m.message), 10)
    assert hit, c.states()
    assert hit[0] - t0 < 10.0
    print(f'MEASURED parser missing -> paused on /bakebot/status: {hit[0] - t0:.2f} s after the goal')
    g.start_services()
    res = c.result(h, 60)
    assert res is not None and res.result.success, res and res.result.message
    assert c.find_status(lambda m: m.message.startswith('resumed: the parser is back'))


def test_bad_parameter_exits_with_a_message(graph):
    g, _ = graph
    proc = g.start_executive('precondition_policy:=sometimes')
    assert proc.wait(timeout=30) == 2
    assert 'precondition_policy must be help, run or fail' in g.log('executive')


def test_parsed_topic_queue_and_parse_errors(graph):
    g, c = graph
    g.start_bridge('--primitive-s', '1.0')
    g.start_executive('queue_limit:=1')
    assert c.action.wait_for_server(timeout_sec=30)  # the executive is up
    assert wait_until(lambda: c.parsed_pub.get_subscription_count() > 0, 10)
    bad = c.ParsedRecipe(recipe_id='bad-one', text='???', ok=False, error='no instruction sentences')
    c.parsed_pub.publish(bad)
    hit = wait_until(lambda: c.find_status(lambda m: m.state == 'error' and 'no instruction' in m.message), 10)
    assert hit and hit[1].recipe_id == 'bad-one'
    from fake_services_node import to_msg
    from fake_inference import simple_parse
    for i in range(3):
        c.parsed_pub.publish(to_msg(simple_parse('Add butter. Beat it.', f'topic-{i}')))
    assert wait_until(lambda: c.find_status(lambda m: m.state == 'error' and 'queue full' in m.message), 10)
    # an action goal goes before the queued topic recipe, which it displaces (the queue is full)
    h = c.send('Add sugar.', 'goal-x')
    assert h is not None and h.accepted
    assert wait_until(lambda: c.find_status(lambda m: 'refused topic-1: displaced by the action goal goal-x'
                                            in m.message), 10), [m.message for _, m in c.statuses]
    res = c.result(h, 40)
    assert res is not None and res.result.success
    assert 'done' in c.states('topic-0') and not c.states('topic-1') and not c.states('topic-2')


def test_a_sigkilled_executive_resumes_its_recipe_after_the_done_steps_and_reports_diagnostics(graph):
    g, c = graph
    g.start_bridge('--primitive-s', '1.0', '--slow', 'mix:8')    # the kill lands inside the mix
    g.start_executive('unavailable_wait_s:=30.0')
    h = c.send('Add butter. Beat it. Add sugar.', 'node-resume')
    assert h is not None and h.accepted
    assert wait_until(lambda: g.log('bridge').count('DONE pour') >= 1 and 'GOAL mix' in g.log('bridge'), 30), \
        g.log('executive')
    diag = wait_until(lambda: [d for _t, d in c.diagnostics if d.get('running') == 'node-resume'], 10)
    assert diag and diag[-1]['received'] == '1' and diag[-1]['queue_depth'] == '0'
    t_kill = time.monotonic()
    g.kill('executive')                                    # SIGKILL mid-mix: the journal is all that is left
    g.start_executive('unavailable_wait_s:=30.0')
    resumed = wait_until(lambda: c.find_status(lambda m: m.recipe_id == 'node-resume' and
                                               m.message.startswith('resumed after a restart: steps 0, 1')), 40)
    assert resumed, (c.states('node-resume'), g.log('executive'))
    assert wait_until(lambda: c.states('node-resume')[-1:] == ['done'], 40), (c.states('node-resume'),
                                                                                g.log('executive'))
    after = g.log('bridge').split('GOAL mix', 1)[1]
    # after the restart: the mix again and the last pour, no second mise en place nor butter pour
    assert 'GOAL mise_en_place' not in after and 'GOAL pour butter' not in after and 'GOAL pour sugar' in after
    done = wait_until(lambda: [d for _t, d in c.diagnostics if d.get('done') == '1'], 10)
    assert done and done[-1]['resumed'] == '1'
    print(f'MEASURED executive SIGKILL -> resumed from the journal: {resumed[0] - t_kill:.2f} s')


def test_a_second_sigint_during_shutdown_still_exits_0_without_a_traceback(graph):
    g, c = graph
    g.start_bridge('--primitive-s', '0.5')
    codes = []
    for i in range(4):
        proc = g.start_executive("journal_path:=''")
        assert wait_until(lambda: g.log('executive').count('bakebot_executive ready') > i, 30)
        if i % 2:
            assert c.send('Add butter. Beat it.', f'node-sigint-{i}').accepted
            time.sleep(0.5 + 0.3 * i)
        os.killpg(proc.pid, signal.SIGINT)
        time.sleep(0.05 * i)
        os.killpg(proc.pid, signal.SIGINT)                 # launch and the terminal both send one
        codes.append(proc.wait(timeout=30))
    log = g.log('executive')
    assert codes == [0, 0, 0, 0] and 'Traceback' not in log and 'terminate called' not in log, (codes, log[-3000:])
