"""Kill tests (docs/mutation.md) for the stacked balancing of lq/riccati/sweep.py
(``_stacked_solve``): on a badly scaled system, where the symplectic balancing is not the
identity, ``lqr_sweep`` returns what the loop of ``lqr`` returns, bit for bit (the module's
contract), with the weights after the first solved on the stacked path (``lqr`` called once).
The balancing there must be the one ``core.symplectic_scaling`` makes (``|H|`` with its
diagonal set to 0, LAPACK ``dgebal`` without permutation), or the bits differ: a system in
badly matched units, and one whose Hamiltonian a permuting balance would split.
"""

import numpy as np
import pytest

from gncrepro.lq.riccati import lqr, sweep
from gncrepro.lq.riccati.core import symplectic_scaling
from gncrepro.lq.riccati.sweep import lqr_sweep

# A third-order chain in badly matched units (states scaled by 1, 1e-3, 1e4) with a weight
# of matching spread: the balancing's powers of two are far from 1.
S = np.diag([1.0, 1e-3, 1e4])
A = S @ np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, -2.0, -0.5]]) @ np.linalg.inv(S)
B = S @ np.array([[0.0], [0.0], [1.0]])
Q = np.diag([1.0, 1e6, 1e-8])
WEIGHTS = [1.0, 0.5, 2.0, 10.0]

# A triangular A whose Hamiltonian a permuting dgebal would split (tests/mutation_kills/
# test_riccati_balancing.py: unpermuted the scaling is (1, 256, 8), permuted (1, 1, 0.25)).
A_TRI = np.array([[411.63053637413282, 10425.133694426775, -0.012853466294403426],
                  [0.0, -6651.9467348661356, 3.5151007009301969],
                  [0.0, 0.0, -74.349924935380841]])  # fmt: skip
B_TRI = np.array([[0.0], [0.0], [1.0]])
Q_TRI = np.diag([0.0, 0.0, 0.001])
CASES = {"units": (A, B, Q), "permutable": (A_TRI, B_TRI, Q_TRI)}


@pytest.mark.parametrize("case", sorted(CASES))
def test_a_badly_scaled_sweep_is_the_loop_bit_for_bit_on_the_stacked_path(monkeypatch, case):
    A, B, Q = CASES[case]
    d = symplectic_scaling(A, B @ B.T, Q)
    assert np.abs(np.log2(d)).max() >= 4  # the premise: the balancing is far from identity
    calls = []

    def counted(*args, **kwargs):
        calls.append(float(args[3][0, 0]))
        return lqr(*args, **kwargs)

    monkeypatch.setattr(sweep, "lqr", counted)
    K, P, infos = lqr_sweep(A, B, Q, WEIGHTS)
    assert calls == [1.0]  # the others on the stacked path
    for i, w in enumerate(WEIGHTS):
        Ki, Pi, info = lqr(A, B, Q, w * np.eye(1))
        np.testing.assert_array_equal(K[i], Ki)
        np.testing.assert_array_equal(P[i], Pi)
        assert infos[i] == info
