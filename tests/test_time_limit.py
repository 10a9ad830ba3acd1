"""A command's time limit names the stage it cut; limits nest; isolation cannot swallow them."""

import pytest

from robodyn.solvers.errors import TimeLimitError
from robodyn.solvers.time_limit import (TimeLimitExceeded, command_time_limit, current_stage,
                                        stage, time_limit)


def _spin():
    while True:
        pass


def test_the_message_names_the_innermost_stage_that_was_running():
    with pytest.raises(TimeLimitError) as caught:
        with command_time_limit(0.2):
            with stage("solving u05-e11"):
                with stage("Euler-Lagrange of u05-e11"):
                    _spin()
    assert caught.value.stage == "Euler-Lagrange of u05-e11"
    assert caught.value.exit_code == 3
    assert "0.2 s" in str(caught.value) and "--timeout" in str(caught.value)
    assert current_stage() == "starting"     # the stages unwound


def test_no_limit_when_zero_or_none():
    for seconds in (0, None):
        with command_time_limit(seconds):
            with stage("quick"):
                assert current_stage() == "quick"


def test_a_per_item_limit_inside_a_command_limit_keeps_its_own_meaning():
    with command_time_limit(30):
        with time_limit(0.05) as inner:
            _spin()
        assert inner.expired
    # the command's own limit never fired


def test_except_exception_cannot_swallow_a_time_limit():
    swallowed = False
    with pytest.raises(TimeLimitError):
        with command_time_limit(0.2):
            with stage("grading S01.yaml"):
                try:
                    _spin()
                except Exception:   # what per-student isolation does
                    swallowed = True
    assert not swallowed
    assert issubclass(TimeLimitExceeded, BaseException) and not issubclass(TimeLimitExceeded, Exception)


def test_an_inner_limit_caught_inside_a_stage_does_not_name_that_stage_later():
    with pytest.raises(TimeLimitError) as caught:
        with command_time_limit(0.5):
            with time_limit(0.05) as answer:   # one answer's budget, spent and caught
                with stage("grading A.yaml"):
                    _spin()
            assert answer.expired
            with stage("grading B.yaml"):
                _spin()
    assert caught.value.stage == "grading B.yaml"
