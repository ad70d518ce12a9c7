"""python -m dacvox: info and convert, as the dacvox command-line tool has them."""

import sys

from ._cli import main

sys.exit(main())
