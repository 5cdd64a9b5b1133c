"""The planning REPL (`hairry` alone, `hairry repl`): goal lists, runs, answers, commands."""

import io
import os
import subprocess
import sys

import pytest

from interpreter.cli.repl import PlanningRepl

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORLD1 = os.path.join(REPO, "domains", "worlds", "example-1.lisp")

GOAL = "(inroom box3 r5)"


@pytest.fixture(scope="module")
def reference():
    """The reference run of GOAL in Example I's world (solve, no REPL): its answers and review lines."""
    from interpreter.cli.solve import solve

    run = solve([GOAL], world_file=WORLD1).run
    answers = ["yes" if a else "no" for _, _, a in run.observer.questions]
    review = [f"({i}) {' '.join(str(x) for x in a)}" for i, a in enumerate(run.review, 1)]
    assert review[-1].endswith(" PUSHTHRUDR BOX3 D5-6 R5") and "GOTOB BOX3" in " ".join(review)
    return answers, review


def lines_after(out, marker, n):
    """The n lines that follow the first line equal to marker."""
    return block(out, marker, n + 1)[1:]


class Input(io.StringIO):
    """Piped input whose line `^C` raises KeyboardInterrupt, as Ctrl-C would."""

    def readline(self, *args):
        line = super().readline(*args)
        if line.strip() == "^C":
            raise KeyboardInterrupt
        return line


def session(lines, **kw):
    """Run the REPL on the typed lines; return (status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    status = PlanningRepl(stdin=Input("".join(line + "\n" for line in lines)), stdout=out, stderr=err, **kw).run()
    return status, out.getvalue(), err.getvalue()


def hairry(*args, stdin=""):
    """`python -m interpreter ARGS` with stdin piped."""
    env = dict(os.environ, PYTHONPATH=REPO + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", "interpreter", *args], input=stdin, capture_output=True,
                          text=True, cwd=REPO, env=env, timeout=120)


def block(out, first, n):
    """The n lines of out from the line equal to first."""
    lines = out.splitlines()
    i = lines.index(first)
    return lines[i:i + n]


# ============================================================ through the command


@pytest.mark.slow
def test_hairry_alone_is_the_planning_repl(reference):
    """`python -m interpreter` alone: goals, typed answers, the run, help, Lisp; EOF exits 0."""
    answers, review = reference
    p = hairry(stdin="\n".join([GOAL, "go", *answers, "help", "(PLUS 1 2)"]) + "\n")
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""
    lines = p.stdout.splitlines()
    assert lines[:3] == ["INITIAL SPECIFICATIONS -D TO EXIT", ">>> " + GOAL, ">>> go"]
    assert "*****EXECUTE ACTION: PUSHTHRUDR BOX3 D5-6 R5" in lines
    assert lines_after(p.stdout, "REVIEW OF PLAN EXECUTED", len(review)) == review
    # The header and the goal appear once: the REPL showed them, the run does not repeat them.
    assert p.stdout.count("INITIAL SPECIFICATIONS -D TO EXIT") == 1 and p.stdout.count(GOAL) == 1
    assert "hairry> help\n" in p.stdout and "  history " in p.stdout
    assert "hairry> (PLUS 1 2)\n3\n" in p.stdout
    assert p.stdout.endswith("hairry> \n")


@pytest.mark.slow
def test_repl_command_with_world_option(monkeypatch, capsys):
    """`hairry repl --world FILE`: EOF ends the goal list, the world answers, the run executes."""
    from interpreter.cli.main import main

    monkeypatch.setattr("sys.stdin", io.StringIO(GOAL + "\n"))
    assert main(["repl", "--world", WORLD1]) == 0
    out, err = capsys.readouterr()
    assert "*****EXECUTE ACTION: PUSHTHRUDR BOX3 D5-6 R5" in out
    assert "IS (STATE D4-7 OPEN) ?\n>>> yes\n" in out  # the world's answer, echoed
    assert "REVIEW OF PLAN EXECUTED" in out and out.endswith("hairry> \n")
    assert err == ""


def test_missing_world_file_is_a_message():
    """A world file that is not there: status 66 and a message, no traceback."""
    status, out, err = session([], world_file="no/such/world.lisp")
    assert status == 66
    assert "cannot read the world file no/such/world.lisp" in err


# ============================================================ runs


@pytest.mark.slow
def test_world_run_then_review_questions_plans(reference):
    """After a run with --world, review, questions and plans describe that run."""
    answers, review = reference
    status, out, err = session([GOAL, "go", "review", "questions", "plans"], world_file=WORLD1)
    assert status == 0, err
    assert err == ""
    assert lines_after(out, "hairry> review", len(review)) == review
    questions = lines_after(out, "hairry> questions", len(answers))
    assert questions[0] == "IN R4: IS (STATE D4-7 OPEN) ? yes"
    assert [q.rsplit(" ", 1)[1] for q in questions] == answers
    assert all(q.startswith("IN R") and " IS (" in q for q in questions)
    plans = out.split("hairry> plans\n", 1)[1]
    assert plans.startswith("MG1 (INROOM BOX3 R5)\n(MG1 PROG\n")
    assert "ACTION (PUSHTHRUDR BOX3 D5-6 R5))" in plans


@pytest.mark.slow
def test_typed_answers_with_a_garbage_answer_asked_again(reference):
    """Without --world the person answers at >>> ; anything but yes/no is asked again."""
    answers, review = reference
    status, out, err = session([GOAL, "go", "maybe", *answers, "review"])
    assert status == 0, err
    assert block(out, "IS (STATE D4-7 OPEN) ?", 4) == [
        "IS (STATE D4-7 OPEN) ?", ">>> maybe", "PLEASE ANSWER yes OR no", ">>> yes"]
    assert out.count("PLEASE ANSWER yes OR no") == 1
    assert "*****EXECUTE ACTION: PUSHTHRUDR BOX3 D5-6 R5" in out
    assert out.count("*****EXECUTE ACTION:") == len(review)
    assert lines_after(out, "hairry> review", len(review)) == review


def test_answers_file(tmp_path, reference):
    """--answers FILE: the script answers (echoed after >>> ), then the run's review is there."""
    answers, review = reference
    script = tmp_path / "answers.txt"
    script.write_text("\n".join(answers) + "\n")
    status, out, err = session([GOAL, "go", "review"], answers_file=str(script))
    assert status == 0, err
    assert lines_after(out, "IS (STATE D4-7 OPEN) ?", 1) == [">>> yes"]
    assert lines_after(out, "hairry> review", len(review)) == review


