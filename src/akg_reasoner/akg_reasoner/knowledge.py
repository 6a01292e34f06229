"""Cutting and mixing knowledge of the AKG as answers: task inputs and results, prior tasks, tools per task
and food, food parts and whether they are eaten, mixing motion/tool/container per ingredient type.

Every answer comes from one of the fixed SELECT templates in QUERIES, run on the read-only /akg/query path.
A name in a question is looked up in Python (labels, verbs, alt labels of the graph) and the node it names is
bound with rdflib initBindings (in-process), or the unbound template's rows are filtered by that node (over
the ROS service, whose request carries only the query text). User text never enters a query. A name that
is not in the graph gives an answer with found=False that says so, never an exception.
"""
from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field
from typing import Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple

from rdflib import URIRef
from rdflib.util import from_n3

from .graph import AKG

PREFIXES = ('PREFIX akg: <http://bakebot-akg.invalid/akg#> '
            'PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> ')

#: The question templates. Bound variables (?task, ?food) are always selected, so rows can be filtered by them.
QUERIES: Dict[str, str] = {name: PREFIXES + text for name, text in {
    'labels': 'SELECT ?node ?label ?plural ?symbol WHERE { ?node rdfs:label ?label . '
              'OPTIONAL { ?node akg:plural ?plural } OPTIONAL { ?node akg:symbol ?symbol } }',
    'names': 'SELECT ?node ?kind ?name WHERE { '
             '{ ?node a akg:ActionGroup . BIND("task" AS ?kind) { ?node rdfs:label ?name } UNION { ?node akg:verb ?name } } '
             'UNION { ?node a akg:Food . BIND("food" AS ?kind) { ?node rdfs:label ?name } UNION { ?node akg:altLabel ?name } } '
             'UNION { ?node a akg:FoodPart . BIND("part" AS ?kind) { ?node rdfs:label ?name } UNION { ?node akg:plural ?name } } '
             'UNION { ?node rdfs:label ?name . { ?node a akg:Tool } UNION { ?node a akg:Device } UNION { ?node a akg:Container } '
             'BIND("tool" AS ?kind) } }',
    'input': 'SELECT ?task ?input WHERE { ?task akg:hasInputObject ?input }',
    'result': 'SELECT ?task ?result ?count ?remainder ?keepsForm ?removes WHERE { ?task a akg:ActionGroup . '
              'OPTIONAL { ?task akg:hasResultObject ?result } OPTIONAL { ?task akg:resultCount ?count } '
              'OPTIONAL { ?task akg:hasRemainder ?remainder } OPTIONAL { ?task akg:keepsForm ?keepsForm } '
              'OPTIONAL { ?task akg:removesPart ?removes } }',
    'prior': 'SELECT ?task ?prior WHERE { ?task akg:requiresPriorTask ?prior }',
    'tool': 'SELECT ?task ?default ?suitable ?foodProperty WHERE { ?task a akg:ActionGroup . '
            'OPTIONAL { ?task akg:affordsTrigger|akg:hasParticipant ?default } '
            'OPTIONAL { ?task akg:suitableTool ?suitable } OPTIONAL { ?task akg:toolFromFood ?foodProperty } }',
    'food_tool': 'SELECT ?task ?food ?tool WHERE { ?task akg:toolFromFood ?property . ?food ?property ?tool }',
    'parts': 'SELECT ?food ?part ?edibility ?eaten WHERE { ?food ?property ?part . '
             '?property rdfs:subPropertyOf akg:hasPart ; akg:edibility ?edibility . ?edibility akg:eaten ?eaten }',
    'part_removal': 'SELECT ?part ?task WHERE { ?task akg:removesPart ?part }',
    'repetitions': 'SELECT ?task ?repetitions ?minimum WHERE { ?task a akg:ActionGroup . '
                   'OPTIONAL { ?task akg:repetitions ?repetitions } OPTIONAL { ?task akg:minRepetitions ?minimum } }',
    'position': 'SELECT ?task ?position WHERE { ?task akg:affordsPosition ?position }',
    'mixing_rule': 'SELECT ?task ?rule ?consistency ?motion ?tool ?container WHERE { ?rule a akg:MixingRule ; '
                   'akg:forTask ?task . OPTIONAL { ?rule akg:forConsistency ?consistency } '
                   'OPTIONAL { ?rule akg:useMotion ?motion } OPTIONAL { ?rule akg:useTool ?tool } '
                   'OPTIONAL { ?rule akg:useContainer ?container } }',
    'task_defaults': 'SELECT ?task ?core ?motion ?tool ?container WHERE { ?task a akg:ActionGroup ; akg:partOfCore ?core . '
                     'OPTIONAL { ?task akg:requiresMotion ?motion } OPTIONAL { ?task akg:affordsTrigger ?tool } '
                     'OPTIONAL { ?task akg:hasDestination ?container } }',
    'consistency': 'SELECT ?food ?consistency WHERE { ?food akg:hasConsistency ?consistency }',
}.items()}

