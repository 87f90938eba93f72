"""Kill tests (docs/mutation.md) for the run's length and pieces: ``loop_args.run_steps``
(``n = round(t_final / dt)``, a warning beyond the relative rounding ``STEP_RTOL``, at least
one update, numbers only), ``checked_chunks`` (an integer >= 1) and ``_edges`` (progress
points at ``chunks`` evenly spaced updates, rounded down, and every piece boundary)."""

import warnings

import pytest

from gncrepro.rhc.loop_args import RunLengthWarning, _edges, checked_chunks, run_steps


@pytest.mark.parametrize(("t_final", "dt", "n"), [
    (1.0, 1.0, 1),  # one update is enough
    (1.0, 0.5, 2),  # an exact ratio: no warning
    (1000.0000005, 1.0, 1000),  # 5e-7 off: 5e-10 relative to n, below STEP_RTOL = 1e-9
])  # fmt: skip
def test_whole_runs_without_a_warning(t_final, dt, n):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert run_steps(t_final, dt) == n


def test_a_run_beyond_the_rounding_is_rounded_with_a_warning():
    with pytest.warns(RunLengthWarning, match="the run is 1000 updates"):
        assert run_steps(1000.000002, 1.0) == 1000  # 2e-9 relative to n


@pytest.mark.parametrize("bad", ["1", True, None])
def test_run_steps_refuses_what_is_not_a_number_by_name(bad):
    with pytest.raises(ValueError, match=r"^t_final must be a number > 0, got "):
        run_steps(bad, 0.1)
    with pytest.raises(ValueError, match=r"^dt must be a number > 0, got "):
        run_steps(1.0, bad)


def test_one_chunk_is_admitted():
    assert checked_chunks(1) == 1
    with pytest.raises(ValueError, match=r"^chunks must be an integer >= 1, got 0"):
        checked_chunks(0)


@pytest.mark.parametrize(("n", "chunks", "snaps", "prog", "edges"), [
    (10, 5, None, {2, 4, 6, 8, 10}, [0, 2, 4, 6, 8, 10]),
    (10, 3, [5], {3, 6, 10}, [0, 3, 5, 6, 10]),  # 10 / 3, 20 / 3 rounded down
    (10, 1, [0, 7], {10}, [0, 7, 10]),
])  # fmt: skip
def test_edges(n, chunks, snaps, prog, edges):
    p, s, e = _edges(n, chunks, snaps)
    assert p == prog and s == set(snaps or ()) and e == edges
