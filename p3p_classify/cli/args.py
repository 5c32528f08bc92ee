"""Argument types and argv handling shared by every subcommand.

argparse reads any token that starts with ``-`` as an option, so ``solve -1/3 2/5 ...``,
``solve 1 -inf 1 1 1`` or ``batch in.jsonl -o -1.jsonl`` would fail.  :func:`protect_values`
marks every such token that is no option of the chosen subcommand as a value, and
:func:`restore_values` gives the parsed namespace back the tokens exactly as typed.

>>> import argparse
>>> ap = argparse.ArgumentParser(prog="demo")
>>> sub = ap.add_subparsers(dest="command")
>>> s = sub.add_parser("solve")
>>> _ = s.add_argument("p"); _ = s.add_argument("-o", "--output")
>>> argv, marked = protect_values(["solve", "-1/3", "-o", "-1.jsonl"], ap)
>>> ns = restore_values(ap.parse_args(argv), marked)
>>> ns.p, ns.output
('-1/3', '-1.jsonl')
"""
from __future__ import annotations

import argparse

__all__ = ["positive_int", "protect_values", "restore_values"]


def positive_int(text: str) -> int:
    """argparse type for --digits N, --workers K: an integer >= 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text.strip()!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {n}")
    return n


def _subcommands(parser: argparse.ArgumentParser) -> dict:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices
    return {}


def _options(parser: argparse.ArgumentParser) -> dict:
    """option string -> its action, for every option of ``parser``."""
    return {opt: action for action in parser._actions for opt in action.option_strings}


def _optional_value(options: dict, tok: str):
    """The action of ``tok`` when it names (or abbreviates) an option whose value is optional."""
    if "=" in tok or not tok.startswith("--"):
        return None
    matches = {a for opt, a in options.items() if opt.startswith(tok) and opt.startswith("--")}
    exact = options.get(tok)
    action = exact if exact is not None else (matches.pop() if len(matches) == 1 else None)
    return action if action is not None and action.nargs == "?" and action.choices else None


def protect_values(argv, parser: argparse.ArgumentParser):
    """``argv`` with values that look like options marked for argparse, and the marks made.

    A token ``-X...`` (one dash; ``-5`` or longer than two characters) that does not start with a
    short option of the subcommand it follows (``-n5``, ``-o-1.jsonl``) is a value: a space in
    front makes argparse read it as one.  An option whose value is optional and restricted to choices
    (``--verify [ROUTE]``) takes the next token only when it is one of them, so
    ``solve --verify 1 2 3 4 5`` keeps its five numbers.
    """
    commands = _subcommands(parser)
    options = _options(parser)
    out, marked, chosen = [], {}, False
    for i, tok in enumerate(argv):
        if not chosen and tok in commands:       # the main parser's options take no values
            options, chosen = _options(commands[tok]), True
            out.append(tok)
            continue
        optional = _optional_value(options, tok)
        if optional is not None and (i + 1 >= len(argv) or argv[i + 1] not in optional.choices):
            out.append(f"{tok}={optional.const}")
            continue
        if len(tok) > 1 and tok[0] == "-" and tok[1] != "-" and (len(tok) > 2 or not tok[1].isalpha()) \
                and tok[:2] not in options and tok.split("=", 1)[0] not in options:
            marked[" " + tok] = tok
            out.append(" " + tok)
        else:
            out.append(tok)
    return out, marked


def restore_values(ns: argparse.Namespace, marked: dict) -> argparse.Namespace:
    """Undo :func:`protect_values` on the parsed values (strings and lists of strings)."""
    for key, value in vars(ns).items():
        if isinstance(value, str) and value in marked:
            setattr(ns, key, marked[value])
        elif isinstance(value, list):
            setattr(ns, key, [marked.get(v, v) if isinstance(v, str) else v for v in value])
    return ns
