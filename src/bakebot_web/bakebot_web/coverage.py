"""Read the output directory of `akg-coverage CORPUS --out DIR --json` for the coverage page (no rclpy).

The directory holds JSON results and PNG/SVG plots. The page shows "Table 1" (how many verbs of the corpus the
AKG covers, per matching stage) and every plot. Tables are found by name (`table1`, `table_1`, `Table 1`) or, failing
that, any list of flat records in the JSON. Only files directly in the directory are served, by exact listed name.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

PLOT_NAME = re.compile(r'[A-Za-z0-9][A-Za-z0-9_.\-]{0,120}\.(png|svg)')
MAX_JSON_BYTES = 8 * 1024 * 1024
MAX_ROWS = 500
_TABLE1_KEYS = ('table1', 'table_1', 'Table 1', 'table 1', 'Table1')


def _is_scalar(v) -> bool:
    return v is None or isinstance(v, (str, int, float, bool))


def _records_table(title: str, rows: list) -> dict | None:
    """A {title, columns, rows} table from a list of flat dicts (or of lists), None if it is not one."""
    if not rows or not isinstance(rows, list):
        return None
    if all(isinstance(r, dict) for r in rows):
        columns: list[str] = []
        for r in rows:
            for k, v in r.items():
                if k not in columns and _is_scalar(v):
                    columns.append(k)
        if not columns:
            return None
        body = [[r.get(c) for c in columns] for r in rows[:MAX_ROWS]]
        return {'title': title, 'columns': columns, 'rows': body, 'truncated': len(rows) > MAX_ROWS}
    if all(isinstance(r, list) and all(_is_scalar(x) for x in r) for r in rows):
        width = max(len(r) for r in rows)
        return {'title': title, 'columns': [str(i) for i in range(width)], 'rows': rows[:MAX_ROWS],
                'truncated': len(rows) > MAX_ROWS}
    return None


def _table_from(title: str, value) -> dict | None:
    if isinstance(value, dict) and isinstance(value.get('rows'), list):
        cols = value.get('columns')
        if isinstance(cols, list) and all(isinstance(r, list) for r in value['rows']):
            return {'title': title, 'columns': [str(c) for c in cols], 'rows': value['rows'][:MAX_ROWS],
                    'truncated': len(value['rows']) > MAX_ROWS}
        return _records_table(title, value['rows'])
    if isinstance(value, list):
        return _records_table(title, value)
    if isinstance(value, dict) and value and all(_is_scalar(v) for v in value.values()):
        return {'title': title, 'columns': ['key', 'value'], 'rows': [[k, v] for k, v in value.items()],
                'truncated': False}
    if isinstance(value, dict) and value and all(isinstance(v, dict) and all(_is_scalar(x) for x in v.values())
                                                 for v in value.values()):
        inner: list[str] = []
        for v in value.values():
            inner += [k for k in v if k not in inner]
        rows = [[k] + [v.get(c) for c in inner] for k, v in list(value.items())[:MAX_ROWS]]
        return {'title': title, 'columns': [''] + inner, 'rows': rows, 'truncated': len(value) > MAX_ROWS}
    return None


def tables_of(data, source: str) -> tuple[dict | None, list[dict]]:
    """(table 1, other tables) found in one parsed JSON document."""
    table1, others = None, []
    if isinstance(data, dict):
        for key in _TABLE1_KEYS:
            if key in data:
                table1 = _table_from('Table 1', data[key])
                break
        summary = {k: v for k, v in data.items() if _is_scalar(v)}
        if summary:
            others.append({'title': f'{source}: totals', 'columns': ['key', 'value'],
                           'rows': [[k, v] for k, v in summary.items()], 'truncated': False})
        for key, value in data.items():
            if key in _TABLE1_KEYS or _is_scalar(value):
                continue
            tab = _table_from(f'{source}: {key}', value)
            if tab:
                others.append(tab)
    else:
        tab = _table_from(source, data)
        if tab:
            others.append(tab)
    return table1, others


def load(directory: str | Path | None) -> dict:
    """Everything the coverage page shows; `ok` false with an `error` when the directory is unusable."""
    if not directory:
        return {'ok': False, 'error': 'no coverage directory configured (parameter coverage_dir / --coverage-dir); '
                'run: akg-coverage CORPUS --out DIR --json', 'dir': '', 'table1': None, 'tables': [], 'plots': []}
    path = Path(directory)
    if not path.is_dir():
        return {'ok': False, 'error': f'coverage directory {str(path)!r} does not exist; '
                'run: akg-coverage CORPUS --out DIR --json', 'dir': str(path), 'table1': None, 'tables': [],
                'plots': []}
    table1, tables, errors, files = None, [], [], []
    for jf in sorted(path.glob('*.json')):
        files.append(jf.name)
        if jf.stat().st_size > MAX_JSON_BYTES:
            errors.append(f'{jf.name}: larger than {MAX_JSON_BYTES} bytes, skipped')
            continue
        try:
            data = json.loads(jf.read_text(encoding='utf-8'))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            errors.append(f'{jf.name}: {exc}')
            continue
        t1, others = tables_of(data, jf.stem)
        if t1 is not None and table1 is None:
            table1 = dict(t1, source=jf.name)
        tables.extend(others)
    plots = plot_names(path)
    ok = bool(files or plots)
    error = '' if ok else f'no JSON results or plots in {str(path)!r}; run: akg-coverage CORPUS --out DIR --json'
    return {'ok': ok, 'error': error, 'dir': str(path), 'json_files': files, 'table1': table1, 'tables': tables,
            'plots': plots, 'warnings': errors}


def plot_names(directory: str | Path) -> list[str]:
    """Names of the plot files directly in `directory` (safe names only)."""
    path = Path(directory)
    if not path.is_dir():
        return []
    return sorted(p.name for p in path.iterdir() if p.is_file() and PLOT_NAME.fullmatch(p.name))


def plot_path(directory: str | Path | None, name: str) -> Path | None:
    """The file of plot `name` if it is one of `plot_names(directory)`, else None."""
    if not directory or not isinstance(name, str) or name not in plot_names(directory):
        return None
    return Path(directory) / name
