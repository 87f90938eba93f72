"""Linear-quadratic layer: verified Riccati solves and single-mode closed forms.

Sign convention everywhere: ``u = -K x`` with ``K = R^-1 B^T P`` (python-control's).
"""

from gncrepro.lq.riccati import RiccatiError, RiccatiInfo, kalman, lqr

__all__ = ["RiccatiError", "RiccatiInfo", "kalman", "lqr"]
