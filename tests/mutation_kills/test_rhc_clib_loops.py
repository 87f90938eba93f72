"""Kill tests (docs/mutation.md) for the checks of the compiled closed loops' entry points
(``CompiledProblem.closed_loop``, ``ms_closed_loop``, ``cb_closed_loop``): every array's shape
or size refused before the kernel (which trusts them) is called, by the array's name, and the
edges the checks admit (no steps, ``X`` with exactly ``k1 + 1`` rows) run.  One compiled
problem for the module (the same as ``test_rhc_clib_entries.py``'s)."""

import functools

import numpy as np
import pytest
from test_rhc_clib_entries import _problem  # the shared problem, built once per process

from gncrepro.rhc import CGMRESSettings, make_solver

ST = CGMRESSettings(N=8, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0)
X0 = np.array([0.4, -0.2, 0.3])
DT = 0.01
KINDS = {"single": {}, "ms": {"shooting": "multiple"}, "cb": {"condense_bounds": True}}


@functools.cache
def _solver(kind):
    s = make_solver(_problem(), ST.replace(**KINDS[kind]), "compiled")
    s.U = np.tile(_problem().step_unknowns(np.array([0.2, -0.1])), ST.N)
    return s


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def call(kind, X, Ucmd, NF, k0, k1, plant):
    s, mod = _solver(kind), _problem().compiled
    if kind == "single":
        return mod.closed_loop(s.mem, s.VA, X, Ucmd, NF, k0, k1, DT, plant)
    if kind == "ms":
        return mod.ms_closed_loop(s.mem, s.VA, s.XL, X, Ucmd, NF, k0, k1, DT, plant)
    return mod.cb_closed_loop(s.mem, s.VA, s.CB, X, Ucmd, NF, k0, k1, DT, plant)


def arrays(k1=3, rows=None):
    X = np.zeros((k1 + 1 if rows is None else rows, 3))
    X[0] = X0
    # [gain, low_0, high_0, low_1, high_1, method]: no limits, RK4
    plant = np.array([1.0, -1e300, 1e300, -1e300, 1e300, 0.0])
    return X, np.zeros((k1, 2)), np.zeros(k1), plant


@pytest.mark.parametrize("kind", list(KINDS))
def test_the_loops_run_at_the_edges_the_checks_admit(ocp, kind):
    """No steps (``k0 == k1``): nothing diverges, ``X`` beyond ``x_0`` untouched; two steps
    into an ``X`` of exactly ``k1 + 1`` rows: the states move, finite."""
    if kind == "ms":
        _solver(kind).consistent(X0, 0.0)
    X, U, NF, plant = arrays(0)
    assert call(kind, X, U, NF, 0, 0, plant) == -1
    X, U, NF, plant = arrays(2)
    assert call(kind, X, U, NF, 0, 2, plant) == -1
    assert np.isfinite(X).all() and np.abs(X[2] - X[0]).max() > 1e-4


@pytest.mark.parametrize("kind", list(KINDS))
def test_each_bad_array_is_refused_by_its_name(ocp, kind):
    X, U, NF, plant = arrays(3)
    cases = [
        # X: one column short; too few rows for k1; k0 above k1
        ((X[:, :2].copy(), U, NF, 0, 3, plant), ValueError, r"^X must have shape \(> 3, 3\)"),
        ((np.zeros((3, 3)), U, NF, 0, 3, plant), ValueError, r"^X must have shape"),
        ((X, U, NF, 2, 1, plant), ValueError, r"^X must have shape"),
        ((X[0].copy(), U, NF, 0, 0, plant), ValueError, r"^X must have shape"),
        ((X, np.zeros((3, 1)), NF, 0, 3, plant), ValueError, r"^Ucmd must have 2 columns"),
        ((X, np.zeros((2, 2)), NF, 0, 3, plant), ValueError, r"^Ucmd must hold at least 6 "),
        ((X, U, np.zeros(2), 0, 3, plant), ValueError, r"^NF must hold at least 3 "),
        ((X, U, NF, 0, 3, plant[:5].copy()), ValueError, r"^plant must hold at least 6 "),
        ((X.astype(np.float32), U, NF, 0, 3, plant), TypeError, r"^X must be a C-contiguous"),
    ]
    for args, exc, match in cases:
        with pytest.raises(exc, match=match):
            call(kind, *args)
    if kind == "cb":
        s, mod = _solver("cb"), ocp.compiled
        size = mod.cb_size(ST.N)[0]
        with pytest.raises(ValueError, match=f"^CB must hold at least {size} values"):
            mod.cb_closed_loop(s.mem, s.VA, s.CB[:-1], X, U, NF, 0, 3, DT, plant)
        with pytest.raises(ValueError, match=f"^CB must hold at least {size} values"):
            mod.cb_closed_loop(s.mem, s.VA, s.CB[:1], X, U, NF, 0, 3, DT, plant)
    if kind == "ms":
        s, mod = _solver("ms"), ocp.compiled
        with pytest.raises(ValueError, match="^XL must hold at least"):
            mod.ms_closed_loop(s.mem, s.VA, s.XL[:-1], X, U, NF, 0, 3, DT, plant)
