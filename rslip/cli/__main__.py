"""``python -m rslip.cli``: the same as the ``rslip`` console script."""
import sys

from rslip.cli import main

sys.exit(main())
