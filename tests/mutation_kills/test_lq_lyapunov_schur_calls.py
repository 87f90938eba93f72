"""``gncrepro.lq.lyapunov.real_schur`` against its documented contract (mutation kills).

- the same ``dgees`` call as ``scipy.linalg.schur`` with the same (queried) workspace, so the
  same bits, also at an order where the workspace matters (``dgees`` reduces to Hessenberg
  form in blocks from order 128 on only with the optimal workspace: order 140);
- ``overwrite=True`` on a Fortran-contiguous float64 ``M``: the decomposition is made in ``M``'s
  own storage (what the option is for: no copy);
- the unsorted form does not call the sort callback (f2py writes a warning to stderr for every
  eigenvalue whose callback returns no value);
- the refusals for each ``dgees`` failure code are ``scipy.linalg.schur``'s (type and message),
  by a wrapper of ``dgees`` that reports the code after the real call (the only way to reach
  LAPACK's rare failure codes deterministically), the same wrapper given to scipy.
"""

from __future__ import annotations

import types

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.linalg._decomp_schur as sla_schur_module
from scipy.linalg import lapack

from gncrepro.lq import lyapunov
from gncrepro.lq.lyapunov import real_schur


@pytest.fixture
def empty_cache(monkeypatch):
    monkeypatch.setattr(lyapunov, "_GEES_LWORK", {})


def _rand(n, seed):
    return np.random.default_rng(seed).standard_normal((n, n))


@pytest.mark.parametrize("sort_lhp", [False, True])
def test_blocked_order_is_scipys_bit_for_bit(sort_lhp, empty_cache):
    M = _rand(140, 7)
    T, Z, sdim = real_schur(np.asfortranarray(M), sort_lhp=sort_lhp)
    ref = sla.schur(M, sort="lhp" if sort_lhp else None, check_finite=False)
    # documented: the same routine and the same (optimal) workspace as scipy, so the same bits
    assert np.array_equal(T, ref[0]) and np.array_equal(Z, ref[1])
    assert sdim == (ref[2] if sort_lhp else 0)
    # and a Schur form of M (orthogonal similarity to 1e-12 relative at order 140)
    assert np.abs(Z @ T @ Z.T - M).max() <= 1e-12 * np.abs(M).max() * 140


def test_overwrite_decomposes_in_the_callers_storage():
    M0 = _rand(6, 3)
    M = np.asfortranarray(M0.copy())
    T, Z, _ = real_schur(M, overwrite=True)
    # the option's purpose: no copy of a Fortran-contiguous float64 M, T is formed in M
    assert np.shares_memory(T, M)
    Tr, Zr = sla.schur(M0, check_finite=False)
    assert np.array_equal(T, Tr) and np.array_equal(Z, Zr)  # the same bits as without it


def test_unsorted_form_does_not_call_the_sort_callback(capfd, empty_cache):
    M = _rand(5, 4)
    capfd.readouterr()
    T, Z, sdim = real_schur(np.asfortranarray(M))
    T2, Z2, _ = real_schur(np.asfortranarray(M))  # the cached workspace too
    out, err = capfd.readouterr()
    # no output at all: f2py warns on stderr whenever a called sort callback returns None
    assert out == "" and err == ""
    assert sdim == 0 and np.array_equal(T, T2) and np.array_equal(Z, Z2)


def _gees_reporting(info_code):
    """A ``dgees`` that makes the real call and then reports ``info_code`` (query untouched)."""

    def dgees(select, a, *args, **kwargs):
        result = lapack.dgees(select, a, *args, **kwargs)
        if kwargs.get("lwork") == -1:
            return result
        return (*result[:-1], info_code)

    return dgees


def _scipy_schur_refusal(monkeypatch, M, sort, gees):
    monkeypatch.setattr(sla_schur_module, "get_lapack_funcs", lambda names, arrays: (gees,))
    with pytest.raises((ValueError, np.linalg.LinAlgError)) as exc:
        sla.schur(M, sort=sort, check_finite=False)
    monkeypatch.undo()
    return exc.type, str(exc.value)


@pytest.mark.parametrize("code", ["n+1", "n+2", "1", "n", "-3"])
@pytest.mark.parametrize("sort_lhp", [False, True])
def test_refusals_are_scipys(code, sort_lhp, monkeypatch):
    n = 4
    info = {"n+1": n + 1, "n+2": n + 2, "1": 1, "n": n, "-3": -3}[code]
    M = _rand(n, 11)
    gees = _gees_reporting(info)
    want_type, want_msg = _scipy_schur_refusal(monkeypatch, M, "lhp" if sort_lhp else None, gees)
    monkeypatch.setattr(lyapunov, "lapack", types.SimpleNamespace(dgees=gees))
    # documented: the refusals of scipy.linalg.schur, the same type and message for each code
    with pytest.raises(want_type) as exc:
        real_schur(np.asfortranarray(M), sort_lhp=sort_lhp)
    assert exc.type is want_type and str(exc.value) == want_msg
