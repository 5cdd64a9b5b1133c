"""The sandbox and the limits: what Lisp code cannot reach, and how runaway input and code stop.

Lisp reaches the file system only through LOAD of .lisp files under the loading
file's directory, lib/, domains/ and Interpreter.allowed_roots (interpreter/lisp/sandbox.py).
It has no function that runs a command, opens a socket or writes a file, and no way
to a Python object's attributes.  Each attempt below is made from Lisp and refused
with a positioned Lisp error.  The limits (evaluation depth, evaluation steps, input
size) each have a default and a clear message when hit.
"""

import io
import os
import subprocess
import sys

import pytest

from interpreter.lisp.data import Cons, Symbol
from interpreter.lisp.errors import HairryError, LispRuntimeError, LispSyntaxError
from interpreter.lisp.evaluator import DEFAULT_MAX_DEPTH, DEFAULT_MAX_STEPS
from interpreter.lisp.runtime import Builtin, Lambda, LimitError
from interpreter.lisp.evaluator import Interpreter as LispInterpreter
from interpreter.conniver import Interpreter
from interpreter.lisp.paths import repo_root
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import DEFAULT_MAX_INPUT, read_all
from interpreter.lisp.repl import Repl

REPO = repo_root()


@pytest.fixture
def lisp():
    """A whole Lisp world, CONNIVER layer included (PRESENT, INITIAL, frames)."""
    return Interpreter()


def fails(interp, source, file="test.lisp"):
    """Evaluate `source`, which must fail with a Lisp error; return it."""
    with pytest.raises(HairryError) as info:
        interp.eval_text(source, file)
    err = info.value
    assert err.pos is not None, "every refusal is positioned"
    return err


def fails_with_each(interp, cases):
    """Each source of `cases` fails with an error whose message holds the text it maps to."""
    for source, message in cases.items():
        assert message in fails(interp, source).message, source


@pytest.fixture
def cwd_apart(tmp_path, monkeypatch):
    """The cwd (a root at top level) moved to a directory of its own, so that tmp_path is outside every root."""
    # Run from /tmp, the cwd would hold tmp_path and every file there would be loadable.
    here = tmp_path / "cwd"
    here.mkdir()
    monkeypatch.chdir(here)


def lisp_string(path) -> str:
    """A Lisp string literal naming `path`."""
    return '"' + str(path).replace("\\", "\\\\").replace('"', '\\"') + '"'


# ============================================================ LOAD: only .lisp files, only under the roots


def test_load_of_etc_passwd_is_refused(lisp):
    """Not a .lisp file: refused before the file system is looked at."""
    err = fails(lisp, '(LOAD "/etc/passwd")')
    assert "LOAD only loads .lisp files, not '/etc/passwd'" in err.message
    assert (err.pos.line, err.pos.col) == (1, 1)


def test_load_of_an_absolute_lisp_path_elsewhere_is_refused(lisp, tmp_path, cwd_apart):
    """An absolute path outside the roots is refused, whether or not the file exists."""
    (tmp_path / "elsewhere.lisp").write_text("(SETQ REACHED T)")
    for path in (tmp_path / "elsewhere.lisp", "/etc/passwd.lisp"):
        err = fails(lisp, f"(LOAD {lisp_string(path)})")
        assert "LOAD refuses" in err.message and "outside the directories Lisp may load from" in err.message
    assert not lisp.boundp("REACHED")


def test_load_escaping_with_dot_dot_is_refused(lisp, tmp_path):
    """`..` out of the loading file's directory (and out of lib/ and domains/) is refused."""
    (tmp_path / "x.lisp").write_text("(SETQ REACHED T)")
    inner = tmp_path / "a" / "b"
    inner.mkdir(parents=True)
    main = inner / "main.lisp"
    main.write_text('(LOAD "../../x.lisp")\n')
    with pytest.raises(LispRuntimeError) as info:
        lisp.load(str(main))
    err = info.value
    assert "LOAD refuses '../../x.lisp'" in err.message
    assert err.pos.file == str(main) and (err.pos.line, err.pos.col) == (1, 1)
    assert not lisp.boundp("REACHED")


