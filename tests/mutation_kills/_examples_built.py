"""Module-scoped fixtures for the examples of ``gncrepro.rhc.examples``, one per example and
named after it (for the kill tests of ``test_rhc_examples_*``).

A test of one example asks for that example's fixture and builds it alone: under a mutant of
``examples.hexacopter`` the hexacopter's test is the one that catches it, and building all four
problems with sympy (and lambdifying them) in one fixture cost each such mutant about 0.3 s of
its 0.4 s (docs/mutation.md).  Each build is a fixture's set-up, not a cache in the test module,
so the mutation run credits it to every test that uses the fixture (a cache would credit it to
the first test that asked only, and a mutant of the builder would run that test alone)."""

from collections.abc import Callable

import pytest

from gncrepro.rhc import examples

#: the examples' names, as in ``examples.EXAMPLES``
NAMES = tuple(sorted(examples.EXAMPLES))


def example_fixture(name: str, make: Callable[[str], object] | None = None):
    """A module-scoped fixture named ``name`` whose value is ``make(name)`` (by default
    ``examples.EXAMPLES[name]()``); assign it to the module-level name ``name``."""
    if name not in examples.EXAMPLES:
        raise ValueError(f"no example {name!r}; the examples are {', '.join(NAMES)}")

    def built():
        return make(name) if make is not None else examples.EXAMPLES[name]()

    built.__name__ = built.__qualname__ = name
    built.__doc__ = f"``examples.{name}()``, built once for the module."
    return pytest.fixture(scope="module", name=name)(built)
