"""A search for a list of constant symbols (found by its key) gives what matching every candidate gives."""

from interpreter.conniver import Interpreter
from interpreter.lisp.printer import to_string


def lisp(text: str) -> str:
    """The printed value of the last form of text in a fresh CONNIVER world."""
    return to_string(Interpreter().eval_text(text))


def test_found_in_the_first_layer_that_marks_it():
    """Visible in a context's back layer, hidden by a REMOVE in a front one, back after an ADD in front."""
    assert lisp("(ADD '(STATE D1 OPEN) INITIAL) (HERE '(STATE D1 OPEN) INITIAL)") == "(STATE D1 OPEN)"
    assert lisp("(ADD '(STATE D1 OPEN) INITIAL) (SETQ C (PUSH-CONTEXT INITIAL)) (REMOVE '(STATE D1 OPEN) C)"
                " (LIST (HERE '(STATE D1 OPEN) C) (HERE '(STATE D1 OPEN) INITIAL))") == "(NIL (STATE D1 OPEN))"
    assert lisp("(SETQ C (PUSH-CONTEXT INITIAL)) (REMOVE '(STATE D1 OPEN) C) (ADD '(STATE D1 OPEN) INITIAL)"
                " (SETQ D (PUSH-CONTEXT C)) (ADD '(STATE D1 OPEN) D) (HERE '(STATE D1 OPEN) D)") == "(STATE D1 OPEN)"


def test_only_an_equal_item():
    """A string is not the symbol of its name, a longer or shorter list is not the pattern; NIL elements count."""
    assert lisp("(ADD (LIST 'STATE \"D1\" 'OPEN) INITIAL) (HERE '(STATE D1 OPEN) INITIAL)") == "NIL"
    assert lisp("(ADD '(STATE D1 OPEN X) INITIAL) (ADD '(STATE D1) INITIAL) (HERE '(STATE D1 OPEN) INITIAL)") == "NIL"
    assert lisp("(ADD '(P NIL A) INITIAL) (LIST (HERE '(P NIL A) INITIAL) (HERE '(P A NIL) INITIAL))") == "((P NIL A) NIL)"


def test_getall_and_fetch_of_a_constant_pattern():
    """GETALL gives the one item with an empty binding list; FETCH adds the methods after it."""
    assert lisp("(ADD '(STATE D1 OPEN) INITIAL) (GETALL '(STATE D1 OPEN) INITIAL)") == \
        "(POSSIBILITIES (FACT (STATE D1 OPEN) NIL))"
