"""The CONNIVER primitives from Lisp: the thesis's own examples (6-29..6-32, Figure 6-2 U-II)."""

import pytest

from interpreter.lisp.errors import LispRuntimeError


def test_thesis_6_29_to_6_32(lisp):
    lisp("(SETQ THEN (PUSH-CONTEXT INITIAL))")
    lisp("(ADD '(JOHN IS AT HOME) THEN)")                   # (6-29): THEN contains the fact
    lisp("(SETQ NOW (PUSH-CONTEXT THEN))")                  # (6-30)
    lisp("(REMOVE '(JOHN IS AT HOME) NOW)")                 # (6-31)
    lisp("(ADD '(JOHN IS AT WORK) NOW)")                    # (6-32)
    assert lisp("(HERE '(JOHN IS AT ?WHERE) NOW)") == "(JOHN IS AT WORK)"
    assert lisp("?WHERE") == "WORK"
    assert lisp("(HERE '(JOHN IS AT ?WHERE) THEN)") == "(JOHN IS AT HOME)"
    assert lisp("?WHERE") == "HOME"
    assert lisp("(LIST (HERE '(JOHN IS AT HOME) NOW) (HERE '(JOHN IS AT WORK) THEN))") == "(NIL NIL)"


PRIMS = [
    # setup, expression, printed result
    ("", "(LIST (CONTEXTP INITIAL) (CONTEXTP PRESENT) (CONTEXTP 'INITIAL))", "(T T NIL)"),
    ("", "(EQ (CONTEXT 'INITIAL) INITIAL)", "T"),
    ("", "INITIAL", "#<CONTEXT INITIAL>"),
    ("", "(CONTEXT-LAYERS (PUSH-CONTEXT (PUSH-CONTEXT INITIAL)))", "3"),
    ("(SETQ C (PUSH-CONTEXT INITIAL)) (ADD '(P 1) C)", "(CONTEXT-LAYERS (POP-CONTEXT C))", "1"),
    ("(SETQ C (PUSH-CONTEXT INITIAL)) (ADD '(P 1) C)", "(HERE '(P ?X) (POP-CONTEXT C))", "NIL"),
    ("(ADD '(P 1) INITIAL) (SETQ C (PUSH-CONTEXT INITIAL)) (INSERT-LAYER C 1)",
     "(LIST (CONTEXT-LAYERS C) (HERE '(P ?X) C))", "(3 (P 1))"),
    ("(NAME-CONTEXT 'THEN (PUSH-CONTEXT INITIAL))", "(CONTEXT 'THEN)", "#<CONTEXT THEN>"),
    ("(ADD '(P 1) INITIAL) (ADD '(P 2) INITIAL)", "(FACTS INITIAL)", "((P 1) (P 2))"),
    ("(ADD '(P 1) PRESENT)", "(LIST (HERE '(P ?X)) (FACTS))", "((P 1) ((P 1)))"),   # ctx defaults to PRESENT
    ("(ADD '(P 1) INITIAL)", "(ADD '(P 1) INITIAL)", "(P 1)"),
    ("(ADD '(P 1) INITIAL)", "(LIST (REMOVE '(P 1) INITIAL) (REMOVE '(P 1) INITIAL))", "((P 1) NIL)"),
    ("(ADD '(STATE D1 OPEN) PRESENT)", "(LIST (PRESENT '(STATE D1 ?S) PRESENT) ?S)", "((STATE D1 OPEN) OPEN)"),
    ("(ADD '(OPEN-INTO D1 R1) INITIAL) (ADD '(OPEN-INTO D2 R1) INITIAL) (ADD '(OPEN-INTO D3 R2) INITIAL)",
     "(GETALL '(OPEN-INTO ?D R1) INITIAL)",
     "(POSSIBILITIES (FACT (OPEN-INTO D1 R1) ((?D . D1))) (FACT (OPEN-INTO D2 R1) ((?D . D2))))"),
    ("", "(GETALL '(OPEN-INTO ?D R1) INITIAL)", "(POSSIBILITIES)"),
    # Appendix III's loop over GETALL: (CDR (ASSQ '?D (CADDAR POSS))) reads each binding.
    ("(ADD '(OPEN-INTO D1 R1) INITIAL) (ADD '(OPEN-INTO D2 R1) INITIAL)",
     "(DO ((POSS (CDR (GETALL (LIST 'OPEN-INTO '?D 'R1) INITIAL)) (CDR POSS)) (LIST)) "
     "((NULL POSS) LIST) (SETQ LIST (CONS (CDR (ASSQ '?D (CADDAR POSS))) LIST)))", "(D2 D1)"),
    ("(SETQ URX 'R1 URY 'R2)", "(!= '(CONCLUSIVE (=?URX =?URY) ?Z))", "(CONCLUSIVE (R1 R2) ?Z)"),
    ("(SETQ D 'D7)", "(HERE '(STATE =?D ?S) INITIAL)", "NIL"),
    ("(ADD '(STATE D7 OPEN) INITIAL) (SETQ D 'D7)", "(LIST (HERE '(STATE =?D ?S) INITIAL) ?S)",
     "((STATE D7 OPEN) OPEN)"),
]


