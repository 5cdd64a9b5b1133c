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


# ---------------------------------------------------------------- the plans kept

@pytest.fixture(scope="module")
def example_1():
    """Example I's whole run, quietly: the RunResult."""
    import os
    from interpreter.cli.solve import example_spec, solve
    from interpreter.lisp.paths import repo_root
    goals, world = example_spec("1")
    return solve(goals, None, os.path.join(repo_root(), world))


def intermediate_tags(alt):
    """The (MGn PCSm) labels of the FACT entries alt found in an intermediate model."""
    from interpreter.lisp.printer import to_string
    from interpreter.planner.plan import walk_entries
    return {to_string(e.db) for _, _, e in walk_entries(alt.root)
            if e.kind == "FACT" and e.db is not None and not isinstance(e.db, str)}


def test_backpoints_kept_are_the_kept_plannings(example_1):
    """A goal planned once after each subplan of an earlier plan keeps the backpoints of the
    planning it keeps (6.8.2): its set-aside alternatives stand in the same intermediate model."""
    after = [mg for mg in example_1.run.mgs if mg.deps]
    assert after, "Example I plans (NEXTTO BOX5 BOX2) after (NEXTTO BOX4 BOX2)"
    for mg in after:
        kept = set().union(*(intermediate_tags(a) for a in mg.alts))
        assert kept, mg.name
        assert mg.set_aside, mg.name
        aside = set().union(*(intermediate_tags(a) for a in mg.set_aside))
        assert aside and aside <= kept, (mg.name, kept, aside)


# ---------------------------------------------------------------- the questions, room by room

ENTERS = re.compile(r"^\*+ ?EXECUTE ACTION: (?:GOTHRUDR|PUSHTHRUDR) .* (R\d+)$")
ACTION = re.compile(r"^\*+ ?EXECUTE ACTION: ")


def stays(lines):
    """[(room, [(question, actions before it in the stay) ...]) ...]: each stay of the robot in a room and what it asked there, in order."""
    out = [("R4", [])]                       # Appendix I: the robot starts in R4
    done = 0                                 # actions executed in this stay so far
    for line in lines:
        m = ENTERS.match(line)
        if m:
            out.append((m.group(1), []))
            done = 0
        elif ACTION.match(line):
            done += 1
        elif line.startswith("IS ") and line.endswith(" ?"):
            out[-1][1].append((line[3:-2], done))
    return out


def score(n):
    """(the thesis's questions, those we ask in the same stay, ours it does not ask, [rooms of the stays whose shared questions come in another order])."""
    theirs, ours = stays(thesis_lines(n)), stays(our_lines(n))
    assert [r for r, _ in ours] == [r for r, _ in theirs], "the runs enter the same rooms in order"
    total = asked = extra = 0
    disorder = []
    for k, ((room, tq), (_, oq)) in enumerate(zip(theirs, ours)):
        tf, of = [q for q, _ in tq], [q for q, _ in oq]
        total += len(tq)
        asked += sum(q in of for q in tf)
        extra += sum(q not in tf for q in of)
        # In order: the questions both ask come in the same order, and each between
        # the same actions of the stay (asked on entering, or after an action).
        if [x for x in tq if x[0] in of] != [x for x in oq if x[0] in tf]:
            disorder.append(f"{room}#{k + 1}")
    return total, asked, extra, disorder


def test_questions_as_today():
    """The questions as the observation rule gives them today (docs/fidelity.md, "Where our
    questions differ"): 44 of the thesis's 46 asked in the same stay, 1 it does not ask, and
    three stays whose shared questions come in another order or between other actions."""
    assert score(1) == (24, 23, 0, ["R12#9", "R11#10"])
    assert score(2) == (22, 21, 1, ["R2#4"])


def test_questions_near_the_thesiss():
    """The observation rule (chapter 8, "all relevant observations are made"; docs/fidelity.md):
    of the thesis's 24 and 22 questions at least 44 asked in the same stay, at most 1 it does
    not ask, and the thesis's order in every stay but at most 3 (the shared questions in the
    same order and between the same actions)."""
    scores = [score(n) for n in (1, 2)]
    assert [s[0] for s in scores] == [24, 22]
    total, asked, extra = (sum(s[i] for s in scores) for i in range(3))
    disorder = [r for s in scores for r in s[3]]
    assert asked >= 44 and extra <= 1 and len(disorder) <= 3, \
        f"{asked} of the thesis's {total} asked, {extra} it does not ask, stays in another order: {disorder}"


# ---------------------------------------------------------------- the size of the first class's search

PLANNING = re.compile(r"^INITIATING PLANNING MG(\d+) ")


def first_class_frames(lines):
    """The frames each main goal of the first class spends: from its MG frame to the next, the last to the first link."""
    starts = [int(m.group(1)) for m in map(PLANNING.match, lines[:lines.index(next(
        l for l in lines if l.startswith("INITIATE LINK PLANNING")))]) if m]
    first_link = min(int(x) for x in link_listings(lines)[0])
    bounds = starts + [first_link]
    return [b - a for a, b in zip(bounds, bounds[1:])]


def test_the_thesiss_first_class_frames():
    """The thesis's first class: MG1 MG23 MG132 MG233, first link LINK357 (9.1, 9.2)."""
    assert first_class_frames(thesis_lines(1)) == first_class_frames(thesis_lines(2)) == [22, 109, 101, 124]


@pytest.mark.parametrize("n", [1, 2])
def test_first_class_frames(n):
    """The frames our search spends on the first class, goal by goal: 373 where the thesis
    spends 356 (22, 109, 101, 124); (NEXTTO BOX6 BOX1) is the most over (docs/fidelity.md)."""
    assert first_class_frames(our_lines(n)) == [17, 125, 106, 125]


@pytest.mark.parametrize("n", [1, 2])
def test_first_class_frames_near_the_thesiss(n):
    """Within 15% of the thesis's 356 frames in all, each goal within 25% of its count."""
    ours, theirs = first_class_frames(our_lines(n)), first_class_frames(thesis_lines(n))
    assert abs(sum(ours) - sum(theirs)) <= 0.15 * sum(theirs)
    assert all(abs(a - b) <= 0.25 * b for a, b in zip(ours, theirs)), (ours, theirs)


def test_the_first_class_is_planned_alike_in_both_examples():
    """Examples I and II type (NEXTTO BOX4 BOX2) and (NEXTTO BOX2 BOX4): the same plans, the
    same frames and the same first links, as in the thesis (9.2: "the same four linkages")."""
    def first(lines):
        k = next(i for i, l in enumerate(lines) if l.startswith("INITIATE LINK PLANNING"))
        return [l.replace("(NEXTTO BOX2 BOX4)", "(NEXTTO BOX4 BOX2)") for l in lines[:k + 1]
                if not l.startswith(">>>")]
    assert first(our_lines(1)) == first(our_lines(2))
