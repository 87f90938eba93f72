"""The structure families against their closed forms (mutation kills): the plate's lowest modes
against a brute-force enumeration of ``(j, k)``, its shapes orthonormal under the plate's mass
(unit modal mass), the beam's frequencies ``omega_1 i^2`` and the documented defaults.

Reference: Blevins, *Formulas for Natural Frequency and Mode Shape* (1979), the pinned-pinned
beam and the simply supported rectangular plate (the formulas in
:mod:`gncrepro.models.structures`).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from gncrepro.models.structures import (
    beam_frequencies,
    pinned_beam,
    plate,
    plate_modes,
    plate_shapes,
    structure_from_dict,
)


def _brute_force_modes(n, aspect):
    """The n lowest (j, k) of a wide enumeration (j, k <= 40), ties by j then k."""
    cands = [
        ((j**2 + (k / aspect) ** 2) / (1 + 1 / aspect**2), j, k)
        for j, k in itertools.product(range(1, 41), repeat=2)
    ]
    cands.sort()
    return [(j, k) for _, j, k in cands[:n]], [lam for lam, _, _ in cands[:n]]


@pytest.mark.parametrize("aspect", [0.1, 0.37, 1.0, 1.1, 2.9, 10.0])
def test_plate_modes_are_the_lowest_of_every_half_wave_pair(aspect):
    # a long thin plate (aspect 0.1 or 10) has its n lowest modes at j = 1..n (or k = 1..n):
    # the candidates must reach j = n and k = n
    n = 6
    jk, omega = plate_modes(n, aspect, omega_1=3.0)
    ref_jk, ref_lam = _brute_force_modes(n, aspect)
    assert jk.tolist() == [list(p) for p in ref_jk]
    # same formula, evaluated in a different order: a few ulps
    np.testing.assert_allclose(omega, 3.0 * np.array(ref_lam), rtol=1e-14)


def test_plate_shapes_are_orthonormal_under_the_plates_mass():
    # midpoint rule on N x N cells: sum_i sin(j pi (i+1/2)/N) sin(j' pi (i+1/2)/N) = N/2 delta
    # exactly for 0 < j, j' < N, so the discrete mass matrix is the identity up to rounding
    aspect, N = 1.7, 64
    jk, _ = plate_modes(8, aspect)
    u = (np.arange(N) + 0.5) / N
    X, Y = np.meshgrid(u, aspect * u, indexing="ij")
    pts = np.column_stack([X.ravel(), Y.ravel()])
    phi = plate_shapes(jk, aspect, pts)
    mass = phi @ phi.T * (1.0 / N) * (aspect / N)
    np.testing.assert_allclose(mass, np.eye(len(jk)), atol=1e-12)  # rounding of 4096 terms
    # and the closed form at one point
    x, y = 0.3137, 0.4519
    ref = [
        2 / np.sqrt(aspect) * np.sin(j * np.pi * x) * np.sin(k * np.pi * y / aspect) for j, k in jk
    ]
    np.testing.assert_allclose(plate_shapes(jk, aspect, [[x, y]])[:, 0], ref, rtol=1e-13)


def test_beam_frequencies_are_omega_1_times_i_squared():
    # the default fundamental is 1 rad/s (docstring); an integer fundamental is a frequency too
    assert beam_frequencies(3).tolist() == [1.0, 4.0, 9.0]
    big = 2 * 10**18  # omega_1 i^2 must not wrap around as a 64-bit integer would (> 2**63)
    np.testing.assert_allclose(beam_frequencies(3, big), [2e18, 8e18, 18e18], rtol=1e-15)


def test_documented_defaults_of_the_builders():
    b = pinned_beam(2, zeta=0.01, actuators=[0.3137], sensors=[0.4519])
    assert b.name == "beam" and b.omega.tolist() == [1.0, 4.0]
    p = plate(3, aspect=1.0, zeta=0.01, actuators=[[0.3137, 0.4519]], sensors=[[0.618, 0.2361]])
    assert p.name == "plate" and p.omega.tolist() == [1.0, 2.5, 2.5]  # docstring example
    # omega_1 scales every frequency, names are passed through
    p3 = plate(
        3,
        aspect=1.3,
        zeta=0.01,
        actuators=[[0.3137, 0.4519]],
        sensors=[[0.618, 0.2361]],
        omega_1=3.0,
        name="p",
    )
    np.testing.assert_allclose(p3.omega, 3.0 * plate_modes(3, 1.3)[1], rtol=1e-15)  # one product
    assert p3.name == "p"
    b3 = pinned_beam(2, zeta=0.01, actuators=[0.3137], sensors=[0.4519], name="b")
    assert b3.name == "b"


@pytest.mark.parametrize(
    "kind, name, expected",
    [("beam", "", "beam"), ("beam", "x", "x"), ("plate", "", "plate"), ("plate", "y", "y")],
)
def test_structure_from_dict_names_and_description(kind, name, expected):
    spec = {"kind": kind, "zeta": 0.01, "description": "ignored"}
    if kind == "beam":
        spec.update(actuators=[0.3137], sensors=[0.4519])
    else:
        spec.update(aspect=1.3, actuators=[[0.3137, 0.4519]], sensors=[[0.618, 0.2361]])
    m = structure_from_dict(spec, 2, name) if name else structure_from_dict(spec, 2)
    assert m.name == expected
    with pytest.raises(ValueError, match="kind must be 'beam' or 'plate', got None"):
        structure_from_dict({"zeta": 0.01}, 2)
