"""Optional LLM stage: classify a verb into an action group through an OpenAI-compatible endpoint.

Off by default. The prompt follows the AKG paper's Figure 8 (cores, groups and their verbs).
The answer is validated against the graph: only an existing group (or 'none') is accepted.
"""
from __future__ import annotations

import json
import os
import re
import urllib.error
import urllib.request
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

SYSTEM_PROMPT = (
    'Imagine you are a robot executing meal preparation tasks. Match the given action into one of the '
    'pre-defined action groups if it entails a similar motion during cooking. These are the action cores '
    'and their groups (Core -> Group: verbs):\n{groups}\n'
    'Answer with one JSON object only: {{"action_core": "<core>", "action_group": "<group>", '
    '"confidence": <0..1>}}, or {{"action_core": "none", "action_group": "none", "confidence": <0..1>}} '
    'if the action is no physical cooking action or fits no group.')
USER_PROMPT = 'Action to match: {verb}'


class LlmError(RuntimeError):
    """The endpoint failed or answered something unusable."""


@dataclass(frozen=True)
class LlmAnswer:
    """A validated answer: group label ('' = none), core label, confidence, raw text."""

    group: str
    core: str
    confidence: float
    raw: str


class LlmClassifier:
    """Chat-completions client (urllib, no extra dependency)."""

    def __init__(self, base_url: str, model: str, groups: Sequence[Tuple[str, str, Sequence[str]]],
                 api_key_env: str = 'AKG_LLM_API_KEY', timeout_s: float = 10.0):
        if not base_url.startswith(('http://', 'https://')):
            raise ValueError(f'llm_base_url must be an http(s) URL, got {base_url!r}')
        self.url = base_url.rstrip('/') + '/chat/completions'
        self.model = model
        self.api_key_env = api_key_env
        self.timeout_s = timeout_s
        self.groups = {g.lower(): (c, g) for c, g, _v in groups}
        lines = [f'{c} -> {g}: {", ".join(v)}' for c, g, v in groups]
        self.system = SYSTEM_PROMPT.format(groups='\n'.join(lines))

    def classify(self, verb: str) -> LlmAnswer:
        """Ask the endpoint for the verb's group; raises LlmError on transport or format errors."""
        body = json.dumps({
            'model': self.model, 'temperature': 0,
            'messages': [{'role': 'system', 'content': self.system},
                         {'role': 'user', 'content': USER_PROMPT.format(verb=verb)}],
        }).encode()
        headers = {'Content-Type': 'application/json'}
        key = os.environ.get(self.api_key_env, '') if self.api_key_env else ''
        if key:
            headers['Authorization'] = f'Bearer {key}'
        req = urllib.request.Request(self.url, data=body, headers=headers, method='POST')
        try:
            with urllib.request.urlopen(req, timeout=self.timeout_s) as resp:  # noqa: S310 (configured URL)
                payload = json.loads(resp.read(1_000_000).decode('utf-8', 'replace'))
        except (urllib.error.URLError, OSError, ValueError) as exc:
            raise LlmError(f'LLM endpoint {self.url} failed: {exc}') from exc
        try:
            content = payload['choices'][0]['message']['content']
        except (KeyError, IndexError, TypeError) as exc:
            raise LlmError('LLM answer has no choices[0].message.content') from exc
        return self.parse(str(content))

    def parse(self, content: str) -> LlmAnswer:
        """Validate an answer text against the known groups."""
        m = re.search(r'\{.*\}', content, re.S)
        if not m:
            raise LlmError(f'LLM answer is not JSON: {content[:120]!r}')
        try:
            obj = json.loads(m.group(0))
        except ValueError as exc:
            raise LlmError(f'LLM answer is not JSON: {content[:120]!r}') from exc
        group = str(obj.get('action_group', '')).strip()
        try:
            conf = max(0.0, min(1.0, float(obj.get('confidence', 0.5))))
        except (TypeError, ValueError):
            conf = 0.5
        if group.lower() in ('', 'none', 'null'):
            return LlmAnswer('', '', conf, content[:500])
        hit = self.groups.get(group.lower())
        if hit is None:
            raise LlmError(f'LLM proposed unknown action group {group!r}')
        return LlmAnswer(hit[1], hit[0], conf, content[:500])


def maybe_classifier(enabled: bool, base_url: str, model: str, groups, api_key_env: str,
                     timeout_s: float) -> Optional[LlmClassifier]:
    """Return a classifier when enabled, else None."""
    if not enabled:
        return None
    return LlmClassifier(base_url, model, groups, api_key_env, timeout_s)
