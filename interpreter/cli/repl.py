"""The planning REPL that `hairry` alone starts: type goals, answer the robot, look at the run.

As in the thesis (chapter 9) it opens with ``INITIAL SPECIFICATIONS -D TO EXIT``;
goals are typed at ``>>> ``, one form each, until Ctrl-D (or a line ``go``);
then the run starts and the robot's questions are answered at ``>>> `` with yes
or no.  After the run, commands at ``hairry> `` show its plans, actions,
questions and the robot's model of the world; a form starting with ``(`` is
evaluated as Lisp in the session.  Each run starts from a fresh session (the
domain's initial world); the last finished run is kept for looking at, so an
interrupted run leaves things as they were before it.
"""

import argparse
from typing import Any, Callable, List, Optional, TextIO

from interpreter.world.answers import ScriptAnswers, TerminalAnswers
from interpreter.cli.options import (EX_OK, Command, add_lisp_limits, add_planning_options, exit_status, add_search_limit,
                                     check_readable, make_interpreter, planning_options)
from interpreter.lisp.data import Cons
from interpreter.lisp.errors import HairryError, IncompleteInput
from interpreter.lisp.interrupts import pass_on
from interpreter.lisp.paths import read_input
from interpreter.cli.plan import check_goal_size
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.lisp.repl import CONTINUATION, Repl

HEADER = "INITIAL SPECIFICATIONS -D TO EXIT"
GOAL_PROMPT = ">>> "
GOAL_CONTINUATION = "... "
COMMAND_PROMPT = "hairry> "
GO = "go"

HELP = """\
At >>> type the goals, one form each; a form may span lines.
  A goal of the default domain: (INROOM BOX3 R5).
  go or Ctrl-D ends the list and starts the run; a bad goal is reported and left out.
  The robot's questions are answered at >>> with yes or no.
Commands at hairry>:
  help            this list
  goals           type a new list of goals at >>> (each run starts from the initial world)
  plans           the outlines of the last run's main-goal plans
  tree            the same plans as indented trees, one frame a line
  why STEP        which goal a step serves, up to its main goal; STEP is a frame name
                  (EXECUTE24, PC22, A43, SC138, ...) or an action (PUSHTHRUDR BOX6 D12-13 R13)
  rests-on STEP   the assumptions a step depends on, with their types and LINKAIDs
  unknowns [MG..] each unknown-failure of the main goals' planning, and whether it became a
                  shortcut or which of the three conditions (6.7.2) it failed
  review          the actions the last run executed
  questions       the questions the robot asked in the last run, and the answers
  world [WORD..]  the real-world model: the facts the robot knows (those naming every WORD)
  history         what you have typed this session
  reset           a fresh world and session: forget the last run and any Lisp definitions
  quit            leave (so does Ctrl-D)
  (FORM ...)      any Lisp form: evaluated in the session's interpreter, its value printed
Ctrl-C at >>> drops the goal list; during a run it abandons the run, leaving the world as before it.
"""


def configure(p: argparse.ArgumentParser) -> None:
    """The options of `hairry repl` (and of `hairry` alone)."""
    p.add_argument("--domain", action="append", metavar="FILE",
                   help="a domain file to load (repeatable; replaces the default "
                        "domains/boxes-and-rooms.lisp + domains/thesis-floor-plan.lisp)")
    source = p.add_mutually_exclusive_group()
    source.add_argument("--world", metavar="FILE", help="answer the robot from the real world in this world file")
    source.add_argument("--answers", metavar="FILE",
                        help="answer the robot from this script of yes/no lines (used up across runs)")
    p.add_argument("--clock", action="store_true", help="stamp each transcript line with the clock")
    add_search_limit(p, ", per planning")
    add_planning_options(p)


