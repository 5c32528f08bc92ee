"""Argument types and argv handling shared by every subcommand."""
from __future__ import annotations

import argparse

__all__ = ["positive_int", "protect_negatives"]


def positive_int(text: str) -> int:
    """argparse type for --digits N, --workers K: an integer >= 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text.strip()!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {n}")
    return n


def protect_negatives(argv):
    """Let '-3/7' or '-1' be positional values: argparse would read them as options."""
    out = []
    for tok in argv:
        if len(tok) > 1 and tok[0] == "-" and (tok[1].isdigit() or tok[1] == "."):
            out.append(" " + tok)   # to_rational strips spaces
        else:
            out.append(tok)
    return out
