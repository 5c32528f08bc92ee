"""``python3 -m p3p_classify``: the same command line as ``p3p-classify``."""
import sys

try:
    from p3p_classify.cli import main
except KeyboardInterrupt:       # Ctrl-C while the package loads: as quiet as later on
    print("interrupted", file=sys.stderr)
    sys.exit(130)

sys.exit(main())
