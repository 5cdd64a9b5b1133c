"""Golden transcripts: our runs compared exactly (clock masked), and with the thesis's runs."""

import difflib
import re

import pytest

from interpreter.cli import goldens
from interpreter.cli.goldens import golden_path, run_scenario, scenarios
from tests.thesis_paths import THESIS_DIR

SCENARIOS = scenarios()
DIFFS = golden_path("x").parent / "thesis-differences"


@pytest.mark.parametrize("name, argv", SCENARIOS, ids=[n for n, _ in SCENARIOS])
def test_golden_transcript(name, argv):
    """The run prints exactly its golden file (regenerate: python -m interpreter.cli.goldens NAME)."""
    status, text = run_scenario(argv)
    assert status == 0, text[-2000:]
    golden = golden_path(name).read_text(encoding="utf-8")
    if text != golden:
        diff = "".join(difflib.unified_diff(golden.splitlines(True), text.splitlines(True),
                                            f"{name}.transcript", "this run"))
        pytest.fail(f"transcript {name} changed:\n{diff}")


def test_the_regenerator_helps_and_refuses_what_it_cannot_find(capsys):
    """`goldens --help` says how to use it; an unknown scenario or page changes nothing."""
    assert goldens.main(["--help"]) == 0
    assert "transcripts/NAME.transcript" in capsys.readouterr().out
    assert goldens.main(["no-such-scenario"]) == 64
    assert goldens.main(["no-such-page.md"]) == 66
    err = capsys.readouterr().err
    assert "no such scenario: no-such-scenario" in err and "no such page: no-such-page.md" in err


# ---------------------------------------------------------------- the thesis's runs

FRAME = re.compile(r"\b(MG|LINK|A|PCS|G|SC|EX)\d+\b")


def thesis_lines(n):
    """The thesis's run n as lines: cleaning notes, clock, banner and GC time dropped."""
    lines = []
    for line in (THESIS_DIR / f"example-{n}.transcript").read_text().splitlines():
        if line.startswith(";;") or not line.strip():
            continue
        text = line.split("\t", 1)[1]
        if text.startswith(("RPTI", "1975 ", "TOTAL GCTIME")):
            continue
        lines.append(text)
    return lines


def our_lines(n):
    """Our golden run n as lines."""
    return golden_path(f"example-{n}").read_text().splitlines()


def normalized(lines):
    """Frame numbers and clock figures out, the person's goals in one case."""
    out = []
    for line in lines:
        line = FRAME.sub(r"\1#", line)
        line = re.sub(r"^(TOTAL RUNTIME: ).*", r"\1<clock>", line)
        out.append(line.lower() if line.startswith(">>> (") else line)
    return out


def executed(lines):
    return [l.split(": ", 1)[1] for l in lines if l.startswith("*****EXECUTE ACTION: ")]


def review(lines):
    return [l.split(") ", 1)[1] for l in lines if re.match(r"^\(\d+\) ", l)]


def questions(lines):
    out = []
    for i, l in enumerate(lines):
        if l.startswith("IS ") and i + 1 < len(lines):
            out.append((lines[i - 1], l, lines[i + 1]))
    return out


def stats(lines):
    return [l for l in lines if l.startswith(("PRECONDITION", "SHORTCUTS TAKEN"))]


@pytest.mark.parametrize("n, count", [(1, 42), (2, 40)])
def test_same_actions_as_the_thesis(n, count):
    """Each example executes the thesis's actions, in order, and reviews them."""
    ours, theirs = our_lines(n), thesis_lines(n)
    assert executed(ours) == executed(theirs)
    assert review(ours) == review(theirs) == executed(theirs)
    assert len(executed(ours)) == count


@pytest.mark.parametrize("n", [1, 2])
def test_shortcuts_taken_as_in_the_thesis(n):
    ours, theirs = stats(our_lines(n)), stats(thesis_lines(n))
    assert ours[-1] == theirs[-1] == "SHORTCUTS TAKEN: 1"


@pytest.mark.parametrize("n", [1, 2])
def test_recorded_difference_from_the_thesis(n):
    """The whole transcript's difference from the thesis's is the one recorded in
    transcripts/thesis-differences/example-N.diff (see docs/fidelity.md for why)."""
    diff = "".join(difflib.unified_diff(
        [l + "\n" for l in normalized(thesis_lines(n))], [l + "\n" for l in normalized(our_lines(n))],
        f"thesis example-{n}", f"hairry example {n}", n=1))
    recorded = (DIFFS / f"example-{n}.diff").read_text()
    assert diff == recorded, "the difference from the thesis changed; if on purpose, rewrite the .diff file"


@pytest.mark.xfail(strict=True, reason="the questions differ in places: transcripts/thesis-differences/")
@pytest.mark.parametrize("n", [1, 2])
def test_same_questions_as_the_thesis(n):
    assert questions(our_lines(n)) == questions(thesis_lines(n))


@pytest.mark.parametrize("n", [1, 2])
def test_same_statistics_as_the_thesis(n):
    """77/17/1 and 74/17/1: the REVIEW's figures as docs/fidelity.md reads them."""
    assert stats(our_lines(n)) == stats(thesis_lines(n))


@pytest.mark.xfail(strict=True, reason="frame numbers aside, the transcripts still differ: thesis-differences/")
@pytest.mark.parametrize("n", [1, 2])
def test_same_transcript_as_the_thesis(n):
    assert normalized(our_lines(n)) == normalized(thesis_lines(n))
