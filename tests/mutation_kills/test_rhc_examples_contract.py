"""Kill tests (docs/mutation.md) for the examples' closed loop and task check
(``Example.simulate``, ``examples._upright``) on a hand-made example (a scalar integrator, the
numpy solver: nothing compiled), and for the compiler's name (``codegen.compiler``): what the
docstrings promise."""

import shutil
import types

import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP, CGMRESSettings, InputPlant
from gncrepro.rhc.codegen import compiler
from gncrepro.rhc.examples import Example, _upright


@pytest.fixture(scope="module")
def example():
    """``x' = u - x``, quadratic cost: the loop drives ``x`` to 0 from 1."""
    x, u = sp.symbols("x u")
    ocp = OCP.from_sympy([x], [u], [u - x], (x**2 + u**2) / 2, x**2)
    ocp.hu(np.zeros(1), np.zeros(1), np.zeros(1))  # lambdified in the setup
    st = CGMRESSettings(N=4, horizon=0.5, alpha=0.0, kmax=4, zeta=20.0)
    return Example(name="integrator", ocp=ocp, settings=st, dt=0.05, x0=(1.0,), u0=(0.3,),
                   t_final=0.25)  # fmt: skip


def test_example_simulate_runs_the_examples_loop(example):
    """Over the example's own length by default, from its ``x0``, with its plant (forward
    Euler: ``x_{k+1} = x_k + dt (u_k - x_k)`` exactly, which RK4 is not), its start guess
    ``u0`` (the first command differs for another guess: from the given start the first
    update moves ``U`` by ``dt`` times its rate only), and ``kw`` passed on; a length given
    overrides the default."""
    run = example.simulate(backend="numpy")
    assert run.t[-1] == pytest.approx(0.25, abs=1e-12) and run.x.shape == (6, 1)
    assert run.x[0, 0] == 1.0
    euler = run.x[:-1, 0] + 0.05 * (run.u[:, 0] - run.x[:-1, 0])
    np.testing.assert_allclose(run.x[1:, 0], euler, rtol=1e-15, atol=0)
    other = Example(**{**example.__dict__, "u0": (-0.3,)}).simulate(backend="numpy")
    assert abs(other.u[0, 0] - run.u[0, 0]) > 0.1
    short = example.simulate(0.1, backend="numpy")
    assert short.t[-1] == pytest.approx(0.1, abs=1e-12) and short.x.shape == (3, 1)
    rk4 = example.simulate(backend="numpy", plant=InputPlant(method="rk4"))
    rk4_euler = rk4.x[:-1, 0] + 0.05 * (rk4.u[:, 0] - rk4.x[:-1, 0])
    assert np.abs(rk4.x[1:, 0] - rk4_euler).max() > 1e-5


def test_upright_measures_the_last_second():
    """``t >= t_end - 1`` (the instant one second before the end included), the worst
    ``|x_angle - target|`` and the worst ``|x_j|`` over ``others`` (0 with none), success only
    if both are strictly below the tolerance (binary fractions: exact)."""
    t = np.array([0.0, 0.5, 1.0, 1.5, 2.0])
    x = np.array([
        [9.0, 9.0, 9.0],    # t = 0, outside the window
        [8.0, 8.0, -8.0],   # t = 0.5, outside
        [3.5, 0.125, 0.0],  # t = 1.0, the window's first instant: the worst angle
        [3.25, -0.25, 0.5],
        [3.0, 0.0, -0.375],
    ])  # fmt: skip
    run = types.SimpleNamespace(t=t, x=x)
    out = _upright(run, 0, 3.25, (1, 2), 1.0)
    assert out == {"angle_error": 0.25, "other_error": 0.5, "success": True}
    assert _upright(run, 0, 3.25, (1,), 0.25) == {"angle_error": 0.25, "other_error": 0.25,
                                                  "success": False}  # fmt: skip
    assert _upright(run, 0, 3.25, (2,), 0.5)["success"] is False  # 0.25 < 0.5, 0.5 not < 0.5
    assert _upright(run, 0, 3.25, (1,), 0.5)["success"] is True
    assert _upright(run, 2, 0.5, (), 1.0) == {"angle_error": 0.875, "other_error": 0.0,
                                              "success": True}  # fmt: skip
    assert type(out["angle_error"]) is float and type(out["success"]) is bool


def test_compiler_is_the_first_word_of_cc_on_the_path(monkeypatch):
    """The first word of ``$CC`` (the rest are flags), resolved on ``PATH``; else ``cc``."""
    if shutil.which("gcc") is None or shutil.which("cc") is None:
        pytest.skip("needs gcc and cc on PATH")
    monkeypatch.setenv("CC", "gcc -O2 -march=native")
    assert compiler() == shutil.which("gcc")
    monkeypatch.delenv("CC")
    assert compiler() == shutil.which("cc")
