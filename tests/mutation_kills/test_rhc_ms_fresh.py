"""Kill tests (docs/mutation.md) for a fresh compiled multiple-shooting solver
(``CompiledMultipleShootingCGMRES.__init__``, ``consistent``, ``CompiledProblem.ms_consistent``):
no states before the first update (they are made consistent with ``U`` then, so the first
update is the numpy reference's), a state given as integers read as floats, and a short state
refused by its name."""

import numpy as np
import pytest
from test_rhc_clib_entries import _problem  # the shared problem, built once per process

from gncrepro.rhc import CGMRESSettings, make_solver

ST = CGMRESSettings(N=8, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0, shooting="multiple")
X = np.array([1.0, -2.0, 0.0])


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def test_a_fresh_solver_has_no_states_until_its_first_update(ocp):
    a, b = make_solver(ocp, ST, "numpy"), make_solver(ocp, ST, "compiled")
    assert b.X is None and b.Lam is None
    _, nf_a = a.update(X, 0.3, 0.01)
    _, nf_b = b.update(X, 0.3, 0.01)
    # lambdify and C round differently: 1e-9 relative (test_rhc_clib_entries.py)
    assert nf_b == pytest.approx(nf_a, rel=1e-9)
    np.testing.assert_allclose(b.X, a.X, rtol=0, atol=1e-6 * np.abs(a.X).max())


def test_consistent_reads_an_integer_state_as_floats(ocp):
    a, b = make_solver(ocp, ST, "compiled"), make_solver(ocp, ST, "compiled")
    a.consistent([1, -2, 0], 0.3)
    b.consistent(X, 0.3)
    np.testing.assert_array_equal(a.X, b.X)
    np.testing.assert_array_equal(a.Lam, b.Lam)
    with pytest.raises(ValueError, match="^x must hold at least 3"):
        ocp.compiled.ms_consistent(a.mem, a.XL, X[:2].copy(), 0.3)