def test_load_of_a_python_file_is_refused(lisp, tmp_path):
    """A .py file, by absolute path or beside the loading file, is never read."""
    (tmp_path / "evil.py").write_text("import os\nos.system('touch /tmp/hairry-owned')\n")
    main = tmp_path / "main.lisp"
    main.write_text('(LOAD "evil.py")')
    with pytest.raises(LispRuntimeError, match="LOAD only loads .lisp files, not 'evil.py'"):
        lisp.load(str(main))
    assert "only loads .lisp files" in fails(lisp, f"(LOAD {lisp_string(tmp_path / 'evil.py')})").message


def test_load_through_a_symlink_out_of_the_roots_is_refused(lisp, tmp_path):
    """Symlinks are resolved (os.path.realpath) before the check."""
    outside = tmp_path / "outside"
    inside = tmp_path / "inside"
    outside.mkdir()
    inside.mkdir()
    (outside / "secret.lisp").write_text("(SETQ REACHED T)")
    (inside / "link.lisp").symlink_to(outside / "secret.lisp")
    (inside / "dirlink").symlink_to(outside, target_is_directory=True)
    (inside / "main.lisp").write_text('(LOAD "link.lisp")')
    with pytest.raises(LispRuntimeError, match="LOAD refuses 'link.lisp'"):
        lisp.load(str(inside / "main.lisp"))
    (inside / "main.lisp").write_text('(LOAD "dirlink/secret.lisp")')
    with pytest.raises(LispRuntimeError, match="LOAD refuses 'dirlink/secret.lisp'"):
        lisp.load(str(inside / "main.lisp"))
    assert not lisp.boundp("REACHED")


def test_load_of_a_lisp_named_link_to_another_kind_of_file_is_refused(lisp, tmp_path):
    """x.lisp -> x.py inside the directory: the real name must end in .lisp too."""
    (tmp_path / "x.py").write_text("(SETQ REACHED T)")
    (tmp_path / "x.lisp").symlink_to(tmp_path / "x.py")
    (tmp_path / "main.lisp").write_text('(LOAD "x.lisp")')
    with pytest.raises(LispRuntimeError, match="not a .lisp file"):
        lisp.load(str(tmp_path / "main.lisp"))
    assert not lisp.boundp("REACHED")


def test_load_of_something_that_is_not_a_regular_file_is_refused(lisp, tmp_path):
    """A directory or a FIFO named *.lisp: refused at once (a FIFO would block the read)."""
    (tmp_path / "dir.lisp").mkdir()
    os.mkfifo(tmp_path / "fifo.lisp")
    for name in ("dir.lisp", "fifo.lisp"):
        (tmp_path / "main.lisp").write_text(f'(LOAD "{name}")')
        with pytest.raises(LispRuntimeError, match="not a regular file"):
            lisp.load(str(tmp_path / "main.lisp"))


def test_load_with_a_nul_in_the_name_is_refused(lisp):
    """A NUL character cannot smuggle a different name past the .lisp check."""
    assert "NUL" in fails(lisp, '(LOAD "/etc/passwd\u0000.lisp")').message


def test_load_within_the_roots_still_works(lisp, tmp_path, monkeypatch):
    """The loading file's directory and below, lib/ and domains/, and the cwd at top level."""
    sub = tmp_path / "sub"
    sub.mkdir()
    (tmp_path / "main.lisp").write_text('(SETQ TRAIL (LIST \'MAIN))\n(LOAD "sub/a.lisp")\n')
    # a file below may come back up to its loader's directory, and reach lib/ by its path
    (sub / "a.lisp").write_text(
        f"(SETQ TRAIL (CONS 'A TRAIL))\n(LOAD \"../c.lisp\")\n(LOAD {lisp_string(os.path.join(REPO, 'lib', 'facts.lisp'))})\n"
    )
    (tmp_path / "c.lisp").write_text("(SETQ TRAIL (CONS 'C TRAIL))\n")
    monkeypatch.chdir(tmp_path)
    assert lisp.eval_text('(LOAD "main.lisp")', "<stdin>") == Symbol("T")
    assert to_string(lisp.lookup("TRAIL")) == "(C A MAIN)"
    # the domain files LOAD ../lib/... relative to themselves
    assert lisp.load(os.path.join(REPO, "domains", "thesis-floor-plan.lisp")) == Symbol("T")


