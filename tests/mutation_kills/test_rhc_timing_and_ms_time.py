"""Kill tests (docs/mutation.md) for the replay timing of a closed loop
(``update_timing.time_updates``, ``summarise_times``) and for the time in the numpy
multiple-shooting solver's residuals (``MultipleShootingCGMRES.retrieve``, ``evaluate``): a
replay from the run's own start reproduces its commands exactly; the arguments' checks; the
percentile's definition; and, for a problem whose dynamics, stage and terminal costs all read
the time, the multiple-shooting residuals against the single-shooting reference's prediction
and residual (zero state and costate residuals where the states follow ``U``)."""

import functools

import numpy as np
import pytest
import sympy as sp
from test_rhc_clib_entries import _problem  # the shared problem, built once per process

from gncrepro.rhc import CGMRES, OCP, CGMRESSettings, simulate
from gncrepro.rhc.multiple_shooting import MultipleShootingCGMRES
from gncrepro.rhc.update_timing import summarise_times, time_updates

ST = CGMRESSettings(
    N=8, horizon=1.0, alpha=0.0, kmax=5, zeta=50.0
)  # fixed: a start by continuation
X0 = np.array([0.4, -0.2, 0.3])
DT = 0.01


@functools.cache
def _run():
    return simulate(_problem(), X0, 5 * DT, DT, ST, backend="compiled", start="continuation")


@functools.cache
def _timed():
    """The quartic, fully time-dependent problem for the multiple-shooting residuals."""
    x, u, t = sp.Symbol("x"), sp.Symbol("u"), sp.Symbol("t")
    stage = (x - sp.sin(t)) ** 2 / 2 + u**4 / 4 + t * u
    ocp = OCP.from_sympy([x], [u], [-x + u + sp.sin(3 * t)], stage, (x - t) ** 2, t=t)
    ocp.hu(np.zeros(1), np.zeros(1), np.zeros(1))
    return ocp


@pytest.fixture(scope="module")
def run():
    return _problem(), _run()


@pytest.fixture(scope="module")
def timed():
    return _timed()


def test_a_replay_from_the_runs_start_reproduces_its_commands(run):
    ocp, r = run
    out = time_updates(ocp, ST, X0, r.x, r.u, DT, start="continuation", passes=2)
    assert set(out) == {"seconds", "passes", "updates", "max_command_diff"}
    assert out["passes"] == 2 and out["updates"] == 5 and out["max_command_diff"] == 0.0
    assert out["seconds"].shape == (5,) and (out["seconds"] > 0).all()
    assert (out["seconds"] < 0.1).all()  # an update of this problem takes microseconds
    # X of n rows (not n + 1) is enough, and the passes default to 3
    out = time_updates(ocp, ST, X0, r.x[:5], r.u, DT, start="continuation")
    assert out["passes"] == 3 and out["max_command_diff"] == 0.0
    # started otherwise than the run (from the given guess), the commands differ
    other = time_updates(ocp, ST, X0, r.x, r.u, DT, passes=1)
    assert other["max_command_diff"] > 1e-6


def test_time_updates_refuses_bad_arguments(run):
    ocp, r = run
    for passes in (0, True, 1.5):
        with pytest.raises(ValueError, match="passes must be an integer >= 1"):
            time_updates(ocp, ST, X0, r.x, r.u, DT, passes=passes)
    with pytest.raises(ValueError, match="dt must be > 0"):
        time_updates(ocp, ST, X0, r.x, r.u, 0.0)
    with pytest.raises(ValueError, match="X has 4 rows, fewer than the 5 updates"):
        time_updates(ocp, ST, X0, r.x[:4], r.u, DT)


def test_summarise_times_in_microseconds():
    s = np.arange(1, 101) * 1e-6  # 1 .. 100 us
    out = summarise_times(s)
    # numpy's linear interpolation: the 99th percentile of 1 .. 100 is 99.01
    assert out["median_us"] == pytest.approx(50.5, rel=1e-12)
    assert out["p99_us"] == pytest.approx(99.01, rel=1e-12)
    assert out["max_us"] == pytest.approx(100.0, rel=1e-12)


def test_multiple_shooting_residuals_read_the_time(timed):
    """At ``t = 0.7`` with ``T = 1`` and integer-valued inputs (``u^3`` of ``3e6`` overflows
    int64: they are read as floats): ``retrieve``'s states and ``F`` are the single-shooting
    prediction and residual (``rtol=1e-14``: the same operations), and ``evaluate`` at those
    states and costates has zero state and costate residuals and the same ``F``."""
    st = CGMRESSettings(N=4, horizon=1.0, alpha=0.0, kmax=4, zeta=10.0, shooting="multiple")
    ms, ss = MultipleShootingCGMRES(timed, st), CGMRES(timed, st.replace(shooting="single"))
    x = np.array([0.3])
    for U in (np.array([0.5, -0.2, 0.1, 0.4]), np.array([3_000_000, 0, -1, 2])):
        xs, lam, F = ms.retrieve(U, x, 1.0, 0.7)
        Uf = U.astype(float)
        np.testing.assert_allclose(xs, ss.predicted(Uf, x, 1.0, 0.7), rtol=1e-14)
        np.testing.assert_allclose(F, ss.residual_T(Uf, x, 1.0, 0.7), rtol=1e-14)
        F2, E = ms.evaluate(U, x, xs[1:], lam[1:], 1.0, 0.7)
        np.testing.assert_allclose(F2, F, rtol=1e-14)
        assert np.abs(E).max() <= 1e-14 * max(1.0, np.abs(xs).max(), np.abs(lam).max())
    # the time matters: at t = 0 another residual
    assert np.abs(ms.retrieve(Uf, x, 1.0, 0.0)[2] - F).max() > 1e-3
