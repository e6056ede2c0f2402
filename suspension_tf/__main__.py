"""``python -m suspension_tf``: the ``suspension-tf`` command line."""

import sys

from .cli import main

sys.exit(main())
