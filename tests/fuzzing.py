"""What the hypothesis property tests share: seeded settings from the environment and a time limit per example.

HAIRRY_FUZZ_EXAMPLES=N runs N examples of every property instead of its CI default;
HAIRRY_FUZZ_SEED=N explores with seed N instead of the fixed derandomized one.
"""

import contextlib
import os
import signal

from hypothesis import HealthCheck, seed, settings

TIME_LIMIT = 10.0  # seconds per example: an example taking longer counts as a hang

_EXAMPLES = int(os.environ.get("HAIRRY_FUZZ_EXAMPLES", "0") or 0)
_SEED = os.environ.get("HAIRRY_FUZZ_SEED")


def fuzz(default_examples: int):
    """The settings of one property: CI's default count, or HAIRRY_FUZZ_EXAMPLES; seeded."""

    def decorate(test):
        test = settings(
            max_examples=_EXAMPLES or default_examples,
            deadline=None,
            derandomize=_SEED is None,
            database=None,
            suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
        )(test)
        return seed(int(_SEED))(test) if _SEED is not None else test

    return decorate


class Hang(Exception):
    """Raised by the alarm when one example runs past TIME_LIMIT."""


@contextlib.contextmanager
def time_limit(seconds: float = TIME_LIMIT):
    """Fail the example (instead of hanging the run) if its body takes longer than `seconds`."""

    def alarm(signum, frame):
        raise Hang(f"no answer within {seconds} s")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
