"""``python -m plasma_fcs``: the same as the ``plasma-fcs`` command."""

import sys

from .cli import main

sys.exit(main())
