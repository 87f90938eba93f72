"""Kill tests (docs/mutation.md) for the point at which ``verify._minimum_checks`` compares the
costate gradient with central differences: the inputs moved inside their bounds (5 % of the
interval), then each entry by its own random offset of at most 1 % of its input's interval
(1 for a free input), in both directions.  The offsets are seeded (``default_rng(0)``): the
recorded check rows of a run are the same on every run.  The point is read from the first
residual the check evaluates (a recording subclass of the numpy reference solver); and the
check itself tells a minimum from a point that is not one."""

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import CGMRES, OCP, CGMRESSettings, verify

ST = CGMRESSettings(N=6, horizon=1.0, alpha=0.0, kmax=5, zeta=10.0)
LO, HI = -0.5, 0.8  # u0's bounds (interval 1.3); u1 free


class Recording(CGMRES):
    def residual_T(self, U, x, T, t=0.0):
        self.seen.append(np.array(U, dtype=float))
        return super().residual_T(U, x, T, t)


@pytest.fixture(scope="module")
def case():
    x, u = sp.Symbol("x"), sp.symbols("u0:2")
    ocp = OCP.from_sympy([x], list(u), [-x + u[0] + u[1]], (x**2 + u[0] ** 2 + u[1] ** 2) / 2,
                         x**2, u_bounds=[(LO, HI), None], bound="fb")  # fmt: skip
    s = Recording(ocp, ST)
    s.seen = []
    # inputs: u0 below its 5 % margin on the even steps (moved in), inside on the odd ones
    useq = np.column_stack([np.where(np.arange(6) % 2, 0.3, -0.49), np.linspace(-1, 1, 6)])
    U = verify.on_manifold(ocp, useq)
    s.residual_T(U, np.array([0.7]), 1.0)  # lambdified here
    return s, useq, U


def _probe(case):
    s, useq, U = case
    s.seen.clear()
    out = verify._minimum_checks(s, np.array([0.7]), 1.0, U, useq)
    return out, s.seen[0].reshape(6, s.problem.nw)[:, :2]


def test_the_gradient_is_probed_near_the_interior_inputs(case):
    """Offsets from the inputs moved 5 % inside: each within 1 % of its interval, both signs,
    all different (a random direction, not one shift of every entry)."""
    _, useq, _ = case
    _, probe = _probe(case)
    inside = useq.copy()
    inside[:, 0] = np.clip(inside[:, 0], LO + 0.05 * 1.3, HI - 0.05 * 1.3)
    off = (probe - inside) / np.array([1.3, 1.0])
    assert np.all(np.abs(off) <= 0.01 + 1e-15)
    assert (off > 0).any() and (off < 0).any()
    assert np.unique(off).size == off.size
    # seeded: numpy's default_rng(0) offsets, the same on every run
    ref = 0.01 * np.random.default_rng(0).uniform(-1, 1, (6, 2))
    np.testing.assert_allclose(off, ref, rtol=0, atol=1e-15)


def test_the_adjoint_matches_central_differences_there(case):
    """The costate gradient at the probe equals the central differences (``h = 1e-6``:
    truncation ~1e-12, rounding ~1e-10 relative)."""
    out, _ = _probe(case)
    assert out["adjoint_rel_error"] < 1e-7
    assert out["hessian_min_ratio"] > 0  # a convex quadratic: positive definite
