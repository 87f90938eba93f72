"""``kernels.fminbound`` on a degenerate interval, against scipy.

The documented contract is scipy's ``minimize_scalar(method="bounded")`` iterate for iterate.
For ``x1 == x2 == 0`` with ``xatol = 0`` both tolerances are 0 (``tol1 = sqrt(eps) |xf| +
xatol / 3`` with ``xf = 0``) and the loop test ``|xf - xm| > tol2 - (b - a) / 2`` is ``0 > 0``:
scipy evaluates the function once, at 0, and stops.
"""

from scipy.optimize import minimize_scalar

from gncrepro.lq.poles.kernels import fminbound


def test_zero_width_interval_at_the_origin_evaluates_once_as_scipy():
    ours, theirs = [], []

    def f(x, log):
        log.append(x)
        return (x - 1.0) ** 2

    x, fun = fminbound(lambda x: f(x, ours), 0.0, 0.0, xatol=0.0)
    res = minimize_scalar(
        lambda x: f(x, theirs), bounds=(0.0, 0.0), method="bounded", options={"xatol": 0.0}
    )
    assert theirs == [0.0] and res.nfev == 1  # scipy's behaviour, the reference
    assert ours == theirs
    assert (x, fun) == (res.x, res.fun) == (0.0, 1.0)
