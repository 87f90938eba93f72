"""Kill tests (docs/mutation.md) for the size guards of ``CompiledProblem._mem``: arrays one
value (or one row) short of the documented sizes are refused by name, and arrays with the wrong
number of columns too.  The short arrays are views into larger buffers, so that an unguarded
kernel call stays inside owned memory (a missed refusal is then a failed ``pytest.raises``,
not a crash of the process).  One compiled problem for the module (``test_rhc_clib_entries``)."""

import numpy as np
import pytest
from test_rhc_clib_entries import _problem  # the shared problem, built once per process

from gncrepro.rhc import CGMRESSettings, make_solver

ST = CGMRESSettings(N=8, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0)
X = np.array([0.4, -0.2, 0.3])
PAD = 4096  # values past every short view: room for the kernel if a guard is missing


@pytest.fixture(scope="module")
def ocp():
    return _problem()


@pytest.fixture
def solver(ocp):
    return make_solver(ocp, ST, "compiled")


def _short_mem(s, missing=1):
    """``s.mem`` less its last ``missing`` values, a view into a larger buffer."""
    big = np.full(s.mem.size + PAD, np.nan)
    big[: s.mem.size] = s.mem
    return big[: s.mem.size - missing]


def test_mem_one_value_short_is_refused_before_the_kernel(ocp, solver):
    # CompiledProblem's contract: mem of memory_size(N, kcap) floats, refused by name otherwise
    s, mod = solver, ocp.compiled
    n = ST.N * ocp.nw
    U, F = np.array(s.U), np.zeros(n)
    assert s.mem.size == mod.memory_size(ST.N, s.kcap)
    with pytest.raises(ValueError, match=f"^mem must hold at least {s.mem.size} values, it holds"):
        mod.residual_into(_short_mem(s), U, X.copy(), 1.0, F)
    with pytest.raises(ValueError, match=f"^mem must hold at least {s.mem.size} values"):
        mod.update(_short_mem(s), s.VA, X.copy(), 0.0, 0.01)
    # the documented size itself (a view of it too) is accepted and gives the same residual
    F0, F1 = np.zeros(n), np.zeros(n)
    mod.residual_into(s.mem, U, X.copy(), 1.0, F0)
    mod.residual_into(_short_mem(s, missing=0), U, X.copy(), 1.0, F1)
    np.testing.assert_array_equal(F1, F0)  # the same kernel on the same values: same bits


def test_va_one_row_short_is_refused_by_the_krylov_capacity_of_mem(ocp, solver):
    # VA needs min(kcap, N NW) + 3 rows, kcap being mem[8] (here 60, so 35 rows for n = 32)
    s, mod = solver, ocp.compiled
    n = ST.N * ocp.nw
    assert s.mem[8] == s.kcap == 60 and s.VA.shape == (n + 3, n)
    big = np.zeros((s.VA.shape[0] + PAD // n + 1, n))
    short = big[: s.VA.shape[0] - 1]
    with pytest.raises(ValueError, match=rf"^VA must have shape \({n + 3}, {n}\), got \({n + 2}, "):
        mod.update(s.mem, short, X.copy(), 0.0, 0.01)
    # exactly the rows needed, as a view of the larger buffer: accepted, ||F|| finite
    assert np.isfinite(mod.update(s.mem, big[: s.VA.shape[0]], X.copy(), 0.0, 0.01))


def test_va_with_one_column_more_is_refused(ocp, solver):
    # the columns must be N NW exactly (the kernel's row stride); more memory is no excuse
    s, mod = solver, ocp.compiled
    n = ST.N * ocp.nw
    wide = np.zeros((s.VA.shape[0] + 2, n + 1))
    with pytest.raises(
        ValueError, match=rf"^VA must have shape \({n + 3}, {n}\), got \({n + 5}, {n + 1}\)"
    ):
        mod.update(s.mem, wide, X.copy(), 0.0, 0.01)
