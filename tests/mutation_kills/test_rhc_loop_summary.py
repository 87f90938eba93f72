"""Kill tests (docs/mutation.md) for a closed-loop run's summary and export
(``ClosedLoopRun.summary``, ``to_dict``, ``closed_loop.bound_violation``) on hand-made runs
whose every entry is known: binary fractions, so the values are exact."""

import numpy as np

from gncrepro.rhc.closed_loop import ClosedLoopRun, bound_violation


def run(applied=True):
    t = np.arange(5) * 0.25
    x = np.array([[1.0, 0.0], [0.5, 0.25], [0.25, -0.5], [0.125, 0.75], [-0.25, 0.5]])
    u = np.array([[2.0, -1.0], [-0.75, 0.5], [0.25, 1.5], [1.0, -0.25]])
    ua = np.clip(u, -0.5, 1.25) if applied else None
    return ClosedLoopRun(t=t, x=x, u=u, residual_norm=np.array([0.5, 2.0, 0.25, 0.125]),
                         start_residual_norm=4.0, u_applied=ua,
                         u_bounds=((-0.5, 1.25), (None, 1.0)), seconds_per_update=1e-4)  # fmt: skip


def test_summary_reports_each_entry():
    s = run().summary()
    assert s == {
        "steps": 4, "final_state": [-0.25, 0.5], "min_u": [-0.75, -1.0], "max_u": [2.0, 1.5],
        "min_u_applied": [-0.5, -0.5], "max_u_applied": [1.25, 1.25],
        # u0 = 2 is 0.75 above 1.25 (u0 = -0.75 only 0.25 below -0.5); u1 = 1.5 is 0.5 above 1
        "max_bound_violation": 0.75, "max_residual_norm": 2.0, "final_residual_norm": 0.125,
        "start_residual_norm": 4.0, "seconds_per_update": 1e-4,
    }  # fmt: skip
    bare = run(applied=False).summary()  # nothing received: the raw inputs
    assert bare["min_u_applied"] == [-0.75, -1.0] and bare["max_u_applied"] == [2.0, 1.5]


def test_to_dict_thins_the_arrays_but_not_the_summary():
    r = run()
    d = r.to_dict(every=2)
    np.testing.assert_array_equal(d["t"], [0.0, 0.5, 1.0])
    np.testing.assert_array_equal(d["x"], r.x[[0, 2, 4]])
    np.testing.assert_array_equal(d["u"], r.u[[0, 2]])
    np.testing.assert_array_equal(d["u_applied"], r.u_applied[[0, 2]])
    np.testing.assert_array_equal(d["residual_norm"], [0.5, 0.25])
    assert d["summary"] == r.summary()
    full = run(applied=False).to_dict()
    np.testing.assert_array_equal(full["u_applied"], r.u)
    np.testing.assert_array_equal(full["t"], r.t)


def test_bound_violation_per_side():
    """The largest distance outside a bound, 0 inside; one-sided and unbounded inputs; an
    input column after an unbounded one is still checked; no steps: 0; integers read as
    floats."""
    u = np.array([[0.5, 3.0, -4.0], [0.75, -1.0, 2.0]])
    assert bound_violation(u, [(0.0, 1.0), None, (-3.0, None)]) == 1.0  # -4 is 1 below -3
    assert bound_violation(u, [None, (None, 2.5), None]) == 0.5
    assert bound_violation(u, [(0.625, 1.0), None, None]) == 0.125  # 0.5 below 0.625
    assert bound_violation(u, [(0.0, 1.0), (-1.0, 3.0), (-4.0, 2.0)]) == 0.0
    assert bound_violation(np.zeros((0, 3)), [(0.0, 1.0), None, None]) == 0.0
    assert bound_violation(np.array([[0.5]]), [(0.0, 1.0)]) == 0.0  # one value, inside
    assert bound_violation(np.array([[2.0]]), [(0.0, 1.0)]) == 1.0  # one value, outside
    big = np.array([[2**62 + 2**61]], dtype=np.int64)  # b[0] - u overflows in int64
    assert bound_violation(big, [(-(2**62), None)]) == 0.0
