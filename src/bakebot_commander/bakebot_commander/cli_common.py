"""Shared argument handling of the command-line clients."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

MAX_RECIPE_BYTES = 1_000_000


def add_recipe_args(parser: argparse.ArgumentParser) -> None:
    """TEXT | -f FILE, as every client takes a recipe."""
    parser.add_argument('text', nargs='?', help='recipe text ("-" reads stdin)')
    parser.add_argument('-f', '--file', type=Path, help='read the recipe from this file')


def read_recipe(opts: argparse.Namespace, parser: argparse.ArgumentParser) -> str:
    """The recipe text from TEXT, -f FILE or stdin; exits with a clear message on bad input."""
    if opts.file is not None and opts.text is not None:
        parser.error('give either TEXT or -f FILE, not both')
    if opts.file is not None:
        try:
            raw = opts.file.read_bytes()
        except OSError as exc:
            parser.error(f'cannot read {opts.file}: {exc.strerror}')
    elif opts.text == '-':
        raw = sys.stdin.buffer.read()
    elif opts.text is not None:
        return opts.text
    else:
        parser.error('no recipe: give TEXT or -f FILE')
    if len(raw) > MAX_RECIPE_BYTES:
        parser.error(f'recipe is {len(raw)} bytes; the limit is {MAX_RECIPE_BYTES}')
    return raw.decode('utf-8', errors='replace')
