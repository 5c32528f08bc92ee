"""The command line ``p3p-classify``: argparse front ends only, thin clients of the library.

>>> from p3p_classify.cli import main
>>> callable(main)
True
"""
from p3p_classify.cli.app import main

__all__ = ["main"]
