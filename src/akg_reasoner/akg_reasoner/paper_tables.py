"""akg-paper-tables: check the AKG against the AKG paper's Table 1 and Table 4.

Table 1 lists the 20 most frequent Recipe1M+ verbs with the action core the paper gives
(18 action verbs; remain and make are no actions). Table 4 translates the verbs of one recipe
(Apple And Almond Chutney) into cores and action parameters. Short quotes of the paper's tables.
"""
from __future__ import annotations

import argparse
import json
import sys

TABLE1 = [('add', 'mix'), ('stir', 'mix'), ('cook', 'cook'), ('heat', 'cook'), ('serve', 'pick and place'),
          ('place', 'pick and place'), ('mix', 'mix'), ('cover', 'pick and place'), ('bake', 'cook'),
          ('move', 'pick and place'), ('combine', 'mix'), ('use', 'pick and place'), ('pour', 'pour'),
          ('cool', 'cool'), ('remain', None), ('set', 'pick and place'), ('cut', 'cut'), ('make', None),
          ('turn', 'pick and place'), ('sprinkle', 'pour')]

# (step, verb, object, sentence, paper core, paper action parameters)
TABLE4 = [
    (1, 'put', 'the almonds', 'Put the almonds into a small bowl', 'Pick and place', ['object', 'destination']),
    (2, 'add in', 'boiling water', 'add in sufficient boiling water to cover them', 'Mixing', ['ingredient', 'destination']),
    (3, 'cover', 'them', 'to cover them', 'Pick and place', ['object', 'destination']),
    (4, 'set aside', '', 'Set aside for 15 min', 'Pick and place', ['object', 'destination']),
    (5, 'drain', 'the almonds', 'then drain', 'Pouring', ['object', 'tool']),
    (6, 'put into', '', 'and put into a blender', 'Pick and place', ['object', 'destination']),
    (7, 'peel', 'the apple', 'Peel and core the apple', 'Preparing', ['object', 'tool']),
    (8, 'core', 'the apple', 'Peel and core the apple', 'Preparing', ['object', 'tool']),
    (9, 'chop', 'it', 'chop it roughly', 'Cutting', ['object', 'tool', 'position', 'repetitions']),
    (10, 'mix', 'the lemon juice', 'Mix with the lemon juice', 'Mixing', ['ingredients', 'motion', 'tool']),
    (11, 'add in', 'the remaining ingredients', 'add in to the blender together with the remaining ingredients',
     'Mixing', ['ingredient', 'destination']),
    (12, 'blend', '', 'Blend till smooth.', 'Mixing', ['ingredients', 'tool', 'duration']),
    (13, 'refrigerate', '', 'Refrigerate for an hour.', 'Cook and cool', ['destination', 'duration']),
]


def check(reasoner) -> dict:
    """Return the Table 1 and Table 4 rows with what the reasoner gives and whether they agree."""
    t1 = []
    for verb, core in TABLE1:
        r = reasoner.resolve(verb)
        want = reasoner.index.core_names.get(core, '') if core else ''
        ok = (r.match_kind == 'none') if core is None else (r.action_core == want)
        t1.append({'verb': verb, 'paper_core': core or '-', 'akg_core': r.action_core or '-',
                   'match_kind': r.match_kind, 'ok': ok})
    t4 = []
    for step, verb, obj, sent, core, names in TABLE4:
        r = reasoner.resolve(verb, object=obj, context=sent)
        got = [p.name for p in r.parameters]
        ok = r.action_core == core and got[:len(names)] == names
        t4.append({'step': step, 'verb': verb, 'paper_core': core, 'akg_core': r.action_core,
                   'paper_parameters': names,
                   'akg_parameters': {p.name: p.value + (f' {p.unit}' if p.unit and p.unit != '1' else '')
                                      for p in r.parameters},
                   'ok': ok})
    return {'table1': t1, 'table1_ok': sum(x['ok'] for x in t1), 'table4': t4, 'table4_ok': sum(x['ok'] for x in t4)}


def main(argv=None) -> int:
    """Entry point of akg-paper-tables (exit 1 if a row disagrees)."""
    from .config import load_config
    from .reasoner import Reasoner
    ap = argparse.ArgumentParser(prog='akg-paper-tables', description=__doc__.splitlines()[0])
    ap.add_argument('--json', action='store_true')
    args = ap.parse_args(argv)
    res = check(Reasoner.from_default_graph(**load_config()))
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        print('Table 1 (paper core vs AKG core)')
        for x in res['table1']:
            print(f"  {'ok ' if x['ok'] else 'BAD'} {x['verb']:10s} paper: {x['paper_core']:15s} akg: {x['akg_core']:15s} ({x['match_kind']})")
        print(f"  {res['table1_ok']}/{len(res['table1'])} rows agree "
              f"({sum(1 for x in res['table1'] if x['akg_core'] != '-')} action verbs, remain/make not actions)")
        print('Table 4 (paper core and action parameters vs AKG)')
        for x in res['table4']:
            params = ', '.join(f'{k}={v}' if v else k for k, v in x['akg_parameters'].items())
            print(f"  {'ok ' if x['ok'] else 'BAD'} {x['step']:>2} {x['verb']:12s} {x['akg_core']:15s} {params}")
        print(f"  {res['table4_ok']}/{len(res['table4'])} rows agree")
    return 0 if res['table1_ok'] == len(TABLE1) and res['table4_ok'] == len(TABLE4) else 1


if __name__ == '__main__':
    sys.exit(main())
