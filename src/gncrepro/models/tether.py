"""In-plane dynamics of a tethered subsatellite (Kokubun, Anazawa & Fujii, seed Eqs. 1-2).

Dimensionless: time ``tau = Omega t`` (one orbit is ``2 pi``), length ``Lambda = l / L``,
tension ``That = T / (m Omega^2 L)``.  State ``x = [Lambda, Theta, Lambda', Theta']``, input
``u = That`` (a tether can only pull: ``That >= 0``)::

    Lambda'' = Lambda Theta'^2 + 2 Lambda Theta' + 3 Lambda cos^2 Theta - That      (Eq. 1)
    Theta''  = -2 (Lambda'/Lambda)(Theta' + 1) - 3 sin Theta cos Theta              (Eq. 2)

Stationkeeping at ``Lambda = Lc``, ``Theta = 0`` needs ``That = 3 Lc``.  Linearised there at
constant tension the characteristic polynomial is ``s^4 + 4 s^2 - 9`` (any ``Lc``): eigenvalues
``+-sqrt(sqrt(13) - 2)`` (real: unstable) and ``+-j sqrt(sqrt(13) + 2)``.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "dynamics",
    "jacobians",
    "equilibrium_tension",
    "linearisation",
    "linearised_eigenvalues_closed_form",
    "ORBIT",
]

#: One orbit in dimensionless time.
ORBIT = 2.0 * np.pi


def dynamics(x, u):
    """``dx/dtau`` for Eqs. 1-2, vectorised over leading axes.

    Parameters
    ----------
    x : array_like, shape (..., 4)
        ``[Lambda, Theta, Lambda', Theta']`` (``Lambda > 0``).
    u : array_like, shape (...) or (..., 1)
        Dimensionless tension ``That``.

    Returns
    -------
    ndarray, shape (..., 4)
    """
    x = np.asarray(x, dtype=float)
    u = np.asarray(u, dtype=float)
    if u.ndim == x.ndim:
        u = u[..., 0]
    lam, th, dlam, dth = x[..., 0], x[..., 1], x[..., 2], x[..., 3]
    c, s = np.cos(th), np.sin(th)
    ddlam = lam * dth**2 + 2 * lam * dth + 3 * lam * c**2 - u
    ddth = -2 * (dlam / lam) * (dth + 1) - 3 * s * c
    return np.stack([dlam, dth, ddlam, ddth], axis=-1)


def jacobians(x, u):
    """``df/dx`` (4, 4) and ``df/du`` (4,) at one state and input."""
    lam, th, dlam, dth = np.asarray(x, dtype=float)  # numpy scalars: overflow -> inf, not raise
    c, s = np.cos(th), np.sin(th)
    fx = np.zeros((4, 4))
    fx[0, 2] = 1.0
    fx[1, 3] = 1.0
    fx[2, 0] = dth**2 + 2 * dth + 3 * c**2
    fx[2, 1] = -6 * lam * s * c
    fx[2, 3] = 2 * lam * dth + 2 * lam
    fx[3, 0] = 2 * dlam * (dth + 1) / lam**2
    fx[3, 1] = -3 * (c**2 - s**2)
    fx[3, 2] = -2 * (dth + 1) / lam
    fx[3, 3] = -2 * dlam / lam
    fu = np.array([0.0, 0.0, -1.0, 0.0])
    return fx, fu


def equilibrium_tension(length: float) -> float:
    """Stationkeeping tension ``That = 3 Lambda`` at ``Theta = 0`` (from Eq. 1)."""
    if length <= 0:
        raise ValueError(f"length must be > 0, got {length}")
    return 3.0 * length


def linearisation(length: float = 1.0):
    """``(A, B)`` about stationkeeping at ``Lambda = length``, ``u = That - 3 length``."""
    x0 = np.array([length, 0.0, 0.0, 0.0])
    return jacobians(x0, equilibrium_tension(length))


def linearised_eigenvalues_closed_form() -> np.ndarray:
    """Roots of ``s^4 + 4 s^2 - 9``: ``+-sqrt(sqrt(13) - 2)``, ``+-j sqrt(sqrt(13) + 2)``."""
    a = np.sqrt(np.sqrt(13.0) - 2.0)
    b = np.sqrt(np.sqrt(13.0) + 2.0)
    return np.array([a, -a, 1j * b, -1j * b])
