"""Load and dead nodes on the real graph: 100 recipes back to back are executed in order or refused with a
reason (none silently dropped); a bridge SIGKILLed mid-pour is noticed within 10 s, respawned by bakebot-up, and the
recipe ends `done` with the plan's dish."""
import os
import re
import signal
import time
from collections import Counter

import pytest
from bakebot_bringup.bagging import TERMINAL_STATES
from graph_testing import ROOT, node_pids, start_graph, wait_until

pytestmark = pytest.mark.integration

QUICK_RECIPE = 'Preheat the oven to 180°C.'


def exec_log(tmp_path, name='bakebot_executive', chars=4000):
    """The tail of one node's log under the graph's log dir (for a failure message)."""
    logs = sorted((tmp_path / 'logs').glob(f'*{name}*.log'))
    return ''.join(p.read_text(errors='replace')[-chars:] for p in logs) or f'(no {name} log)'


def test_hundred_recipes_back_to_back_are_executed_in_order_or_refused(tmp_path, processes, ros_domain):
    up, commander = start_graph(tmp_path, processes, 'load_test')
    try:
        n = 100
        parsed_before = len(commander.parsed)
        for i in range(n):
            commander.publish_text(f'Preheat the oven to {150 + i}°C.')
        t_sent = time.monotonic()
        wait_until(lambda: len(commander.parsed) - parsed_before >= n, 120, f'{n} ParsedRecipe messages')
        ids = [p.recipe_id for p in commander.parsed[parsed_before:parsed_before + n]]
        assert len(set(ids)) == n
        id_set = set(ids)

        def fate():
            done, refused = {}, {}
            for order, s in enumerate(list(commander.statuses)):
                # a refused recipe's status names it in the message
                match = re.match(r'refused (\S+): ', s.message) if s.state == 'error' else None
                if match and match.group(1) in id_set:
                    refused[match.group(1)] = s.message
                # an executed recipe ends in a terminal state under its own id (error included: it says why)
                elif s.state in TERMINAL_STATES and s.recipe_id in id_set:
                    done.setdefault(s.recipe_id, order)
            return done, refused
        try:
            wait_until(lambda: sum(map(len, fate())) >= n, 400, 'every recipe executed or refused', interval_s=0.5)
        except pytest.fail.Exception:
            done, refused = fate()
            states = Counter(s.state for s in commander.statuses)
            tail = '\n'.join(f'{s.state} {s.recipe_id} {s.message}' for s in list(commander.statuses)[-15:])
            pytest.fail(f'{len(done)} executed, {len(refused)} refused of {n}; states seen {dict(states)}; '
                        f'last statuses:\n{tail}\n--- executive log\n{exec_log(tmp_path)}')
        done, refused = fate()
        print('end states:', dict(Counter(s.state for s in commander.statuses
                                          if s.recipe_id in done and s.state in TERMINAL_STATES)))
        assert set(done) | set(refused) == set(ids), 'a recipe was silently dropped'
        assert not set(done) & set(refused)
        assert all(re.search(r'queue full|shutting down', m) for m in refused.values()), refused
        executed_in_order = sorted(done, key=done.get)
        assert executed_in_order == [i for i in ids if i in done], 'recipes not executed in order'
        assert len(done) >= 1
        print(f'executed {len(done)} in {time.monotonic() - t_sent:.1f} s')
        # the action path: goals beyond the queue are rejected, the accepted ones all finish
        from bakebot_commander.commander import BakebotCommander
        clients = [BakebotCommander(f'load_goal_{k}') for k in range(6)]
        try:
            accepted = [c.execute(QUICK_RECIPE) for c in clients]
            assert any(accepted)
            for c, ok in zip(clients, accepted):
                if ok:
                    assert c.wait_for_result(300), 'an accepted goal did not finish'
                else:
                    assert c.error
        finally:
            for c in clients:
                c.close()
        print(f'recipes queued: {n}; executed: {len(done)}; refused with a reason: {len(refused)}')
    finally:
        commander.close()


def test_killed_bridge_is_noticed_respawned_and_the_recipe_goes_on(tmp_path, processes, ros_domain):
    """SIGKILL in the middle of the second pour (the butter already in the bowl): the recipe must end `done`, with
    no person asked, and the world must hold the plan's dish (tests/test_chaos.py kills at three other moments)."""
    import json
    from bakebot_executive.convert import world_from_msg
    from bakebot_executive.machine import assemble
    from bakebot_executive.verify import dish_in_world, dish_of, goal_state
    up, commander = start_graph(tmp_path, processes, 'load_test')
    try:
        # Afghan Biscuits with its butter and sugar only (as tests/test_chaos.py): a fault-free run of it is `done`
        lines = (ROOT / 'recipes' / 'afghan_biscuits.txt').read_text().splitlines()
        recipe = '\n'.join(lines[i] for i in (0, 1, 2, 6, 7, 10, 11)) + '\n'
        assert recipe.count('\n') == 7 and 'Add sugar and beat to a cream.' in recipe
        plan = commander.plan(recipe, timeout_s=60)
        assert plan is not None and plan.ok, getattr(plan, 'error', 'no plan')
        goal = dish_of(goal_state(assemble(json.loads(plan.plan_json))))
        assert len(goal.sheet) == 2 and goal.baked, goal
        assert commander.execute(recipe)

        def second_pour():
            return [s for s in commander.statuses if s.primitive == 'pour' and s.step_index == 3
                    and re.search(r'motion \d+/\d+', s.message)]
        wait_until(second_pour, 120, 'the second pour moving')
        time.sleep(1.0)
        pid = node_pids(ros_domain, ['pr2_sim_bridge']).get('pr2_sim_bridge')
        assert pid is not None
        n_status = len(commander.statuses)
        killed_at = time.monotonic()
        os.kill(pid, signal.SIGKILL)

        def noticed():
            return [s for s in commander.statuses[n_status:]
                    if s.state in ('paused', 'failed', 'error') or 'bridge' in s.message.lower()]
        wait_until(noticed, 10, 'a status that says the bridge is gone')
        notice_s = time.monotonic() - killed_at
        wait_until(lambda: node_pids(ros_domain, ['pr2_sim_bridge']).get('pr2_sim_bridge') not in (None, pid), 30,
                   'bakebot-up to respawn the bridge')
        asked = []
        deadline = time.monotonic() + 300
        while not commander.is_task_complete() and time.monotonic() < deadline:
            for request in list(commander.help_requests):     # nobody should be asked: a 'skip' ends it quickly
                asked.append(request.question)
                commander.answer_help('skip', request_id=request.request_id)
                commander.help_requests.remove(request)
            time.sleep(0.2)
        result = commander.get_result()
        assert result is not None, 'the recipe hung after the bridge died'
        print(f'killed bridge noticed after {notice_s:.2f} s; outcome {result.outcome}: {result.message}')
        assert result.outcome == 'done', (result.outcome, result.message, exec_log(tmp_path))
        assert not asked, asked
        world = commander.world_state()
        assert world is not None and world.ok
        dish = dish_in_world(world_from_msg(world))
        assert dish.same_food(goal), (dish, goal)
        assert notice_s <= 10.0
    finally:
        commander.close()
