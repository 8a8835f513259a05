"""``python -m controller.cli``: the same as ``braille-sim``."""
import sys

from controller.cli import main

sys.exit(main())
