"""Dynamic scope, the Python API of the contract, plist providers, LOAD, the CONNIVER hook."""

import os

import pytest

from conftest import error_of, run
from interpreter.lisp.data import Cons, Symbol, lisp_list
from interpreter.lisp.errors import LispRuntimeError

# ============================================================ dynamic scope

SCOPE = [
    # a function reads a variable its caller bound
    ("(DEFUN SHOW () ROOM) (DEFUN VISIT (ROOM) (SHOW)) (VISIT 'R1)", "R1"),
    # ... and its caller's binding is undone on return
    ("(SETQ ROOM 'HALL) (DEFUN SHOW () ROOM) (DEFUN VISIT (ROOM) (SHOW)) (VISIT 'R1) (SHOW)", "HALL"),
    # a SETQ in the callee changes the caller's binding, not the global one
    ("(SETQ N 0) (DEFUN BUMP () (SETQ N (ADD1 N))) (DEFUN OUTER (N) (BUMP) (BUMP) N) (LIST (OUTER 10) N)", "(12 0)"),
    # PROG and LET variables are dynamic too
    ("(DEFUN PEEK () V) (PROG (V) (SETQ V 'P) (RETURN (PEEK)))", "P"),
    ("(DEFUN PEEK () V) (LET ((V 'L)) (PEEK))", "L"),
    ("(DEFUN PEEK () V) (DO ((V 0 (ADD1 V)) (ACC NIL (CONS (PEEK) ACC))) ((= V 3) ACC))", "(2 1 0)"),
    # MAPCAR's function sees the variables bound around the MAPCAR
    ("(DEFUN SCALE (L K) (MAPCAR '(LAMBDA (X) (TIMES K X)) L)) (SCALE '(1 2) 10)", "(10 20)"),
    # recursion shadows and restores the same name
    ("(DEFUN DEPTH (N) (COND ((ZEROP N) NIL) (T (DEPTH (SUB1 N)) N))) (DEPTH 3)", "3"),
]


@pytest.mark.parametrize("source,expected", SCOPE, ids=[s[0][:50] for s in SCOPE])
def test_dynamic_scope(interp, source, expected):
    """MACLISP's dynamic scoping, shallow-bound."""
    assert run(interp, source) == expected


def test_bindings_context_manager(interp):
    """interp.bindings binds for the with-block; pattern variables ?X / =?X read X."""
    interp.setq("X", "GLOBAL")
    with interp.bindings({"X": Symbol("BOX1"), Symbol("Y"): 2}):
        assert run(interp, "(LIST X ?X =?X Y)") == "(BOX1 BOX1 BOX1 2)"
        assert interp.lookup("?X") == "BOX1"
    assert interp.lookup("X") == "GLOBAL"
    with pytest.raises(LispRuntimeError, match="unbound variable Y"):
        interp.lookup("Y")


def test_bindings_restore_on_exception(interp):
    """The save stack unwinds when the block raises."""
    with pytest.raises(KeyError):
        with interp.bindings({"Z": 1}):
            raise KeyError
    assert not interp.boundp("Z")


def test_lone_question_mark_is_its_own_variable(interp):
    """A lone `?` is not a pattern variable."""
    assert "unbound variable ?" in error_of(interp, "(LIST ?)").message


def test_unbound_pattern_variable_names_the_bare_variable(interp):
    """An unbound ?X reports X."""
    assert "unbound variable X in (LIST ?X)" in error_of(interp, "(LIST ?X)").message


# ============================================================ the Python API


def test_eval_apply_lookup_setq(interp):
    """eval, apply (symbol, builtin, Lambda, LAMBDA list), lookup, setq."""
    assert interp.eval(lisp_list(Symbol("PLUS"), 1, 2)) == 3
    assert interp.apply(Symbol("LIST"), [1, 2]) == lisp_list(1, 2)
    assert interp.apply(interp.functions["CONS"], [1, 2]) == Cons(1, 2)
    lam = lisp_list(Symbol("LAMBDA"), lisp_list(Symbol("X")), lisp_list(Symbol("ADD1"), Symbol("X")))
    assert interp.apply(lam, [4]) == 5
    interp.eval_text("(DEFUN F (A B) (LIST B A))")
    assert interp.apply(interp.functions["F"], [1, 2]) == lisp_list(2, 1)
    interp.setq("Q", 7)
    assert interp.lookup(Symbol("Q")) == 7
    assert interp.eval_text("(SETQ R 1) (PLUS Q R)") == 8


