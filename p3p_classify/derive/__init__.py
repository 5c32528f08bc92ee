"""Re-derivation and proof of the table (``p3p-classify derive --check``).

A build-and-check tool beside the layers: may import ``exact`` and ``table`` (and sympy);
nothing in the layers imports it.
"""
