"""Kill tests (docs/mutation.md) for the checks every Riccati solution passes (``failed_check``
in lq/riccati/verify.py, as ``verified_solve`` in chain.py applies it with the caller's
tolerances) and for where the extended refinement applies (``EXTENDED_MAX_N`` states).

Each tolerance made impossible (1e-300) on a well-conditioned 3-state problem: the solve is
refused by exactly that check, and the refusal states the value found and the bound given; the
values are those ``info`` reports for the same solve with the default tolerances (the same
computation: the tolerances only judge it).
"""

import numpy as np
import pytest

from gncrepro.lq.riccati.core import NEWTON_STEPS
from gncrepro.lq.riccati.extended import EXTENDED_MAX_N
from gncrepro.lq.riccati.solve import RiccatiError, care, lqr

RNG = np.random.default_rng(7)
A3 = RNG.standard_normal((3, 3))
B3 = RNG.standard_normal((3, 1))
TIGHT = 1e-300


def _messages(info):
    return {
        "residual_tol": (
            f"lqr: Riccati residual {info.residual:.2e} exceeds the bound {TIGHT:.1e} "
            "(ill-conditioned problem; rescale the states or the weights)"
        ),
        "correction_tol": (
            f"lqr: a Newton step from the solution changes it by {info.correction:.1e} "
            f"relative (bound {TIGHT:.1e}): it is accurate to no more than that "
            "(ill-conditioned: closed-loop poles within rounding of the imaginary axis, "
            f"max Re {info.spectral_abscissa:.1e})"
        ),
        "error_tol": (
            f"lqr: the estimated forward error bound {info.error_bound:.1e} of the solution "
            f"exceeds error_tol = {TIGHT:.1e} (an ill-conditioned equation: the "
            "residual, at rounding level, does not certify P)"
        ),
    }


@pytest.mark.parametrize("method", ["schur", "scipy"])
def test_a_passing_solve_and_its_record(method):
    """With the default tolerances the solve passes with both refinement steps kept, a
    stabilising ``P > 0`` (``Q = I``) and every measure positive (a rounding-level residual,
    a nonzero last step and bound: the preconditions of the refusals below)."""
    K, P, info = lqr(A3, B3, np.eye(3), 1.0, method=method)
    assert info.method == method and info.newton_steps == NEWTON_STEPS
    assert 0.0 < info.residual < 1e-14  # rounding level of a well-conditioned 3-state solve
    assert 0.0 < info.correction < 1e-10 and 0.0 < info.error_bound < 1e-8
    assert info.spectral_abscissa < 0.0 and info.min_eig_p > 0.0


@pytest.mark.parametrize("tol", ["residual_tol", "correction_tol", "error_tol"])
def test_each_tolerance_is_applied_and_named_in_the_refusal(tol):
    info = lqr(A3, B3, np.eye(3), 1.0, method="scipy")[2]
    with pytest.raises(RiccatiError) as exc:
        lqr(A3, B3, np.eye(3), 1.0, method="scipy", **{tol: TIGHT})
    assert str(exc.value) == _messages(info)[tol]


@pytest.mark.parametrize("tol", ["residual_tol", "correction_tol", "error_tol"])
def test_a_loose_tolerance_is_the_callers_not_the_default(tol):
    """A tolerance above the default passes a solution the default passes (the caller's
    value is the one compared, and the others keep their defaults)."""
    info = lqr(A3, B3, np.eye(3), 1.0, method="scipy", **{tol: 0.5})[2]
    assert info.method == "scipy"


