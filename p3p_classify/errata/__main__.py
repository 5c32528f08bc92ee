"""``python3 -m p3p_classify.errata``: print the computations of the seed's errata."""
import sys

from p3p_classify.errata.computations import main

sys.exit(main())