def test_apply_arity_error(interp):
    """apply checks the argument count too."""
    with pytest.raises(LispRuntimeError, match="CAR takes 1 argument, given 0"):
        interp.apply(Symbol("CAR"), [])


def test_defprimitive_and_defspecial(interp):
    """Other layers add primitives and special forms through the contract's two calls."""
    interp.defprimitive("DOUBLE", lambda i, x: x * 2, nargs=(1, 1))
    interp.defspecial("QUOTE-BOTH", lambda i, form: lisp_list(form.cdr.car, form.cdr.cdr.car))
    assert run(interp, "(DOUBLE 21)") == "42"
    assert run(interp, "(QUOTE-BOTH A B)") == "(A B)"
    assert "DOUBLE takes 1 argument, given 2" in error_of(interp, "(DOUBLE 1 2)").message


def test_get_putprop_remprop_api(interp):
    """The property-list calls of the contract (MACLISP argument order for putprop)."""
    b = Symbol("BOX1")
    assert interp.putprop(b, Symbol("ROOM1"), Symbol("INROOM")) == "ROOM1"
    assert interp.get(b, "INROOM") == "ROOM1"
    assert run(interp, "(GET 'BOX1 'INROOM)") == "ROOM1"
    assert interp.remprop(b, "INROOM") == "T"
    assert interp.get(b, "INROOM") is None


def test_plist_provider_gives_frames_their_own_plist(interp):
    """A provider can give some symbols (frame names) a plist of their own."""
    frames = {"MG1": {}}
    interp.add_plist_provider(lambda s: frames.get(s) if isinstance(s, str) else None)
    run(interp, "(PUTPROP 'MG1 '(INROOM BOX1 R2) 'GOAL) (PUTPROP 'OTHER 1 'P)")
    assert frames["MG1"] == {"GOAL": lisp_list(Symbol("INROOM"), Symbol("BOX1"), Symbol("R2"))}
    assert run(interp, "(LIST (GET 'MG1 'GOAL) (GET 'OTHER 'P))") == "((INROOM BOX1 R2) 1)"
    assert run(interp, "(REMPROP 'MG1 'GOAL) (GET 'MG1 'GOAL)") == "NIL"


def test_gensym_counter_is_per_interpreter(interp):
    """Each Lisp world counts its own gensyms."""
    from interpreter.lisp.evaluator import Interpreter

    other = Interpreter()
    assert run(interp, "(GENSYM)") == "G0001"
    assert run(other, "(GENSYM)") == "G0001"


def test_functions_print_as_objects(interp):
    """Builtins, special forms and lambdas print as #<KIND name>."""
    assert run(interp, "(DEFUN F (X) X) (LIST (FUNCTION (LAMBDA (X) X)))") == "(#<EXPR LAMBDA>)"
    from interpreter.lisp.printer import to_string

    assert to_string(interp.functions["CAR"]) == "#<SUBR CAR>"
    assert to_string(interp.functions["F"]) == "#<EXPR F>"
    assert to_string(interp.specials["COND"]) == "#<FSUBR COND>"


def test_the_conniver_layer_installs_itself_above_the_bare_lisp():
    """conniver.Interpreter() has the CONNIVER database (interp.db) and primitives; the evaluator's is the bare Lisp."""
    from interpreter.conniver import Interpreter
    from interpreter.lisp.evaluator import Interpreter as LispInterpreter

    world, bare = Interpreter(), LispInterpreter()
    assert hasattr(world, "db") and "FETCH" in world.functions
    assert not hasattr(bare, "db") and "FETCH" not in bare.functions


# ============================================================ LOAD


