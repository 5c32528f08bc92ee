"""Every difference between the seed and the table, each an exact computation.

``python3 -m p3p_classify.errata --list`` lists them; ``python3 -m p3p_classify.errata NAME`` runs one.
A tool beside the layers; nothing in the layers imports it.
"""
