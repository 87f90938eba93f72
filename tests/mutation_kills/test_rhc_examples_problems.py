"""Kill tests (docs/mutation.md) for the examples' problems (``examples.cartpole``,
``pendubot``, ``hexacopter``, ``mobilerobot``, ``_quadratic``, ``_settings``,
``_pendubot_dynamics``): each problem's dynamics, stage and terminal cost evaluated at random
points against a numpy transcription of its docstring's equations (the pendubot's
accelerations by ``np.linalg.solve`` of its mass matrix), its bounds, weights, settings and
set-up, and each task check on hand-made runs.  Each problem is built (sympy) and lambdified
once per module, by its own fixture (a test of one example builds that one), and evaluated in
the tests (``rtol=1e-12``: the same formulas in another order, rounding of terms of order up
to 1e3)."""

import types

import numpy as np
import pytest
from _examples_built import example_fixture

from gncrepro.rhc import examples

G = 9.80665
RT = 1e-12


def _example(name):
    ex = examples.EXAMPLES[name]()
    ex.ocp.stage_cost(np.zeros(ex.ocp.nx), np.zeros(ex.ocp.nu))  # lambdified here
    ex.ocp.hu(np.zeros(ex.ocp.nx), np.zeros(ex.ocp.nw), np.zeros(ex.ocp.nx))
    return ex


cartpole = example_fixture("cartpole", _example)
pendubot = example_fixture("pendubot", _example)
hexacopter = example_fixture("hexacopter", _example)
mobilerobot = example_fixture("mobilerobot", _example)


@pytest.fixture(scope="module")
def exs(cartpole, pendubot, hexacopter, mobilerobot):
    """Every example, by name (for the tests that loop over them)."""
    return {ex.name: ex for ex in (cartpole, pendubot, hexacopter, mobilerobot)}


def quad(e, w):
    return 0.5 * float(np.sum(np.asarray(w) * np.asarray(e) ** 2))


def cartpole_f(x, u):
    y, th, dy, dth = x
    mc, mp, lp = 2.0, 0.2, 0.5
    den = mc + mp * np.sin(th) ** 2
    ddy = (u[0] + mp * np.sin(th) * (lp * dth**2 + G * np.cos(th))) / den
    ddth = (-u[0] * np.cos(th) - mp * lp * dth**2 * np.cos(th) * np.sin(th)
            - (mc + mp) * G * np.sin(th)) / (lp * den)  # fmt: skip
    return np.array([dy, dth, ddy, ddth])


def pendubot_f(x, u):
    q1, q2, w1, w2 = x
    m1, m2, l1, d1, d2, J1, J2 = 0.2, 0.7, 0.3, 0.15, 0.257, 0.006, 0.051
    c2, h = np.cos(q2), m2 * l1 * d2 * np.sin(q2)
    M = np.array([[J1 + J2 + m1 * d1**2 + m2 * (l1**2 + d2**2 + 2 * l1 * d2 * c2),
                   J2 + m2 * (d2**2 + l1 * d2 * c2)],
                  [J2 + m2 * (d2**2 + l1 * d2 * c2), J2 + m2 * d2**2]])  # fmt: skip
    c = np.array([-h * (2 * w1 * w2 + w2**2), h * w1**2])
    s12 = np.sin(q1 + q2)
    g = np.array([G * ((m1 * d1 + m2 * l1) * np.sin(q1) + m2 * d2 * s12), G * m2 * d2 * s12])
    acc = np.linalg.solve(M, np.array([u[0], 0.0]) - c - g)
    return np.array([w1, w2, *acc])


HEX = dict(m=1.44, l=0.23, k=1.6e-9, I=(0.0348, 0.0459, 0.0977), gamma=0.01, z0=5.0)
HEX_Q = [1, 1, 1, 0.01, 0.01, 0, 0.01, 0.01, 0.01, 0.1, 0.1, 0.001]


