"""Ingredient names from ingredient lines, and resolution of "the remaining / dry ingredients"."""
from __future__ import annotations

import re
from typing import Iterable, List, Sequence

from .text import _QTY, _UNITS

_PREP_WORDS = frozenset('''
chopped minced diced sliced grated shredded crushed softened melted beaten sifted packed
fresh freshly finely roughly coarsely thinly large small medium peeled cored cubed halved
ground toasted unsalted salted cold warm hot room temperature dried frozen canned cooked
lightly firmly optional divided about approximately heaping level scant good quality
'''.split())
DRY_WORDS = frozenset('''
flour sugar salt powder soda cocoa cornflakes oats oatmeal cornmeal cornstarch starch spice
spices cinnamon nutmeg pepper yeast bran semolina breadcrumbs crumbs nuts almonds walnuts
pecans raisins coconut chips seeds rice ginger cloves allspice paprika cumin weetbix cereal
'''.split())
WET_WORDS = frozenset('''
milk water egg eggs oil butter margarine juice vanilla extract cream buttermilk yogurt yoghurt
honey syrup vinegar wine stock broth sauce molasses mayonnaise
'''.split())
_REMAINING_RE = re.compile(r'\b(remaining|rest|everything|other|all)\b', re.IGNORECASE)
_DRY_RE = re.compile(r'\bdry\s+(?:ingredients|mixture|mix)\b', re.IGNORECASE)
_WET_RE = re.compile(r'\b(?:wet|liquid)\s+(?:ingredients|mixture|mix)\b', re.IGNORECASE)


def ingredient_name(line: str) -> str:
    """Return the ingredient name of a line: '200g (7 oz) butter' -> 'butter'."""
    s = re.sub(r'\([^)]*\)', ' ', line)
    s = s.split(',')[0]
    s = re.sub(r'^\s*[-*•·]\s*', '', s)
    s = re.sub(rf'^\s*{_QTY}\s*(?:{_UNITS}\b\.?)?', ' ', s, flags=re.IGNORECASE)
    s = re.sub(rf'^\s*(?:{_QTY}\s*)?(?:{_UNITS}\b\.?)\s+', ' ', s, flags=re.IGNORECASE)
    s = re.sub(r'^\s*(?:of|a|an)\s+', ' ', s, flags=re.IGNORECASE)
    s = re.sub(r'\b(?:or|to taste|for serving|for garnish)\b.*$', ' ', s, flags=re.IGNORECASE)
    words = [w for w in re.findall(r"[A-Za-z][A-Za-z'\-]*", s.lower()) if w not in _PREP_WORDS]
    return ' '.join(words).strip()


def ingredient_names(lines: Iterable[str]) -> List[str]:
    """Return the distinct non-empty ingredient names in order."""
    out: List[str] = []
    for ln in lines:
        n = ingredient_name(ln)
        if n and n not in out:
            out.append(n)
    return out


def _stem(w: str) -> str:
    w = w.lower()
    if w.endswith('ies') and len(w) > 4:
        return w[:-3] + 'y'
    if w.endswith('es') and len(w) > 4 and w[-3] in 'sxz':
        return w[:-2]
    if w.endswith('s') and not w.endswith('ss') and len(w) > 3:
        return w[:-1]
    return w


def mentions(arg_text: str, names: Sequence[str]) -> List[str]:
    """Return the ingredient names an argument mentions ('cocoa' -> 'cocoa powder')."""
    words = {_stem(w) for w in re.findall(r'[a-zA-Z]+', arg_text)}
    out = []
    for n in names:
        nw = [_stem(w) for w in n.split()]
        if not nw:
            continue
        head = nw[-1]
        if head in words or (nw[0] in words and nw[0] not in ('baking', 'brown', 'white')):
            out.append(n)
    return out


def resolve(arg_text: str, names: Sequence[str], used: Sequence[str]) -> List[str]:
    """Resolve a collective object against the ingredient list.

    "the remaining ingredients" / "the rest" -> names not used yet; "dry ingredients" and "wet
    ingredients" -> by category; otherwise the names the text mentions.
    """
    if not names:
        return []
    low = arg_text.lower()
    if _DRY_RE.search(low):
        return [n for n in names if any(_stem(w) in DRY_WORDS or w in DRY_WORDS for w in n.split())]
    if _WET_RE.search(low):
        return [n for n in names if any(_stem(w) in WET_WORDS or w in WET_WORDS for w in n.split())]
    if _REMAINING_RE.search(low) and re.search(r'\b(ingredients?|rest|everything|remaining)\b', low):
        if re.search(r'\ball\b|\beverything\b', low) and not re.search(r'remaining|rest|other', low):
            return list(names)
        return [n for n in names if n not in used]
    return mentions(arg_text, names)
