"""`python -m interpreter`: the same as the `hairry` command."""

import sys

from .cli import entry

if __name__ == "__main__":
    sys.exit(entry())
