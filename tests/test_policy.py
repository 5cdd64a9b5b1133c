"""The policy record: every behaviour beyond the thesis is a named, documented field."""

import re
from pathlib import Path

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from interpreter.planner.policy import FIELDS, NAMES, Policy, PolicyError

FIDELITY = Path(__file__).resolve().parent.parent / "docs" / "fidelity.md"


def _beyond() -> str:
    """The "Beyond the thesis" part of docs/fidelity.md."""
    text = FIDELITY.read_text(encoding="utf-8")
    start = text.index("## Beyond the thesis")
    end = text.find("\n## ", start + 1)
    return text[start:] if end < 0 else text[start:end]


def test_every_field_has_a_doc_line_and_a_kind():
    assert len(set(NAMES)) == len(NAMES)
    for f in FIELDS:
        assert f.doc and not f.doc.endswith("."), f.name
        assert f.kind in ("extension", "bound"), f.name
        if f.kind == "bound":
            assert f.thesis == f.default, f"a bound keeps its value under --thesis: {f.name}"
        else:
            assert f.thesis != f.default, f"an extension must be off in the thesis: {f.name}"


def test_every_field_names_an_entry_of_beyond_the_thesis():
    titles = {t.rstrip(".") for t in re.findall(r"^- \*\*(.+?)\*\*", _beyond(), re.M)}
    for f in FIELDS:
        assert f.section in titles, f"{f.name}: no entry '{f.section}' in docs/fidelity.md"


def test_the_table_of_beyond_the_thesis_lists_exactly_the_fields():
    rows = [line for line in _beyond().splitlines() if line.startswith("| ") and not line.startswith("| extension")]
    named = set()
    for row in rows:
        last = row.rstrip(" |").rsplit("|", 1)[-1]
        named |= set(re.findall(r"`(\w+)`", last))
    assert named == set(NAMES)


def test_the_thesis_turns_every_extension_off_and_keeps_the_bounds():
    thesis = Policy.thesis()
    extensions = [f.name for f in FIELDS if f.kind == "extension"]
    assert thesis.off() == extensions
    assert Policy().off() == []
    for f in FIELDS:
        assert getattr(thesis, f.name) == f.thesis
        assert getattr(Policy(), f.name) == f.default


def test_a_misspelled_field_is_an_error_with_a_suggestion():
    with pytest.raises(PolicyError, match="no policy field go_to_lok; did you mean go_to_look"):
        Policy(go_to_lok=False)
    p = Policy()
    with pytest.raises(PolicyError, match="no policy field restore_round"):
        p.restore_round = 1


def test_changed_gives_a_copy():
    p = Policy()
    q = p.changed(max_looks=3)
    assert q.max_looks == 3 and p.max_looks == 12
    assert q != p and q.changed(max_looks=12) == p
    with pytest.raises(PolicyError):
        p.changed(nonsense=1)
