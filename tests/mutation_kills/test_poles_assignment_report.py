"""What lqr_pole_assignment reports (gncrepro.lq.poles.assign), against independent
computations on small single-input requests (a few milliseconds each): ``rounding_level`` is
``max_i ROUNDING_FACTOR eps kappa_i ||A_cl||_2 / max(1, |t_i|)`` with ``kappa_i`` the
eigenvalue condition numbers of the closed loop (scipy's left and right eigenvectors, scipy's
singular values); one input leaves no refinement; and a mirror-image request (``Q = 0``, the
ratio ``|Delta_cl(jw)| / |Delta_ol(jw)|`` identically 1) reports the touching frequencies
``w = 0`` and ``w = inf`` (``sum Re p^2 = sum Re lambda^2``)."""

import numpy as np
import pytest
import scipy.linalg as sla

from gncrepro.lq.poles import assign
from gncrepro.lq.poles.assign import lqr_pole_assignment


def _companion(ev):
    c = np.real(np.poly(ev))
    n = len(ev)
    A = np.zeros((n, n))
    A[:-1, 1:] = np.eye(n - 1)
    A[-1] = -c[:0:-1]
    return A, np.eye(n)[:, -1:]


@pytest.mark.parametrize(
    "ev, targets",
    [
        ([-0.1 + 1j, -0.1 - 1j, 0.5], [-1.2 + 0.5j, -1.2 - 0.5j, -1.5]),  # |t| in (1, 2)
        ([0.2, -0.3 + 2j, -0.3 - 2j], [-3.0, -0.8 + 2.5j, -0.8 - 2.5j]),
        ([0.0, 1.0], [-0.4, -1.7]),
    ],
)
def test_rounding_level_is_the_documented_bound(ev, targets):
    A, B = _companion(ev)
    Q, K, info = lqr_pole_assignment(A, B, targets)
    Acl = A - B @ K
    lam, vl, vr = sla.eig(Acl, left=True, right=True)
    kappa = np.linalg.norm(vl, axis=0) * np.linalg.norm(vr, axis=0) / abs(np.sum(vl.conj() * vr, 0))
    t = np.array(targets, dtype=complex)
    near = np.argmin(abs(lam[:, None] - t[None, :]), axis=1)  # each pole's target
    assert sorted(near) == list(range(len(t)))
    level = assign.ROUNDING_FACTOR * np.finfo(float).eps * kappa * sla.svdvals(Acl)[0]
    level = (level / np.maximum(1.0, abs(t[near]))).max()
    # the condition numbers from two eigenvector computations agree to eps kappa^2 (1e-9 here)
    assert info.rounding_level == pytest.approx(level, rel=1e-9, abs=0.0)  # level ~ 1e-13
    # one input: no family of weights, so no refinement and no criterion
    assert info.refinement == {} and info.criterion is None


def test_mirror_image_request_touches_at_zero_and_infinity():
    # eigenvalues 1 and 2 to -1 and -2: the LQR of Q = 0 mirrors them, |Delta_cl(jw)| =
    # |Delta_ol(jw)| at every w, so the ratio touches 1 at w = 0 and (c_inf = 0) at w = inf
    A, B = _companion([1.0, 2.0])
    Q, K, info = lqr_pole_assignment(A, B, [-1.0, -2.0])
    assert info.method == "zero weight" and not Q.any()
    assert "w = 0" in info.constraints and "w = inf" in info.constraints
    np.testing.assert_allclose(np.sort(np.linalg.eigvals(A - B @ K).real), [-2, -1], atol=1e-12)
