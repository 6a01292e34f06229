"""The reasoner's /diagnostics counts (plain Python, no ROS)."""
from akg_reasoner.diagnostics import OK, WARN, ReasonerDiagnostics


def test_counts_per_service_and_totals_add_up():
    d = ReasonerDiagnostics()
    for _ in range(3):
        d.received('resolve')
    d.answered('resolve', True)
    d.answered('resolve', False, 'empty verb')
    d.failed('resolve', "RuntimeError('x')")
    d.received('query')
    d.answered('query', False, 'read-only: INSERT')
    v = dict(d.values())
    assert (v['received'], v['answered'], v['refused'], v['failed']) == ('4', '1', '2', '1')
    assert (v['resolve_received'], v['resolve_refused'], v['query_refused']) == ('3', '1', '1')
    assert v['last_error'] == 'query refused: read-only: INSERT'
    assert all(isinstance(x, str) for pair in d.values() for x in pair)


def test_warn_after_an_internal_error_until_the_next_answer():
    d = ReasonerDiagnostics()
    assert d.level() == (OK, 'ok')
    d.failed('query', 'boom')
    assert d.level()[0] == WARN and 'boom' in d.level()[1]
    d.answered('query', True)
    assert d.level()[0] == OK
