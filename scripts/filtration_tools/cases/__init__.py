"""Scene registry: each module defines one Case; `run` looks cases up here by name."""
from ..params import UsageError
from .channel_fibre import CASE as CHANNEL_FIBRE

CASES = {c.name: c for c in (CHANNEL_FIBRE,)}


def get(name):
    if name not in CASES:
        raise UsageError(f"unknown case '{name}'; valid cases: {', '.join(sorted(CASES))}")
    return CASES[name]
