"""The fixed-iteration GMRES of each C/GMRES update (:mod:`gncrepro.rhc.cgmres`, which
re-exports it): ``kmax`` Arnoldi steps from the previous rate, no restart, on a matrix-free
product.
"""

from __future__ import annotations

import numpy as np

__all__ = ["gmres_fixed"]


def gmres_fixed(matvec, b: np.ndarray, x0: np.ndarray, kmax: int) -> np.ndarray:
    """``kmax`` iterations of GMRES (Arnoldi with modified Gram-Schmidt, no restart).

    Returns the iterate minimising ``||b - A x||`` over ``x0 + K_k`` (stops early on a
    breakdown, i.e. an exact solution: the new direction's norm ``h_{j+1,j}`` at most
    ``1e-14 ||A v_j||``, a test that does not depend on the scale of ``b``; it was relative to
    ``||r0||`` before, which stopped GMRES after one iteration whenever ``||b||`` exceeded about
    ``1e14 ||A||``).

    See Also
    --------
    gncrepro.rhc.cgmres.CGMRES : Calls it at every update.
    scipy.sparse.linalg.gmres : Restarted GMRES to a tolerance.

    References
    ----------
    Saad & Schultz, "GMRES: a generalized minimal residual algorithm for solving nonsymmetric linear
    systems", SIAM J. Sci. Stat. Comput. 7(3), 856-869 (1986); Kelley, *Iterative Methods for Linear
    and Nonlinear Equations*, SIAM (1995) (the matrix-free forward-difference products).
    """
    r0 = b - matvec(x0)
    beta = np.linalg.norm(r0)
    if beta == 0.0 or kmax <= 0:
        return x0
    n = b.size
    k = min(kmax, n)
    V = np.zeros((k + 1, n))
    Hm = np.zeros((k + 1, k))
    V[0] = r0 / beta
    j_used = k
    for j in range(k):
        w = matvec(V[j])
        scale = np.linalg.norm(w)  # ||A v_j||: the breakdown test is relative to it
        for i in range(j + 1):
            Hm[i, j] = w @ V[i]
            w = w - Hm[i, j] * V[i]
        Hm[j + 1, j] = np.linalg.norm(w)
        if Hm[j + 1, j] <= 1e-14 * scale:
            j_used = j + 1
            break
        V[j + 1] = w / Hm[j + 1, j]
    e1 = np.zeros(j_used + 1)
    e1[0] = beta
    y, *_ = np.linalg.lstsq(Hm[: j_used + 1, :j_used], e1, rcond=None)
    return x0 + V[:j_used].T @ y
