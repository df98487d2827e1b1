"""A runner wrapper for the tuners' resume tests (tests/python/test_tune.py, test_tune2.py)."""


class Interrupting:
    """A runner that raises KeyboardInterrupt after ``limit`` evaluations (like Ctrl-C)."""

    def __init__(self, inner, limit):
        self.inner, self.limit, self.n = inner, limit, 0

    def map(self, points):
        for item in self.inner.map(points):
            if self.n == self.limit:
                raise KeyboardInterrupt
            self.n += 1
            yield item
