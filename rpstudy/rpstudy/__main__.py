"""``python -m rpstudy``: see rpstudy.cli."""

import sys

from rpstudy.cli import main

sys.exit(main())