def test_a_load_loop_is_an_error_not_a_hang(lisp, tmp_path):
    """A file that LOADs itself, or two that LOAD each other: refused at the first repeat."""
    (tmp_path / "self.lisp").write_text('(LOAD "self.lisp")')
    (tmp_path / "a.lisp").write_text('(LOAD "b.lisp")')
    (tmp_path / "b.lisp").write_text('(LOAD "a.lisp")')
    for name, again in (("self.lisp", "self.lisp"), ("a.lisp", "a.lisp")):
        with pytest.raises(LispRuntimeError, match=f"LOAD of '{again}' while that file is being loaded"):
            lisp.load(str(tmp_path / name))
        assert lisp.loading == [] and lisp.load_dirs == []
    # loading the same file twice in a row is no loop
    (tmp_path / "twice.lisp").write_text("(SETQ N (1+ N))")
    lisp.eval_text('(SETQ N 0) (LOAD "twice.lisp") (LOAD "twice.lisp")', str(tmp_path / "main.lisp"))
    assert lisp.lookup("N") == 2


def test_allowed_roots_extend_where_lisp_may_load(lisp, tmp_path, cwd_apart):
    """A host adds the directories of files it was given; Lisp may then LOAD from them."""
    (tmp_path / "given.lisp").write_text("(SETQ GIVEN 'YES)")
    source = f"(LOAD {lisp_string(tmp_path / 'given.lisp')})"
    fails(lisp, source)
    lisp.allowed_roots.append(str(tmp_path))
    lisp.eval_text(source, "test.lisp")
    assert lisp.lookup("GIVEN") == "YES"


@pytest.mark.slow
def test_hairry_run_may_load_beside_its_file_but_not_above(tmp_path):
    """`hairry run FILE`: FILE's own directory is allowed, its parent is not (exit 70, no traceback)."""
    (tmp_path / "above.lisp").write_text("(PRINC 'ABOVE)")
    work = tmp_path / "work"
    work.mkdir()
    (work / "beside.lisp").write_text("(PRINC 'BESIDE)")
    (work / "main.lisp").write_text('(LOAD "beside.lisp")\n(LOAD "../above.lisp")\n')
    env = dict(os.environ, PYTHONPATH=REPO + os.pathsep + os.environ.get("PYTHONPATH", ""))
    p = subprocess.run([sys.executable, "-m", "interpreter", "run", str(work / "main.lisp")],
                       capture_output=True, text=True, cwd=tmp_path, env=env, timeout=120)
    assert p.returncode == 70, p.stderr
    assert p.stdout == "BESIDE"
    assert "main.lisp:2:1: LOAD refuses '../above.lisp'" in p.stderr
    assert "Traceback" not in p.stderr


# ============================================================ no shell, no socket, no files, no Python

DANGEROUS = [
    # files
    "OPEN", "CLOSE", "WRITE", "WRITE-FILE", "READ-FILE", "OUTFILE", "INFILE", "UWRITE", "UREAD", "UFILE",
    "UKILL", "DELETE-FILE", "RENAME-FILE", "PROBE-FILE", "DIRECTORY", "SAVE", "DUMP", "FASLOAD",
    # processes and the operating system (VALRET is MACLISP's way to the job above it)
    "SHELL", "SYSTEM", "RUN-PROGRAM", "EXEC", "VALRET", "SUSPEND", "CALL", "SYSCALL", "QUIT", "EXIT",
    "STATUS", "SSTATUS", "GETENV", "SETENV",
    # the network
    "SOCKET", "CONNECT", "OPEN-SOCKET", "HTTP-GET",
    # Python
    "PYTHON", "PY-EVAL", "PYEVAL", "EXEC-PYTHON", "IMPORT", "GETATTR", "SETATTR", "HASATTR", "DIR",
    "TYPE-OF", "__IMPORT__", "|__import__|", "|eval|", "|exec|", "|open|", "|getattr|",
]


@pytest.mark.parametrize("name", DANGEROUS)
def test_no_function_reaches_outside(lisp, name):
    """Each name is an undefined function, positioned at the call."""
    err = fails(lisp, f'(PROGN\n  ({name} "/tmp/hairry-sandbox" "ls"))')
    shown = name.strip("|")
    assert f"undefined function {shown}" in err.message
    assert (err.pos.line, err.pos.col) == (2, 3)