def hex_f(x, u):
    m, arm, k, (Ix, Iy, Iz), gamma = HEX["m"], HEX["l"], HEX["k"], HEX["I"], HEX["gamma"]
    ph, th, ps = x[3:6]
    dph, dth, dps = x[9:12]
    U1 = u.sum()
    U2 = arm * (-u[0] / 2 - u[1] - u[2] / 2 + u[3] / 2 + u[4] + u[5] / 2)
    U3 = arm * np.sqrt(3) / 2 * (-u[0] + u[2] + u[3] - u[5])
    U4 = k * (-u[0] + u[1] - u[2] + u[3] - u[4] + u[5]) - gamma * dps
    acc = [(np.cos(ps) * np.sin(th) * np.cos(ph) + np.sin(ps) * np.sin(ph)) * U1 / m,
           (np.sin(ps) * np.sin(th) * np.cos(ph) - np.cos(ps) * np.sin(ph)) * U1 / m,
           -G + np.cos(th) * np.cos(ph) * U1 / m,
           (Iy - Iz) / Ix * dth * dps + U2 / Ix,
           (Iz - Ix) / Iy * dph * dps + U3 / Iy,
           (Ix - Iy) / Iz * dph * dth + U4 / Iz]  # fmt: skip
    return np.concatenate([x[6:9], x[9:12], acc])


def hex_err(x, t):
    ref = np.array([np.sin(2 * t), 1 - np.cos(2 * t), HEX["z0"] + 2 * np.sin(t)])
    dref = np.array([2 * np.cos(2 * t), 2 * np.sin(2 * t), 2 * np.cos(t)])
    return np.concatenate([x[:3] - ref, x[3:6], x[6:9] - dref, x[9:12]])


OBST = [(1.0, 0.25, 0.5), (2.0, -0.25, 0.5)]


def robot_state_cost(x, t):
    return (10 * (x[0] - 0.4 * t) ** 2 + x[1] ** 2 + 0.01 * x[2] ** 2) / 2


def check_problem(ocp, f, stage, phi, nu, rng, scale=1.0, times=(0.0,)):
    for _ in range(3):
        x = scale * rng.uniform(-1, 1, ocp.nx)
        u = rng.uniform(-1, 1, nu) + (0.0 if nu < 6 else 3.0)
        for t in times:
            np.testing.assert_allclose(ocp.f(x, u, t), f(x, u, t), rtol=RT, atol=RT)
            assert float(ocp.stage_cost(x, u, t)) == pytest.approx(stage(x, u, t), rel=RT)
            assert ocp.terminal_cost(x, t) == pytest.approx(phi(x, t), rel=RT)


def test_cartpole(cartpole):
    ex = cartpole
    e = lambda x: [x[0], x[1] - np.pi, x[2], x[3]]  # noqa: E731
    q = [2.5, 10.0, 0.01, 0.01]
    check_problem(ex.ocp, lambda x, u, t: cartpole_f(x, u),
                  lambda x, u, t: quad(e(x), q) + u[0] ** 2 / 2,
                  lambda x, t: quad(e(x), q), 1, np.random.default_rng(1), 3.0)  # fmt: skip
    assert ex.ocp.u_bounds == [(-15.0, 15.0)] and ex.ocp.bound == "dummy"
    assert ex.ocp.dummy_weights() == [0.1]
    assert (ex.name, ex.dt, ex.x0, ex.u0, ex.t_final) == ("cartpole", 0.001, (0.0,) * 4,
                                                         (0.01,), 10.0)  # fmt: skip


def test_pendubot(pendubot):
    ex = pendubot
    e = lambda x: [x[0] - np.pi, x[1], x[2], x[3]]  # noqa: E731
    q = [1.0, 1.0, 0.1, 0.1]
    check_problem(ex.ocp, lambda x, u, t: pendubot_f(x, u),
                  lambda x, u, t: quad(e(x), q) + 0.1 * u[0] ** 2 / 2,
                  lambda x, t: quad(e(x), q), 1, np.random.default_rng(2), 3.0)  # fmt: skip
    assert ex.ocp.u_bounds == [(-5.0, 5.0)] and ex.ocp.bound == "dummy"
    assert ex.ocp.dummy_weights() == [0.1]
    assert (ex.name, ex.dt, ex.x0, ex.u0, ex.t_final) == ("pendubot", 0.001, (0.0,) * 4,
                                                         (0.01,), 10.0)  # fmt: skip