def test_answers_file_running_out(tmp_path):
    """A script that runs out: a message, the run abandoned, the REPL goes on."""
    script = tmp_path / "answers.txt"
    script.write_text("yes\n")
    status, out, err = session([GOAL, "go", "review"], answers_file=str(script))
    assert status == 0
    assert "ran out at question 2" in err and "Traceback" not in err
    assert "hairry> review\nno run yet" in out


def test_end_of_input_during_a_question():
    """EOF while the robot asks: a message, the run abandoned, exit 0, no traceback."""
    status, out, err = session([GOAL, "go", "yes"])
    assert status == 0
    assert "end of input while the robot was asking a question" in err
    assert "REVIEW OF PLAN EXECUTED" not in out
    assert "Traceback" not in err


@pytest.mark.slow
def test_ctrl_c_during_a_run_restores_the_world(reference):
    """Ctrl-C at a question abandons the run: back at hairry>, no run kept, the world as before."""
    answers, review = reference
    status, out, err = session([GOAL, "go", "yes", "^C", "review", "world box3",
                                "goals", GOAL, "go", *answers, "review"])
    assert status == 0, err
    assert "interrupted" in err
    after = out.split("hairry> review\n", 1)[1]
    assert after.startswith("no run yet")
    world = after.split("hairry> world box3\n", 1)[1].split("hairry>", 1)[0].splitlines()
    assert "(INROOM BOX3 R6)" in world and "(INROOM BOX3 R5)" not in world
    # The next goal list runs from the start again (same questions) and finishes.
    assert out.split("hairry> review\n")[2].splitlines()[:len(review)] == review


# ============================================================ goals


