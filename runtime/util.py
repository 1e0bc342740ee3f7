"""Small helpers of the runtime package."""
from __future__ import annotations

from common.atomic import atomic_write_text

__all__ = ["Closing", "atomic_write_text", "pass_fail_summary"]


class Closing:
    """A context manager that calls ``close()`` on exit (here a no-op; subclasses close
    what they opened)."""

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def pass_fail_summary(rows) -> str:
    """The last line of a conformance / replay table: rows have a boolean ``passed``."""
    passed = sum(bool(r.passed) for r in rows)
    return f"{passed}/{len(rows)} outputs within tolerance: {'PASS' if passed == len(rows) else 'FAIL'}"