def test_load_resolves_relative_to_the_loading_file(interp, tmp_path, monkeypatch):
    """A LOAD inside a file resolves against that file's directory; at top level, the cwd."""
    sub = tmp_path / "sub"
    sub.mkdir()
    (tmp_path / "main.lisp").write_text('(SETQ TRAIL (LIST \'MAIN))\n(LOAD "sub/a.lisp")\n')
    (sub / "a.lisp").write_text('(SETQ TRAIL (CONS \'A TRAIL))\n(LOAD "b.lisp")\n')
    (sub / "b.lisp").write_text("(SETQ TRAIL (CONS 'B TRAIL))\n(DEFUN FROM-B () 'HELLO)\n")
    monkeypatch.chdir(tmp_path)
    assert run(interp, '(LOAD "main.lisp")', "<stdin>") == "T"
    assert run(interp, "(LIST TRAIL (FROM-B))") == "((B A MAIN) HELLO)"
    # the path is the file's, not the cwd's: from elsewhere, main.lisp's own LOAD still works
    monkeypatch.chdir(sub)
    assert interp.load(str(tmp_path / "main.lisp")) == "T"


def test_load_via_eval_text_of_a_real_file(interp, tmp_path):
    """eval_text under a real file name resolves LOADs against that file's directory."""
    (tmp_path / "lib.lisp").write_text("(SETQ LOADED 'YES)")
    main = tmp_path / "main.lisp"
    main.write_text('(LOAD "lib.lisp") LOADED')
    assert to_s(interp.eval_text(main.read_text(), str(main))) == "YES"


def to_s(x):
    """PRIN1 form."""
    from interpreter.lisp.printer import to_string

    return to_string(x)


def test_load_errors_point_into_the_loaded_file(interp, tmp_path):
    """A run-time error in a loaded file shows that file's position and line."""
    (tmp_path / "bad.lisp").write_text(";; a comment\n(SETQ A 1)\n(CAR A)\n")
    # The sandbox lets LOAD reach a directory outside the project only when allowed,
    # as the command line allows the directories of the files it names.
    interp.allowed_roots.append(str(tmp_path))
    err = error_of(interp, f'(LOAD "{tmp_path / "bad.lisp"}")')
    assert err.pos.file.endswith("bad.lisp") and (err.pos.line, err.pos.col) == (3, 1)
    assert "  (CAR A)\n  ^" in err.format(interp.sources)


def test_load_refuses_other_files(interp, tmp_path):
    """LOAD is the only way to the file system, and only for .lisp files."""
    (tmp_path / "evil.py").write_text("print('no')")
    assert "only loads .lisp files" in error_of(interp, f'(LOAD "{tmp_path / "evil.py"}")').message


# ============================================================ the thesis


FIGURE_6_2_STYLE = """
;; In the manner of Appendix III: a PROG with SETQ pairs, COND, ASSQ, MEMQ, DO.
(DEFUN DOORS-OPENING-INTO (ROOM FACTS)
  (DO ((POSS FACTS (CDR POSS)) (LIST))
      ((NULL POSS) LIST)
      (COND ((AND (EQ (CAAR POSS) 'OPEN-INTO) (EQ (CADDAR POSS) ROOM))
             (SETQ LIST (CONS (CADAR POSS) LIST))))))

(DEFUN CHECK-DOOR (DOOR FACTS)
  (PROG (X STATE)
    (SETQ X (ASSQ DOOR (CDR (ASSQ 'STATES FACTS))) STATE (CDR X))
    (COND ((MEMQ STATE '(OPEN CLOSED)) (RETURN NIL)))
    (RETURN (LIST 'CONCLUSIVE (DOORS-OPENING-INTO 'R1 (CDR (ASSQ 'GEOMETRY FACTS)))))))

(SETQ WORLD '((STATES (D1 . OPEN) (D2))
              (GEOMETRY (OPEN-INTO D1 R1) (OPEN-INTO D2 R1) (OPEN-INTO D3 R2))))
(LIST (CHECK-DOOR 'D1 WORLD) (CHECK-DOOR 'D2 WORLD))
"""


def test_thesis_style_code_runs(interp):
    """Code in the style of the thesis's Figure 6-2 / Appendix III runs in the bare language."""
    assert run(interp, FIGURE_6_2_STYLE) == "(NIL (CONCLUSIVE (D2 D1)))"