def test_bad_goals_reported_and_the_list_goes_on():
    """A non-list, an unknown object and an unknown predicate are reported; good goals are kept."""
    status, out, err = session(["box3", "(inroom box99 r5)", "(inroom box3", "  r6)", "(foo a)", "go"])
    assert status == 0
    assert "<stdin>:1:1: a goal must be a list such as (PREDICATE OBJECT ...), not BOX3\n  box3\n  ^" in err
    assert "<stdin>:2:1: unknown object BOX99 in goal\n  (inroom box99 r5)\n  ^" in err
    assert "<stdin>:5:1: unknown predicate FOO in goal" in err
    assert "Traceback" not in err
    # The goal spanning lines 3-4 is the one run: it already holds.
    assert "... " in out
    assert "MAINGOAL MG1 (INROOM BOX3 R6) SATISFIED IN PRESENT" in out
    assert out.count("MAINGOAL") == 1 and "BOX99" not in out


def test_an_empty_goal_list_goes_to_the_commands():
    """go with no goals: no run, straight to hairry>; EOF there exits 0."""
    status, out, err = session(["", "go", "review"])
    assert status == 0
    assert "INITIATING PLANNING" not in out
    assert "hairry> review\nno run yet" in out


# ============================================================ commands


def test_help_lists_every_command():
    """help names each command at the start of a line."""
    status, out, err = session(["go", "help"])
    words = {line.split()[0] for line in out.split("hairry> help\n", 1)[1].splitlines() if line.startswith("  ")}
    assert {"help", "goals", "plans", "review", "questions", "world", "history", "reset", "quit"} <= words


def test_lisp_forms_evaluate_in_the_session():
    """A form at hairry> is Lisp: values printed, definitions kept, multi-line forms read, errors reported."""
    status, out, err = session(["go", "(DEFUN SQ (X)", "  (TIMES X X))", "(SQ 7)", "(CAR 5)", "(WHERE-IS 'BOX3)"])
    assert status == 0
    assert "SQ\n" in out and "hairry> (SQ 7)\n49\n" in out
    assert "<stdin>:5:1: CAR of a non-list 5 in (CAR 5)\n  (CAR 5)\n  ^" in err
    assert "hairry> (WHERE-IS 'BOX3)\n(R6)\n" in out


@pytest.mark.slow
def test_world_history_reset_and_unknown_command():
    """world shows the model, history the lines typed, reset forgets the run; an unknown word is a message."""
    status, out, err = session(["(inroom box3 r5)", "go", "world box3", "frob", "reset",
                                "world box3", "history", "quit", "never read"], world_file=WORLD1)
    assert status == 0
    first, second = (part.split("hairry>")[0].splitlines() for part in out.split("hairry> world box3\n")[1:3])
    assert "(INROOM BOX3 R5)" in first and "(NOT (INROOM BOX3 R6))" in first and "(INROOM BOX3 R6)" not in first
    assert "(INROOM BOX3 R6)" in second and "(INROOM BOX3 R5)" not in second
    assert all("BOX3" in line for line in first + second)
    assert "unknown command 'frob'" in err and "help" in err
    history = out.split("hairry> history\n", 1)[1].splitlines()
    assert [line.split(None, 1)[1] for line in history[:7]] == [
        "(inroom box3 r5)", "go", "world box3", "frob", "reset", "world box3", "history"]
    assert "never read" not in out


@pytest.mark.slow
def test_goals_command_starts_a_new_list():
    """goals returns to >>> with the header; the new run is the one inspected."""
    status, out, err = session(["go", "goals", "(inroom box3 r6)", "go", "review", "plans"])
    assert status == 0
    assert out.count("INITIAL SPECIFICATIONS -D TO EXIT") == 2
    assert "hairry> review\nno action was executed" in out
    assert "hairry> plans\nthe last run planned no main goal" in out


@pytest.mark.slow
@pytest.mark.parametrize("word", ["quit", "exit"])
def test_quit(word):
    """quit leaves at once with status 0."""
    status, out, err = session(["go", word, "help"])
    assert status == 0 and "Commands at hairry>" not in out


def test_ctrl_c_while_typing_goals_drops_the_list():
    """Ctrl-C at >>> drops the goals typed so far; nothing runs; the commands follow."""
    status, out, err = session(["(inroom box3 r5)", "^C", "review"], world_file=WORLD1)
    assert status == 0
    assert "interrupted: the goal list is dropped" in err
    assert "INITIATING PLANNING" not in out
    assert "hairry> review\nno run yet" in out
