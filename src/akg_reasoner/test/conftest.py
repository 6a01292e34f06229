"""Shared fixtures: the reasoner (graph, WordNet, embedding table) is loaded once per session."""
import pytest

from akg_reasoner import Reasoner
from akg_reasoner.config import load_config


@pytest.fixture(scope='session')
def reasoner():
    """The reasoner with the shipped config (config/akg_reasoner.yaml)."""
    return Reasoner.from_default_graph(**load_config())