def test_a_solution_on_the_axis_is_refused_as_not_stabilizing():
    """An undamped oscillator the weight does not see (``Q = 0``): scipy's solution is
    ``P = 0``, whose closed loop is ``A`` itself, eigenvalues ``+-i`` (real part 0), and the
    rounding margin is ``10 eps ||A||_1 = 2.2e-15``."""
    A = np.array([[0.0, 1.0], [-1.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    with pytest.raises(RiccatiError) as exc:
        lqr(A, B, np.zeros((2, 2)), 1.0, method="scipy")
    assert str(exc.value) == (
        "lqr: the solution is not stabilizing (max Re eig of the closed loop = 0.000e+00, "
        "not below -2.2e-15, the rounding level); the problem is not stabilizable/detectable"
    )


@pytest.mark.parametrize("n", [EXTENDED_MAX_N, EXTENDED_MAX_N + 1])
def test_extended_refinement_up_to_and_including_its_largest_order(n):
    """``care`` refines in extended precision up to ``EXTENDED_MAX_N`` states inclusive: there
    it takes at least one step beyond the two double ones (the first extended step is always
    taken), one state more it does not.  A well-conditioned problem (``A`` diagonal stable,
    full actuation: cheap, the extended products of 64 states dominate)."""
    A = -np.diag(1.0 + np.arange(n) / n)
    info = care(A, np.eye(n), np.eye(n), np.eye(n))[3]
    if n <= EXTENDED_MAX_N:
        assert info.newton_steps > NEWTON_STEPS
    else:
        assert info.newton_steps == NEWTON_STEPS


def test_a_closed_loop_drifting_to_the_axis_is_refused_with_the_callers_name():
    """CAREX 2.5 at ``eps = 0`` (no stabilising solution: a double eigenvalue pair of the
    Hamiltonian on the axis; see tests/test_riccati_extended.py): scipy's solution, refined in
    extended precision, is refused by the drift check, naming the caller, the closed loop's
    abscissa and the last step's move of it, which is more than ``DRIFT_TOL`` of it."""
    import re

    from gncrepro.lq.riccati.extended import DRIFT_TOL
    from gncrepro.testproblems.carex import example

    p = example("2.5", eps=0.0)
    with pytest.raises(RiccatiError) as exc:
        care(p.A, p.B, p.Q, p.R, name="plant", method="scipy")
    m = re.fullmatch(
        r"plant: the solution is not certified stabilizing: the last Newton step moved the "
        r"closed loop's max Re eig \((\S+)\) by (\S+), so the iteration is converging to the "
        r"imaginary axis \(a Hamiltonian with eigenvalues on the axis: no stabilizing "
        r"solution\)",
        str(exc.value),
    )
    assert m is not None, str(exc.value)
    alpha, drift = float(m.group(1)), float(m.group(2))
    assert alpha < 0.0 and drift > DRIFT_TOL * abs(alpha)


def test_a_tolerance_equal_to_the_value_found_passes():
    """Each bound is inclusive (``value <= tol`` passes): the same solve with each tolerance
    set to exactly the value ``info`` reports for it."""
    info = lqr(A3, B3, np.eye(3), 1.0, method="scipy")[2]
    for tol, value in (
        ("residual_tol", info.residual),
        ("correction_tol", info.correction),
        ("error_tol", info.error_bound),
    ):
        again = lqr(A3, B3, np.eye(3), 1.0, method="scipy", **{tol: value})[2]
        assert again == info


def test_a_singular_semidefinite_solution_is_accepted():
    """``A = -I``, ``B = I``, ``Q = diag(1, 0)``: ``P = diag(sqrt 2 - 1, 0)`` (closed form:
    ``p^2 + 2 p - 1 = 0``), semidefinite with a zero eigenvalue, which the ``P >= 0`` check
    accepts (``rtol = 1e-13``: a well-conditioned 2-state solve)."""
    K, P, info = lqr(-np.eye(2), np.eye(2), np.diag([1.0, 0.0]), np.eye(2))
    np.testing.assert_allclose(P, np.diag([np.sqrt(2.0) - 1.0, 0.0]), rtol=1e-13, atol=1e-16)
    assert abs(info.min_eig_p) <= 1e-16


def test_check_solution_requires_p_semidefinite():
    """``check_solution`` (whose ``Q`` must be ``>= 0``) refuses the exact stabilising solution
    ``P = diag(p, 0)``, ``p = -5e-13``, of ``Q = diag(-1e-12, 0)`` (``Q`` at the rounding
    tolerance, so counted as ``>= 0``; closed form ``p = -1e-12 / (1 + sqrt(1 - 1e-12))``):
    its residual and stability pass, its definiteness does not."""
    from gncrepro.lq.riccati.verify import check_solution

    p = -1e-12 / (1.0 + np.sqrt(1.0 - 1e-12))
    with pytest.raises(RiccatiError, match=r"^lqr: solution is not positive semidefinite"):
        check_solution(-np.eye(2), np.eye(2), np.diag([-1e-12, 0.0]), np.eye(2), np.diag([p, 0]))


def _info(**kw):
    from gncrepro.lq.riccati.verify import RiccatiInfo

    base = {
        "residual": 1e-16,
        "residual_over_p": 1e-16,
        "residual_schur": 1e-16,
        "newton_steps": 2,
        "spectral_abscissa": -1.0,
        "min_eig_p": 1.0,
        "method": "schur",
        "correction": 1e-16,
        "error_bound": 1e-12,
    }
    return RiccatiInfo(**dict(base, **kw))


def test_failed_check_boundaries_on_a_hand_made_record():
    """Each check at its exact boundary (``failed_check`` on a record written here, ``P = [[1]]``
    so ``||P||_F = 1``): the residual, correction and error bounds are inclusive, stability
    needs the abscissa strictly below ``-margin``, ``P >= 0`` allows ``min eig`` down to
    ``-1e-10 ||P||`` inclusive; the default ``error_tol`` is ``DEFAULT_ERROR_TOL``; ``psd``
    defaults to required."""
    from gncrepro.lq.riccati.verify import DEFAULT_ERROR_TOL, failed_check

    P = np.array([[1.0]])

    def fc(info, *rest, **kw):
        return failed_check("lqr", info, P, 1e-10, 1e-15, 1e-6, *rest, **kw)

    assert fc(_info(), 1e-4) is None
    assert fc(_info(residual=1e-10), 1e-4) is None
    assert fc(_info(residual=1.01e-10), 1e-4).startswith("lqr: Riccati residual")
    assert fc(_info(correction=1e-6), 1e-4) is None
    assert fc(_info(correction=1.01e-6), 1e-4).startswith("lqr: a Newton step")
    assert fc(_info(error_bound=1e-4), 1e-4) is None
    assert fc(_info(spectral_abscissa=-1.01e-15), 1e-4) is None
    assert fc(_info(spectral_abscissa=-1e-15), 1e-4).startswith("lqr: the solution is not stab")
    assert fc(_info(spectral_abscissa=1e-3), 1e-4).startswith("lqr: the solution is not stab")
    assert fc(_info(min_eig_p=-1e-10), 1e-4) is None
    assert fc(_info(min_eig_p=-1.01e-10), 1e-4).startswith("lqr: solution is not positive")
    assert fc(_info(min_eig_p=-1.0), 1e-4, psd=False) is None
    assert fc(_info(error_bound=DEFAULT_ERROR_TOL)) is None
    said = fc(_info(error_bound=1.01 * DEFAULT_ERROR_TOL))
    assert said.startswith("lqr: the estimated forward error bound 1.0e-04 of the solution ")
    assert f"exceeds error_tol = {DEFAULT_ERROR_TOL:.1e}" in said
