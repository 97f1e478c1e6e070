"""Waiting in tests for something another process or thread does."""
import time


def wait_for(predicate, timeout_s, what, period_s=0.05, stop=None):
    """Calls ``predicate`` every ``period_s`` [s] until it returns a true value, and returns that value.

    Raises:
        AssertionError: "timed out waiting for <what>" after ``timeout_s`` [s], or as soon as
            ``stop()`` (e.g. ``rospy.is_shutdown``) is true.
    """
    deadline = time.time() + timeout_s
    while time.time() < deadline and not (stop is not None and stop()):
        value = predicate()
        if value:
            return value
        time.sleep(period_s)
    raise AssertionError(f"timed out waiting for {what}")
