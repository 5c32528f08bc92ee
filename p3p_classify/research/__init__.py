"""Research tools beside the layers: exact stratum samplers and solution-count maps.

May import: any layer; nothing in the layers imports this package.
"""
