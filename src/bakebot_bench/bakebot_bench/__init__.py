"""Benches and evaluations of the executive on the real graph or its fakes (console scripts bakebot-chaos,
bakebot-executive-coverage, bakebot-executive-faults, bakebot-executive-journal); no node imports this package."""
