"""Research tools beside the layers: exact stratum samplers, solution-count maps, the physical-maximum search.

May import: any layer; nothing in the layers imports this package.
"""
