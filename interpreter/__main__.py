"""`python -m interpreter`: the same as the `hairry` command."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
