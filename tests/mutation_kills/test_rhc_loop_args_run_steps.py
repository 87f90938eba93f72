"""``loop_args.run_steps``: a ``t_final`` off a whole number of steps by exactly ``STEP_RTOL``
is not rounded "beyond" it (no warning); one off by more is."""

import warnings

import pytest

from gncrepro.rhc.loop_args import STEP_RTOL, RunLengthWarning, run_steps

# n = 5^9 updates of dt = 1: STEP_RTOL n = 1e-9 5^9 = 2^-9 exactly (and so is its float
# product), and n + 2^-9 is a float: t_final / dt - n is exactly STEP_RTOL n
N = 5**9


def test_the_tolerance_itself_is_within_it():
    assert STEP_RTOL * N == 2.0**-9 and (N + 2.0**-9) - N == 2.0**-9
    with warnings.catch_warnings():
        warnings.simplefilter("error", RunLengthWarning)
        assert run_steps(N + 2.0**-9, 1.0) == N


def test_beyond_the_tolerance_is_rounded_with_a_warning():
    with pytest.warns(RunLengthWarning, match=f"the run is {N} updates"):
        assert run_steps(N + 2.0**-8, 1.0) == N
