"""Kill test (docs/mutation.md) for the budget of ``verify._bounded_minimum_check``'s L-BFGS-B
(its docstring: at most 500 iterations).  A stand-in problem whose condensed cost is a steep
Rosenbrock valley (``(1 - u0)^2 + 1e6 (u1 - u0^2)^2``, one step, two inputs, ``u0`` in
``[-2, 2]``) takes L-BFGS-B well over 500 iterations from ``(-1.2, 1)``; the result scipy
returns (recorded by a pass-through wrapper of ``scipy.optimize.minimize``) stopped at the
iteration limit, and the check's excess and move are those of that result."""

import types

import numpy as np
import scipy.optimize

from gncrepro.rhc import verify


def _rosenbrock(us, x, T, t):
    u0, u1 = us
    return (1 - u0) ** 2 + 1e6 * (u1 - u0**2) ** 2


def test_lbfgsb_stops_after_500_iterations(monkeypatch):
    seen = []
    real = scipy.optimize.minimize

    def recording(*args, **kw):
        seen.append(real(*args, **kw))
        return seen[-1]

    monkeypatch.setattr(scipy.optimize, "minimize", recording)
    ocp = types.SimpleNamespace(u_bounds=[(-2.0, 2.0), None], condensed_cost=_rosenbrock)
    start = np.array([[-1.2, 1.0]])
    out = verify._bounded_minimum_check(ocp, np.zeros(1), 1.0, start)
    (res,) = seen
    assert res.nit == 500 and res.status == 1  # scipy's status 1: the iteration limit
    J0 = _rosenbrock(start.ravel(), None, None, None)
    assert out["bounded_cost_excess"] == (J0 - res.fun) / abs(res.fun)
    assert out["bounded_input_diff"] == np.max(np.abs(res.x - start.ravel()))
    assert res.fun < J0  # it went down the valley, not yet to its end (0 at (1, 1))
    assert res.fun > 0
