"""Kill tests (docs/mutation.md) for the memory :class:`CompiledCGMRES.__init__` lays out for
the kernel (``kernel.c``: ``cfg = [mode, T_f, alpha, ...]``, mode 0 receding, 1 fixed final
time; ``VA`` the Krylov basis in all rows but the last two, which are scratch): an update in the
``"fixed_final_time"`` mode measures ``||F||`` at the horizon ``T(t) = max(t_f - t, 0)``
(``gncrepro.rhc.settings``), and an update whose Krylov basis fills ``VA`` (``kmax = N NW``)
matches the numpy reference :class:`CGMRES` of the same settings.  The problem is
``test_rhc_clib_entries.py``'s (one compiled library, built once per process)."""

import numpy as np
import pytest
from test_rhc_clib_entries import ST, X, _problem  # the shared problem, built once per process

from gncrepro.rhc import InputPlant, make_solver

TIME, DT = 0.3, 0.01


@pytest.fixture(scope="module")
def ocp():
    return _problem()


def start(ocp, N):
    rng = np.random.default_rng(7)
    U = np.tile(ocp.step_unknowns(np.array([0.2, -0.1])), N)
    return U + 0.01 * rng.normal(size=U.size)


def pair(ocp, settings):
    """The numpy reference and the compiled solver of ``settings``, from the same ``U``."""
    a, b = make_solver(ocp, settings, "numpy"), make_solver(ocp, settings, "compiled")
    U = start(ocp, settings.N)
    a.U, b.U = U.copy(), U.copy()
    return a, b, U


def assert_same_update(a, b, nf_a, nf_b):
    # as test_rhc_clib_entries.py: lambdify and C round differently, amplified to about 1e-8
    # relative by the forward differences of the update
    assert nf_b == pytest.approx(nf_a, rel=1e-9)
    np.testing.assert_allclose(b.U, a.U, rtol=0, atol=1e-6 * np.abs(a.U).max())
    np.testing.assert_allclose(b.Udot, a.Udot, rtol=0, atol=2e-5 * np.abs(a.Udot).max())


def test_fixed_final_time_update_uses_the_remaining_time(ocp):
    """``mode="fixed_final_time"``: ``T(t) = t_f - t`` (``horizon`` is ``t_f``), so the update's
    ``||F||`` (before it, ``CGMRES.update``) is that of the residual at ``T = 0.7`` for
    ``t_f = 1``, ``t = 0.3``, not the receding ``T_f (1 - exp(-alpha t)) = 0.26``; the update
    itself is the reference's."""
    s = ST.replace(mode="fixed_final_time")
    assert s.horizon == 1.0 and s.horizon_at(TIME) == pytest.approx(0.7, abs=1e-15)
    a, b, U = pair(ocp, s)
    want = np.linalg.norm(a.residual_T(U, X, 1.0 - TIME, TIME))
    receding = np.linalg.norm(a.residual_T(U, X, ST.horizon_at(TIME), TIME))
    assert abs(want - receding) > 1e-3 * want  # the two modes are told apart here
    _, nf_a = a.update(X, TIME, DT)
    _, nf_b = b.update(X, TIME, DT)
    assert nf_b == pytest.approx(want, rel=1e-12)
    assert_same_update(a, b, nf_a, nf_b)


def test_fixed_final_time_closed_loop_is_the_updates(ocp):
    """The compiled closed loop reads the same mode: its ``||F||`` per step equals that of the
    reference's updates at ``t = k dt`` (from ``t = 0``, ``T = t_f - t``), the states held
    (``X[k + 1]`` not checked: the plant is not the subject here)."""
    s = ST.replace(mode="fixed_final_time")
    a, b, U = pair(ocp, s)
    steps = 3
    Xs = np.zeros((steps + 1, ocp.nx))
    Xs[0] = X
    Ucmd, NF = np.zeros((steps, ocp.nu)), np.zeros(steps)
    lim = InputPlant().limits(ocp.nu)  # no clipping, gain 1
    assert b.closed_loop(Xs, Ucmd, NF, 0, steps, DT, lim) == -1
    for k in range(steps):
        _, nf = a.update(Xs[k], k * DT, DT)
        assert NF[k] == pytest.approx(nf, rel=1e-8)  # rounding, amplified by the updates


@pytest.mark.parametrize("kmax", [3, 4])
def test_update_whose_krylov_basis_fills_va_is_the_references(ocp, kmax):
    """``N = 1``, ``N NW = 4`` unknowns, ``kmax`` 3 or 4: the basis takes ``kmax + 1`` of
    ``VA``'s ``N NW + 3 = 7`` rows and the scratch rows are the last two (``kernel.c``), apart
    from the basis, so each GMRES update is the reference's (``gmres_fixed``, the same
    iterations; the second and third start from the previous rates)."""
    s = ST.replace(N=1, kmax=kmax)
    a, b, _ = pair(ocp, s)
    assert b.VA.shape == (ocp.nw + 3, ocp.nw)
    for k in range(3):
        _, nf_a = a.update(X, TIME + k * DT, DT)
        _, nf_b = b.update(X, TIME + k * DT, DT)
        assert_same_update(a, b, nf_a, nf_b)
