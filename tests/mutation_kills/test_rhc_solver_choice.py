"""Kill tests (docs/mutation.md) for ``rhc.solvers.make_solver`` and the multiple-shooting
update's bound: a settings object that is not a :class:`CGMRESSettings` is refused by the
solver with the documented ``TypeError`` (``make_solver`` reads no field of it first), each
setting picks its documented class, and ``||[F, E]||`` equal to ``f_bound`` is not above it."""

import types

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import CGMRES, OCP, CGMRESSettings
from gncrepro.rhc.cgmres import CGMRESDiverged
from gncrepro.rhc.multiple_shooting import MultipleShootingCGMRES
from gncrepro.rhc.solvers import make_solver

S = CGMRESSettings(N=3, horizon=1.0, alpha=0.0, kmax=4, zeta=10.0)
X0 = np.array([0.4])


@pytest.fixture(scope="module")
def ocp():
    x, u = sp.symbols("x u")
    ocp = OCP.from_sympy([x], [u], [-x + u], (x**2 + u**2) / 2, x**2, u_bounds=[(-1.0, 1.0)])
    w = ocp.step_unknowns(np.array([0.2]))
    ocp.f(X0, w), ocp.hu(X0, w, X0), ocp.hx(X0, w, X0), ocp.phix(X0)
    return ocp


@pytest.mark.parametrize("settings", [object(), types.SimpleNamespace(N=3, kmax=4)])
def test_settings_that_are_not_cgmres_settings_are_refused(ocp, settings):
    with pytest.raises(TypeError, match="^settings must be a CGMRESSettings, got "):
        make_solver(ocp, settings, "numpy")


def test_each_setting_picks_its_solver(ocp):
    assert type(make_solver(ocp, S, "numpy")) is CGMRES
    assert type(make_solver(ocp, S.replace(shooting="multiple"), "numpy")) is (
        MultipleShootingCGMRES
    )


@pytest.fixture(scope="module")
def ms_at_the_bound(ocp):
    """Multiple-shooting solvers at one ``U`` whose ``f_bound`` is ``||F||`` there (the state
    and costate residuals are zero after ``consistent``) and one float64 step below it."""
    ms = S.replace(shooting="multiple")
    probe = MultipleShootingCGMRES(ocp, ms)
    probe.U = np.tile(ocp.step_unknowns(np.array([0.2])), S.N)
    probe.consistent(X0, 0.0)
    F, E = probe.evaluate(probe.U, X0, probe.X, probe.Lam, S.horizon, 0.0)
    assert not E.any()
    nf = float(np.sqrt(F @ F))
    out = {"nf": nf}
    for key, bound in (("at", nf), ("below", float(np.nextafter(nf, 0)))):
        out[key] = MultipleShootingCGMRES(ocp, ms.replace(f_bound=bound))
        out[key].U = probe.U
    return out


def test_multiple_shooting_f_bound_is_inclusive(ms_at_the_bound):
    assert ms_at_the_bound["at"].update(X0, 0.0, 0.01)[1] == ms_at_the_bound["nf"]
    with pytest.raises(CGMRESDiverged):
        ms_at_the_bound["below"].update(X0, 0.0, 0.01)
