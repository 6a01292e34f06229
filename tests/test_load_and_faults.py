"""Load on the real graph: 100 recipes back to back are executed in order or refused with a reason (none
silently dropped). (A bridge SIGKILLed mid-pour, noticed, respawned and resumed within 10 s with the plan's dish
at the end: tests/test_chaos.py, with three other kills in the same recipe.)"""
import re
import time
from collections import Counter

import pytest
from bakebot_bringup.bagging import TERMINAL_STATES
from graph_testing import start_graph, wait_until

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
