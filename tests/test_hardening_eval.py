"""The evaluator's bounds: nesting through builtins, work inside builtins, error messages, malformed forms.

A crash of the C stack cannot be caught in-process: the nesting tests run each
program in a fresh Python, where a SIGSEGV shows as a negative return code.
"""

import subprocess
import sys

import pytest

from interpreter.lisp.errors import HairryError as HairryErrorType
# The hang guard (SIGALRM, autouse) of the shared-structure tests guards these too.
from test_hardening_shared import hang_guard  # noqa: F401
from interpreter.conniver import Interpreter
from interpreter.lisp.evaluator import deepest_safe_depth

# Subprocesses, whole plannings and thousands of generated calls: out of the quick loop.
pytestmark = pytest.mark.slow

# Programs that recurse for ever, each through another way Lisp re-enters evaluation.
ENDLESS = {
    "funcall-funcall": "(DEFUN F () (FUNCALL 'FUNCALL 'FUNCALL 'F)) (F)",
    "apply-apply": "(DEFUN F () (APPLY 'APPLY '(APPLY (F NIL)))) (F)",
    "apply": "(DEFUN F () (APPLY 'F NIL)) (F)",
    "mapcar-mapcar": "(DEFUN F (X) (MAPCAR 'MAPCAR (LIST 'F) '((1)))) (F 1)",
    "maplist": "(DEFUN F (X) (MAPLIST 'F '(1))) (F 1)",
    "apply-eval": "(DEFUN F () (APPLY 'EVAL '((F)))) (F)",
    "funcall-eval": "(DEFUN F () (FUNCALL 'EVAL '(F))) (F)",
    "method": "(ADD '(IF-NEEDED M (P ?X) (PROG () (RETURN (TRY-NEXT (FETCH '(P 1) PRESENT 'TO))))) 'TO) "
              "(TRY-NEXT (FETCH '(P 1) PRESENT 'TO))",
    "restriction": "(DEFUN PRED (X) (HERE '(Q (!R ?Y PRED)) PRESENT)) (ADD '(Q 1)) (PRED 1)",
}

RUN_AT_DEPTH = """
import sys
from interpreter.lisp.errors import HairryError
from interpreter.conniver import Interpreter
interp = Interpreter(max_depth=int(sys.argv[1]))
try:
    interp.eval_text(sys.argv[2], "deep.lisp")
except HairryError as e:
    print(e.message)
    sys.exit(70)
"""


