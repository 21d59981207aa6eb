"""hotbed: the Python side of the hotbed simulation service (results plotting for now)."""

__all__ = ["plots"]
