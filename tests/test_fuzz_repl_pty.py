"""The planning REPL as a real process (issue 8): `python -m interpreter` in a PTY, driven
with pexpect, and with piped stdin.  It receives seeded random mixes of goals, garbage,
half-open forms, answers that are not yes or no, commands, Lisp, real Ctrl-C (also while
a run is planning or executing) and Ctrl-D.  After every line, Ctrl-C and Ctrl-D it must
prompt again (or, at Ctrl-D at hairry>, leave); no traceback may appear; at end of input
it leaves with exit status 0.

Each session is one process fed many lines (a start costs about 2 s).  The seeds are
0, 1, ...; `HAIRRY_FUZZ_EXAMPLES=N` runs N sessions instead of the default few (the
in-process test of test_fuzz_repl.py reads the same variable), and
`HAIRRY_FUZZ_LINES=N` gives each session N steps instead of 30.
"""

import io
import os
import random
import re
import subprocess
import sys

import pexpect
import pytest

from tests.test_fuzz_repl import PIECES

# Fuzzing: left out of the quick loop (pytest -m "not slow"), run in full by .ci/run.
pytestmark = pytest.mark.slow

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORLD1 = os.path.join(REPO, "domains", "worlds", "example-1.lisp")
SESSIONS = max(1, int(os.environ.get("HAIRRY_FUZZ_EXAMPLES", "12")) // 4)
STEPS = int(os.environ.get("HAIRRY_FUZZ_LINES", "30"))
# Long enough for any run on a loaded machine; reaching it means the REPL hung.
PATIENCE = 120

# The lines of the in-process mix, less its stand-in for Ctrl-C: here Ctrl-C is real.
LINES = [p for p in PIECES if p != "^C"]
# Example I's goals: a run long enough (a second or so) to be interrupted while it plans
# or executes.
RUN_GOALS = ["(nextto box5 box2)", "(nextto box4 box2)", "(nextto box6 box1)",
             "(state d6-7 closed)", "(inroom box3 r5)"]

# What the REPL shows when it waits for a line: the goal and answer prompt, the goal
# continuation, the command prompt, and the continuation of a Lisp form at hairry>.
# The world's echoed answers (">>> yes") are written as whole lines, so a prompt is
# recognised only as the last thing written.
PROMPT = re.compile(r"(>>> |\.\.\. |hairry> |\n  )\Z")


def env(home):
    """The environment of the child: the repository importable, no terminal codes, a
    scratch home (readline's history file goes there, not into the user's)."""
    e = dict(os.environ, PYTHONPATH=REPO + os.pathsep + os.environ.get("PYTHONPATH", ""),
             TERM="dumb", HOME=str(home))
    e.pop("PYTHONSTARTUP", None)
    return e


class Session:
    """One `hairry` process in a PTY, and everything it wrote."""

    def __init__(self, args, cwd):
        self.out = io.StringIO()  # everything read from the terminal
        self.child = pexpect.spawn(sys.executable, ["-m", "interpreter", *args], cwd=str(cwd),
                                   env=env(cwd), encoding="utf-8", codec_errors="replace",
                                   timeout=PATIENCE, dimensions=(50, 400))
        self.child.logfile_read = self.out
        self.log = []       # what was sent, in order, for the failure message
        self.prompt = None  # the prompt the REPL last showed
        self.wait()

    def text(self):
        """Everything the process wrote so far, as the terminal showed it."""
        return self.out.getvalue()

    def tail(self):
        """The last steps sent and the end of the output, for a failure message."""
        return f"sent: {self.log[-15:]!r}\noutput:\n" + self.text()[-3000:]

    def wait(self, allow_exit=False):
        """Wait for the next prompt (or for the end when allowed); True if the process ended."""
        i = self.child.expect([PROMPT, pexpect.EOF, pexpect.TIMEOUT])
        assert "Traceback" not in self.text(), self.tail()
        assert i != 2, "no prompt within %d s (a hang?)\n%s" % (PATIENCE, self.tail())
        if i == 1:
            assert allow_exit, "the REPL ended unasked\n" + self.tail()
            return True
        self.prompt = self.child.match.group(1)
        return False

    def line(self, text):
        """Type one line and wait for the next prompt."""
        self.log.append(text)
        self.child.sendline(text)
        self.wait()

    def interrupt(self):
        """Press Ctrl-C and wait for the next prompt."""
        self.log.append("^C")
        self.child.sendintr()
        self.wait()

    def eof(self):
        """Press Ctrl-D; True if the process ended (it may only end at hairry>)."""
        self.log.append("^D")
        at = self.prompt
        self.child.sendeof()
        ended = self.wait(allow_exit=True)
        if ended:
            assert at == "hairry> ", "Ctrl-D at %r ended the REPL\n%s" % (at, self.tail())
        return ended

    def go_and_interrupt(self, delay):
        """Type go, and press Ctrl-C delay seconds after planning starts (or at the prompt
        the run ended at, if it ended first)."""
        self.log.append("go")
        self.child.sendline("go")
        self.child.expect(["INITIATING PLANNING", pexpect.TIMEOUT])
        if delay:
            # Waiting is all this does: a prompt within the delay means the run ended first,
            # and the Ctrl-C then lands at hairry>.
            self.child.expect([pexpect.TIMEOUT, PROMPT], timeout=delay)
        self.interrupt()

    def finish(self):
        """Ctrl-D until the process leaves; assert it left with status 0."""
        for _ in range(6):  # at most: a question, a goal entry, the goal list, hairry>
            if self.eof():
                break
        else:
            pytest.fail("Ctrl-D did not end the REPL\n" + self.tail())
        self.child.close()
        assert self.child.signalstatus is None and self.child.exitstatus == 0, self.tail()
        assert "Traceback" not in self.text() and "internal error" not in self.text(), self.tail()


def interrupted_run(s, rng):
    """Type Example I's goals and go, then press Ctrl-C at a random moment of the run."""
    if s.prompt != ">>> ":
        s.line("goals")
        if s.prompt != ">>> ":
            return
    for g in RUN_GOALS:
        s.line(g)
    s.go_and_interrupt(rng.uniform(0.0, 1.5))


@pytest.mark.parametrize("seed", range(SESSIONS))
def test_repl_in_a_pty_survives_any_input(seed, tmp_path):
    rng = random.Random(seed)
    world = seed % 2 == 0
    # Run from elsewhere than the repository: the default domain must still be found.
    s = Session(["--world", WORLD1] if world else [], cwd=tmp_path)
    assert s.prompt == ">>> ", s.tail()
    for _ in range(STEPS):
        r = rng.random()
        if s.prompt == "hairry> " and rng.random() < 0.2:
            s.line("goals")  # most lines would land at hairry> otherwise
        elif r < 0.12:
            s.interrupt()
        elif r < 0.17:
            # Ctrl-D anywhere but at hairry> (there it ends the session; finish does that).
            if s.prompt != "hairry> ":
                s.eof()
        elif r < 0.25 and world:
            interrupted_run(s, rng)
        else:
            s.line(rng.choice(LINES))
    s.finish()


def test_ctrl_c_during_a_run_returns_to_the_prompt(tmp_path):
    """A Ctrl-C while Example I's run is under way abandons it; the REPL goes on and leaves with 0."""
    s = Session(["--world", WORLD1], cwd=tmp_path)
    for g in RUN_GOALS:
        s.line(g)
    s.go_and_interrupt(0)
    assert s.prompt == "hairry> ", s.tail()
    assert "interrupted: the run is abandoned" in s.text(), s.tail()
    # Nothing of the abandoned run is kept to look at.
    s.line("review")
    assert "no run yet" in s.text().rsplit("review", 1)[1], s.tail()
    s.line("goals")
    s.line("(inroom box3 r5)")
    s.line("go")
    assert s.prompt == "hairry> " and "PUSHTHRUDR BOX3 D5-6 R5" in s.text(), s.tail()
    s.finish()


@pytest.mark.parametrize("seed", range(2))
def test_repl_on_piped_stdin_survives_any_input(seed, tmp_path):
    """`hairry` with its stdin a pipe: the same mix (no Ctrl-C), status 0 at end of input."""
    rng = random.Random(1000 + seed)
    lines = [rng.choice(LINES) for _ in range(60)]
    args = ["--world", WORLD1] if seed % 2 == 0 else []
    p = subprocess.run([sys.executable, "-m", "interpreter", *args], input="".join(l + "\n" for l in lines),
                       capture_output=True, text=True, cwd=str(tmp_path), env=env(tmp_path), timeout=PATIENCE)
    text = p.stdout + p.stderr
    assert p.returncode == 0, f"lines: {lines!r}\n{text[-3000:]}"
    assert "Traceback" not in text and "internal error" not in text, text[-3000:]
    # Piped lines are echoed after their prompts: every line read got a prompt.
    assert p.stdout.rstrip(" \n").endswith((">>>", "hairry>", "...")), p.stdout[-500:]
