"""akg-ask QUESTION: answer a cutting or mixing question from the AKG alone.

Question types (those a cutting graph answers, plus mixing): prior task, repetitions, position, input,
result, tool, peeling tool, (edible) parts, mixing motion/tool/container. The question is read with cue
words and the graph's own names (tasks by label, verb or gerund; foods by label or alt label, plurals);
the answers come from knowledge.Knowledge (fixed SELECT templates). --ros asks the running akg_reasoner
node over /akg/query instead of loading the graph.
"""
from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Tuple

from .knowledge import Answer, Knowledge, KnowledgeError, graph_stats
from .normalize import InputError, clean_text

MAX_QUESTION_CHARS = 500

#: (question type, cue pattern). A question may ask several things ('which tool and motion ...').
CUES: Tuple[Tuple[str, str], ...] = (
    ('prior', r'\bprior\b|\bbefore\b|\bfirst\b|\bprecede[sd]?\b|\bprerequisites?\b|\bpreceding\b'),
    ('repetitions', r'\brepetitions?\b|\bhow many (?:times|cuts|strokes)\b|\bhow often\b|\brepeat(?:ed)?\b'),
    ('position', r'\bpositions?\b|\bwhere\b'),
    ('input', r'\binputs?\b|\btakes? in\b|\bstart(?:s|ing)? (?:from|with)\b|\bstarts? out with\b'),
    ('result', r'\bresults?\b|\boutputs?\b|\bgives?(?: out)?\b|\bproduces?\b|\byields?\b|\bend up with\b|'
               r'\bturns? (?:it )?into\b|\bcomes? out\b|\bget\b'),
    ('tool', r'\btools?\b|\butensils?\b|\bdevices?\b|\bimplements?\b|\bwith what\b|\bwith\W*$|\bwhat (?:do|should|can) '
             r'(?:i|you|we|one|a robot) use\b'),
    ('parts', r'\bparts?\b|\bedible\b|\binedible\b|\beaten\b|\beat\b|\beatable\b'),
    ('motion', r'\bmotions?\b|\bmovements?\b|\bhow (?:do|should|to)\b'),
    ('container', r'\bcontainers?\b|\bvessels?\b|\bbowl\b|\bin what\b|\bin which\b'),
)
NOT_EATEN = r'\bnot (?:be )?eaten\b|\binedible\b|\bnot edible\b|\bavoid(?:ed)?\b|\bthrow(?:n)? away\b|\bdiscard(?:ed)?\b'
EATEN = r'\beaten\b|\bedible\b|\beat\b|\beatable\b'
STOPWORDS = frozenset('''
a an the of for to in on at by with from into and or but if when while what which who whom whose how why where
is are was were be been being do does did done doing i you we one it its this that these those some any each my
your our their there then than so can could should would will shall may might must need needs robot please tell
me about kind sort type types thing things way ways way part parts tool tools motion motions container containers
input inputs result results output outputs prior first before give gives take takes taken use uses used get eat
eaten edible inedible not no yes task tasks whole many much times often position positions repetition repetitions
fresh ripe large small big little medium raw cooked peeled firm soft together well finely roughly thinly also just
'''.split())
DETERMINERS = frozenset('a an the some my your our their this that these those of'.split())


@dataclass
class Question:
    """What a question asks: its types, the task and foods it names, the words the graph does not know."""

    text: str
    kinds: List[str] = field(default_factory=list)
    task: str = ''                   # the task's name as written ('quartering')
    foods: List[str] = field(default_factory=list)
    part: str = ''
    eaten: Optional[bool] = None
    unknown: List[str] = field(default_factory=list)


@dataclass
class AskResult:
    """The answers to one question; found: every asked thing was in the graph."""

    question: str
    ok: bool
    found: bool
    text: str
    kinds: List[str] = field(default_factory=list)
    task: str = ''
    foods: List[str] = field(default_factory=list)
    answers: List[dict] = field(default_factory=list)
    error: str = ''

    def to_dict(self) -> dict:
        """Return the JSON form."""
        return asdict(self)


