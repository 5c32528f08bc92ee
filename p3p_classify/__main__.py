"""``python3 -m p3p_classify``: the same command line as ``p3p-classify``."""
import sys

from p3p_classify.cli import main

sys.exit(main())