@pytest.mark.parametrize("how", ["(APPLY '{} '(\"ls\"))", "(FUNCALL '{} \"ls\")", "(MAPCAR '{} '(\"ls\"))"])
def test_nor_through_apply_funcall_or_mapcar(lisp, how):
    """Calling them indirectly is the same undefined function."""
    for name in ("SHELL", "OPEN", "|getattr|"):
        assert "undefined function" in fails(lisp, how.format(name)).message


def test_the_function_table_holds_no_such_thing():
    """No name in the Lisp's function table, nor the planner's, names file, process, network or Python access."""
    import hy  # noqa: F401  -- the planner is written in Hy
    from interpreter.planner.session import Session

    tables = [Interpreter().functions, Session(None).interp.functions]
    words = ("SHELL", "SYSTEM", "EXEC", "SOCKET", "PYTHON", "IMPORT", "ATTR", "VALRET", "GETENV", "PROGRAM",
             "WRITE", "DELETE-FILE", "RENAME", "OUTFILE", "INFILE", "UFILE", "UREAD", "UWRITE")
    for table in tables:
        assert not [name for name in DANGEROUS if name in table]
        for name in table:
            assert not any(w in name for w in words), name
        # LOAD is the one primitive that reads a file
        assert table["LOAD"].fn.__module__ == "interpreter.lisp.builtins.io"


def test_apply_of_a_non_function_is_refused(lisp):
    """Strings, numbers, lists, contexts: none of them is callable, directly or through APPLY."""
    fails_with_each(lisp, {
        "(APPLY \"os.system\" '(\"ls\"))": "not a function",
        "(APPLY 5 NIL)": "not a function: 5",
        "(APPLY '(1 2) NIL)": "not a function",
        "(APPLY PRESENT NIL)": "not a function: #<CONTEXT PRESENT>",
        "(FUNCALL INITIAL)": "not a function: #<CONTEXT INITIAL>",
        "(APPLY 'COND '((T 1)))": "cannot apply the special form COND",
        "(APPLY 'CAR 'A)": "APPLY needs a list of arguments",
        "(\"print\" 1)": "not a function",
    })


def test_contexts_are_opaque_lisp_values(lisp):
    """PRESENT and INITIAL are bound to contexts, but no Python attribute is reachable through them."""
    assert to_string(lisp.eval_text("PRESENT")) == "#<CONTEXT PRESENT>"
    assert to_string(lisp.eval_text("(EVAL PRESENT)")) == "#<CONTEXT PRESENT>"
    assert lisp.eval_text("(GET PRESENT 'LAYERS)") is None
    assert lisp.eval_text("(GET 'PRESENT 'LAYERS)") is None
    assert lisp.eval_text("(PLIST PRESENT)") is None
    assert lisp.eval_text("(EQUAL PRESENT INITIAL)") is None
    for source in ("(CAR PRESENT)", "(CDR INITIAL)", "(LENGTH PRESENT)", "(PUTPROP PRESENT 1 'LAYERS)",
                   "(SET PRESENT 1)", "(RPLACA PRESENT 1)", "(PLUS PRESENT 1)", "(LOAD PRESENT)"):
        assert isinstance(fails(lisp, source), LispRuntimeError), source


def test_python_names_are_just_symbols(lisp):
    """Dunder names are ordinary symbols: their properties are NIL, their values unbound."""
    assert lisp.eval_text("(GET '|__class__| '|__dict__|)") is None
    assert lisp.eval_text("(PLIST '|__builtins__|)") is None
    assert "unbound variable __builtins__" in fails(lisp, "|__builtins__|").message
    assert "unbound variable os" in fails(lisp, "(EVAL '|os|)").message


def lisp_datum(x, seen=None) -> bool:
    """True if x is Lisp data all the way down (or one of the opaque Lisp values)."""
    from interpreter.conniver.contexts import Context

    if x is None or type(x) in (Symbol, int, float, str, Context, Builtin, Lambda):
        return True
    if type(x) is Cons:
        seen = seen if seen is not None else set()
        if id(x) in seen:
            return True
        seen.add(id(x))
        return lisp_datum(x.car, seen) and lisp_datum(x.cdr, seen)
    return False


