"""Re-derivation and proof of the table (``p3p-classify derive --check``).

A build-and-check tool beside the layers: may import ``errors``, ``exact`` and ``table`` (and
sympy); no layer below ``cli`` imports it (``cli`` runs ``derive --check``).  Modules, from the bottom up:

* ``kernel``: ES, exact pseudo-division, factor certificates, stratum elimination;
* ``identities``: the identities the proofs cite (``check_*``);
* ``soundness``: ``sound:TSn``, each set solves ES on its stratum;
* ``completeness``: ``complete:TSn``, each set gives every solution in its share;
* ``case_split``: ``check_case_split``, some set applies at every point after all carve-outs;
* ``bounds``: ``check_table1_bounds``, each Table 1 bound is proven and attained;
* ``registry``: the named checks and :func:`~p3p_classify.derive.registry.run_checks` (the CLI's entry).
"""
