"""Kill tests (docs/mutation.md) for the solver settings (``CGMRESSettings.__post_init__``,
``horizon_at``, ``replace``): every field's documented range refused by name at its edge and
accepted just inside, and the horizon's three regimes in closed form."""

import math

import pytest

from gncrepro.rhc import CGMRESSettings

BASE = dict(N=4, horizon=2.0, alpha=1.0, kmax=3, zeta=10.0)


@pytest.mark.parametrize("field, value, match", [
    ("N", 0, "N must be an integer >= 1"), ("N", 2.0, "N must be an integer >= 1"),
    ("N", True, "N must be an integer >= 1"), ("kmax", 0, "kmax must be an integer >= 1"),
    ("kmax", False, "kmax must be an integer >= 1"),
    ("horizon", 0.0, "horizon must be a number > 0"), ("horizon", -1, "horizon must be a"),
    ("horizon", True, "horizon must be a number > 0"), ("horizon", "2", "horizon must be a"),
    ("horizon", math.inf, "horizon must be finite"), ("horizon", math.nan, "horizon must be a"),
    ("zeta", 0, "zeta must be a number > 0"), ("zeta", math.inf, "zeta must be finite"),
    ("fd_step", 0.0, "fd_step must be a number > 0"), ("fd_step", math.inf, "fd_step must be f"),
    ("f_bound", 0.0, "f_bound must be a number > 0"),
    ("alpha", True, "alpha must be a number"), ("alpha", "1", "alpha must be a number"),
    ("alpha", math.inf, "alpha must be finite"), ("alpha", -math.inf, "alpha must be finite"),
    ("alpha", math.nan, "alpha must be finite"),
    ("mode", "moving", "mode must be one of"), ("shooting", "double", "shooting must be one of"),
    ("condense_bounds", 1, "condense_bounds must be True or False"),
])  # fmt: skip
def test_each_field_is_refused_by_name(field, value, match):
    with pytest.raises(ValueError, match="^" + match):
        CGMRESSettings(**{**BASE, field: value})


def test_the_edges_inside_are_accepted():
    CGMRESSettings(N=1, horizon=1e-300, alpha=0, kmax=1, zeta=1e-300, fd_step=1e-300,
                   f_bound=math.inf, mode="fixed_final_time", shooting="multiple")  # fmt: skip
    CGMRESSettings(N=2, horizon=3, alpha=-2, kmax=2, zeta=5, fd_step=1, condense_bounds=True)
    with pytest.raises(ValueError, match="^condense_bounds=True needs shooting='single'"):
        CGMRESSettings(**BASE, condense_bounds=True, shooting="multiple")


def test_horizon_at_in_its_three_regimes():
    s = CGMRESSettings(**BASE)
    assert s.horizon_at(0.0) == 0.0
    assert s.horizon_at(0.5) == pytest.approx(2.0 * (1 - math.exp(-0.5)), rel=1e-15)
    full = s.replace(alpha=0.0)
    assert full.horizon_at(0.0) == 2.0 and full.horizon_at(7.0) == 2.0
    assert s.replace(alpha=-1.0).horizon_at(3.0) == 2.0
    fixed = s.replace(mode="fixed_final_time")
    assert fixed.horizon_at(0.5) == 1.5 and fixed.horizon_at(2.0) == 0.0
    assert fixed.horizon_at(3.0) == 0.0  # past the final time: none left
    assert s.replace(kmax=7).kmax == 7 and s.kmax == 3
    with pytest.raises(ValueError, match="^kmax must be an integer >= 1"):
        s.replace(kmax=0)
