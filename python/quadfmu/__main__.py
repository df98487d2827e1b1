"""``python -m quadfmu``."""

import sys

from .cli import main

sys.exit(main())
