"""The recipe queue, without DDS: limit, action goals first, displacement, withdraw, close."""
import threading

from bakebot_executive.pipeline import RecipeJob
from bakebot_executive.queue import Entry, RecipeQueue


def _topic(rid):
    return Entry(RecipeJob(rid, 'Add butter.', source='topic'))


def _goal(rid):
    return Entry(RecipeJob(rid, 'Add sugar.'), goal=object())


def test_limit_counts_the_recipes_behind_the_running_one():
    q = RecipeQueue(limit=1)
    assert q.offer(_topic('a')) == ('', None)
    assert q.offer(_topic('b')) == ('', None)      # 'a' is about to run, 'b' waits behind it
    why, _ = q.offer(_topic('c'))
    assert why == 'queue full (1 waiting behind a)'
    assert q.take(0.01).job.recipe_id == 'a' and q.current.job.recipe_id == 'a' and q.depth == 1
    why, _ = q.offer(_topic('d'))
    assert why == 'queue full (1 waiting behind a)'


def test_an_action_goal_goes_first_and_displaces_the_newest_topic_recipe():
    q = RecipeQueue(limit=2)
    for rid in ('run', 't1', 't2'):
        q.offer(_topic(rid))
    q.take(0.01)
    assert q.would_accept(is_goal=True) and not q.would_accept(is_goal=False)
    why, evicted = q.offer(_goal('g'))
    assert why == '' and evicted.job.recipe_id == 't2'
    assert [q.take(0.01).job.recipe_id for _ in range(2)] == ['g', 't1']
    q2 = RecipeQueue(limit=0)
    q2.offer(_goal('g1'))
    q2.take(0.01)
    assert q2.offer(_goal('g2'))[0].startswith('queue full')   # goals never displace goals


def test_forced_offer_ignores_the_limit():
    q = RecipeQueue(limit=0)
    q.offer(_topic('a'))
    q.take(0.01)
    assert q.offer(_topic('resumed'), force=True) == ('', None)


def test_withdraw_done_and_close():
    q = RecipeQueue(limit=3)
    a, b = _topic('a'), _topic('b')
    q.offer(a)
    q.offer(b)
    assert q.withdraw(b) and not q.withdraw(b)
    assert q.take(0.01) is a
    q.done(a)
    assert q.current is None and q.take(0.01) is None
    q.offer(_topic('c'))
    waiting, current = q.close()
    assert [e.job.recipe_id for e in waiting] == ['c'] and current is None
    assert q.offer(_topic('d'))[0] == 'the executive is shutting down' and not q.would_accept(True)


def test_take_wakes_on_offer():
    q = RecipeQueue(limit=3)
    threading.Timer(0.05, q.offer, args=(_topic('late'),)).start()
    assert q.take(5.0).job.recipe_id == 'late'