def test_property_lists_give_lisp_data_only(lisp):
    """Frames' plists (views of Python objects) and symbols' plists hold Lisp data, never the objects."""
    lisp.eval_text("(SETQ F (CGEN MG)) (SETQ G (CGEN PC)) (PUTPROP G F 'PARENT) (SET-FVAL '?X 'BOX1 F)"
                   "(PUTPROP 'BOX1 '(IN R1) 'WHERE)")
    for source in ("(PLIST F)", "(PLIST G)", "(GET F 'ALIST)", "(GET G 'PARENT)", "(GET F 'PARTS)",
                   "(GET F 'TYPE)", "(PLIST 'BOX1)", "(FACTS)", "(GETALL '(?X ?Y))", "(METHODS)"):
        value = lisp.eval_text(source)
        assert lisp_datum(value), (source, value)


def test_go_and_return_never_escape_as_python_signals(lisp):
    """A GO to a tag whose statements are not running, or a stray RETURN: a Lisp error, not a BaseException."""
    fails_with_each(lisp, {
        "(PROG () (PROG ((X (GO B))) B))": "GO to tag B outside the statements of its PROG",
        "(DO ((X 0 (GO A))) (NIL) A)": "GO to tag A outside the statements of its PROG",
        "(RETURN 1)": "RETURN outside PROG",
        "(FUNCALL 'RETURN 5)": "RETURN outside PROG",
    })
    assert lisp.depth == 0 and lisp.prog_tags == [] and lisp.go_tags == []
    # A GO to an enclosing PROG's tag from an inner one still works.
    assert lisp.eval_text("(PROG (N) (SETQ N 0) A (SETQ N (1+ N)) (PROG () (COND ((< N 3) (GO A)))) (RETURN N))") == 3


def test_circular_lists_are_refused_not_looped_on(lisp):
    """RPLACD can make a list loop; every walk of it in a primitive says so instead of hanging."""
    lisp.eval_text("(SETQ L (LIST 1 2 3)) (RPLACD (CDDR L) L) (SETQ M (LIST 1 2 3)) (RPLACD (CDDR M) M)")
    for source in ("(LENGTH L)", "(APPEND L NIL)", "(REVERSE L)", "(MEMQ 9 L)", "(MEMBER 9 L)", "(ASSQ 9 L)",
                   "(ASSOC 9 L)", "(DELQ 9 L)", "(DELETE 9 L)", "(LAST L)", "(COPY L)", "(SUBST 0 9 L)",
                   "(NCONC L L)", "(EQUAL L (COPY '(1 2 3 1 2 3 1 2 3)))", "(EQUAL L M)", "(MEMBER M (LIST L))",
                   "(APPLY 'LIST L)", "(MAPCAR 'CAR L)", "(MAPC 'CAR L)", "(MAPLIST 'CAR L)",
                   "(EVAL (CONS 'LIST L))", "(FUNCALL (LIST* 'LAMBDA NIL L))"):
        assert "circular list" in fails(lisp, source).message, source
    assert lisp.eval_text("(EQUAL L L)") == Symbol("T")
    assert lisp.eval_text("(EQUAL (CONS 0 L) (CONS 0 L))") == Symbol("T")  # the same loop: EQ tails
    assert to_string(lisp.eval_text("(MAPCAR 'LIST L '(A B))")) == "((1 A) (2 B))"  # the shorter list ends it


# ============================================================ limits


def test_defaults_of_the_limits():
    """Each limit has a default; the Interpreter carries it and may change it."""
    interp = LispInterpreter()
    assert interp.max_depth == DEFAULT_MAX_DEPTH == 10000
    assert interp.max_steps == DEFAULT_MAX_STEPS == 10_000_000
    assert interp.max_input == DEFAULT_MAX_INPUT == 4 * 1024 * 1024
    small = LispInterpreter(max_depth=100, max_steps=1000, max_input=50)
    assert (small.max_depth, small.max_steps, small.max_input) == (100, 1000, 50)
    small.max_steps = None
    assert small.max_steps is None


