"""The errata registry: the report of one computation (:class:`Erratum`), the ``@erratum`` decorator
and :func:`run`.

A computation is a function of a report: it prints intermediate results (:meth:`Erratum.show`,
:meth:`Erratum.say`), states remarks that are read off the seed rather than computed
(:meth:`Erratum.remark`) and makes checks (:meth:`Erratum.check`).  Its verdict is CONFIRMED when
it made at least one check and every check holds; remarks are never counted.

>>> @erratum("demo", "a demonstration", "1 + 1 = 3", "1 + 1 = 2")
... def _demo(rep):
...     rep.check("1 + 1 = 2", 1 + 1 == 2)
...     rep.summary = "arithmetic holds"
>>> print(run("demo").text())
== demo: a demonstration ==
seed prints : 1 + 1 = 3
right       : 1 + 1 = 2
computation :
  [ok] 1 + 1 = 2
verdict     : CONFIRMED (1/1 checks) -- arithmetic holds
>>> del ERRATA["demo"]
"""
from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Erratum", "ERRATA", "erratum", "run"]


@dataclass
class Erratum:
    """The report of one erratum computation: what the seed prints, what is right, the lines and the checks."""

    name: str
    title: str
    seed: str                      # what the seed prints (translated)
    right: str                     # what is right
    lines: list = field(default_factory=list)
    checks: list = field(default_factory=list)   # (label, bool)
    summary: str = ""

    @property
    def verdict(self) -> bool:
        """True when there is at least one check and every check holds."""
        return bool(self.checks) and all(ok for _, ok in self.checks)

    def say(self, text: str = ""):
        """Print a line of the computation."""
        self.lines.append(text)

    def show(self, label: str, value):
        """Print an intermediate result."""
        self.lines.append(f"  {label} = {value}")

    def remark(self, text: str):
        """Print a statement read off the seed's text, not computed (never counted as a check)."""
        self.lines.append(f"  remark: {text}")

    def check(self, label: str, ok) -> bool:
        """Record and print a check; returns its outcome."""
        ok = bool(ok)
        self.checks.append((label, ok))
        self.lines.append(f"  [{'ok' if ok else 'FAIL'}] {label}")
        return ok

    def text(self) -> str:
        """The printed report, ending with the verdict."""
        out = [f"== {self.name}: {self.title} ==", f"seed prints : {self.seed}", f"right       : {self.right}",
               "computation :"]
        out += self.lines
        n_ok = sum(ok for _, ok in self.checks)
        out.append(f"verdict     : {'CONFIRMED' if self.verdict else 'NOT CONFIRMED'} "
                   f"({n_ok}/{len(self.checks)} checks) -- {self.summary}")
        return "\n".join(out)


#: name -> computation, in the order of docs/errata.md (filled by the section modules; see catalogue)
ERRATA: dict = {}


def erratum(name: str, title: str, seed: str, right: str):
    """Register the decorated function as the computation of erratum ``name``."""
    def register(fn):
        fn.meta = (name, title, seed, right)
        ERRATA[name] = fn
        return fn
    return register


def run(name: str) -> Erratum:
    """Run one erratum computation and return its report (``.verdict``, ``.text()``)."""
    fn = ERRATA[name]
    rep = Erratum(*fn.meta)
    fn(rep)
    return rep
