"""The Planner's options: one checked record (a misspelled option is an error naming it), each with its default."""

import hy  # noqa: F401  (the planner is written in Hy)
import pytest

from interpreter.planner.hierarchical_planner import OPTION_NAMES, Planner, PlannerOptionError
from interpreter.planner.policy import Policy
from interpreter.planner.session import Session


@pytest.fixture(scope="module")
def session():
    """One session with the default domain (the options read only its policy and CPU limit)."""
    return Session()


def test_a_misspelled_option_is_an_error_naming_it_with_the_close_match(session):
    with pytest.raises(PlannerOptionError) as info:
        Planner(session, max_step=3)
    assert str(info.value) == "no planner option max_step; did you mean max_steps?"


def test_an_option_like_none_is_an_error_without_a_suggestion(session):
    with pytest.raises(PlannerOptionError) as info:
        Planner(session, colour="red")
    assert str(info.value) == "no planner option colour"


def test_each_default(session):
    o = Planner(session).options
    assert (o.min_rank, o.max_steps, o.max_seconds, o.phase, o.observe) == (2, 20000, None, "MAINGOAL", None)
    assert (o.labels, o.protect, o.ignore_protection, o.forbid, o.observed) == ({}, [], False, [], [])
    assert (o.hypothesize, o.transpose_after, o.shorten) == (False, 500, None)
    assert set(OPTION_NAMES) == {"min_rank", "max_steps", "max_seconds", "phase", "observe", "labels",
                                 "protect", "ignore_protection", "forbid", "observed", "hypothesize",
                                 "transpose_after", "shorten"}


def test_the_defaults_that_are_the_sessions():
    s = Session(policy=Policy(transpose_after=77))
    s.max_seconds = 4.5
    o = Planner(s).options
    assert (o.transpose_after, o.max_seconds) == (77, 4.5)
    assert Planner(Session(policy=Policy.thesis())).options.transpose_after is None


def test_a_keyword_overrides_the_default_and_the_planner_shows_it(session):
    p = Planner(session, phase="LINK", min_rank=1, transpose_after=9, forbid=["x"])
    assert (p.phase, p.min_rank, p.transpose_after, p.forbid) == ("LINK", 1, 9, ["x"])
    assert p.options.phase == "LINK"


def test_list_and_dict_defaults_are_not_shared(session):
    a, b = Planner(session), Planner(session)
    a.options.protect.append("x")
    a.options.labels["y"] = "PRESENT"
    assert b.options.protect == [] and b.options.labels == {}


def test_the_planners_view_of_an_option_cannot_be_set(session):
    p = Planner(session)
    with pytest.raises(AttributeError):
        p.max_steps = 5