def test_depth_limit_message(lisp):
    """Too deep: the limit, a hint and where to change it; ERRSET may catch it (it is not fatal)."""
    lisp.max_depth = 200
    err = fails(lisp, "(DEFUN DOWN (N) (CONS N (DOWN (1+ N))))\n(DOWN 0)")
    assert "evaluation too deep (limit 200): an endless recursion? (--max-depth N sets the limit)" in err.message
    assert err.pos.line == 1
    assert lisp.eval_text("(ERRSET (DOWN 0) NIL)") is None
    assert lisp.depth == 0


@pytest.mark.slow
@pytest.mark.parametrize("source", [
    "(PROG () A (GO A))",
    "(DO () (NIL))",
    "(DO ((I 0 (1+ I))) (NIL) (SETQ X I))",
    "(DO I 0 I NIL)",
    "(DEFUN FIB (N) (COND ((< N 2) N) (T (+ (FIB (- N 1)) (FIB (- N 2)))))) (FIB 100)",
    "(DEFUN SPIN (L) (MAPC 'SPIN L)) (SETQ L (LIST 1)) (RPLACA L L) (SPIN L)",
    "(SETQ X (LIST 1)) (PROG () A (SETQ X (APPEND X X)) (GO A))",
    "(PROG () A (ERRSET (PROG () B (GO B))) (GO A))",
])
def test_step_limit_stops_endless_and_exponential_work(source):
    """A loop, an exponential recursion, a list doubled each round: stopped by the step limit."""
    interp = Interpreter(max_steps=20_000, max_depth=500)
    err = fails(interp, source)
    assert isinstance(err, LimitError) or "evaluation too deep" in err.message
    if isinstance(err, LimitError):
        assert "evaluation step limit of 20000 reached: an endless loop? (--max-eval-steps N sets the limit)" \
            in err.message
    assert interp.depth == 0 and interp.steps == 0
    # The budget is per outermost evaluation: the next one starts afresh.
    assert interp.eval_text("(PLUS 1 2)") == 3


def test_step_limit_is_not_caught_by_errset():
    """ERRSET catches errors, not the step limit: an endless loop inside one still ends."""
    interp = Interpreter(max_steps=5_000)
    err = fails(interp, "(ERRSET (PROG () A (GO A)))")
    assert isinstance(err, LimitError)


def test_a_hosts_apply_is_one_evaluation_with_one_budget():
    """Interpreter.apply called by the host (the planner) is bounded like a typed form."""
    interp = LispInterpreter(max_steps=2_000)
    interp.eval_text("(DEFUN SQ (X) (TIMES X X))")
    numbers = interp.eval_text("(DO ((I 0 (1+ I)) (L NIL (CONS I L))) ((= I 300) L))")
    assert interp.apply(Symbol("LENGTH"), [numbers]) == 300
    with pytest.raises(LimitError):
        interp.apply(Symbol("MAPCAR"), [Symbol("SQ"), interp.apply(Symbol("APPEND"), [numbers] * 10)])
    assert interp.depth == 0 and interp.steps == 0
    assert interp.apply(Symbol("SQ"), [7]) == 49


def test_step_limit_can_be_lifted():
    """max_steps = None: no limit (a long loop then runs to its end)."""
    interp = LispInterpreter(max_steps=100)
    fails(interp, "(DO ((I 0 (1+ I))) ((= I 1000) I))")
    interp.max_steps = None
    assert interp.eval_text("(DO ((I 0 (1+ I))) ((= I 1000) I))") == 1000


def test_huge_numbers_are_refused():
    """Squaring a number in a loop would fill memory: results past about a million bits are an error."""
    interp = LispInterpreter()
    for source in ("(EXPT 2 2000000)", "(EXPT (EXPT 9 99999) 99999)",
                   "(PROG (X) (SETQ X 3) A (SETQ X (TIMES X X)) (GO A))"):
        assert "result too large" in fails(interp, source).message, source
    assert interp.eval_text("(EXPT 2 100)") == 2 ** 100
    assert "EXPT result too large for a flonum" in fails(interp, "(EXPT 10.0 400)").message
    assert "FLOAT of an integer too large" in fails(interp, "(FLOAT (EXPT 10 400))").message
    assert "FIX of inf" in fails(interp, "(FIX (TIMES 1e308 10.0))").message