class _AfterHeader:
    """A text stream that drops the first n lines written: the header the REPL already showed."""

    def __init__(self, out: TextIO, n: int) -> None:
        self.out, self.skip = out, n

    def write(self, text: str) -> int:
        """Write text, less the lines still to be skipped."""
        while self.skip and text:
            nl = text.find("\n")
            if nl < 0:
                return len(text)
            text = text[nl + 1:]
            self.skip -= 1
        if text:
            self.out.write(text)
        return len(text)

    def flush(self) -> None:
        """Flush the stream underneath."""
        self.out.flush()


class PlanningRepl(Repl):
    """The planning REPL: goal lists at >>>, runs, and commands at hairry>."""

    def __init__(self, domain: Optional[List[str]] = None, world_file: Optional[str] = None,
                 answers_file: Optional[str] = None, stdin: TextIO = None, stdout: TextIO = None,
                 stderr: TextIO = None, max_steps: Optional[int] = None, clock: bool = False,
                 make_interp: Optional[Callable[[], Any]] = None,
                 planning: Optional[Callable[[], dict]] = None) -> None:
        super().__init__(None, stdin, stdout, stderr)
        # Each session gets a fresh Interpreter from make_interp (the Lisp limits); None: the defaults.
        self.make_interp = make_interp or (lambda: None)
        # ... and its policy and trace from planning (Session keywords); None: the defaults.
        self.planning_options = planning or (lambda: {})
        self.domain, self.world_file, self.answers_file = domain, world_file, answers_file
        self.max_steps, self.clock = max_steps, clock
        self.own_output = stdout is not None  # Lisp output goes to the given stream too
        self.planning = None   # the Session looked at and evaluated in (the last run's, or fresh)
        self.last = None       # the RunResult of the last finished run
        self.script: Optional[ScriptAnswers] = None  # --answers, used up across runs
        self.history: List[str] = []  # every line typed, in order
        self.goals: List[Any] = []     # the goal list being typed
        self.hinted = False            # the "type help" hint has been shown
        self.commands: dict = {
            "help": self.do_help, "goals": self.do_goals, "plans": self.do_plans, "tree": self.do_tree,
            "why": self.do_why, "rests-on": self.do_rests_on, "unknowns": self.do_unknowns,
            "review": self.do_review, "questions": self.do_questions, "world": self.do_world,
            "history": self.do_history, "reset": self.do_reset, "quit": self.do_quit, "exit": self.do_quit,
        }

    # ---------------------------------------------------------- output and input

    def say(self, text: str) -> None:
        """One line on stdout."""
        self.stdout.write(text + "\n")
        self.stdout.flush()

    def complain(self, text: str) -> None:
        """One message on stderr (the user's mistake, not a traceback)."""
        self.stdout.flush()
        self.stderr.write(text + "\n")
        self.stderr.flush()

    def _read(self, prompt: str) -> Optional[str]:
        """One line typed after prompt (None at end of input); piped lines are echoed after the prompt."""
        if self.interactive:
            line = self._read_line(prompt)
        else:
            self.stdout.write(prompt)
            raw = self.stdin.readline()
            line = None if raw == "" else raw[:-1] if raw.endswith("\n") else raw
            self.stdout.write(("" if line is None else line) + "\n")
            self.stdout.flush()
        if line is not None:
            self.history.append(line)
            self.lines_read += 1
        return line

    def _answer(self, prompt: str) -> str:
        """A line for TerminalAnswers: EOFError at end of input."""
        line = self._read(prompt)
        if line is None:
            raise EOFError
        return line

    def _entry(self, first: str, prompt: str, take: Callable[[str, int, bool], bool]) -> bool:
        """Read lines after first until take(buffer, start, final) has a whole entry; False at EOF."""
        start = self.lines_read - 1
        buffer = first + "\n"
        while True:
            # Repl._evaluate and _report want the text typed before the entry in self.session.
            self.session = "".join(line + "\n" for line in self.history[:start])
            if take(buffer, start, False):
                return True
            line = self._read(prompt)
            if line is None:
                take(buffer, start, True)
                return False
            buffer += line + "\n"

    # ---------------------------------------------------------- sessions

    def _adopt(self, session) -> None:
        """Make session the one looked at and evaluated in."""
        self.planning = session
        self.interp = session.interp
        if self.own_output:
            self.interp.out = self.stdout

    def _fresh(self) -> None:
        """A fresh session on the domain; the last run is forgotten."""
        import hy  # noqa: F401  -- the planning system is written in Hy
        from interpreter.planner.session import Session

        self._adopt(Session(self.domain, self.make_interp(), **self.planning_options()))
        self.last = None
        if self.script is not None:
            self.script.rewind()

    def _open(self) -> None:
        """Load the domain and read the world and answers files (InputFileError if one cannot be read)."""
        check_readable(self.domain, "domain file")
        # Read before the session is made, so that an unreadable file is reported first.
        world_text = None if self.world_file is None else read_input(self.world_file, "world file")
        answers_text = None if self.answers_file is None else read_input(self.answers_file, "answers file")
        self._fresh()
        if world_text is not None:
            from interpreter.world.simulator import World
            World.from_text(world_text, list(self.planning.initial().facts()), self.world_file,
                            self.planning.domain.vocabulary)  # its errors, now
        if answers_text is not None:
            self.script = ScriptAnswers.from_text(answers_text, self.answers_file)

    # ---------------------------------------------------------- the loop

    def run(self) -> int:
        """Goals first, then commands, until quit or end of input; return the exit status."""
        if self.interactive:
            self._setup_readline()
        try:
            try:
                self._open()
            except HairryError as err:  # a file that cannot be read or used: no session to start
                self.complain(err.format(getattr(self.interp, "sources", None)))
                return exit_status(err)
            want_goals = True
            while True:
                try:
                    if want_goals:
                        want_goals = False
                        goals = self.read_goals()
                        if goals:
                            self.run_goals(goals)
                        continue
                    if not self.hinted:
                        self.hinted = True
                        self.say("(type help for the commands)")
                    line = self._read(COMMAND_PROMPT)
                    if line is None:
                        return EX_OK
                    verdict = self.do_line(line)
                    if verdict == "quit":
                        return EX_OK
                    want_goals = verdict == "goals"
                except KeyboardInterrupt:
                    try:
                        self.stdout.write("\n")
                        self.complain("interrupted")
                    except KeyboardInterrupt:  # a second Ctrl-C while saying so: the prompt comes anyway
                        pass
        finally:
            self._save_history()

    def read_goals(self) -> List[Any]:
        """The goals typed at >>> until go or end of input (bad ones reported and left out)."""
        self.say(HEADER)
        self.goals = []
        try:
            while True:
                line = self._read(GOAL_PROMPT)
                if line is None or line.strip().lower() == GO:
                    break
                if line.strip() and not self._entry(line, GOAL_CONTINUATION, self._take_goals):
                    break
        except KeyboardInterrupt:
            self.stdout.write("\n")
            self.complain("interrupted: the goal list is dropped")
            self.goals = []
        return self.goals

    def _take_goals(self, buffer: str, start: int, final: bool) -> bool:
        """Read the entry's goals and check each against the domain; False while a form is open."""
        try:
            data = read_all("\n" * start + buffer, "<stdin>")
        except IncompleteInput as err:
            if not final:
                return False
            self._report(err, buffer)
            return True
        except HairryError as err:
            self._report(err, buffer)
            return True
        hint = False
        for goal in data:
            try:
                check_goal_size(goal)
                self.planning.domain.check_goal(goal)
            except HairryError as err:
                self._report(err, buffer)
                hint = hint or not isinstance(goal, Cons)
                continue
            self.goals.append(goal)
        if hint:
            self.complain("(go or Ctrl-D ends the list of goals; commands come after it, at hairry>)")
        return True

    def run_goals(self, goals: List[Any]) -> None:
        """Plan, link and execute the goals on a fresh session; keep the run if it finishes."""
        from interpreter.cli.solve import solve

        if self.script is not None:
            answers = self.script
        elif self.world_file is not None:
            answers = None  # solve answers from the world file
        else:
            answers = TerminalAnswers(self._answer, lambda text: (self.stdout.write(text), self.stdout.flush()))
        out = _AfterHeader(self.stdout, 1 + len(goals))  # the header and goals are on the screen
        try:
            result = solve([to_string(g) for g in goals], self.domain, self.world_file, answers,
                           out, self.clock, self.max_steps, interp=self.make_interp(),
                           **self.planning_options())
        except KeyboardInterrupt:
            self.stdout.write("\n")
            self.complain("interrupted: the run is abandoned; the world is as it was before it")
            return
        except HairryError as err:
            self.complain(err.format(self.interp.sources))
            self.complain("the run is abandoned; the world is as it was before it")
            return
        except RecursionError:
            self.complain("error: the run went too deep; it is abandoned")
            return
        except Exception as exc:  # a planner bug: a message, not a traceback
            pass_on(exc)
            self.complain(f"error: internal error during the run: {type(exc).__name__}: {exc}")
            return
        self.last = result
        self._adopt(result.run.session)

    # ---------------------------------------------------------- commands

    def do_line(self, line: str) -> Optional[str]:
        """Carry out one line typed at hairry>: "quit", "goals" or None."""
        text = line.strip()
        if not text:
            return None
        if text.startswith("("):
            self._entry(line, CONTINUATION, self._evaluate)
            return None
        name, *words = text.split()
        do = self.commands.get(name.lower())
        if do is None:
            self.complain(f"unknown command {name!r}; type help for the list of commands")
            return None
        return do(words)

    def do_help(self, words: List[str]) -> None:
        """Print every command."""
        self.stdout.write(HELP)
        self.stdout.flush()

    def do_goals(self, words: List[str]) -> str:
        """Start a new list of goals."""
        return "goals"

    def do_quit(self, words: List[str]) -> str:
        """Leave the REPL."""
        return "quit"

    def _last_run(self):
        """The last finished run, or None (saying so)."""
        if self.last is None:
            self.say("no run yet: type goals to give the robot goals")
            return None
        return self.last.run

    def _planned(self) -> List[Any]:
        """The main goals the last run planned (saying so when there is no run or none)."""
        run = self._last_run()
        if run is None:
            return []
        if not run.mgs:
            self.say("the last run planned no main goal (each held already, or none could be planned)")
        return list(run.mgs)

    def do_plans(self, words: List[str]) -> None:
        """The indented outline of every main goal's plan in the last run."""
        for mg in self._planned():
            self.say(f"{mg.name} {to_string(mg.goal)}")
            try:
                self.say(self.planning.outline_text(mg.alts))
            except Exception as exc:  # an outline the printer cannot make: say so, go on
                self.complain(f"error: cannot print the plan of {mg.name}: {type(exc).__name__}: {exc}")

    def do_tree(self, words: List[str]) -> None:
        """Every main goal's plan in the last run as an indented tree (as `hairry draw plan --text`)."""
        from interpreter.draw.plantree import frame_goals, plan_tree_text
        for mg in self._planned():
            try:
                self.say(plan_tree_text(self.planning.outline(mg.alts), frame_goals(mg.alts)).rstrip("\n"))
            except Exception as exc:  # a tree the drawing code cannot make: say so, go on
                self.complain(f"error: cannot draw the plan of {mg.name}: {type(exc).__name__}: {exc}")

    def _explain(self, what: str, words: List[str]) -> None:
        """why / rests-on: the explanation of a step in whichever main-goal plans of the last run hold it."""
        from interpreter.planner import explain
        run = self._last_run()
        if run is None:
            return
        if not words:
            self.complain(f"usage: {what} STEP -- a frame name (EXECUTE24, PC22, A43, ...) "
                          "or an action, written as the review prints it")
            return
        if not run.mgs:
            self.say("the last run planned no main goal")
            return
        step = " ".join(words)
        do = explain.explain_why if what == "why" else explain.explain_rests_on
        found = False
        for mg in run.mgs:
            try:
                lines = do(mg.alts, step)
            except explain.UnknownStep:
                continue
            found = True
            for line in lines:
                self.say(line)
        if not found:
            self.complain(f"no step {step} in the last run's main-goal plans; give a frame name such as "
                          f"{explain.valid_names(run.mgs[0].alts)} (tree shows every plan's frames)")

    def do_why(self, words: List[str]) -> None:
        """Which goal a step serves, up to its main goal."""
        self._explain("why", words)

    def do_rests_on(self, words: List[str]) -> None:
        """The assumptions a step depends on."""
        self._explain("rests-on", words)

    def do_unknowns(self, words: List[str]) -> None:
        """Each unknown-failure of the main goals' planning (those named, or all) and its verdict."""
        from interpreter.planner.explain import explain_unknowns
        from interpreter.planner.plan import plan_shortcuts
        from interpreter.conniver.matcher import instantiate
        run = self._last_run()
        if run is None:
            return
        wanted = {w.upper() for w in words}
        mgs = [mg for mg in run.mgs if not wanted or mg.name in wanted]
        if not mgs:
            self.complain("no such main goal in the last run; its main goals are "
                          + (", ".join(mg.name for mg in run.mgs) or "none"))
            return
        for mg in mgs:
            # The CONTROLLER keeps the Planner that made (or last replanned) each plan.
            for line in explain_unknowns(mg.planner, mg.alts):
                self.say(line)

    def do_review(self, words: List[str]) -> None:
        """The actions the last run executed, numbered as the REVIEW prints them."""
        run = self._last_run()
        if run is None:
            return
        if not run.review:
            self.say("no action was executed")
        for i, action in enumerate(run.review, 1):
            self.say(f"({i}) {to_string(action)[1:-1]}")

    def do_questions(self, words: List[str]) -> None:
        """The questions the robot asked in the last run, where, and the answers."""
        run = self._last_run()
        if run is None:
            return
        if not run.observer.questions:
            self.say("no question was asked")
        for room, fact, answer in run.observer.questions:
            self.say(f"IN {room}: IS {to_string(fact)} ? {'yes' if answer else 'no'}")

    def do_world(self, words: List[str]) -> None:
        """The facts of the real-world model, or those naming every word given."""
        wanted = [w.upper() for w in words]
        shown = 0
        for fact in self.planning.initial().facts():
            text = to_string(fact)
            tokens = text.replace("(", " ").replace(")", " ").split()
            if all(w in tokens for w in wanted):
                self.say(text)
                shown += 1
        if not shown:
            self.say("no fact names " + " ".join(wanted) if wanted else "the model holds no fact")

    def do_history(self, words: List[str]) -> None:
        """Every line typed this session, numbered."""
        for i, line in enumerate(self.history, 1):
            self.say(f"{i:4}  {line}")

    def do_reset(self, words: List[str]) -> None:
        """A fresh world and session."""
        self._fresh()
        self.say("a fresh session: the domain's initial world; the last run is forgotten")


def repl_command(args: argparse.Namespace) -> int:
    """Start the planning REPL with the options in args (absent ones take their defaults)."""
    return PlanningRepl(getattr(args, "domain", None), getattr(args, "world", None),
                        getattr(args, "answers", None), max_steps=getattr(args, "max_steps", None),
                        clock=getattr(args, "clock", False), make_interp=lambda: make_interpreter(args),
                        planning=lambda: planning_options(args)).run()


def _configure_repl(p: argparse.ArgumentParser) -> None:
    """The options of `hairry repl`: those of `hairry` alone (which has the Lisp limits already)."""
    configure(p)
    add_lisp_limits(p)


REPL = Command("the planning REPL: type goals, answer the robot, look at the run (what `hairry` alone starts)",
               _configure_repl, repl_command)