@pytest.mark.parametrize("setup,expr,expected", PRIMS)
def test_primitive(lisp, setup, expr, expected):
    if setup:
        lisp(setup)
    assert lisp(expr) == expected


def test_fetch_try_next_facts_then_methods(lisp):
    lisp("(ADD '(STATE D1 CLOSED) INITIAL)")
    lisp("(ADD '(IF-NEEDED TO-SDO (STATE ?DX OPEN) ((?RX) (ACTION (OPEN =?DX)))) 'TO)")
    lisp("(ADD '(IF-NEEDED U-X (STATE ?UDX ?US) (PROG () (RETURN (LIST 'RAN ?UDX ?US)))) 'UNKNOWN)")
    lisp("(SETQ P (FETCH '(STATE D1 ?S) INITIAL))")
    assert lisp("(LENGTH P)") == "4"
    assert lisp("(CAR (CADDDR P))") == "METHOD"
    assert lisp("(LIST (TRY-NEXT P) ?S)") == "((STATE D1 CLOSED) CLOSED)"
    assert lisp("(LIST (TRY-NEXT P) ?S)") == "(((?RX) (ACTION (OPEN D1))) OPEN)"
    assert lisp("(TRY-NEXT P)") == "(RAN D1 NIL)"
    assert lisp("(LIST (TRY-NEXT P) P)") == "(NIL (POSSIBILITIES))"
    # Only one class: the UNKNOWN theorem alone; the list is editable (drop the fact entry).
    lisp("(SETQ P (FETCH '(STATE D1 ?S) INITIAL 'UNKNOWN))")
    lisp("(RPLACD P (CDDR P))")
    assert lisp("(TRY-NEXT P)") == "(RAN D1 NIL)"


def test_methods_and_method(lisp):
    lisp("(ADD '(IF-NEEDED M1 (P ?X) ((?X))) 'TO)")
    lisp("(ADD '(IF-NEEDED M2 (Q ?X) ((?X))) 'TO)")
    lisp("(ADD '(IF-NEEDED M3 (Q ?X) (PROG () (RETURN 1))) 'UNKNOWN)")
    assert lisp("(METHODS 'TO)") == "(M1 M2)"
    assert lisp("(METHODS 'UNKNOWN)") == "(M3)"
    assert lisp("(METHOD 'M1)") == "(IF-NEEDED M1 (P ?X) ((?X)))"
    assert lisp("(METHOD-CLASS 'M3)") == "UNKNOWN"
    assert lisp("(METHOD 'NONE)") == "NIL"


def test_if_added_and_if_removed(lisp):
    lisp("(SETQ LOG NIL)")
    lisp("(ADD '(IF-ADDED NOTE-IN (INROOM ?B ?R) (SETQ LOG (CONS (LIST 'IN ?B ?R) LOG))) 'DEMONS)")
    lisp("(ADD '(IF-REMOVED NOTE-OUT (INROOM ?B ?R) (SETQ LOG (CONS (LIST 'OUT ?B ?R) LOG))) 'DEMONS)")
    lisp("(ADD '(INROOM BOX1 R1) INITIAL)")
    lisp("(ADD '(INROOM BOX1 R1) INITIAL)")           # already there: no second demon run
    lisp("(ADD '(TYPE BOX1 OBJECT) INITIAL)")         # no demon for TYPE
    lisp("(REMOVE '(INROOM BOX1 R1) INITIAL)")
    lisp("(REMOVE '(INROOM BOX1 R1) INITIAL)")        # not visible: no demon
    assert lisp("LOG") == "((OUT BOX1 R1) (IN BOX1 R1))"
    assert lisp("(BOUNDP 'B)") == "NIL"               # the demon's variables did not leak


