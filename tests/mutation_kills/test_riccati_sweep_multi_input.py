"""Kill tests (docs/mutation.md) for the sweeps (lq/riccati/sweep.py: ``lqr_sweep``,
``kalman_sweep``, ``_sweep``, ``_stacked_solve``) on several inputs and outputs (the Cholesky
path of ``R = w I``, ``m > 1``), three to five states and a Fortran-ordered ``A``: the result
is the one-weight loop's to the bit (the documented contract), and every weight after the
first stays on the stacked path (the reference is called once, for the first weight).

A fast subset of ``tests/test_riccati_sweep.py::test_sweeps_match_random_systems`` (which
the mutation run's time cap leaves out), with the path asserted as well.
"""

import numpy as np
import pytest

from gncrepro.lq.riccati import sweep
from gncrepro.lq.riccati.solve import kalman, lqr

# (n, m, fortran, seed): well-conditioned random systems, weights over eight decades
CASES = [(3, 2, False, 1), (4, 3, True, 2), (5, 2, False, 3), (2, 2, True, 4), (3, 1, False, 5)]
WEIGHTS = np.array([1e-4, 1e-2, 1.0, 1e2, 1e4])


def _system(n, m, fortran, seed):
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    if fortran:
        A = np.asfortranarray(A)
    B = rng.standard_normal((n, m))
    C = rng.standard_normal((m, n))
    return A, B, C


def _counting(monkeypatch, name, fun):
    calls = []

    def wrapped(*args, **kw):
        calls.append(args)
        return fun(*args, **kw)

    monkeypatch.setattr(sweep, name, wrapped)
    return calls


def _assert_bits(got, ref):
    G, P, infos = got
    assert G.tobytes() == np.stack([r[0] for r in ref]).tobytes()
    assert G.shape == (len(ref), *ref[0][0].shape)
    assert P.tobytes() == np.stack([r[1] for r in ref]).tobytes()
    assert [i.as_dict() for i in infos] == [r[2].as_dict() for r in ref]


@pytest.mark.parametrize("case", CASES)
def test_lqr_sweep_is_the_loop_and_stays_on_the_stacked_path(monkeypatch, case):
    A, B, C = _system(*case)
    m = B.shape[1]
    Q = C.T @ C + 1e-3 * np.eye(A.shape[0])
    ref = [lqr(A, B, Q, w * np.eye(m)) for w in WEIGHTS]
    calls = _counting(monkeypatch, "lqr", lqr)
    _assert_bits(sweep.lqr_sweep(A, B, Q, WEIGHTS), ref)
    assert len(calls) == 1


@pytest.mark.parametrize("case", CASES)
def test_kalman_sweep_is_the_loop_and_stays_on_the_stacked_path(monkeypatch, case):
    A, B, C = _system(*case)
    p = C.shape[0]
    W = np.eye(B.shape[1])
    ref = [kalman(A, B, C, W, w * np.eye(p)) for w in WEIGHTS]
    calls = _counting(monkeypatch, "kalman", kalman)
    _assert_bits(sweep.kalman_sweep(A, B, C, W, WEIGHTS), ref)
    assert len(calls) == 1


def test_a_bad_weight_inside_the_sweep_is_solved_by_the_reference_and_raises_its_error():
    """A non-positive weight after the first leaves the stacked path and raises what ``lqr``
    raises for it; with several inputs the Cholesky factor is where it fails."""
    A, B, C = _system(3, 2, False, 1)
    Q = C.T @ C
    with pytest.raises(ValueError, match=r"^R must be positive definite"):
        sweep.lqr_sweep(A, B, Q, [1.0, 2.0, -1.0, 3.0])
    with pytest.raises(ValueError, match=r"^V must be positive definite"):
        sweep.kalman_sweep(A, B, C, np.eye(2), [1.0, 0.0])


@pytest.mark.parametrize(("n", "k"), [(sweep.SWEEP_MAX, 3), (3, 2)])
def test_the_stacked_path_from_two_weights_and_up_to_sweep_max_states(monkeypatch, n, k):
    """Two weights are enough for the stacked path, and ``SWEEP_MAX`` states are still on it
    (the reference is called once, for the first weight); the result is the loop's."""
    rng = np.random.default_rng(9)
    A = rng.standard_normal((n, n)) / np.sqrt(n) - 2.0 * np.eye(n)
    B = rng.standard_normal((n, 2))
    Q = np.eye(n)
    w = WEIGHTS[:k]
    ref = [lqr(A, B, Q, x * np.eye(2)) for x in w]
    calls = _counting(monkeypatch, "lqr", lqr)
    _assert_bits(sweep.lqr_sweep(A, B, Q, w), ref)
    assert len(calls) == 1


def test_a_non_finite_weight_raises_the_references_error_and_no_warning():
    """The stacked arithmetic on a weight that leaves the path (``inf``, ``nan``: ``inf * 0``
    in ``w I``) is silenced; what the caller sees is the reference's ``ValueError``."""
    import warnings

    A, B, C = _system(3, 1, False, 5)
    for bad in (np.inf, np.nan):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            with pytest.raises(ValueError, match=r"^R must be finite"):
                sweep.lqr_sweep(A, B, C.T @ C, [1.0, 2.0, bad])


def test_one_weight_is_the_one_solve_and_no_weight_is_empty():
    """``k = 1``: the reference's result itself; ``k = 0``: empty results (``K`` with the
    documented ``m`` rows per gain, no solution, no record)."""
    A, B, C = _system(3, 2, False, 1)
    Q = C.T @ C + 1e-3 * np.eye(3)
    _assert_bits(sweep.lqr_sweep(A, B, Q, [2.0]), [lqr(A, B, Q, 2.0 * np.eye(2))])
    K, P, infos = sweep.lqr_sweep(A, B, Q, [])
    assert K.shape[:2] == (0, 2) and K.ndim == 3 and K.size == 0
    assert P.shape[0] == 0 and P.ndim == 3 and P.size == 0 and infos == []


def test_with_one_input_a_refused_weight_leaves_the_others_on_the_stacked_path(monkeypatch):
    """One input (``R = w``): the weights before a non-positive one stay on the stacked path;
    the reference is called for the first weight and the refused one, whose error it raises."""
    A, B, C = _system(3, 1, False, 5)
    Q = C.T @ C + 1e-3 * np.eye(3)
    calls = _counting(monkeypatch, "lqr", lqr)
    with pytest.raises(ValueError, match=r"^R must be positive definite"):
        sweep.lqr_sweep(A, B, Q, [1.0, 2.0, -1.0])
    assert len(calls) == 2