#: Counts of the knowledge (akg-ask --stats); the same texts run on an older graph for a before/after.
STATS: Dict[str, str] = {name: PREFIXES + 'SELECT (COUNT(DISTINCT ?x) AS ?n) WHERE { ' + body + ' }' for name, body in {
    'action groups (tasks)': '?x a akg:ActionGroup',
    'cutting tasks': '?x akg:partOfCore akg:Cutting',
    'tasks with an input or result': '?x akg:hasInputObject|akg:hasResultObject|akg:removesPart|akg:keepsForm ?y',
    'task input/result facts': '?t ?p ?o . VALUES ?p { akg:hasInputObject akg:hasResultObject akg:removesPart } '
                               'BIND(CONCAT(STR(?t), STR(?p), STR(?o)) AS ?x)',
    'tasks with a prior task': '?x akg:requiresPriorTask ?y',
    'food forms (whole, half, slice...)': '?t akg:hasInputObject|akg:hasResultObject ?x',
    'foods': '?x a akg:Food',
    'foods with a peeling tool': '?x akg:peelWith ?y',
    'food tool facts (cut/peel/core/hull/deseed)': '?f ?p ?o . VALUES ?p { akg:cutWith akg:peelWith akg:coreWith '
                                                   'akg:stemWith akg:deseedWith } '
                                                   'BIND(CONCAT(STR(?f), STR(?p), STR(?o)) AS ?x)',
    'tools and devices': '{ ?x a akg:Tool } UNION { ?x a akg:Device }',
    'task tool facts': '?t akg:affordsTrigger|akg:hasParticipant|akg:suitableTool ?o BIND(CONCAT(STR(?t), STR(?o)) AS ?x)',
    'containers': '?x a akg:Container',
    'food part kinds (peel, core, pit...)': '?x a akg:FoodPart FILTER NOT EXISTS { ?t akg:hasInputObject|akg:hasResultObject ?x }',
    'food part facts with edibility': '?f ?p ?o . ?p rdfs:subPropertyOf akg:hasPart BIND(CONCAT(STR(?f), STR(?o)) AS ?x)',
    'motions': '{ ?x a akg:Motion } UNION { ?x a akg:CompoundMotion }',
    'mixing rules (task + ingredient types)': '?x a akg:MixingRule',
    'triples': '?s ?p ?o BIND(CONCAT(STR(?s), STR(?p), STR(?o)) AS ?x)',
}.items()}

QUESTION_KINDS = ('prior', 'repetitions', 'position', 'input', 'result', 'tool', 'peeling_tool', 'parts',
                  'edible_parts', 'motion', 'container')

#: run(query_text, bindings {variable: IRI}) -> (columns, rows of N3 strings); raises KnowledgeError.
Runner = Callable[[str, Mapping[str, str]], Tuple[List[str], List[List[str]]]]


class KnowledgeError(RuntimeError):
    """The query path failed (refused, timed out, truncated): not a missing fact."""


