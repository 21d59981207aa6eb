"""Polling for the Python tests: wait until a condition holds, or fail saying what was awaited."""
import time


def wait_for(condition, timeout_s, what, interval_s=0.05):
    """The first truthy value of condition(), polled every interval_s; AssertionError after
    timeout_s naming `what`."""
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(interval_s)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")