def test_hexacopter(hexacopter):
    ex = hexacopter
    hover = HEX["m"] * G / 6
    check_problem(ex.ocp, lambda x, u, t: hex_f(x, u),
                  lambda x, u, t: quad(hex_err(x, t), HEX_Q) + quad(u - hover, [0.01] * 6),
                  lambda x, t: quad(hex_err(x, t), HEX_Q), 6, np.random.default_rng(3), 2.0,
                  times=(0.0, 0.7, 2.3))  # fmt: skip
    assert ex.ocp.u_bounds == [(0.144, 6.0)] * 6 and ex.ocp.bound == "dummy"
    assert ex.ocp.dummy_weights() == [0.1] * 6
    assert (ex.name, ex.dt, ex.x0, ex.t_final) == ("hexacopter", 0.001, (0.0,) * 12, 10.0)
    assert ex.u0 == pytest.approx((hover,) * 6, rel=1e-15)


def test_mobilerobot(mobilerobot):
    """Also the obstacles' inequality rows: ``mu - g - sqrt(mu^2 + g^2 + 0.1^2)`` with ``g =
    R^2 - (X - X_c)^2 - (Y - Y_c)^2`` (the last two of the 8 unknowns: 2 inputs, 2 x 2 bound
    multipliers, 2 obstacle multipliers), and ``H_x`` with the multipliers' share."""
    ex = mobilerobot
    ocp = ex.ocp
    check_problem(ocp, lambda x, u, t: np.array([u[0] * np.cos(x[2]), u[0] * np.sin(x[2]), u[1]]),
                  lambda x, u, t: robot_state_cost(x, t)
                  + (0.1 * (u[0] * np.cos(x[2]) - 0.4) ** 2 + 0.1 * u[1] ** 2) / 2,
                  robot_state_cost, 2, np.random.default_rng(4), 2.0, times=(0.0, 1.7))  # fmt: skip
    assert ocp.u_bounds == [(-1.0, 1.0)] * 2 and ocp.bound == "fb" and ocp.nw == 8
    rng = np.random.default_rng(5)
    for _ in range(3):
        x, t = rng.uniform([0, -1, -1], [3, 1, 1]), 0.9
        w = np.zeros(8)
        w[:2], w[6:] = rng.uniform(-1, 1, 2), rng.uniform(0, 1, 2)
        g = np.array([R**2 - (x[0] - a) ** 2 - (x[1] - b) ** 2 for a, b, R in OBST])
        mu = w[6:]
        rows = ocp.hu(x, w, np.zeros(3), t)
        np.testing.assert_allclose(rows[6:], mu - g - np.sqrt(mu**2 + g**2 + 0.01), rtol=RT,
                                   atol=RT)  # fmt: skip
        v = w[0]
        hx = np.array(
            [
                10 * (x[0] - 0.4 * t),
                x[1],
                0.01 * x[2] - 0.1 * (v * np.cos(x[2]) - 0.4) * v * np.sin(x[2]),
            ]
        )
        for (a, b, _), m in zip(OBST, mu, strict=True):
            hx += m * np.array([-2 * (x[0] - a), -2 * (x[1] - b), 0.0])
        np.testing.assert_allclose(ocp.hx(x, w, np.zeros(3), t), hx, rtol=RT, atol=RT)
    assert (ex.name, ex.dt, ex.x0, ex.u0, ex.t_final) == ("mobilerobot", 0.001, (0.0,) * 3,
                                                         (0.1, 0.1), 10.0)  # fmt: skip


def test_settings_and_plants(exs):
    want = {"cartpole": (100, 2.0, 0.0, 5, False), "pendubot": (50, 1.0, 0.0, 5, False),
            "hexacopter": (50, 1.0, 1.0, 5, True),
            "mobilerobot": (50, 1.5, 0.0, 10, True)}  # fmt: skip
    for name, (N, T, alpha, kmax, condense) in want.items():
        s = exs[name].settings
        assert (s.N, s.horizon, s.alpha, s.kmax, s.condense_bounds) == (N, T, alpha, kmax,
                                                                        condense)  # fmt: skip
        assert s.zeta == 1000.0 and s.fd_step == 1e-8
        assert exs[name].plant.method == "euler" and exs[name].plant.gain == 1.0