@dataclass
class Answer:
    """One answer from the graph. found=False: the graph does not know (text says what is missing)."""

    kind: str
    found: bool
    text: str
    task: str = ''
    food: str = ''
    values: List[str] = field(default_factory=list)      # labels of the answer nodes, best first
    symbols: List[str] = field(default_factory=list)     # their symbols (what the robot uses)
    details: Dict[str, object] = field(default_factory=dict)
    query: str = ''                                      # name of the template in QUERIES

    def to_dict(self) -> dict:
        """Return the JSON form."""
        return asdict(self)


def local_runner(run_select: Callable[..., object]) -> Runner:
    """Runner over Reasoner.query / BoundedQueryRunner.run-like callables: bindings become initBindings."""
    def run(text: str, bindings: Mapping[str, str]) -> Tuple[List[str], List[List[str]]]:
        res = run_select(text, bindings={k: URIRef(v) for k, v in bindings.items()})
        if not res.ok:
            raise KnowledgeError(res.error)
        if res.truncated:
            raise KnowledgeError('answer truncated at the row limit')
        return res.columns, res.rows
    return run


def filtering_runner(run_text: Callable[[str], Tuple[List[str], List[List[str]]]]) -> Runner:
    """Runner over a text-only SELECT service (/akg/query): the unbound template runs, rows are filtered here."""
    def run(text: str, bindings: Mapping[str, str]) -> Tuple[List[str], List[List[str]]]:
        columns, rows = run_text(text)
        keep = [(columns.index(var), URIRef(iri).n3()) for var, iri in bindings.items()]
        return columns, [r for r in rows if all(r[i] == want for i, want in keep)]
    return run


def _singular(word: str) -> List[str]:
    out = [word]
    if word.endswith('ies') and len(word) > 4:
        out.append(word[:-3] + 'y')
    if word.endswith('es') and len(word) > 3:
        out.append(word[:-2])
    if word.endswith('s') and len(word) > 2:
        out.append(word[:-1])
    if word.endswith('ves'):
        out.append(word[:-3] + 'f')
    return out


def _verb_forms(word: str) -> List[str]:
    """Base forms a gerund or third person may come from: dicing -> dice, chopping -> chop, peels -> peel."""
    out = [word]
    for suffix in ('ing', 'ed'):
        if word.endswith(suffix) and len(word) > len(suffix) + 2:
            stem = word[:-len(suffix)]
            out += [stem, stem + 'e']
            if len(stem) > 2 and stem[-1] == stem[-2]:
                out.append(stem[:-1])
    if word.endswith('es') and len(word) > 4:
        out.append(word[:-2])
    if word.endswith('s') and len(word) > 3:
        out.append(word[:-1])
    return out


def _article(label: str) -> str:
    return ('an ' if label[:1] in 'aeiou' else 'a ') + label


def _join(items: Sequence[str], conjunction: str = 'and') -> str:
    items = list(items)
    if len(items) <= 1:
        return ''.join(items)
    return ', '.join(items[:-1]) + f' {conjunction} ' + items[-1]


