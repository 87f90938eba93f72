"""Kill tests (docs/mutation.md) for the Python side of :class:`CompiledCGMRES`'s closed loop
and update (``_plant``, ``closed_loop``'s default method, ``update``'s bound, the fallback of
``continuation_in_horizon`` past the Krylov capacity).  Each is checked against the documented
contract: only ``limits[: 1 + 2 nu]`` are read, the default integrator is RK4, the limits are
any real numbers (converted to float64), ``||F||`` equal to ``f_bound`` is not above it, and
the fallback runs GMRES with ``inner`` iterations per step.  One compiled problem for the
module (``test_rhc_clib_entries``)."""

import dataclasses

import numpy as np
import pytest
from test_rhc_clib_entries import _problem  # the shared problem, built once per process

import gncrepro.rhc.cgmres as cgmres_module
from gncrepro.rhc import CGMRESSettings, InputPlant, make_solver
from gncrepro.rhc.cgmres import CGMRESDiverged

ST = CGMRESSettings(N=8, horizon=1.0, alpha=1.0, kmax=5, zeta=50.0)
X0 = np.array([0.4, -0.2, 0.3])
DT, STEPS = 0.01, 6


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def _loop(ocp, limits, *method):
    """``STEPS`` steps of the compiled closed loop from one start; returns ``X, Ucmd, NF``."""
    s = make_solver(ocp, ST, "compiled")
    s.U = np.tile(ocp.step_unknowns(np.array([0.2, -0.1])), ST.N)
    X = np.zeros((STEPS + 1, ocp.nx))
    X[0] = X0
    Ucmd, NF = np.zeros((STEPS, ocp.nu)), np.zeros(STEPS)
    assert s.closed_loop(X, Ucmd, NF, 0, STEPS, DT, limits, *method) == -1
    return X, Ucmd, NF


def _same(a, b):
    for p, q in zip(a, b, strict=True):
        np.testing.assert_array_equal(p, q)  # the same kernel on the same inputs: same bits


def test_default_method_is_rk4(ocp):
    # closed_loop's signature and docstring: method "rk4" unless told
    lim = InputPlant().limits(ocp.nu)
    _same(_loop(ocp, lim), _loop(ocp, lim, "rk4"))


def test_limits_past_the_documented_entries_are_not_read(ocp):
    # docstring: clip(limits[0] u, limits[1 + 2 j], limits[2 + 2 j]): 1 + 2 nu entries used;
    # the padding 1.0 would read as the integrator's index 1 (Euler) if it reached the kernel
    lim = InputPlant(low=[-0.3, -0.2], high=[0.3, 0.2]).limits(ocp.nu)
    assert lim.size == 1 + 2 * ocp.nu
    padded = np.concatenate([lim, np.ones(2 * ocp.nu)])
    rk4 = _loop(ocp, lim, "rk4")
    _same(_loop(ocp, padded, "rk4"), rk4)
    # and the integrator does show in the states (so the comparison above can fail)
    assert np.abs(_loop(ocp, lim, "euler")[0][1:] - rk4[0][1:]).max() > 1e-9


def test_limits_of_another_real_dtype_are_converted_to_float64(ocp):
    # limits are real numbers; the kernel's plant array is float64 whatever dtype they come in
    lim = InputPlant(low=[-0.3, -0.2], high=[0.3, 0.2]).limits(ocp.nu)
    want = _loop(ocp, lim, "rk4")
    _same(_loop(ocp, lim.astype(np.longdouble), "rk4"), want)  # float64 values: exact in both
    _same(_loop(ocp, [float(v) for v in lim], "rk4"), want)


def test_norm_equal_to_the_bound_is_not_divergence(ocp):
    # CGMRES.update: CGMRESDiverged if ||F|| is NaN or *above* f_bound; equal is accepted
    U0 = np.tile(ocp.step_unknowns(np.array([0.2, -0.1])), ST.N)
    a = make_solver(ocp, ST, "compiled")
    a.U = U0
    _, nf = a.update(X0, 0.0, DT)
    b = make_solver(ocp, dataclasses.replace(ST, f_bound=float(nf)), "compiled")
    b.U = U0
    u, nf_b = b.update(X0, 0.0, DT)
    assert nf_b == nf  # the same kernel on the same start
    np.testing.assert_array_equal(b.U, a.U)  # and the update was made
    # just below it: refused by name, nothing changed
    c = make_solver(ocp, dataclasses.replace(ST, f_bound=float(np.nextafter(nf, 0))), "compiled")
    c.U = U0
    with pytest.raises(CGMRESDiverged, match=r"^\|\|F\|\| = "):
        c.update(X0, 0.0, DT)
    np.testing.assert_array_equal(c.U, U0)


def test_continuation_past_the_krylov_capacity_runs_inner_iterations(ocp, monkeypatch):
    # continuation_in_horizon's docstring: GMRES with `inner` iterations per step; past the
    # kernel's capacity kcap (60) the inherited numpy march runs, min(n, inner) of them
    seen = []
    real = cgmres_module.gmres_fixed

    def spy(mv, b, x0, k):
        seen.append(k)
        return real(mv, b, x0, k)

    st = dataclasses.replace(ST, N=16)  # n = 16 * 4 = 64 unknowns, more than the capacity
    s = make_solver(ocp, st, "compiled")
    assert s.kcap == 60 and s.U.size == 64
    monkeypatch.setattr(cgmres_module, "gmres_fixed", spy)
    w = ocp.step_unknowns(np.array([0.2, -0.1]))
    nf = s.continuation_in_horizon(X0, 1.0, w, steps=3, inner=62)
    assert seen == [62, 62, 62] and np.isfinite(nf)
