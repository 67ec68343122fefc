"""``python -m flexsim``: the same as the ``flexsim`` command."""

import sys

from flexsim.cli import main

sys.exit(main())