def parse(knowledge: Knowledge, text: str) -> Question:
    """Read a cleaned question: cue words give the types, the graph's names give the task and foods."""
    q = Question(text)
    consumed: List[Tuple[int, int]] = []
    for kind, pattern in CUES:
        for m in re.finditer(pattern, text):
            if kind not in q.kinds:
                q.kinds.append(kind)
            consumed.append(m.span())
    if 'parts' in q.kinds:
        q.eaten = False if re.search(NOT_EATEN, text) else True if re.search(EATEN, text) else None
    tokens = [(m.group(), m.start()) for m in re.finditer(r"[a-z]+(?:-[a-z]+)?", text)]
    free = [not any(a <= pos < b for a, b in consumed) for _, pos in tokens]
    tasks: List[str] = []
    i = 0
    while i < len(tokens):
        word, _ = tokens[i]
        if not free[i] or word in STOPWORDS and word not in knowledge.names('food'):
            i += 1
            continue
        after_det = i > 0 and tokens[i - 1][0] in DETERMINERS
        food_len = 0
        for n in (3, 2, 1):      # longest food name first: 'sweet potatoes', 'bell pepper'
            span = tokens[i:i + n]
            if len(span) == n and all(free[i:i + n]) and knowledge.find('food', ' '.join(w for w, _ in span), False):
                food_len = n
                break
        part = knowledge.find('part', word, False)
        task = knowledge.find('task', word)
        # after a determiner a word names a thing ('the peel', 'a quarter'); otherwise a verb ('cream the butter')
        if task and not (after_det and (food_len or part)) and (not food_len or not tasks):
            tasks.append(word)
            i += 1
        elif food_len:
            q.foods.append(' '.join(w for w, _ in tokens[i:i + food_len]))
            i += food_len
        elif part:
            q.part = q.part or word
            i += 1
        else:
            # a word the graph does not know names something only after a determiner ('a durian', 'of brunoising')
            if after_det and word not in STOPWORDS and not knowledge.find('tool', word, False):
                q.unknown.append(word)
            i += 1
    # the task asked about: a gerund ('when halving a lemon') before a plain verb ('where do I cut')
    q.task = next((t for t in tasks if t.endswith('ing')), tasks[0] if tasks else '')
    return q


def _dispatch(knowledge: Knowledge, q: Question) -> List[Answer]:
    """Answer each asked type; a missing task or food is an answer that says so."""
    task, food = q.task, (q.foods[0] if q.foods else '')
    is_mixing = bool(task) and knowledge.is_mixing_task(task)
    kinds = list(q.kinds)
    if not kinds:
        kinds = ['motion'] if is_mixing else ['tool'] if task else ['parts'] if food else []
    if is_mixing and {'tool', 'motion', 'container'} & set(kinds):
        kinds = [k for k in kinds if k not in ('tool', 'motion', 'container')] + ['motion']
    elif 'container' in kinds and 'motion' in kinds:
        kinds.remove('container')
    answers: List[Answer] = []
    unknown = ', '.join(f"'{w}'" for w in q.unknown)
    for kind in kinds:
        # a word the graph does not know where a food is wanted is that food ('what peels a durian?')
        needs_food = kind == 'parts' or (kind == 'tool' and not task) or (bool(q.unknown) and kind in ('tool', 'motion'))
        if needs_food and not food:
            what = f'{unknown} {"is" if len(q.unknown) == 1 else "are"} not a food in the graph' if unknown \
                else 'the question names no food of the graph'
            answers.append(Answer(kind, False, what[0].upper() + what[1:] + '.'))
            continue
        if not needs_food and not task:
            what = f'{unknown} {"is" if len(q.unknown) == 1 else "are"} not a task in the graph' if unknown \
                else 'the question names no task of the graph'
            answers.append(Answer(kind, False, what[0].upper() + what[1:] + '.'))
            continue
        if kind == 'input':
            answers.append(knowledge.task_inputs(task))
        elif kind == 'result':
            answers.append(knowledge.task_results(task))
        elif kind == 'prior':
            answers.append(knowledge.prior_tasks(task))
        elif kind == 'repetitions':
            answers.append(knowledge.repetitions(task))
        elif kind == 'position':
            answers.append(knowledge.position(task))
        elif kind == 'parts':
            answers.append(knowledge.parts(food, q.eaten, q.part))
        elif kind == 'tool' and not task:
            answers.append(knowledge.food_tools(food))
        elif kind == 'tool' and knowledge.find('task', task) == knowledge.find('task', 'peel') and food:
            answers.append(knowledge.peeling_tool(food))
        elif kind == 'tool':
            answers.append(knowledge.tools(task, food))
        elif kind in ('motion', 'container'):
            answers.append(knowledge.mixing(task, q.foods if is_mixing else ()))
    if unknown and q.foods and q.task and all(a.found for a in answers):
        answers.append(Answer('unknown', False, f'{unknown} {"is" if len(q.unknown) == 1 else "are"} not in the '
                                                f'graph (answered without {"it" if len(q.unknown) == 1 else "them"}).'))
    return answers


