"""akg-resolve VERB [--object X] [--context S] [--json]: what a verb means for the robot.

Besides the resolution (core, group, parameters), the output holds what the graph knows of the task and
the object: the task's inputs and results, its tool for the object's food and the tool that peels that
food ('knowledge'; each answer comes from the graph through the /akg/query path, found=False if unknown)."""
from __future__ import annotations

import argparse
import json
import sys


def format_resolution(d: dict) -> str:
    """Return a human-readable block for a Resolution dict."""
    if d['match_kind'] == 'none':
        return f"{d['verb'] or d['input_verb']!s}: no action ({d['explanation']})"
    lines = [f"{d['verb']}: {d['action_core']} / {d['action_group']}  [{d['match_kind']}, score {d['score']:.3f}]"]
    for p in d['parameters']:
        unit = f" {p['unit']}" if p['unit'] and p['unit'] != '1' else ''
        lines.append(f"  {p['name']:22s} {p['value'] or '(from recipe)'}{unit}")
    if d['prior_tasks']:
        lines.append(f"  prior tasks: {' -> '.join(d['prior_tasks'])}")
    for key, ans in d.get('knowledge', {}).items():
        if ans['found']:
            lines.append(f"  {key.replace('_', ' ') + ':':22s} {ans['text']}")
    lines.append(f"  {d['explanation']}")
    return '\n'.join(lines)


def main(argv=None) -> int:
    """Entry point of akg-resolve (exit 0 when placed, 1 when not, 2 on bad input)."""
    from .config import load_config
    from .reasoner import Reasoner
    ap = argparse.ArgumentParser(prog='akg-resolve', description=__doc__.splitlines()[0])
    ap.add_argument('verb', nargs='+', help='verb or phrasal verb, e.g. "set aside"')
    ap.add_argument('--object', default='', help="the verb's object, e.g. 'the onions'")
    ap.add_argument('--context', default='', help='the sentence (durations/temperatures are read from it)')
    ap.add_argument('--json', action='store_true', help='print the JSON contract')
    ap.add_argument('--no-config', action='store_true', help='ignore config/akg_reasoner.yaml')
    args = ap.parse_args(argv)
    reasoner = Reasoner.from_default_graph(**({} if args.no_config else load_config()))
    res = reasoner.resolve(' '.join(args.verb), object=args.object, context=args.context)
    d = res.to_dict()
    if res.placed:
        from .knowledge import Knowledge
        d['knowledge'] = Knowledge.local(reasoner.akg).for_action(res.action_group, res.object)
    print(json.dumps(d, indent=1) if args.json else format_resolution(d))
    if not res.ok:
        return 2
    return 0 if res.placed else 1


if __name__ == '__main__':
    sys.exit(main())
