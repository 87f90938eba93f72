"""The pair move's search (gncrepro.lq.poles.moves.shift_pair) when no grid point is feasible:
with ``n_angles = 2`` the two lines through the conic's base point meet it only where
``Q~`` is indefinite, so the documented fallback runs (the most nearly feasible point refined
by maximising ``min eig(Q~) / ||Q~||``, then the least gain near it); its move is checked
against the definition: ``Q~ >= 0``, ``P~`` the stabilizing Riccati solution for ``Q~``
(scipy's solve_continuous_are) and ``eig(Lam - G~ P~)`` the targets.  And the default grid
is the signature's 256 angles."""

import numpy as np
from scipy.linalg import solve_continuous_are

from gncrepro.lq.poles import moves as ps

LAM = np.array([[-1.0, 1.0], [-1.0, -1.0]])
GT = np.array([[1.0, 0.2], [0.2, 0.7]])
MU = np.array([-3 + 1j, -3 - 1j])


def _check(Pt, Qt):
    w = np.linalg.eigvalsh(Qt)
    assert w.min() >= -1e-12 * w.max()  # Q~ >= 0 (clipped at rounding)
    # the stabilizing Riccati solution for Q~ and G~ = B B^T (B = chol(G~)): 1e-9 relative
    # (a well-conditioned 2x2 equation)
    B = np.linalg.cholesky(GT)
    Pref = solve_continuous_are(LAM, B, Qt, np.eye(2))
    np.testing.assert_allclose(Pt, Pref, rtol=1e-9, atol=1e-9 * np.abs(Pref).max())
    # the targets, 1e-12 relative to |mu| (a well-conditioned placement)
    ach = np.sort_complex(np.linalg.eigvals(LAM - GT @ Pt))
    np.testing.assert_allclose(ach, np.sort_complex(MU), rtol=0, atol=1e-12 * 3.2)


def test_no_feasible_grid_point_falls_back_to_the_nearly_feasible_refinement():
    calls = []
    fminbound = ps.fminbound

    def counted(*args, **kwargs):
        calls.append(kwargs.get("xatol"))
        return fminbound(*args, **kwargs)

    ps.fminbound = counted
    try:
        Pt, Qt = ps.shift_pair(LAM, GT, MU, np.eye(2), n_angles=2)
    finally:
        ps.fminbound = fminbound
    # the fallback ran: the feasibility search (xatol 1e-13), then the gain search (1e-12)
    assert calls == [1e-13, 1e-12]
    _check(Pt, Qt)


def test_default_grid_is_256_angles():
    Pt, Qt = ps.shift_pair(LAM, GT, MU, np.eye(2))
    _check(Pt, Qt)
    P256, Q256 = ps.shift_pair(LAM, GT, MU, np.eye(2), n_angles=256)
    assert np.array_equal(Pt, P256) and np.array_equal(Qt, Q256)  # bit for bit