def ask(knowledge: Knowledge, question: object) -> AskResult:
    """Answer a question; bad input and unknown names give an AskResult that says so, never an exception."""
    try:
        text = clean_text(question, 'question', MAX_QUESTION_CHARS, unicode_ok=True)
    except InputError as exc:
        return AskResult(str(question)[:80], False, False, f'bad input: {exc}', error=str(exc))
    if not re.search(r'[a-z]', text):
        return AskResult(text, False, False, 'bad input: the question has no words', error='no words')
    q = parse(knowledge, text)
    try:
        answers = _dispatch(knowledge, q)
    except KnowledgeError as exc:
        return AskResult(text, False, False, f'the graph could not be queried: {exc}', q.kinds, q.task, q.foods,
                         error=str(exc))
    if not answers:
        msg = ('The question asks nothing the graph answers (prior task, repetitions, position, input, result, '
               'tool, peeling tool, edible parts, mixing motion/tool/container)')
        if q.unknown:
            msg += f"; not in the graph: {', '.join(repr(w) for w in q.unknown)}"
        return AskResult(text, True, False, msg + '.', q.kinds, q.task, q.foods)
    return AskResult(text, True, all(a.found for a in answers), '\n'.join(a.text for a in answers), q.kinds, q.task,
                     q.foods, [a.to_dict() for a in answers])


# ---------------------------------------------------------------------- over ROS (/akg/query)
class RosQuery:
    """A text-only SELECT client of the running node's /akg/query (QueryGraph)."""

    def __init__(self, timeout_s: float = 10.0):
        import rclpy
        from bakebot_interfaces.srv import QueryGraph
        self._rclpy, self._srv = rclpy, QueryGraph
        self._own = not rclpy.ok()
        if self._own:
            rclpy.init()
        self.node = rclpy.create_node('akg_ask')
        self.client = self.node.create_client(QueryGraph, '/akg/query')
        self.timeout_s = timeout_s
        if not self.client.wait_for_service(timeout_sec=timeout_s):
            self.close()
            raise KnowledgeError('/akg/query is not available (is the akg_reasoner node running?)')

    def __call__(self, text: str) -> Tuple[List[str], List[List[str]]]:
        future = self.client.call_async(self._srv.Request(query=text))
        self._rclpy.spin_until_future_complete(self.node, future, timeout_sec=self.timeout_s)
        if not future.done() or future.result() is None:
            raise KnowledgeError('/akg/query did not answer in time')
        res = future.result()
        if not res.ok:
            raise KnowledgeError(res.error)
        if res.truncated:
            raise KnowledgeError('/akg/query truncated the answer at its row limit')
        return list(res.columns), [list(r.values) for r in res.rows]

    def close(self) -> None:
        """Destroy the client node (and shut rclpy down if this client started it)."""
        self.node.destroy_node()
        if self._own:
            self._rclpy.try_shutdown()


# ---------------------------------------------------------------------- answer rate on written questions
QUESTIONS_PATH = Path(__file__).resolve().parent / 'data' / 'ask_questions.tsv'


def _agrees(res: AskResult, expected: str) -> bool:
    """Does the first answer give the expected symbol ('-': nothing, e.g. no prior task, a part not eaten)?"""
    first = res.answers[0] if res.answers else {}
    if 'eaten' in first.get('details', {}):
        return (expected == '-') != bool(first['details']['eaten'])
    got = first.get('symbols', [])
    if first.get('kind') == 'prior':      # in execution order: the direct prior task is the last
        got = got[::-1]
    if expected == '-':
        return not got
    return bool(got) and got[0] in expected.split('|')


def evaluate(knowledge: Knowledge, path: Path = QUESTIONS_PATH) -> Dict[str, Dict[str, int]]:
    """Per question type: questions, answered from the graph, answers that agree with the expected one."""
    out: Dict[str, Dict[str, int]] = {}
    rows = [line.rstrip('\n').split('\t') for line in path.read_text(encoding='utf-8').splitlines()
            if line.strip() and not line.startswith('#')][1:]
    for kind, question, expected in rows:
        res = ask(knowledge, question)
        c = out.setdefault(kind, {'questions': 0, 'answered': 0, 'agree': 0})
        c['questions'] += 1
        c['answered'] += int(res.found)
        c['agree'] += int(res.found and _agrees(res, expected))
    return out