def run_of(t, x):
    return types.SimpleNamespace(t=np.asarray(t, dtype=float), x=np.asarray(x, dtype=float))


def test_swing_up_checks(exs):
    """Upright over the last second within 0.05 in every state: the angle is state 1 (cart
    pole) or 0 (pendubot), the others at 0."""
    t = np.arange(0, 3.01, 0.5)
    for name, angle in (("cartpole", 1), ("pendubot", 0)):
        x = np.zeros((t.size, 4))
        x[:, angle] = np.pi
        x[0] = 5.0  # before the last second: not looked at
        assert exs[name].check(run_of(t, x))["success"] is True
        for j in range(4):
            bad = x.copy()
            bad[-1, j] += 0.06
            out = exs[name].check(run_of(t, bad))
            assert out["success"] is False, (name, j)
        bad = x.copy()
        bad[-1, angle] += 0.04
        assert exs[name].check(run_of(t, bad))["success"] is True


def test_hexacopter_check(hexacopter):
    """On the reference with the body level: error 0, success; 0.3 m off or rolled by 0.7 rad
    (``cos 0.7 = 0.76 < 0.8``) in the last 5 s fails; earlier, anything goes."""
    check = hexacopter.check
    t = np.arange(0, 10.01, 0.5)
    x = np.zeros((t.size, 12))
    x[:, :3] = np.stack([np.sin(2 * t), 1 - np.cos(2 * t), 5 + 2 * np.sin(t)], axis=1)
    early = t < 4.9
    x[early, 0] += 3.0
    x[early, 3] = 1.5
    out = check(run_of(t, x))
    assert out["success"] is True and out["position_error"] < 1e-12
    assert out["min_body_z_up"] == 1.0
    off = x.copy()
    off[-3, 2] += 0.3
    out = check(run_of(t, off))
    assert out["success"] is False and out["position_error"] == pytest.approx(0.3, rel=1e-12)
    tilt = x.copy()
    tilt[-2, 3], tilt[-4, 4] = 0.7, 0.2
    out = check(run_of(t, tilt))
    assert out["min_body_z_up"] == pytest.approx(np.cos(0.7), rel=1e-14)
    assert out["success"] is False
    x[t >= 5.0, 3] = 0.6  # cos 0.6 = 0.825: upright enough
    assert check(run_of(t, x))["success"] is True


def test_mobilerobot_check(mobilerobot):
    """Clearance from both obstacles along the run (a path along ``Y = 1`` clears the first
    by 0.276 at its closest), the final error from ``(0.4 t_end, 0)`` below 0.05 in each
    coordinate."""
    check = mobilerobot.check
    t = np.linspace(0, 10, 11)
    x = np.zeros((t.size, 3))
    x[:, 0], x[:, 1] = 0.4 * t, 1.0
    x[-1, :2] = [4.0 + 0.01, -0.02]
    # closest: (0.8, 1) and (1.2, 1) to the first centre, 0.776 - 0.5
    clear = np.hypot(0.2, 0.75) - 0.5
    out = check(run_of(t, x))
    assert out["min_clearance"] == pytest.approx(clear, rel=1e-12)
    assert out["final_error"] == pytest.approx([0.01, 0.02], rel=1e-9)
    assert out["success"] is True
    far = x.copy()
    far[-1, 1] = 0.06  # 0.06 off the line at the end
    assert check(run_of(t, far))["success"] is False
    far[-1, :2] = [4.06, 0.0]
    assert check(run_of(t, far))["success"] is False
    x[5, :2] = [2.0, 0.0]  # 0.25 from the second centre: inside
    out = check(run_of(t, x))
    assert out["min_clearance"] == pytest.approx(-0.25, rel=1e-12) and out["success"] is False
