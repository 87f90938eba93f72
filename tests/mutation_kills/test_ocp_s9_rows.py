"""Kill tests (docs/mutation.md) for the numpy rows of a problem (``OCP.f``, ``hx``, ``hu``,
``phix``) against sympy's own derivatives of the Hamiltonian, evaluated independently with
``subs``: the time defaults to 0 (a time-dependent problem tells it), the rows are float arrays
whatever the arguments' dtype (integer states, costates and inputs: an integer row would refuse
the in-place float update of a solver step), and a complex input is refused, not cut to its real
part."""

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP

q, v, u, t = sp.symbols("q v u t")
LAM = sp.symbols("lq lv")
X, W, L = (2, 3), (1,), (5, 7)  # integers on purpose


def _rows(f, stage, phi, tval):
    """``f``, ``H_x``, ``H_u``, ``phi_x`` at ``X, W, L`` by sympy (``H = l + lam^T f``)."""
    H = stage + sum(a * b for a, b in zip(LAM, f, strict=True))
    at = {q: X[0], v: X[1], u: W[0], LAM[0]: L[0], LAM[1]: L[1], t: tval}
    ev = [float(sp.sympify(e).subs(at)) for e in f]
    hx = [float(sp.diff(H, s).subs(at)) for s in (q, v)]
    hu = [float(sp.diff(H, u).subs(at))]
    phix = [float(sp.diff(phi, s).subs(at)) for s in (q, v)]
    return ev, hx, hu, phix


@pytest.fixture(scope="module")
def timed():
    f, stage, phi = [t * v, -q + t * u], (q**2 + v**2 + u**2) / 2 + t * q, t * (q**2 + 3 * v**2) / 2
    ocp = OCP.from_sympy([q, v], [u], f, stage, phi, t=t)
    ocp.hx(np.zeros(2), np.zeros(1), np.zeros(2))  # lambdified here
    return ocp, (f, stage, phi)


@pytest.fixture(scope="module")
def integral():
    """Rows without numbers that are not integers: integer arguments give integer sums."""
    f, stage, phi = [v, -q], (q**2 + v**2 + u**2) / 2, (q**2 + v**2) / 2
    ocp = OCP.from_sympy([q, v], [u], f, stage, phi)
    ocp.hx(np.zeros(2), np.zeros(1), np.zeros(2))
    return ocp, (f, stage, phi)


def test_the_time_defaults_to_zero(timed):
    """At ``t = 0`` (the default) the rows are sympy's at ``t = 0``, not at ``t = 1``."""
    ocp, exprs = timed
    f0, hx0, hu0, phix0 = _rows(*exprs, 0)
    _, hx1, hu1, phix1 = _rows(*exprs, 1)
    assert hx0 != hx1 and hu0 != hu1 and phix0 != phix1  # the problem tells the two apart
    x, w, lam = np.array(X, float), np.array(W, float), np.array(L, float)
    np.testing.assert_allclose(ocp.hx(x, w, lam), hx0, rtol=1e-14, atol=0)
    np.testing.assert_allclose(ocp.hu(x, w, lam), hu0, rtol=1e-14, atol=0)
    np.testing.assert_allclose(ocp.phix(x), phix0, rtol=1e-14, atol=0)
    np.testing.assert_allclose(ocp.f(x, w), f0, rtol=1e-14, atol=0)
    # and a given time is read: sympy's rows at t = 1
    np.testing.assert_allclose(ocp.hx(x, w, lam, 1.0), hx1, rtol=1e-14, atol=0)


def test_rows_of_integer_arguments_are_float_arrays(integral):
    """Integer ``x``, ``w``, ``lam``: each row is float64 with sympy's values, so a solver's
    in-place ``row += 0.5`` is the float sum (an int64 row refuses a float in-place add)."""
    ocp, exprs = integral
    f0, hx0, hu0, phix0 = _rows(*exprs, 0)
    x, w, lam = np.array(X), np.array(W), np.array(L)
    rows = {
        "f": (ocp.f(x, w), f0),
        "hx": (ocp.hx(x, w, lam), hx0),
        "hu": (ocp.hu(x, w, lam), hu0),
        "phix": (ocp.phix(x), phix0),
    }
    for name, (got, ref) in rows.items():
        assert got.dtype == np.float64, name
        got += 0.5
        np.testing.assert_allclose(got, np.add(ref, 0.5), rtol=1e-15, atol=0, err_msg=name)


def test_a_complex_input_is_refused_not_cut_to_its_real_part(integral):
    """``f``'s inputs are read as real numbers: a complex ``w`` raises ``TypeError`` (its
    imaginary part is not dropped with a warning)."""
    ocp, _ = integral
    with pytest.raises(TypeError, match="complex"):
        ocp.f(np.array(X, float), [0.5 + 1j])


def test_integer_inputs_are_read_as_their_values(timed):
    """``f`` at integer ``w``: sympy's ``f`` at those inputs (float64)."""
    ocp, exprs = timed
    f1 = _rows(*exprs, 1)[0]
    got = ocp.f(np.array(X), [1], 1.0)
    assert got.dtype == np.float64
    np.testing.assert_allclose(got, f1, rtol=1e-15, atol=0)
