"""Examples I and II measured against the thesis's runs: link listings, statistics, plans."""

import re

import pytest

from interpreter.cli.goldens import golden_path
from tests.thesis_paths import THESIS_DIR

LINK_ENTRY = re.compile(r"\(LINK(\d+) \(\(")


def thesis_lines(n):
    """The thesis's run n as its lines of text: cleaning notes and clock dropped."""
    out = []
    for line in (THESIS_DIR / f"example-{n}.transcript").read_text().splitlines():
        if line.startswith(";;") or "\t" not in line:
            continue
        out.append(line.split("\t", 1)[1])
    return out


def our_lines(n):
    """Our golden run n (tests/test_transcripts.py holds it to the code) as lines."""
    return golden_path(f"example-{n}").read_text().splitlines()


def link_listings(lines):
    """The LINK frame numbers of each INITIATE LINK PLANNING line, in order."""
    return [LINK_ENTRY.findall(l) for l in lines if l.startswith("INITIATE LINK PLANNING")]


# ---------------------------------------------------------------- the link listings

@pytest.mark.parametrize("n", [1, 2])
def test_one_entry_per_link_frame(n):
    """INITIATE LINK PLANNING lists each LINK frame once (9.1, 6:44:17), however many subplans need it."""
    for frames in link_listings(our_lines(n)):
        assert len(frames) == len(set(frames)), frames


@pytest.mark.parametrize("n", [1, 2])
def test_link_listings_as_long_as_the_thesis(n):
    """Each link planning lists as many links as the thesis's does at the same point."""
    assert [len(f) for f in link_listings(our_lines(n))] == [len(f) for f in link_listings(thesis_lines(n))]


# ---------------------------------------------------------------- the REVIEW's figures

def figures(lines):
    """The REVIEW's three figures, as numbers."""
    return [int(l.rsplit(": ", 1)[1]) for l in lines
            if l.startswith(("PRECONDITIONS SATISFIED", "PRECONDITION SATISFIED", "SHORTCUTS TAKEN"))]


@pytest.mark.parametrize("n, expected", [(1, [77, 17, 1]), (2, [74, 17, 1])])
def test_review_figures_are_the_thesiss(n, expected):
    """The figures docs/fidelity.md's rule gives are those the thesis prints."""
    assert figures(thesis_lines(n)) == expected
    assert figures(our_lines(n)) == expected
