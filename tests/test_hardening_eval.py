"""The evaluator's bounds: nesting through builtins, work inside builtins, error messages, malformed forms.

A crash of the C stack cannot be caught in-process: the nesting tests run each
program in a fresh Python, where a SIGSEGV shows as a negative return code.
"""

import subprocess
import sys

import pytest

from interpreter.errors import HairryError as HairryErrorType
from interpreter.evaluator import Interpreter, deepest_safe_depth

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
from interpreter.errors import HairryError
from interpreter.evaluator import Interpreter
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