U_II = """
;; Figure 6-2 (thesis line 515), the unknown theorem U-II.  Scan repairs:
;;  - (ADD (IF-NEEDED   -> (ADD '(IF-NEEDED     (quote lost)
;;  - (LIST 'STATE ?UDX OPEN) / CLOSED -> 'OPEN / 'CLOSED   (quotes lost)
;;  - (HERE (STATE =?UDX ?US) PRESENT) -> (HERE '(STATE ...) PRESENT)   (quote lost)
;;  - ' (STATE, ' (OPEN, ' (CONCLUSIVE -> '(...   (OCR space after the quote)
;;  - UNKNOWN) -> 'UNKNOWN)   (quote lost)
(ADD '(IF-NEEDED U-II (STATE ?UDX ?USTATE)
        (PROG (X)
          (COND ((SETQ X (OR (PROTECTED? (LIST 'STATE ?UDX 'OPEN))
                             (PROTECTED? (LIST 'STATE ?UDX 'CLOSED))))
                 (RETURN X))
                ((OR (HERE '(STATE =?UDX ?US) PRESENT)
                     (HERE '(STATE =?UDX ?US) INITIAL))
                 (MEMQ ?US '(OPEN CLOSED))
                 (RETURN NIL)))
          (HERE '(CONNECTS =?UDX ?URX ?URY) INITIAL)
          (RETURN (!= '(CONCLUSIVE (=?URX =?URY))))))
     'UNKNOWN)
"""

U_II_SETUP = """
(SETQ PROTECTIONS NIL)
(DEFUN PROTECTED? (CONDITION)
  (COND ((MEMBER CONDITION PROTECTIONS) (LIST 'PROTECTED CONDITION 'MG1))))
(SETQ INITIAL (PUSH-CONTEXT INITIAL))
(SETQ PRESENT (PUSH-CONTEXT PRESENT))
(ADD '(CONNECTS D1 R1 R2) INITIAL)
(ADD '(CONNECTS D2 R2 R3) INITIAL)
(ADD '(STATE D2 CLOSED) INITIAL)
"""

U_II_CASES = [
    # extra setup, goal, expected answer of U-II
    ("", "(STATE D2 OPEN)", "NIL"),                                     # state known in INITIAL
    ("(ADD '(STATE D1 OPEN) PRESENT)", "(STATE D1 CLOSED)", "NIL"),      # state known in PRESENT
    ("", "(STATE D1 OPEN)", "(CONCLUSIVE (R1 R2))"),                      # unknown: observe in R1 or R2
    ("(SETQ PROTECTIONS '((STATE D1 CLOSED)))", "(STATE D1 OPEN)",
     "(PROTECTED (STATE D1 CLOSED) MG1)"),                                # protection result
    ("(SETQ PROTECTIONS '((STATE D2 OPEN)))", "(STATE D2 CLOSED)", "(PROTECTED (STATE D2 OPEN) MG1)"),
]


@pytest.mark.parametrize("extra,goal,expected", U_II_CASES)
def test_figure_6_2_u_ii(lisp, extra, goal, expected):
    lisp(U_II, "u-ii.lisp")
    lisp(U_II_SETUP)
    if extra:
        lisp(extra)
    lisp("(SETQ US 'GLOBAL-US URX 'GLOBAL-URX)")
    assert lisp(f"(TRY-NEXT (FETCH '{goal} PRESENT 'UNKNOWN))") == expected
    # HERE inside the body set ?US / ?URX: those were fresh bindings, the globals are intact.
    assert lisp("(LIST US URX (BOUNDP 'UDX))") == "(GLOBAL-US GLOBAL-URX NIL)"


def test_u_ii_is_code_and_filed_under_unknown(lisp):
    lisp(U_II)
    db = lisp.interp.db
    m = db.method("U-II")
    assert m.is_code(lisp.interp) and m.cls == "UNKNOWN"
    assert set(m.vars) == {"UDX", "USTATE", "US", "URX", "URY"}


