"""One pair move of the stepwise pole assignment (``lq.poles.moves.shift_pair``) on a case with
a closed form: with ``G~ = I`` and ``Lam = diag(1, 3)`` moved to ``(-2, -3)`` the diagonal
``P~ = diag(3, 6)`` places the pair and gives ``Q~ = diag(3, 0) >= 0``."""

import warnings

import numpy as np

from gncrepro.lq.poles.moves import shift_pair


def test_an_ordinary_pair_move_is_the_closed_form_and_warns_nothing():
    Lam = np.diag([1.0, 3.0])
    with warnings.catch_warnings():
        # the search's masked candidates (infinite or huge) once leaked "invalid value" and
        # "overflow" RuntimeWarnings on this ordinary request
        warnings.simplefilter("error")
        Pt, Qt = shift_pair(Lam, np.eye(2), np.array([-2.0, -3.0]), np.eye(2))
    # the closed form; 1e-12: rounding of the search's conic arithmetic on O(10) numbers
    np.testing.assert_allclose(Pt, np.diag([3.0, 6.0]), atol=1e-12)
    np.testing.assert_allclose(Qt, np.diag([3.0, 0.0]), atol=1e-12)
    np.testing.assert_allclose(np.sort(np.linalg.eigvals(Lam - Pt)), [-3.0, -2.0], atol=1e-12)
