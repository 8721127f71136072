"""``python -m plasma_fcs``: the same as the ``plasma-fcs`` command."""

import sys

from plasma_fcs.cli.main import main

sys.exit(main())