# ---------------------------------------------------------------------- stats before/after
def _text_runner(graph):
    """A text-only SELECT callable over an rdflib graph (the stats' fixed queries)."""
    def run(text: str):
        res = graph.query(text)
        return [str(v) for v in res.vars], [[v.n3() if v is not None else '' for v in row] for row in res]
    return run


def baseline_graph(rev: str):
    """Load the data/*.ttl files of the reasoner package at git revision rev (for a before/after count)."""
    import rdflib
    pkg = Path(__file__).resolve().parent
    top = subprocess.run(['git', 'rev-parse', '--show-toplevel'], cwd=pkg, capture_output=True, text=True,
                         check=True).stdout.strip()
    data = (pkg / 'data').relative_to(top).as_posix()
    names = subprocess.run(['git', 'ls-tree', '--name-only', rev, data + '/'], cwd=top, capture_output=True,
                           text=True, check=True).stdout.split()
    g = rdflib.Graph()
    for name in names:
        if name.endswith('.ttl'):
            g.parse(data=subprocess.run(['git', 'show', f'{rev}:{name}'], cwd=top, capture_output=True, text=True,
                                        check=True).stdout, format='turtle')
    return g


def format_stats(after: Dict[str, int], before: Optional[Dict[str, int]] = None, rev: str = '') -> str:
    """Return the counts as a table (with a 'before' column when given)."""
    width = max(len(k) for k in after)
    lines = [f"{'':{width}}  {'before (' + rev[:10] + ')' if before else '':>18}  {'now':>6}"] if before else []
    for k, v in after.items():
        lines.append(f'{k:{width}}  {before.get(k, 0):>18}  {v:>6}' if before else f'{k:{width}}  {v:>6}')
    return '\n'.join(lines)


def main(argv=None) -> int:
    """Entry point of akg-ask (exit 0: answered; 1: not in the graph; 2: bad input or no graph)."""
    ap = argparse.ArgumentParser(prog='akg-ask', description=__doc__.splitlines()[0])
    ap.add_argument('question', nargs='*', help='e.g. "When quartering an apple, what is the input?"')
    ap.add_argument('--json', action='store_true', help='print the answers as JSON')
    ap.add_argument('--ros', action='store_true', help="ask the running akg_reasoner node's /akg/query")
    ap.add_argument('--timeout', type=float, default=10.0, help='ROS service timeout (s)')
    ap.add_argument('--stats', action='store_true', help='count the tasks, foods, tools, parts... of the graph')
    ap.add_argument('--baseline', default='', help='with --stats: also count the graph of this git revision')
    ap.add_argument('--eval', action='store_true', help='answer rate per question type on data/ask_questions.tsv')
    args = ap.parse_args(argv)
    if args.eval:
        rates = evaluate(Knowledge.local())
        if args.json:
            print(json.dumps(rates, indent=1))
        for kind, c in ([] if args.json else rates.items()):
            print(f"{kind:14s} answered {c['answered']:2d}/{c['questions']:2d}   agree with the reference "
                  f"{c['agree']:2d}/{c['questions']:2d}")
        return 0
    if args.stats:
        from .graph import AkgGraph
        after = graph_stats(_text_runner(AkgGraph.load().graph))
        before = graph_stats(_text_runner(baseline_graph(args.baseline))) if args.baseline else None
        print(json.dumps({'now': after, 'before': before, 'baseline': args.baseline}, indent=1) if args.json
              else format_stats(after, before, args.baseline))
        return 0
    if not args.question:
        ap.error('a question is needed (or --stats)')
    client = None
    try:
        if args.ros:
            from .knowledge import filtering_runner
            client = RosQuery(args.timeout)
            knowledge = Knowledge(filtering_runner(client))
        else:
            knowledge = Knowledge.local()
        res = ask(knowledge, ' '.join(args.question))
    except KnowledgeError as exc:
        print(f'akg-ask: {exc}', file=sys.stderr)
        return 2
    finally:
        if client is not None:
            client.close()
    print(json.dumps(res.to_dict(), indent=1) if args.json else res.text)
    if not res.ok:
        return 2
    return 0 if res.found else 1


if __name__ == '__main__':
    sys.exit(main())
