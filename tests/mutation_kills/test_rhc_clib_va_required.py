"""Regression test for ``CompiledProblem``'s entry points that need the Krylov basis ``VA``
(``update``, ``closed_loop``, ``continuation``, and their multiple-shooting and condensed-bounds
forms): a ``VA`` that is not an array (``None``, a list) is refused by name before the kernel
runs.  Before the fix ``None`` reached the kernel as a NULL basis and killed the interpreter
(SIGSEGV), and a list raised a raw ``AttributeError``.  One compiled problem for the module
(``test_rhc_clib_entries``)."""

import numpy as np
import pytest
from test_rhc_clib_entries import _problem  # the shared problem, built once per process

from gncrepro.rhc import CGMRESSettings, make_solver

ST = CGMRESSettings(N=8, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0)
X = np.array([0.4, -0.2, 0.3])


@pytest.fixture(scope="module")
def parts():
    ocp = _problem()
    s = make_solver(ocp, ST, "compiled")
    mod = ocp.compiled
    XL, CB = np.zeros(mod.ms_size(ST.N)), np.zeros(mod.cb_size(ST.N)[0])
    Xs, Uc, NF = np.zeros((3, ocp.nx)), np.zeros((2, ocp.nu)), np.zeros(2)
    plant = np.append(np.array([1.0] + [-np.inf, np.inf] * ocp.nu), 0.0)
    return mod, s, XL, CB, Xs, Uc, NF, plant


@pytest.mark.parametrize("bad", [None, "list"])
def test_every_basis_entry_refuses_a_va_that_is_no_array(parts, bad):
    mod, s, XL, CB, Xs, Uc, NF, plant = parts
    VA = None if bad is None else s.VA.tolist()
    mem = s.mem
    calls = {
        "update": lambda: mod.update(mem, VA, X.copy(), 0.0, 0.01),
        "closed_loop": lambda: mod.closed_loop(mem, VA, Xs, Uc, NF, 0, 2, 0.01, plant),
        "continuation": lambda: mod.continuation(mem, VA, np.array(s.U), X.copy(), 1.0, 2, 5),
        "ms_update": lambda: mod.ms_update(mem, VA, XL, X.copy(), 0.0, 0.01),
        "ms_closed_loop": lambda: mod.ms_closed_loop(mem, VA, XL, Xs, Uc, NF, 0, 2, 0.01, plant),
        "cb_update": lambda: mod.cb_update(mem, VA, CB, X.copy(), 0.0, 0.01),
        "cb_closed_loop": lambda: mod.cb_closed_loop(mem, VA, CB, Xs, Uc, NF, 0, 2, 0.01, plant),
    }
    before = mem.copy()
    for name, call in calls.items():
        with pytest.raises(TypeError, match="^VA must be a C-contiguous float64 array"):
            call()
        np.testing.assert_array_equal(mem, before, err_msg=name)  # refused before the kernel
