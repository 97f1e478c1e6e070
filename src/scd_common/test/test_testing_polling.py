import pytest

from scd_common.testing.polling import wait_for


def test_returns_the_first_true_value():
    answers = iter([0, None, "ready"])
    assert wait_for(lambda: next(answers), 5.0, "the third answer", period_s=0.0) == "ready"


def test_names_what_it_waited_for_when_it_times_out():
    with pytest.raises(AssertionError, match="timed out waiting for the impossible"):
        wait_for(lambda: False, 0.05, "the impossible", period_s=0.01)


def test_gives_up_at_once_when_stop_says_so():
    calls = []
    with pytest.raises(AssertionError, match="timed out waiting for shutdown"):
        wait_for(lambda: calls.append(1), 60.0, "shutdown", stop=lambda: True)
    assert calls == []