class Knowledge:
    """Answers about tasks and foods, from the fixed templates over a Runner (local or over /akg/query)."""

    def __init__(self, run: Runner):
        self._run = run
        self._labels: Dict[str, Tuple[str, str, str]] = {}       # IRI -> (label, plural, symbol)
        self._names: Dict[str, Dict[str, str]] = {'task': {}, 'food': {}, 'part': {}, 'tool': {}}  # kind -> name -> IRI
        columns, rows = self._select('labels')
        for row in self._dicts(columns, rows):
            self._labels.setdefault(row['node'], (row['label'], row.get('plural', ''), row.get('symbol', '')))
        columns, rows = self._select('names')
        # labels before verbs: 'quarter' is the verb of Quartering, a group label wins over another group's verb
        named = sorted(self._dicts(columns, rows), key=lambda r: (r['name'].lower() != self.label(r['node']).lower(),
                                                                   r['name']))
        for row in named:
            self._names[row['kind']].setdefault(row['name'].lower(), row['node'])

    # ------------------------------------------------------------------ construction
    @classmethod
    def local(cls, akg=None) -> 'Knowledge':
        """Knowledge over an in-process graph (default: the package's Turtle files), with initBindings."""
        import threading
        from .graph import AkgGraph
        from .query import BoundedQueryRunner
        akg = akg or AkgGraph.load()
        runner = BoundedQueryRunner(akg.graph, threading.RLock())

        def run_select(text, bindings=None):
            return runner.run(text, max_rows=20000, timeout_s=5.0, bindings=bindings)
        return cls(local_runner(run_select))

    # ------------------------------------------------------------------ plumbing
    def _select(self, name: str, **bindings: str) -> Tuple[List[str], List[List[str]]]:
        return self._run(QUERIES[name], bindings)

    @staticmethod
    def _dicts(columns: Sequence[str], rows: Iterable[Sequence[str]]) -> List[Dict[str, str]]:
        out = []
        for row in rows:
            d = {}
            for col, cell in zip(columns, row):
                if cell:
                    term = from_n3(cell)
                    d[col] = str(term.toPython() if hasattr(term, 'toPython') and not isinstance(term, URIRef)
                                 else term)
            out.append(d)
        return out

    def _rows(self, name: str, **bindings: str) -> List[Dict[str, str]]:
        return self._dicts(*self._select(name, **bindings))

    def label(self, iri: str) -> str:
        """Return the rdfs:label of a node (or its IRI fragment)."""
        return self._labels.get(iri, (iri.rsplit('#', 1)[-1], '', ''))[0]

    def plural(self, iri: str) -> str:
        """Return the plural label of a node (or its label + s)."""
        lab, plural, _ = self._labels.get(iri, (self.label(iri), '', ''))
        return plural or lab + 's'

    def symbol(self, iri: str) -> str:
        """Return the symbol of a node (what the robot uses), or its label made symbolic."""
        _, _, sym = self._labels.get(iri, ('', '', ''))
        return sym or self.label(iri).lower().replace(' ', '_')

    # ------------------------------------------------------------------ names
    def find(self, kind: str, name: str, drop_words: bool = True) -> Optional[str]:
        """Return the IRI of the task ('quartering', 'chop'), food ('the ripe apples'), part or tool a name means.

        drop_words: a food or part may have leading words the graph does not know ('ripe apples' -> apple).
        """
        names = self._names[kind]
        text = ' '.join(re.findall(r"[a-z]+(?:-[a-z]+)?", str(name).lower()))
        if not text:
            return None
        words = text.split(' ')
        if kind != 'task':
            for drop in range(len(words) if drop_words else 1):      # 'the ripe apples' -> 'ripe apples' -> 'apples'
                head = words[drop:]
                for last in _singular(head[-1]):
                    key = ' '.join(head[:-1] + [last])
                    if key in names:
                        return names[key]
            return None
        if text in names:
            return names[text]
        for form in _verb_forms(words[0]):
            key = ' '.join([form] + words[1:])
            if key in names:
                return names[key]
        return None

    def names(self, kind: str) -> Dict[str, str]:
        """Return name -> IRI of every task or food name in the graph."""
        return dict(self._names[kind])

    def _task(self, task: str, kind: str) -> Tuple[Optional[str], Optional[Answer]]:
        iri = self.find('task', task)
        if iri is None:
            return None, Answer(kind, False, f"'{task}' is not a task in the graph.", task=str(task))
        return iri, None

    def _food(self, food: str, kind: str, task: str = '') -> Tuple[Optional[str], Optional[Answer]]:
        iri = self.find('food', food)
        if iri is None:
            return None, Answer(kind, False, f"'{food}' is not a food in the graph.", task=task, food=str(food))
        return iri, None

    def _answer(self, kind: str, iris: Sequence[str], text: str, task: str = '', food: str = '',
                query: str = '', **details) -> Answer:
        return Answer(kind, bool(iris), text, task, food, [self.label(i) for i in iris],
                      [self.symbol(i) for i in iris], details, query)

    # ------------------------------------------------------------------ cutting tasks
    def task_inputs(self, task: str) -> Answer:
        """What a task takes in: 'quartering' -> half."""
        iri, missing = self._task(task, 'input')
        if missing:
            return missing
        name = self.label(iri)
        inputs = sorted({r['input'] for r in self._rows('input', task=iri)}, key=self._form_order)
        if not inputs:
            return Answer('input', False, f'The graph holds no input object for {name}.', task=name, query='input')
        text = f"{name} takes in {' or '.join(_article(self.label(i)) for i in inputs)}."
        return self._answer('input', inputs, text, name, query='input')

    def task_results(self, task: str) -> Answer:
        """What a task gives: 'dicing' -> cubes (the rest of the stripe is cut again)."""
        iri, missing = self._task(task, 'result')
        if missing:
            return missing
        name = self.label(iri)
        rows = self._rows('result', task=iri)
        results = sorted({r['result'] for r in rows if 'result' in r}, key=self._form_order)
        inputs = sorted({r['input'] for r in self._rows('input', task=iri)}, key=self._form_order)
        count = next((r['count'] for r in rows if 'count' in r), '')
        remainder = sorted({r['remainder'] for r in rows if 'remainder' in r})
        removes = sorted({r['removes'] for r in rows if 'removes' in r}, key=self.label)
        keeps = any(r.get('keepsForm', '').lower() == 'true' for r in rows)
        if results:
            what = ' or '.join((f'{count} ' if count else '') + self.plural(r) for r in results)
            text = f'{name} gives {what}'
            if count:
                text += f" from each {self.label(inputs[0]) if len(inputs) == 1 else 'piece it takes in'}"
            if remainder:
                text += f" (what is left, {_article(self.label(remainder[0]))}, is cut again)"
            text += '.'
        elif keeps:
            back = _join([self.label(i) for i in inputs], 'or') or 'food'
            text = f"{name} gives back the {back} it takes in, without its {_join([self.label(p) for p in removes], 'or')}."
            results = inputs
        else:
            return Answer('result', False, f'The graph holds no result object for {name}.', task=name, query='result')
        return self._answer('result', results, text, name, query='result', count=int(count) if count else None,
                            remainder=[self.label(x) for x in remainder], removes=[self.label(x) for x in removes])

    def prior_tasks(self, task: str) -> Answer:
        """Which tasks must come first: 'dicing' -> Slicing, Julienning (in order)."""
        iri, missing = self._task(task, 'prior')
        if missing:
            return missing
        name = self.label(iri)
        chain: List[str] = []
        node = iri
        while True:
            rows = self._rows('prior', task=node)
            if not rows or rows[0]['prior'] in chain or rows[0]['prior'] == iri:
                break
            node = rows[0]['prior']
            chain.insert(0, node)
        if not chain:
            return Answer('prior', True, f'{name} needs no prior task.', task=name, query='prior')
        text = f'{name} needs {self.label(chain[-1])} first'
        if len(chain) > 1:
            text += f" (in order: {' -> '.join(self.label(c) for c in chain)})"
        return self._answer('prior', chain, text + '.', name, query='prior')

    def repetitions(self, task: str) -> Answer:
        """How many times the task's motion repeats by default (and the minimum)."""
        iri, missing = self._task(task, 'repetitions')
        if missing:
            return missing
        name = self.label(iri)
        rows = self._rows('repetitions', task=iri)
        reps = next((r['repetitions'] for r in rows if 'repetitions' in r), '')
        minimum = next((r['minimum'] for r in rows if 'minimum' in r), '')
        if not reps and not minimum:
            return Answer('repetitions', False, f'The graph holds no repetitions for {name}.', task=name,
                          query='repetitions')
        n = reps or minimum
        text = f"{name}: {_num(n)} repetition{'s' if _num(n) != '1' else ''}"
        text += f' by default, at least {_num(minimum)}.' if minimum and reps else ' (fixed).' if reps else ' at least.'
        return Answer('repetitions', True, text, name, '', [_num(n)], [_num(n)],
                      {'repetitions': _num(reps) if reps else None, 'minimum': _num(minimum) if minimum else None},
                      'repetitions')

    def position(self, task: str) -> Answer:
        """Where the tool is put on the food for the task (slicing position, halving position)."""
        iri, missing = self._task(task, 'position')
        if missing:
            return missing
        name = self.label(iri)
        pos = sorted({r['position'] for r in self._rows('position', task=iri)})
        if not pos:
            return Answer('position', False, f'The graph holds no position for {name}.', task=name, query='position')
        return self._answer('position', pos, f"{name} cuts at the {' or '.join(self.label(p) for p in pos)}.", name,
                            query='position')

    # ------------------------------------------------------------------ tools
    def tools(self, task: str, food: str = '') -> Answer:
        """Which tool does a task (on a food): 'peel' + 'mango' -> peeler; mixing tasks use their mixing rule."""
        iri, missing = self._task(task, 'tool')
        if missing:
            return missing
        name = self.label(iri)
        food_iri = None
        if food:
            food_iri, missing = self._food(food, 'tool', name)
            if missing:
                return missing
        if self._mixing_rules(iri):
            mix = self.mixing(task, [food] if food else [])
            tool = mix.details.get('tool_iri')
            if tool:
                on = f' {mix.food}' if mix.food else ''
                return self._answer('tool', [tool], f'{name}{on}: {_article(self.label(tool))} ({mix.details["why"]}).',
                                    name, mix.food, query='mixing_rule', source='mixing rule', tool_iri=tool)
        rows = self._rows('tool', task=iri)
        default = next((r['default'] for r in rows if 'default' in r), '')
        suitable = sorted({r['suitable'] for r in rows if 'suitable' in r} - {default}, key=self.label)
        per_food = ''
        food_name = self.label(food_iri) if food_iri else ''
        if food_iri:
            per_food = next((r['tool'] for r in self._rows('food_tool', task=iri, food=food_iri)), '')
        best = [t for t in [per_food or default] if t]
        if not best and not suitable:
            return Answer('tool', False, f'The graph holds no tool for {name}.', task=name, food=food_name,
                          query='tool')
        others = [t for t in ([default] if per_food and default != per_food else []) + suitable if t not in best]
        if per_food:
            text = f"{name} {food_name}: {_article(self.label(per_food))} (the graph's tool for {food_name})"
        elif best:
            text = f"{name}{' ' + food_name if food_name else ''}: {_article(self.label(best[0]))}"
            if food_name:
                text += f" (the task's default; the graph names no {name.lower()} tool for {food_name})"
        else:
            text = f'{name}: no default tool'
        if others:
            text += f"; other tools for {name.lower()}: {_join([self.label(t) for t in others])}"
        return self._answer('tool', best + others, text + '.', name, food_name,
                            query='food_tool' if per_food else 'tool', source='food' if per_food else 'task',
                            tool_iri=best[0] if best else '')

    def food_tools(self, food: str) -> Answer:
        """Every tool the graph names for a food, per task: apple -> cutting: knife, peeling: peeler, ..."""
        iri, missing = self._food(food, 'tool')
        if missing:
            return missing
        name = self.label(iri)
        rows = sorted(self._rows('food_tool', food=iri), key=lambda r: self.label(r['task']))
        if not rows:
            return Answer('tool', False, f'The graph names no tool for {name}.', food=name, query='food_tool')
        by_tool: Dict[str, List[str]] = {}
        for r in rows:
            by_tool.setdefault(r['tool'], []).append(self.label(r['task']).lower())
        text = f"{name.capitalize()}: " + '; '.join(f'{_article(self.label(t))} for {_join(tasks)}'
                                                   for t, tasks in by_tool.items()) + '.'
        return self._answer('tool', [r['tool'] for r in rows], text, food=name, query='food_tool',
                            per_task={self.label(r['task']): self.label(r['tool']) for r in rows})

    def peeling_tool(self, food: str) -> Answer:
        """What peels a food: 'mango' -> peeler, 'banana' -> hand."""
        ans = self.tools('peeling', food)
        ans.kind = 'peeling_tool'
        if ans.found and ans.details.get('source') == 'food':
            tool = self.label(ans.details['tool_iri'])
            ans.text = (f'{_article(ans.food).capitalize()} is peeled by hand.' if tool == 'hand'
                        else f'{_article(tool).capitalize()} peels {_article(ans.food)}.')
        return ans

    def for_action(self, task: str, food: str = '') -> Dict[str, dict]:
        """What akg-resolve adds to a resolution: the task's inputs and results, its tool for the food and
        the tool that peels the food, each an Answer dict from the graph (found=False when it does not know)."""
        out = {'inputs': self.task_inputs(task), 'results': self.task_results(task),
               'tool': self.tools(task, food) if food and self.find('food', food) else self.tools(task)}
        if food:
            out['peeling_tool'] = self.peeling_tool(food)
        else:
            out['peeling_tool'] = Answer('peeling_tool', False, 'No food was given.', task=str(task))
        return {k: v.to_dict() for k, v in out.items()}

    # ------------------------------------------------------------------ food parts
    def parts(self, food: str, eaten: Optional[bool] = None, part: str = '') -> Answer:
        """A food's parts and their edibility; eaten=True/False keeps only the parts that are (not) eaten.

        part ('peel') asks about one part: is the kiwi's peel eaten?
        """
        kind = 'parts' if eaten is None else 'edible_parts'
        iri, missing = self._food(food, kind)
        if missing:
            return missing
        name = self.label(iri)
        rows = self._rows('parts', food=iri)
        if part:
            part_iri = self.find('part', part)
            if part_iri is None:
                return Answer(kind, False, f"'{part}' is not a food part in the graph.", food=name)
            rows = [r for r in rows if r['part'] == part_iri]
            if not rows:
                return Answer(kind, False, f'The graph holds no {self.label(part_iri)} of {name}.', food=name,
                              query='parts')
            how = self.label(rows[0]['edibility'])
            eaten_now = rows[0]['eaten'].lower() == 'true'
            text = (f"{name.capitalize()} {self.label(part_iri)}: {'eaten' if eaten_now else 'not eaten'} "
                    f'({how}).')
            return self._answer(kind, [part_iri], text, food=name, query='parts', edibility=how, eaten=eaten_now)
        if not rows:
            return Answer(kind, False, f'The graph holds no parts of {name}.', food=name, query='parts')
        order = {'edible': 0, 'should be avoided': 1, 'must be avoided': 2}
        by_part = sorted(((r['part'], self.label(r['edibility']), r['eaten'].lower() == 'true') for r in rows),
                         key=lambda x: (order.get(x[1], 9), self.label(x[0])))
        removal = {r['part']: r['task'] for r in self._rows('part_removal')}
        eaten_parts = [p for p, _, e in by_part if e]
        not_eaten = [(p, how) for p, how, e in by_part if not e]
        details = {'parts': [{'part': self.label(p), 'edibility': how, 'eaten': e,
                              'removed_by': self.label(removal[p]) if p in removal else ''} for p, how, e in by_part]}
        eaten_text = f"eaten: {_join([self.label(p) for p in eaten_parts]) or 'nothing'}"
        not_text = 'not eaten: ' + (_join([f'{self.label(p)} ({how})' for p, how in not_eaten]) or 'nothing')
        if eaten is None:
            return self._answer(kind, [p for p, _, _ in by_part], f'{name.capitalize()}: {eaten_text}; {not_text}.',
                                food=name, query='parts', **details)
        keep = eaten_parts if eaten else [p for p, _ in not_eaten]
        text = f'{name.capitalize()}: {eaten_text if eaten else not_text}' + (f'; {not_text}' if eaten else '') + '.'
        ans = self._answer(kind, keep, text, food=name, query='parts', **details)
        ans.found = True
        return ans

    # ------------------------------------------------------------------ mixing
    def _mixing_rules(self, task_iri: str) -> Dict[str, Dict[str, object]]:
        rules: Dict[str, Dict[str, object]] = {}
        for r in self._rows('mixing_rule', task=task_iri):
            rule = rules.setdefault(r['rule'], {'consistencies': set(), 'motion': '', 'tool': '', 'container': ''})
            if 'consistency' in r:
                rule['consistencies'].add(r['consistency'])
            for k in ('motion', 'tool', 'container'):
                rule[k] = r.get(k, rule[k])
        return rules

    def is_mixing_task(self, task: str) -> bool:
        """True when the task is in the Mixing core or has mixing rules."""
        iri = self.find('task', task)
        if iri is None:
            return False
        core = next(iter(self._rows('task_defaults', task=iri)), {}).get('core')
        return core == str(AKG.Mixing) or bool(self._mixing_rules(iri))

    def mixing(self, task: str, ingredients: Sequence[str] = ()) -> Answer:
        """Motion, tool and container of a task; a mixing task by its ingredients' consistencies ('whisk' + eggs).

        A rule fits when its consistencies are exactly the ingredients' (or it has none: any ingredients);
        otherwise the task's own motion, tool and destination.
        """
        iri, missing = self._task(task, 'motion')
        if missing:
            return missing
        name = self.label(iri)
        foods, cons = [], set()
        for ing in ingredients:
            f, missing = self._food(ing, 'motion', name)
            if missing:
                return missing
            foods.append(f)
            cons |= {r['consistency'] for r in self._rows('consistency', food=f)}
        rules = self._mixing_rules(iri)
        defaults = next(iter(self._rows('task_defaults', task=iri)), {})
        pick, source = None, 'task default'
        exact = [k for k, r in rules.items() if r['consistencies'] and r['consistencies'] == cons]
        anyr = [k for k, r in rules.items() if not r['consistencies']]
        if exact or anyr:
            pick = rules[(exact or anyr)[0]]
            source = (exact or anyr)[0]
        chosen = {k: (pick or {}).get(k) or defaults.get(k, '') for k in ('motion', 'tool', 'container')}
        food_text = ' ' + _join([self.label(f) for f in foods]) if foods else ''
        cons_text = _join(sorted(self.label(c) for c in cons))
        parts = [f'{k} {self.label(v)}' for k, v in chosen.items() if v]
        text = f"{name}{food_text}: {', '.join(parts) or 'no motion, tool or container in the graph'}"
        if pick is not None and exact:
            why = f'rule for {cons_text} ingredients'
        elif pick is not None:
            why = 'rule for any ingredients'
        elif cons:
            why = f"the graph has no rule for {name.lower()} {cons_text} ingredients: the task's defaults"
        else:
            why = "the task's defaults"
        text += f' ({why})'
        values = [v for v in chosen.values() if v]
        if not values:
            return Answer('motion', False, f'The graph holds no motion, tool or container for {name}.', task=name,
                          query='task_defaults')
        return self._answer('motion', values, text + '.', name, _join([self.label(f) for f in foods]),
                            query='mixing_rule', source=source.rsplit('#', 1)[-1], why=why,
                            consistencies=sorted(self.label(c) for c in cons),
                            **{f'{k}_iri': v for k, v in chosen.items()},
                            **{k: self.label(v) if v else '' for k, v in chosen.items()})

    # ------------------------------------------------------------------ helpers
    def _form_order(self, iri: str) -> Tuple[int, str]:
        order = ['whole food', 'half', 'quarter', 'slice', 'stripe', 'cube', 'wedge', 'piece']
        lab = self.label(iri)
        return (order.index(lab) if lab in order else len(order), lab)


def _num(text: str) -> str:
    try:
        x = float(text)
    except ValueError:
        return text
    return str(int(x)) if x.is_integer() else str(x)


def graph_stats(run_text: Callable[[str], Tuple[List[str], List[List[str]]]]) -> Dict[str, int]:
    """Return the STATS counts over a text-only SELECT callable."""
    out = {}
    for name, text in STATS.items():
        _, rows = run_text(text)
        out[name] = int(from_n3(rows[0][0]).toPython()) if rows and rows[0] and rows[0][0] else 0
    return out
