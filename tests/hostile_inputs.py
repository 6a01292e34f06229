"""A seeded generator of hostile recipe texts and service arguments (for the fuzz tests of the graph)."""
from __future__ import annotations

import random
import string

INJECTIONS = [
    '"} ; DROP GRAPH <urn:x> ; SELECT * WHERE { ?s ?p ?o',
    "' UNION { ?s ?p ?o } #",
    '> } INSERT DATA { <urn:a> <urn:b> <urn:c> } #',
    'SERVICE <http://127.0.0.1:1/sparql> { ?s ?p ?o }',
    'LOAD <file:///etc/passwd>',
    '$(rm -rf /) `reboot` ; cat /etc/shadow',
    '../../../../etc/passwd',
    '<script>alert(1)</script>',
    '{{7*7}} ${jndi:ldap://x/a}',
    '%s%s%s%n',
]
SCRIPTS = ['Rühren Sie den Teig sorgfältig um.', '把面粉和糖混合在一起。', 'Смешайте муку с сахаром.',
           'اخلط الدقيق مع السكر.', 'बेकिंग के लिए ओवन गरम करें।', '小麦粉と砂糖を混ぜます。']
EMOJI = '🍪🎂🥚🧈🔥❄️🥄🍳👩‍🍳🇳🇿'
HTML = ['<html><body><h1>Cookies</h1><p>Add <b>sugar</b>.</p></body></html>', '<div onclick="x()">Mix</div>',
        '&lt;b&gt;Stir&lt;/b&gt; &amp; bake']


def hostile_texts(n: int, seed: int = 0, big: bool = True) -> list[tuple[str, str]]:
    """`n` (category, text) pairs covering every category; sizes up to 1 MB when `big`."""
    rng = random.Random(seed)
    fixed = [('empty', ''), ('whitespace', ' \n\t\r  \u00a0\u2003'), ('control', ''.join(map(chr, range(32)))),
             ('nul', 'Add\x00 sugar\x00'), ('surrogate-ish', 'Add \ufffd\ufeff sugar \u202e reversed'),
             ('emoji', EMOJI * 20), ('only-punctuation', '!!!???...;;;---')]
    if big:
        fixed += [('1MB', 'a' * 1_000_000), ('10k-sentences', 'Stir. ' * 10_000),
                  ('1MB-words', ' '.join(rng.choice(['add', 'mix', 'flour', 'bake']) for _ in range(200_000)))]
    out = list(fixed)
    out += [('injection', s) for s in INJECTIONS] + [('script', s) for s in SCRIPTS] + [('html', s) for s in HTML]
    generators = [
        ('random-unicode', lambda: ''.join(chr(rng.randint(0x20, 0x2FFF)) for _ in range(rng.randint(1, 300)))),
        ('random-bytes', lambda: bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 300))).decode('latin-1')),
        ('random-ascii', lambda: ''.join(rng.choice(string.printable) for _ in range(rng.randint(1, 500)))),
        ('mixed-recipe', lambda: ' '.join(rng.choice(['Add sugar.', 'Bake at 9999999°C for -5 minutes.', EMOJI,
                                                       rng.choice(INJECTIONS), rng.choice(SCRIPTS), 'Mix well.',
                                                       'Preheat.', '1/0 cups of ???'])
                                          for _ in range(rng.randint(1, 12)))),
        ('long-word', lambda: 'Stir ' + 'x' * rng.randint(1000, 20000)),
    ]
    while len(out) < n:
        name, gen = rng.choice(generators)
        out.append((name, gen()))
    return out[:max(n, len(fixed))]


def hostile_verbs(seed: int = 0) -> list[str]:
    """Arguments for /akg/resolve_action verb/object fields."""
    rng = random.Random(seed)
    return ['', ' ', 'x' * 10_000, '\x00', 'stir\x00; DROP', '🍪', 'rühren', '搅拌', 'a' * 257] + INJECTIONS + \
        [''.join(_no_surrogate(rng.randint(0x20, 0xFFFF)) for _ in range(40)) for _ in range(10)]


def _no_surrogate(code: int) -> str:
    """A character for `code`, moved out of the surrogate block (ROS strings must be valid UTF-8)."""
    return chr(code + 0x800 if 0xD800 <= code <= 0xDFFF else code)


HOSTILE_QUERIES = [
    '', 'SELECT', 'DROP ALL', 'INSERT DATA { <urn:a> <urn:b> <urn:c> }', 'DELETE WHERE { ?s ?p ?o }',
    'LOAD <http://example.org/x.ttl>', 'CLEAR DEFAULT', 'SELECT * WHERE { SERVICE <http://127.0.0.1:9/> { ?s ?p ?o } }',
    'CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }', 'SELECT * WHERE { ?a ?b ?c . ?d ?e ?f . ?g ?h ?i }',
    'x' * 100_000, 'SELECT * WHERE { ?s ?p ?o } ; DROP ALL',
]
