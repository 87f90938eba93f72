"""Kill tests (docs/mutation.md) for the memory checks of a compiled problem
(``CompiledProblem._mem``, ``memory_size``, ``ms_size``, ``cb_size``, ``__init__``'s sizes):
``mem`` and ``VA`` of the documented sizes accepted, anything smaller or of another shape
refused by name before the kernel runs, and the problem's sizes as the problem has them."""

import numpy as np
import pytest
from test_rhc_clib_entries import _problem  # the shared problem, built once per process

from gncrepro.rhc import CGMRESSettings, make_solver

ST = CGMRESSettings(N=8, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0)
X = np.array([0.4, -0.2, 0.3])


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def test_the_problems_sizes(ocp):
    mod = ocp.compiled
    # 3 states, 2 inputs, w = [u, v, mu_low, mu_high], parameters k, _fb_eps, _dummy_weight
    assert (mod.NX, mod.NU, mod.NW, mod.NP) == (3, 2, 4, 3) and mod.PROJECT is False
    assert mod.ms_size(8) >= 2 * 8 * 3 and mod.ms_size(8) > mod.ms_size(4)
    assert mod.memory_size(8, 60) > mod.memory_size(4, 60) >= 9 + 3 + 2 * 4 * 4
    size, nb = mod.cb_size(8)
    assert nb == 1 and size > mod.cb_size(4)[0] > 0
    assert mod.__name__.startswith("gncrepro_ocp_") and mod.__file__.endswith(".c")


def test_mem_and_va_of_other_sizes_are_refused_by_name(ocp):
    s = make_solver(ocp, ST, "compiled")
    mod, n, F = ocp.compiled, ST.N * ocp.nw, np.zeros(ST.N * ocp.nw)
    U = np.array(s.U)
    assert s.mem.size == mod.memory_size(ST.N, s.kcap)
    assert s.VA.shape == (min(s.kcap, n) + 3, n)
    with pytest.raises(ValueError, match=f"^mem must hold at least {s.mem.size} values"):
        mod.residual_into(s.mem[:-1].copy(), U, X, 1.0, F)
    with pytest.raises(TypeError, match="^mem must be a C-contiguous float64"):
        mod.residual_into(s.mem.astype(np.float32), U, X, 1.0, F)
    shape = rf"\({min(s.kcap, n) + 3}, {n}\)"
    for VA in (s.VA[:-1].copy(), s.VA[:, :-1].copy(), s.VA.ravel().copy()):
        with pytest.raises(ValueError, match=f"^VA must have shape {shape}"):
            mod.update(s.mem, VA, X.copy(), 0.0, 0.01)
    with pytest.raises(TypeError, match="^VA must be a C-contiguous float64"):
        mod.update(s.mem, np.asfortranarray(s.VA), X.copy(), 0.0, 0.01)
    # a VA with more rows than needed is accepted
    big = np.zeros((s.VA.shape[0] + 2, n))
    nf = mod.update(s.mem, big, X.copy(), 0.0, 0.01)
    assert np.isfinite(nf)
