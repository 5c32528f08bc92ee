"""Package data (read with :mod:`importlib.resources`): ``physical_maxima.json``, the witnesses
of the physical-maximum search (``python3 -m p3p_classify.errata search``), and ``catalogue.jsonl``,
the catalogue of strata (:mod:`p3p_classify.research.catalogue`, made by ``scripts/make_catalogue.py``)."""
