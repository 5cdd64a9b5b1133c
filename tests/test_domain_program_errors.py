"""Mistakes in a domain's programs: a positioned Lisp error naming the method and what it gave, exit 70.

Each case is the boxes domain with one faulty method added at its end, solved with Example
I's goal and world (`hairry solve`, in process).  The error must point at the faulty
method's form, name it and what it returned, and never be an internal error or name a
Python exception.
"""

from pathlib import Path

import pytest

from interpreter.cli.main import main

DOMAINS = Path(__file__).resolve().parent.parent / "domains"

BOXES = (DOMAINS / "boxes-and-rooms.lisp").read_text(encoding="utf-8").replace(
    '(LOAD "../lib/', f'(LOAD "{DOMAINS.parent}/lib/')
FLOOR = str(DOMAINS / "thesis-floor-plan.lisp")
WORLD = str(DOMAINS / "worlds" / "example-1.lisp")

PAINT = ("(ADD '(IF-NEEDED TO-PAINT (PAINTED (!R ?BX BOX?))\n"
         "  (() (ACTION (PAINT =?BX)) (PRECONDITIONS (4. (PAINTED =?BX))) (ADDITION (4. (PAINTED =?BX)))))\n"
         "  'TO)\n"
         "(ADD '(IF-NEEDED RANK-PAINTED (PAINTED ?) 4) 'RANK)\n")


def solve_with(tmp_path, capsys, extra, goal="(inroom box3 r5)"):
    """Solve goal in Example I's world with the boxes domain and extra added: (status, stderr, line of extra's last form)."""
    domain = tmp_path / "faulty.lisp"
    domain.write_text(BOXES + extra, encoding="utf-8")
    status = main(["solve", goal, "--domain", str(domain), "--domain", FLOOR, "--world", WORLD])
    err = capsys.readouterr().err
    last = BOXES.count("\n") + extra.rstrip("\n").count("\n") + 1
    return status, err, last


def assert_positioned(tmp_path, status, err, line, col, message):
    """exit 70, the message at the faulty form, no internal error."""
    assert status == 70, err
    assert f"{tmp_path / 'faulty.lisp'}:{line}:{col}: {message}" in err, err
    assert "internal error" not in err and "Error:" not in err and "Traceback" not in err


@pytest.mark.parametrize("body,shown", [("T", "T"), ("7", "7")])
def test_an_assumption_program_that_gives_no_assumption(tmp_path, capsys, body, shown):
    status, err, line = solve_with(tmp_path, capsys, f"(ADD '(IF-NEEDED A-BAD (STATE ?ADX OPEN) {body}) 'ASSUMPTION)\n")
    assert_positioned(tmp_path, status, err, line, 7,
                      f"ASSUMPTION method A-BAD gives {shown}: an assumption program must give NIL or (name TYPE frame)")


@pytest.mark.parametrize("body,shown", [("T", "T"), ("3", "3")])
def test_an_unknown_theorem_that_gives_no_verdict(tmp_path, capsys, body, shown):
    # Filed under U-II's name, it replaces Figure 6-2's theorem of door states.
    status, err, line = solve_with(tmp_path, capsys, f"(ADD '(IF-NEEDED U-II (STATE ?UDX ?US) {body}) 'UNKNOWN)\n")
    assert_positioned(tmp_path, status, err, line, 7,
                      f"UNKNOWN method U-II gives {shown}: an unknown theorem must give NIL, observation "
                      "environments (CONCLUSIVE ...) or a protection (condition LEVEL)")


@pytest.mark.parametrize("body", ["9", "0", "0.5", "X", "(4)"])
def test_a_rank_method_that_is_not_a_rank(tmp_path, capsys, body):
    status, err, line = solve_with(tmp_path, capsys, f"(ADD '(IF-NEEDED RANK-BAD (PUSHABLE ?) {body}) 'RANK)\n")
    assert_positioned(tmp_path, status, err, line, 7,
                      f"RANK method RANK-BAD gives {body}: a rank must be a number from 1 to 5")


