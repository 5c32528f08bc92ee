"""Every difference between the seed and the table, each an exact computation with a verdict.

``python3 -m p3p_classify.errata --list`` lists them; ``python3 -m p3p_classify.errata NAME`` runs one
(docs/errata.md cites them).  A tool beside the layers; nothing in the layers imports it.  It uses sympy
(a build-and-check dependency); :func:`p3p_classify.engine.solve` never imports it.

Modules, by job:

* :mod:`~p3p_classify.errata.seed` -- the seed's transcription as printed (``SEED``, ``S``);
* :mod:`~p3p_classify.errata.registry` -- the report of a computation, ``@erratum``, ``run``;
* :mod:`~p3p_classify.errata.algebra` -- ES, the table in sympy (``T``), the exact tools shared;
* :mod:`~p3p_classify.errata.seed_cover` -- the seed's sets read as a classifier;
* the sections of docs/errata.md: :mod:`~p3p_classify.errata.formulas` (1, 2),
  :mod:`~p3p_classify.errata.sets` (3), :mod:`~p3p_classify.errata.conditions` (4),
  :mod:`~p3p_classify.errata.coverage` (5), :mod:`~p3p_classify.errata.table1` (6);
* :mod:`~p3p_classify.errata.catalogue` -- all of them, in order (``ERRATA``, ``run``, ``run_all``);
* ``__main__`` -- the command line.  The physical-maximum search is :mod:`p3p_classify.research.search`.

A verdict is CONFIRMED when every check of the computation holds, i.e. the seed differs from the
project exactly as docs/errata.md says.
"""
