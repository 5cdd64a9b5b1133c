"""The documentation's marked excerpts are what their commands print now."""

import difflib
import re
import shlex
from pathlib import Path

import pytest

from interpreter.cli.goldens import excerpt_output, excerpts, mask_clock, run_shell
from tests.thesis_paths import GOLDEN

DOCS = Path(__file__).resolve().parent.parent / "docs"
PAGES = ["walkthrough.md", "pictures.md"]
FRAME = re.compile(r"\b(?:MG|LINK|PCS|PC|EXECUTE|EX|SC|A|G)\d+\b")


def prose(text):
    """A Markdown page without its marked excerpts and its comments."""
    for _, start, end in reversed(excerpts(text)):
        text = text[:start] + text[end:]
    return re.sub(r"<!--.*?-->", "", text, flags=re.S)


def test_the_marker_finds_each_block_and_keeps_its_shown_command():
    text = "a\n<!-- output: echo hi -->\n```\n$ shown\nold\n```\n<!-- output: true -->\n```sh\nx\n```\n"
    found = excerpts(text)
    assert [(c, text[s:e]) for c, s, e in found] == [("echo hi", "old\n"), ("true", "x\n")]


def test_filters_run_on_one_run_of_the_hairry_stage():
    runs = {"printf 'a\\nb\\n' | hairry x": "1\n2\n3\n"}
    assert excerpt_output("printf 'a\\nb\\n' | hairry x | tail -2", runs) == "2\n3\n"


@pytest.mark.slow
@pytest.mark.parametrize("page", PAGES)
def test_every_marked_excerpt_is_the_output_of_its_command(page):
    """Regenerate after an intended change: python -m interpreter.cli.goldens docs/PAGE."""
    text = (DOCS / page).read_text(encoding="utf-8")
    found = excerpts(text)
    assert found, f"no marked excerpt in docs/{page}"
    runs = {}
    for command, start, end in found:
        now = excerpt_output(command, runs)
        if text[start:end] != now:
            diff = "".join(difflib.unified_diff(text[start:end].splitlines(True), now.splitlines(True),
                                                f"docs/{page}", "now"))
            pytest.fail(f"the excerpt of `{command}` changed:\n{diff}")
    # The text between the excerpts names frames of the same runs, or the thesis's.
    printed = set(FRAME.findall("".join(runs.values())))
    thesis = set(FRAME.findall("".join(p.read_text(encoding="utf-8") for p in GOLDEN.rglob("*") if p.is_file())))
    stale = sorted(set(FRAME.findall(prose(text))) - printed - thesis)
    assert not stale, f"docs/{page} names frames that neither its commands nor the thesis print: {stale}"


@pytest.mark.slow
def test_the_readme_session_is_what_the_planning_repl_prints():
    """README.md's "A session", typed into `hairry` (clock masked), prints the session shown."""
    readme = (DOCS.parent / "README.md").read_text(encoding="utf-8")
    block = readme.split("    $ hairry\n", 1)[1].split("\n\n", 1)[0]
    shown = "".join(line[4:] + "\n" for line in block.splitlines())
    typed = [line.split("> ", 1)[1] for line in shown.splitlines() if line.startswith((">>> ", "hairry> "))]
    stdin = "".join(shlex.quote(t) + " " for t in typed)
    assert run_shell(f"printf '%s\\n' {stdin}| hairry") == mask_clock(shown)
