"""``time_updates``' ``max_command_diff`` is the correctly rounded ``|u_replay - u_run|`` also
for run commands held in extended precision (mutation kills, review of
tests/equivalent_mutants.md: the entry argued that the float64 replayed command promotes the
run's commands, which for ``numpy.longdouble`` means extended-precision differences rounded twice).

A replay from the run's own start repeats its commands exactly (test_rhc_timing_and_ms_time.py),
so the replayed ``u`` is known: the run's commands are given back with one entry ``U`` replaced
by a double just under half an ulp of ``u`` (``U = sign(u) (h - h 2^-30)``, ``h = ulp(u) / 2``),
so that ``u - U`` lies just beyond the midpoint ``u -+ h``: rounded once (float64) it is ``u``,
rounded first to 64 bits it is the midpoint, which then rounds to even, ``u -+ 2h`` for an odd
``u``. The expected value is the exact difference rounded once (``fractions.Fraction``).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from test_rhc_timing_and_ms_time import DT, ST, X0, _problem, _run  # the shared run

from gncrepro.rhc.update_timing import time_updates

LD = np.longdouble
pytestmark = pytest.mark.skipif(
    np.finfo(LD).nmant <= np.finfo(float).nmant, reason="longdouble is float64 here"
)


def test_max_command_diff_is_correctly_rounded_for_longdouble_commands():
    ocp, r = _problem(), _run()
    U = np.array(r.u, dtype=float)
    # entries whose 53-bit significand is odd (ties to even then round away from them)
    odd = [(k, j) for k in range(U.shape[0]) for j in range(U.shape[1])
           if int(abs(np.frexp(U[k, j])[0]) * 2.0**53) % 2 == 1]  # fmt: skip
    k, j = max(odd, key=lambda kj: abs(U[kj]))  # the largest: it is the maximum difference
    u = U[k, j]
    h = np.spacing(abs(u)) / 2
    U[k, j] = np.copysign(h - h * 2.0**-30, u)
    exact = float(abs(Fraction(u) - Fraction(U[k, j])))  # one rounding of the exact value
    assert exact == abs(u)  # just beyond the midpoint: rounds back to u
    # rounded to 64 bits first: the midpoint, which rounds to the even neighbour (the check
    # that this case is one where double rounding differs)
    assert float(abs(LD(u) - LD(U[k, j]))) != exact
    out = time_updates(ocp, ST, X0, r.x, U.astype(LD), DT, start="continuation", passes=1)
    assert out["max_command_diff"] == exact
