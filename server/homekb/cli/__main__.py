"""``python -m homekb.cli``: the ``homekb`` command, where the console script is not installed."""

import sys

from homekb.cli.main import main

sys.exit(main())