def test_cgen_fval_get_putprop(lisp):
    assert lisp("(LIST (CGEN MG) (CGEN 'EX) (CGEN PCS) (CGEN A))") == "(MG1 EX2 PCS3 A4)"
    lisp("(PUTPROP 'PCS3 '((?RX . R5) (?RY . R6) (?BX . BOX3)) 'ALIST)")
    assert lisp("(LIST (FVAL '?RX 'PCS3) (FVAL '?RY 'PCS3) (FVAL '?NONE 'PCS3))") == "(R5 R6 NIL)"
    # Appendix III: (CDR (ASSQ '?BX (GET FRAME 'ALIST))) and (FVAL '?RX FRAME) with FRAME a variable.
    lisp("(SETQ FRAME 'PCS3)")
    assert lisp("(LIST (CDR (ASSQ '?BX (GET FRAME 'ALIST))) (FVAL '?RX FRAME))") == "(BOX3 R5)"
    assert lisp("(LIST (GET 'PCS3 'TYPE) (GET 'A4 'TYPE))") == "(PCS A)"
    lisp("(PUTPROP 'PCS3 'EX2 'PARENT) (PUTPROP 'A4 'PCS3 'PARENT)")
    assert lisp("(LIST (GET 'PCS3 'PARENT) (GET 'EX2 'PARTS) (GET 'PCS3 'PARTS))") == "(EX2 (PCS3) (A4))"
    lisp("(PUTPROP 'A4 'LOGIC 'ASSUMPTION-TYPE)")
    assert lisp("(GET 'A4 'ASSUMPTION-TYPE)") == "LOGIC"
    assert lisp("(LIST (FRAMEP 'A4) (FRAMEP 'A5) (SET-FVAL '?D 'D1 'A4) (FVAL '?D 'A4))") == "(T NIL D1 D1)"
    lisp("(PUTPROP 'PLAIN 1 'P)")                      # ordinary symbols keep ordinary plists
    assert lisp("(GET 'PLAIN 'P)") == "1"
    frames = lisp.interp.db.frames
    assert frames["PCS3"].parent is frames["EX2"] and frames["EX2"].parts == [frames["PCS3"]]
    assert frames["PCS3"].alist == {"RX": "R5", "RY": "R6", "BX": "BOX3"}
    lisp("(RESET-FRAMES)")
    assert lisp("(CGEN 'SC)") == "SC1"


ERRORS = [
    # source, message fragment, the text the caret points at (the offending form, else the call)
    ("(HERE '(A (!R 3 BOX?)) INITIAL)", "not a ?variable", "(!R 3"),
    ("(HERE '(A (!R)) INITIAL)", "wants 2 arguments", "(!R)"),
    ("(GETALL '(A (!R ?X)) INITIAL)", "wants 2 arguments", "(!R ?X)"),
    ("(HERE '(A B) 3)", "3 is not a context", "(HERE"),
    ("(ADD '(A B) 'NOWHERE)", "NOWHERE is not a context", "NOWHERE"),
    ("(REMOVE '(A B) '(NOT A CONTEXT))", "is not a context", "(NOT A"),
    ("(ADD '(IF-NEEDED M (P ?X) ((?X))) INITIAL)", "filed under no class", "(IF-NEEDED"),
    ("(ADD '(IF-NEEDED M (P ?X) ((?X))))", "filed under no class", "(IF-NEEDED"),
    ("(ADD '(IF-NEEDED M (P (!R ?X)) ((?X))) 'TO)", "wants 2 arguments", "(!R ?X"),
    ("(ADD '(IF-NEEDED (M) (P ?X) ((?X))) 'TO)", "is not a symbol", "(IF-NEEDED"),
    ("(ADD '(IF-NEEDED M) 'TO)", "malformed method", "(IF-NEEDED"),
    ("(TRY-NEXT '(NOT POSSIBILITIES))", "not a possibilities list", "(NOT POSS"),
    ("(TRY-NEXT '(POSSIBILITIES (WHAT)))", "bad possibility", "(WHAT)"),
    ("(FVAL '?X 'NOT-A-FRAME)", "not a frame", "NOT-A-FRAME"),
    ("(CGEN 3)", "not a symbol", "(CGEN"),
    ("(FETCH '(A ?X) INITIAL 3)", "class 3 is not a symbol", "(FETCH"),
    # A database item is a list (thesis 6.9: facts such as (JOHN IS AT WORK)).
    ("(ADD 5 INITIAL)", "a database item must be a list, not 5", "(ADD"),
    ("(ADD 'FOO)", "a database item must be a list, not FOO", "(ADD"),
    ("(ADD \"S\" INITIAL)", "a database item must be a list", "(ADD"),
    ("(ADD NIL INITIAL)", "a database item must be a list, not NIL", "(ADD"),
]


@pytest.mark.parametrize("src,fragment,at", ERRORS)
def test_positioned_errors(lisp, src, fragment, at):
    with pytest.raises(LispRuntimeError) as e:
        lisp(src, "err.lisp")
    assert fragment in e.value.message
    assert e.value.pos is not None and e.value.pos.file == "err.lisp"
    assert e.value.pos.col == src.index(at) + 1


def test_fetch_fills_a_goal_variable_tied_to_a_structure(lisp):
    # The method's ?X is bound after ?P is tied to (POS ?X 1): ?P still gets (POS 5 1).
    lisp("(ADD '(IF-NEEDED M-AT (AT (POS ?X 1) ?X) ((?X))) 'TO)")
    assert lisp("(CADDDR (CADR (FETCH '(AT ?P 5) INITIAL 'TO)))") == "((?P POS 5 1))"
    assert lisp("(LIST (TRY-NEXT (FETCH '(AT ?P 5) INITIAL 'TO)) ?P)") == "(((5)) (POS 5 1))"