def run_at_depth(depth, program):
    """Run `program` in a fresh Python with max_depth `depth`: (return code, output)."""
    p = subprocess.run([sys.executable, "-c", RUN_AT_DEPTH, str(depth), program],
                       capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout + p.stderr


@pytest.mark.parametrize("depth", [10000, 30000, 10**9])
@pytest.mark.parametrize("name", sorted(ENDLESS))
def test_recursion_through_builtins_is_the_depth_error_at_any_depth(name, depth):
    """Recursion through FUNCALL, APPLY, MAPCAR, EVAL, methods and restrictions ends in the depth error, never SIGSEGV."""
    status, out = run_at_depth(depth, ENDLESS[name])
    assert status == 70, (status, out[-500:])
    assert "evaluation too deep" in out and "Traceback" not in out, out[-500:]


def test_a_depth_beyond_the_c_stack_is_capped_and_the_message_says_so():
    """max_depth past what the C stack holds is lowered to it; the error names both numbers."""
    interp = Interpreter(max_depth=10**9)
    cap = deepest_safe_depth()
    assert interp.max_depth == cap < 10**9
    status, out = run_at_depth(10**9, ENDLESS["apply"])
    assert f"limit {cap}, the most the C stack holds; 1000000000 asked" in out, out
    assert Interpreter(max_depth=50).max_depth == 50


def test_funcall_chains_count_towards_max_depth():
    """Each FUNCALL / APPLY of a function is one level: a chain of builtins alone reaches the limit."""
    interp = Interpreter(max_depth=40)
    interp.eval_text("(DEFUN F (N) (IF (ZEROP N) 'DONE (FUNCALL 'FUNCALL 'FUNCALL 'F (1- N))))")
    assert interp.eval_text("(F 5)") == "DONE"
    with pytest.raises(HairryErrorType) as e:
        interp.eval_text("(F 20)")
    assert "evaluation too deep (limit 40)" in e.value.message


# ---------------------------------------------------------------- bounded error messages

SHARED_AND_LOOPED = ("(SETQ A 1) (DO ((I 0 (1+ I))) ((= I 40)) (SETQ A (LIST A A)))"
                     " (SETQ C (LIST 1 2)) (RPLACD (CDR C) C) (SETQ K (LIST 1 2)) (RPLACA K K)")


def error_message(interp, text):
    """The formatted error `text` raises."""
    with pytest.raises(HairryErrorType) as e:
        interp.eval_text(text, "msg.lisp")
    return e.value.format(interp.sources)


@pytest.mark.parametrize("form, shown", [
    ("(ERROR A)", "((((((((((((((((((((((((((((((((((((((((1 1) (1 1))"),
    ("(ERROR A C)", "..."),
    ("(ERROR C)", "(1 2 . #<CIRCULAR>)"),
    ("(ERROR 'TROUBLE K)", "TROUBLE (#<CIRCULAR> 2)"),
    ("(ADD '(P 1) C)", "(1 2 . #<CIRCULAR>) is not a context"),
    ("(HERE '(P 1) K)", "(#<CIRCULAR> 2) is not a context"),
    ("(FACTS C)", "(1 2 . #<CIRCULAR>)"),
    ("(REMOVE '(P 1) A)", "((((((((((((((((((((((((((((((((((((((((1 1) (1 1))"),
    ("(ADD '(P 1) A)", "is not a context"),
])
def test_error_messages_print_looped_and_shared_data_bounded(form, shown):
    """Every error message prints its data with one bounded printer: #<CIRCULAR> at a loop, ... past its size."""
    interp = Interpreter()
    interp.eval_text(SHARED_AND_LOOPED)
    message = error_message(interp, form)
    assert shown in message and len(message) < 3000, message[:3000]


def test_the_bounded_printer_cuts_long_deep_looped_and_shared_data():
    """printer.show: at most `limit` characters, `...` where cut; a Cons's Python repr stays short too."""
    from interpreter.lisp.data import Cons, from_iter
    from interpreter.lisp.printer import show

    deep = None
    for _ in range(100_000):
        deep = Cons(deep, None)
    shared = Cons(1, None)
    for _ in range(60):
        shared = Cons(shared, Cons(shared, None))
    long = from_iter(range(1_000_000))
    for x in (deep, shared, long):
        text = show(x)
        assert len(text) <= 80 and text.endswith("..."), text
        assert len(repr(x)) <= 80
    assert show(from_iter([1, 2])) == "(1 2)" and show("a b", readable=False) == "a b"


# ---------------------------------------------------------------- work inside builtins counts as steps

WALKS = [
    "(LENGTH L)", "(EQUAL L M)", "(MEMBER 'Z L)", "(MEMQ 'Z L)", "(ASSOC 'Z P)", "(ASSQ 'Z P)",
    "(NTH 49999 L)", "(NTHCDR 49999 L)", "(LAST L)", "(DELETE 'Z L)", "(DELQ 'Z L)",
    "(APPLY 'LIST L)", "(MAPC 'ATOM L)", "(MAPCAR 'ATOM L)", "(MAPLIST 'ATOM L)", "(REVERSE L)",
    "(APPEND L NIL)", "(SUBST 'Y 'Z L)", "(COPY L)", "(NCONC L NIL)", "(MEMBER M (LIST L L L))",
]


@pytest.mark.parametrize("walk", WALKS)
def test_a_loop_over_a_walking_builtin_stops_at_the_step_limit(walk):
    """Each builtin that walks a list counts the cells walked: 200 walks of 50,000 cells pass 1,000,000 steps."""
    interp = Interpreter(max_steps=1_000_000)
    interp.eval_text("(SETQ L NIL) (SETQ P NIL)"
                     " (DO ((I 0 (1+ I))) ((= I 2000)) (SETQ L (CONS 1 L)) (SETQ P (CONS (CONS 1 I) P)))")
    interp.max_steps = None
    interp.eval_text("(SETQ L (APPLY 'APPEND (MAPCAR (FUNCTION (LAMBDA (X) L)) (NTHCDR 1975 L))))"
                     " (SETQ M (COPY L)) (SETQ P (APPLY 'APPEND (MAPCAR (FUNCTION (LAMBDA (X) P)) (NTHCDR 1975 P))))")
    interp.max_steps = 1_000_000
    assert interp.eval_text("(LENGTH L)") == 50_000
    with pytest.raises(HairryErrorType) as e:
        interp.eval_text(f"(DO ((I 0 (1+ I))) ((= I 200)) {walk})")
    assert "evaluation step limit of 1000000 reached" in e.value.message


def test_nthcdr_of_a_huge_count_on_a_circular_list_stops():
    """NTHCDR counts its CDRs in chunks: 10**18 of them round a loop end at the step limit."""
    interp = Interpreter(max_steps=1_000_000)
    interp.eval_text("(SETQ C (LIST 1 2)) (RPLACD (CDR C) C)")
    with pytest.raises(HairryErrorType) as e:
        interp.eval_text("(NTHCDR 1000000000000000000 C)")
    assert "evaluation step limit" in e.value.message
    assert interp.eval_text("(NTHCDR 1000000000000000000 '(1 2))") is None


def test_short_walks_cost_only_their_own_step():
    """A walk of up to FREE_CELLS cells is not charged: (LENGTH '(1 2 3)) is one step."""
    interp = Interpreter(max_steps=3)
    assert interp.eval_text("(LENGTH '(1 2 3 4 5 6 7 8 9 10))") == 10


# ---------------------------------------------------------------- malformed special forms

import io
import itertools
import re

PARTS = ["1", "X", "NIL", '"s"', "(X . 1)", "((1 . 2))", "(1 2)", "((X 1) . 2)", "(X (Y . 3))", "(QUOTE . 1)"]
PYTHON_NAMES = re.compile(r"\b(\w+Error|Exception|Traceback|internal error)\b")


def malformed_forms(name):
    """Forms of special form `name` built from odd parts, proper and dotted."""
    for n in range(3):
        for parts in itertools.product(PARTS, repeat=n):
            body = " ".join(parts)
            yield f"({name} {body})"
            for tail in ("1", "X"):
                yield f"({name} {body} . {tail})"


def test_every_special_form_malformed_is_a_lisp_error():
    """Every special form of the table, with dotted bodies and odd parts, gives a value or a positioned Lisp error."""
    names = sorted(Interpreter().specials)
    assert {"DEFUN", "PROG", "DO", "COND", "LET", "SETQ", "LAMBDA", "ERRSET"} <= set(names)
    tried = 0
    for name in names:
        interp = Interpreter(max_depth=200, max_steps=20_000, out=io.StringIO())
        for text in malformed_forms(name):
            tried += 1
            try:
                interp.eval_text(text, "bad.lisp")
            except HairryErrorType as e:
                message = e.format(interp.sources)
                assert not PYTHON_NAMES.search(message), (text, message)
                assert e.pos is not None, (text, message)
    assert tried > 5_000


def test_a_dotted_defun_names_the_shape():
    """(DEFUN F (X) . 1) is a malformed DEFUN, positioned, with DEFUN's shape."""
    interp = Interpreter()
    message = error_message(interp, "(DEFUN F (X) . 1)")
    assert message.startswith("msg.lisp:1:1: malformed DEFUN (a dotted form); its shape is (DEFUN name params body ...)")


# ---------------------------------------------------------------- method results the planner reads

import os

from interpreter.cli.main import main

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_DOMAIN = [os.path.join(ROOT, "domains", f) for f in ("boxes-and-rooms.lisp", "thesis-floor-plan.lisp")]
WORLD = os.path.join(ROOT, "domains", "worlds", "d4-11-open.lisp")

BAD_METHODS = {
    "rank": ("(ADD '(IF-NEEDED RANK-ZZ (INROOM BOX3 ?) FOO) 'RANK)",
             "extra.lisp:1:7: RANK method RANK-ZZ gives FOO: a rank must be a number from 1 to 5"),
    "rank-code": ("(ADD '(IF-NEEDED RANK-ZZ (INROOM BOX3 ?) (PLUS 1 2)) 'RANK)",
                  "extra.lisp:1:7: RANK method RANK-ZZ gives (PLUS 1 2): a rank must be a number"),
    "denied": ("(ADD '(IF-NEEDED DENIED-ZZ (STATE ?D OPEN) (PROG () (RETURN 7))) 'DENIED)",
               "extra.lisp:1:7: DENIED method DENIED-ZZ gives 7: it must give a list of facts, each a list"),
    "denied-atoms": ("(ADD '(IF-NEEDED DENIED-ZZ (STATE ?D OPEN) (LIST 'A 'B)) 'DENIED)",
                     "DENIED method DENIED-ZZ gives (A B): it must give a list of facts"),
    "initial": ("(ADD 5 INITIAL)", "extra.lisp:1:1: ADD: a database item must be a list, not 5 in (ADD 5 INITIAL)"),
}


@pytest.mark.parametrize("name", sorted(BAD_METHODS))
@pytest.mark.parametrize("command", ["plan", "solve"])
def test_a_method_result_the_planner_cannot_use_is_a_lisp_error(tmp_path, capsys, name, command):
    """A RANK that is no number, a DENIED that gives no list of facts, a fact that is no list: exit 70, named."""
    text, expected = BAD_METHODS[name]
    (tmp_path / "extra.lisp").write_text(text + "\n")
    argv = [command]
    for f in DEFAULT_DOMAIN + [str(tmp_path / "extra.lisp")]:
        argv += ["--domain", f]
    if command == "solve":
        argv += ["--world", WORLD]
    status = main(argv + ["(inroom box3 r5)"])
    err = capsys.readouterr().err
    if command == "plan" and name.startswith("denied"):
        assert status == 0, err  # planning asks no question: DENIED is read while executing
        return
    assert status == 70, err
    assert expected in err and "internal error" not in err and "Traceback" not in err, err


@pytest.mark.parametrize("call", ["(HERE (LIST 'P (LIST A 'Y)) INITIAL)", "(FETCH (LIST 'P (LIST A 'Y)))",
                                  "(PRESENT (LIST 'P (LIST A 'Y)))", "(GETALL (LIST 'P (LIST A 'Y)))",
                                  "(FETCH (LIST 'P (LIST A '?Y)))", "(!= (LIST 'P (LIST A '?Y)))"])
def test_a_search_with_a_pattern_that_shares_its_parts_is_bounded(call):
    """A pattern of 2**30 leaves as a tree, against a fact of the same parts: a value, or the step limit."""
    interp = Interpreter(max_steps=200_000)
    interp.eval_text("(SETQ A 'X) (DO ((I 0 (1+ I))) ((= I 30)) (SETQ A (LIST A A)))"
                     " (ADD (LIST 'P (LIST A A)) INITIAL)")
    try:
        interp.eval_text(call)
    except HairryErrorType as e:
        assert "evaluation step limit of 200000 reached" in e.message
