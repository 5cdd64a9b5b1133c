"""What ends a command from outside its work: Ctrl-C, a reader that closed the pipe, the run's time bound.

Each of them must reach the command line's `main` as itself, whatever code it
interrupts: a catch-all that turns a planner bug into a message, or Hy's macro
expander, which wraps whatever its macros raise (a Ctrl-C during the first load of
the planner) in an error of its own.
"""

import signal
from contextlib import contextmanager
from typing import Iterator, Optional


class RunTimeUp(BaseException):
    """The whole run's CPU-time bound (--run-seconds) was reached.

    A BaseException, as KeyboardInterrupt is: no Lisp ERRSET and no `except Exception`
    of the planner may take it for an error of its own and carry on.
    """

    def __init__(self, seconds: float) -> None:
        super().__init__(seconds)
        self.seconds = seconds


ESCAPING = (KeyboardInterrupt, BrokenPipeError, RunTimeUp)


def escaping_cause(exc: BaseException) -> Optional[BaseException]:
    """The Ctrl-C, closed pipe or time bound behind exc (exc itself, or one it was raised from), if any."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, ESCAPING):
            return exc
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return None


def pass_on(exc: BaseException) -> None:
    """Raise the Ctrl-C, closed pipe or time bound behind exc, if there is one; else return."""
    cause = escaping_cause(exc)
    if cause is not None:
        raise cause


@contextmanager
def cpu_time_bound(seconds: Optional[float]) -> Iterator[None]:
    """Raise RunTimeUp in the body once it has used `seconds` of CPU time (None: no bound)."""
    if not seconds or not hasattr(signal, "setitimer"):
        yield
        return

    def time_up(signum, frame):
        raise RunTimeUp(seconds)

    try:
        old = signal.signal(signal.SIGPROF, time_up)
    except ValueError:  # not the main thread: no timer can interrupt this one
        yield
        return
    signal.setitimer(signal.ITIMER_PROF, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, old)
