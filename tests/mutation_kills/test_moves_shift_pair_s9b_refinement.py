"""The local refinement of the pair move (gncrepro.lq.poles.moves.shift_pair) on coarse grids.

The search picks the least-gain feasible point of its grid (``n_angles`` lines through one
point of the plane ``tr(G~ P~) = tr(Lam) - (mu1 + mu2)``) and refines it locally; the
refinement may only improve on that point (it keeps the grid point when the local search
ends higher).  The grid is rebuilt here independently: the same lines, the conic's points on
each from the quadratic ``f(r) = det(Lam - G~ (P0 + r E)) - mu1 mu2`` (fitted exactly from
three values, roots by ``np.roots``), feasibility ``min eig(Q~) >= -1e-12 ||Q~||``.  A
coarse grid may also miss a narrow feasible arc: the move is then refused by name, never a
point off the conic.  The requests are random draws feasible by construction (``Lam``, ``B``
and ``Q0 >= 0`` at random, the targets the closed loop of scipy's LQR for ``Q0``, as in
test_poles_moves_feasible_pairs), their values written out; on the 5-angle one the local
search ends higher than the grid point (1.788 against 1.707)."""

import numpy as np
import pytest

from gncrepro.lq.poles import moves as ps

# (Lam, B, BtW (None: B^T), mu, n_angles)
REQUESTS = {
    "coarse 5": (
        [[-0.5880366002808199, -1.0492140656020525], [-2.1425107811470006, 0.5628192976057848]],
        [[-1.382749874505499, 0.06538173265005112], [0.2795105229579694, 1.4245838453068234]],
        [[-0.639174972847163, -0.03710775733317284], [1.884371788253058, 0.05465118681894252]],
        [-2.609057863161997 + 0.37253322566113667j, -2.609057863161997 - 0.37253322566113667j],
        5,
    ),
}


def _request(name):
    L, B, BtW, mu, n = REQUESTS[name]
    L, B = np.array(L), np.array(B)
    BtW = B.T if BtW is None else np.array(BtW)
    return L, B @ B.T, BtW, np.array(mu), n


def _grid_least_gain(Lam, Gt, BtW, mu, n):
    """Least ``||BtW P~||_F`` over the feasible conic points on the n lines of the sweep."""
    tau = np.trace(Lam) - (mu[0] + mu[1]).real
    delta = (mu[0] * mu[1]).real
    a = np.array([Gt[0, 0], 2 * Gt[0, 1], Gt[1, 1]])  # tr(Gt P) = a . (p11, p12, p22)
    p0 = tau * a / (a @ a)
    vt = np.linalg.svd(a[None, :])[2]  # rows 1, 2: a basis of the plane's directions

    def sym(v):
        return np.array([[v[0], v[1]], [v[1], v[2]]])

    best = np.inf
    for phi in np.linspace(0.0, np.pi, n, endpoint=False):
        E = sym(np.cos(phi) * vt[1] + np.sin(phi) * vt[2])

        def f(r, E=E):
            return np.linalg.det(Lam - Gt @ (sym(p0) + r * E)) - delta

        fm, f0, fp = f(-1.0), f(0.0), f(1.0)
        for r in np.roots([(fp + fm) / 2 - f0, (fp - fm) / 2, f0]):
            if abs(r.imag) > 1e-9 * max(1.0, abs(r)):
                continue
            P = sym(p0) + r.real * E
            Q = P @ Gt @ P - Lam.T @ P - P @ Lam
            if np.linalg.eigvalsh(Q)[0] >= -1e-12 * np.linalg.norm(Q):
                best = min(best, np.linalg.norm(BtW @ P))
    return best


@pytest.mark.parametrize("name", sorted(REQUESTS))
def test_refined_move_gains_no_more_than_the_best_point_of_its_grid(name):
    Lam, Gt, BtW, mu, n = _request(name)
    Pt, Qt = ps.shift_pair(Lam, Gt, mu, BtW, n_angles=n)
    ach = np.sort_complex(np.linalg.eigvals(Lam - Gt @ Pt))
    # a move: the targets (1e-9, a 2x2 eigenproblem of a well-separated pair) ...
    np.testing.assert_allclose(ach, np.sort_complex(mu), rtol=0, atol=1e-9)
    # ... and no more gain than the grid's best feasible point (independently rebuilt);
    # 1e-9 relative for the rounding of the two constructions of the same points
    best = _grid_least_gain(Lam, Gt, BtW, mu, n)
    assert np.isfinite(best)
    assert np.linalg.norm(BtW @ Pt) <= best * (1 + 1e-9)


def test_a_coarse_grid_that_misses_the_feasible_arc_refuses_by_name_or_places_the_pair():
    # three angles on a request whose feasible arc lies between them: the move, if made,
    # must still be a conic point (the targets placed, Q~ >= 0), else the named refusal
    Lam = np.array(
        [[-0.47657904055841377, 1.3889799748383085], [0.35145507618731386, -0.47433298683443925]]
    )
    B = np.array(
        [[-1.9442649759855442, -1.3077531969011476], [1.0868307847683634, -0.050604063111342405]]
    )
    mu = np.array([-1.2524134601963637, -0.24623466260889104])
    Gt = B @ B.T
    try:
        Pt, Qt = ps.shift_pair(Lam, Gt, mu, B.T, n_angles=3)
    except ps.StepwiseFailure as exc:
        assert "finds no nonnegative weight" in str(exc)
        return
    ach = np.sort(np.linalg.eigvals(Lam - Gt @ Pt).real)
    np.testing.assert_allclose(ach, np.sort(mu), rtol=0, atol=1e-9)  # a 2x2 real pair
    w = np.linalg.eigvalsh(Qt)
    assert w[0] >= -1e-12 * w[1]
