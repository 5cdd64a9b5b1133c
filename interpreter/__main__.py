"""The `hairry` command and `python -m interpreter`: the command line's start-up, then `cli.entry`."""

import sys


def entry() -> int:
    """Import the command line and run it; a Ctrl-C while importing is status 130 and one line too."""
    try:
        from interpreter.cli.main import entry as run
    except KeyboardInterrupt:
        import signal
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # the process is ending: no traceback from a second one
        try:
            sys.stderr.write("interrupted\n")
        except (OSError, ValueError):
            pass
        return 130
    return run()


if __name__ == "__main__":
    sys.exit(entry())