def test_input_size_limit_in_the_reader():
    """A text longer than max_input characters is a LispSyntaxError "input too long"."""
    text = "(LIST " + "A " * 60 + ")"
    with pytest.raises(LispSyntaxError) as info:
        read_all(text, "big.lisp", max_input=100)
    err = info.value
    assert f"input too long: {len(text)} characters, the limit is 100" in err.message
    assert str(err.pos) == "big.lisp:1:1"
    assert read_all(text, "big.lisp", max_input=len(text))[0].car == "LIST"
    # the default is a few MB; leading newlines (the REPL's padding) do not count
    assert read_all("\n" * 200 + "A", max_input=100) == [Symbol("A")]
    with pytest.raises(LispSyntaxError, match="input too long"):
        read_all("A" * (DEFAULT_MAX_INPUT + 1))


def test_input_size_limit_in_eval_text_and_load(tmp_path):
    """Interpreter.max_input bounds eval_text and LOAD (a file is read no further than the limit)."""
    interp = LispInterpreter(max_input=1000)
    with pytest.raises(LispSyntaxError, match="input too long"):
        interp.eval_text("(QUOTE " + "X " * 600 + ")", "big.lisp")
    (tmp_path / "big.lisp").write_text("(SETQ A 1)\n" * 200)
    (tmp_path / "main.lisp").write_text('(LOAD "big.lisp")')
    with pytest.raises(LispSyntaxError, match="input too long: 1001 characters, the limit is 1000"):
        interp.load(str(tmp_path / "main.lisp"))


def run_repl(text, max_input=None):
    """The bare REPL (no CONNIVER) on `text`, which must end with status 0: (stdout, stderr)."""
    interp = LispInterpreter(max_input=max_input)
    out, err = io.StringIO(), io.StringIO()
    interp.out = out
    assert Repl(interp, io.StringIO(text), out, err).run() == 0
    return out.getvalue(), err.getvalue()


def test_repl_refuses_a_line_too_long_and_goes_on():
    """A line longer than max_input is dropped with a message; the REPL prompts again and ends with 0."""
    out, err = run_repl("(PLUS 1 2)\n(LIST " + "A " * 500 + ")\n(PLUS 3 4)\n", max_input=200)
    assert out == "3\n7\n"
    assert "<stdin>:2:1: input too long" in err


def test_repl_refuses_an_open_form_that_grows_too_long():
    """An entry of many lines that stays open is refused once past max_input, then the REPL goes on."""
    out, err = run_repl("(LIST\n" + " A\n" * 400 + ")\n(PLUS 3 4)\n", max_input=300)
    assert "input too long" in err
    assert out.endswith("7\n")


@pytest.mark.slow
def test_repl_keeps_up_with_long_input(monkeypatch):
    """Thousands of entries, and one long open form, are read in linear time (no re-reading)."""
    from interpreter.lisp import reader

    # Counted, not timed (its speed is bench/bench_sizes.py's): each entry reaches the reader once.
    calls, chars = [0], [0]
    read_all = reader.read_all

    def counting_read_all(text, *rest, **kw):
        calls[0] += 1
        chars[0] += len(text)
        return read_all(text, *rest, **kw)

    monkeypatch.setattr(reader, "read_all", counting_read_all)
    interp = LispInterpreter()
    text = "".join(f"(SETQ X{i} {i})\n" for i in range(5000)) + "(LIST\n" + " 1\n" * 5000 + ")\n"
    out, err = io.StringIO(), io.StringIO()
    interp.out = out
    assert Repl(interp, io.StringIO(text), out, err).run() == 0
    assert calls[0] == 5001
    assert chars[0] < 3 * len(text)
    assert err.getvalue() == ""
    assert out.getvalue().count("\n") == 5001


def test_repl_error_lines_after_blank_lines_and_long_sessions():
    """Positions and source lines count every line of the session, blank ones included."""
    out, err = run_repl("(SETQ A 1)\n\n\n(DEFUN F (X)\n  (CAR X))\n\n(F A)\n(ERRSET (F 2))\n")
    assert "<stdin>:5:3: CAR of a non-list 1 in (CAR X)\n    (CAR X))\n    ^" in err
    assert "<stdin>:5:3: CAR of a non-list 2 in (CAR X)\n    (CAR X))\n    ^" in out