@pytest.mark.parametrize("rank", ["9.", "0"])
def test_an_operator_clause_whose_rank_is_out_of_range(tmp_path, capsys, rank):
    extra = (f"(ADD '(IF-NEEDED TO-PAINT (PAINTED (!R ?BX BOX?))\n"
             f"  (() (ACTION (PAINT =?BX)) (PRECONDITIONS ({rank} (INROOM =?BX R1))) (ADDITION (4. (PAINTED =?BX)))))\n"
             f"  'TO)\n")
    status, err, line = solve_with(tmp_path, capsys, extra)
    assert_positioned(tmp_path, status, err, line - 1, 44,
                      f"operator TO-PAINT: rank {rank.rstrip('.')} of (INROOM =?BX R1) must be from 1 to 5")


def test_an_operator_without_action(tmp_path, capsys):
    extra = "(ADD '(IF-NEEDED TO-PAINT (PAINTED (!R ?BX BOX?)) (() (ADDITION (4. (PAINTED =?BX))))) 'TO)\n"
    status, err, line = solve_with(tmp_path, capsys, extra)
    assert_positioned(tmp_path, status, err, line, 7, "operator TO-PAINT has no (ACTION ...) clause")


def test_an_assumption_that_rests_on_its_own_goal(tmp_path, capsys):
    # TO-PAINT needs what it achieves, and A-PAINT assumes it: executing the plan would plan
    # (PAINTED BOX3) again inside itself whenever the assumption proved false.
    extra = PAINT + "(ADD '(IF-NEEDED A-PAINT (PAINTED ?B) (LIST (CGEN 'A) 'LOGIC FRAME)) 'ASSUMPTION)\n"
    status, err, line = solve_with(tmp_path, capsys, extra, goal="(painted box3)")
    assert_positioned(tmp_path, status, err, line, 7,
                      "ASSUMPTION method A-PAINT assumes (PAINTED BOX3) in a plan for (PAINTED BOX3): "
                      "an assumption must not rest on its own goal")
    assert "nested too deep" not in err


def test_an_assumption_of_a_goal_above_is_refused_and_the_other_plans_go_on(tmp_path, capsys):
    # TO-VARNISH needs the box dry, and TO-DRY needs it varnished: A-VARNISH would rest that
    # plan on the goal above it.  The planner leaves that alternative to go on without the
    # assumption and takes TO-COAT's plan, though it is longer (BOX3 is pushed to R5 first);
    # assumed, the shorter plan would stop the run when the assumption proved false.
    extra = ("(ADD '(IF-NEEDED TO-VARNISH (VARNISHED (!R ?BX BOX?))\n"
             "  (() (ACTION (VARNISH =?BX)) (PRECONDITIONS (4. (DRY =?BX))) (ADDITION (4. (VARNISHED =?BX)))))\n"
             "  'TO)\n"
             "(ADD '(IF-NEEDED TO-DRY (DRY (!R ?BX BOX?))\n"
             "  (() (ACTION (DRY =?BX)) (PRECONDITIONS (4. (VARNISHED =?BX))) (ADDITION (4. (DRY =?BX)))))\n"
             "  'TO)\n"
             "(ADD '(IF-NEEDED TO-COAT (VARNISHED (!R ?BX BOX?))\n"
             "  (() (ACTION (COAT =?BX)) (PRECONDITIONS (4. (INROOM =?BX R5))) (ADDITION (4. (VARNISHED =?BX)))))\n"
             "  'TO)\n"
             "(ADD '(IF-NEEDED RANK-VARNISHED (VARNISHED ?) 4) 'RANK)\n"
             "(ADD '(IF-NEEDED RANK-DRY (DRY ?) 4) 'RANK)\n"
             "(ADD '(IF-NEEDED A-VARNISH (VARNISHED ?B) (LIST (CGEN 'A) 'LOGIC FRAME)) 'ASSUMPTION)\n")
    domain = tmp_path / "faulty.lisp"
    domain.write_text(BOXES + extra, encoding="utf-8")
    status = main(["solve", "(varnished box3)", "--domain", str(domain), "--domain", FLOOR, "--world", WORLD])
    captured = capsys.readouterr()
    assert status == 0, captured.err
    assert "EXECUTE ACTION: COAT BOX3" in captured.out, captured.out
    assert "own goal" not in captured.err + captured.out
