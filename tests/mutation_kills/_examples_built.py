"""The examples of ``gncrepro.rhc.examples``, each built on first use (for the kill tests of
``test_rhc_examples_*``).

A test of one example builds that example only: under a mutant of ``examples.hexacopter`` the
hexacopter's test is the one that catches it, and building the four problems with sympy (and
lambdifying them) cost each such mutant about 0.3 s of its 0.4 s (docs/mutation.md)."""

from collections.abc import Callable, Mapping

from gncrepro.rhc import examples


class Built(Mapping):
    """``built[name]``: ``make(name)``, made once per mapping; the names are
    ``examples.EXAMPLES``'s.

    Parameters
    ----------
    make : callable
        ``make(name) -> Example``; by default ``examples.EXAMPLES[name]()``.
    """

    def __init__(self, make: Callable[[str], object] | None = None):
        self._make = make or (lambda name: examples.EXAMPLES[name]())
        self._built: dict[str, object] = {}

    def __getitem__(self, name: str):
        if name not in examples.EXAMPLES:
            raise KeyError(name)
        if name not in self._built:
            self._built[name] = self._make(name)
        return self._built[name]

    def __iter__(self):
        return iter(examples.EXAMPLES)

    def __len__(self) -> int:
        return len(examples.EXAMPLES)
