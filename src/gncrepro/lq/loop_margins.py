"""Gain and phase margins of one feedback loop: exact from a realisation, or from a grid.

Conventions: a loop is broken at the plant input and closed in *negative* feedback, so for
state feedback ``u = -K x`` the loop transfer is ``L(s) = K (sI - A)^-1 B`` and for the LQG
compensator ``u = -K(s) y`` it is ``L(s) = K(s) g_yu(s)``.  The closed loop with the loop gain
scaled by ``k`` is stable for ``k`` in an open interval ``(gain_margin_down, gain_margin_up)``
around 1; the phase margin is ``180 deg - |angle L(j w_c)|`` at the gain crossovers
``|L(j w_c)| = 1`` (the smallest over all of them).

Two ways to compute them:

* :func:`siso_margins` from a state-space realisation ``(A, B, C)``: exact.  The gain
  crossovers are the imaginary-axis zeros of ``1 - L(s) L(-s)``, i.e. imaginary eigenvalues of
  the Hamiltonian matrix ``[[-A, B C], [-B C, A]]``; the phase crossovers (``L`` real) are the
  imaginary-axis zeros of ``L(s) - L(-s)``, the finite generalised eigenvalues of a Rosenbrock
  pencil.  Candidates from both (and, as a safety net, sign changes on a dense grid) are
  refined by root bracketing on the exact response, so no crossing between grid points is
  missed.  The closed loop at ``k`` loses stability exactly where ``1 + k L(jw) = 0``, so the
  nearest phase-crossover factors ``-1 / L(jw)`` above and below 1 are the ends of the stable
  interval (when the loop is stable at ``k = 1``).
* :func:`loop_margins` from a frequency response known only on a grid (an asymptotic
  compensator): the same quantities, interpolated between grid points.

Split from :mod:`gncrepro.lq.margins` (which re-exports every public name here and holds the
margins of a multi-input state feedback).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
import scipy.linalg as sla

from gncrepro.validation import real_array, real_matrix, square_matrix

__all__ = ["LoopMargins", "siso_margins", "loop_margins", "frequency_grid"]


@dataclass(frozen=True)
class LoopMargins:
    """Margins of one loop closed in negative feedback (``u = -K x`` or ``u = -K(s) y``).

    Attributes
    ----------
    gain_margin_up : float
        Smallest factor ``k > 1`` on the loop gain at which the closed loop loses stability
        (``inf`` if none).
    gain_margin_down : float
        Largest factor ``k < 1`` at which it loses stability (``0`` if none; LQR: <= 1/2).
    phase_margin_deg : float
        ``min over gain crossovers of 180 - |angle L(j w_c)|`` in degrees (``inf`` if ``|L|``
        never crosses 1).
    gain_crossover_w : list of float
        The gain-crossover frequencies (rad/s).
    phase_crossover_w : list of float
        The frequencies (rad/s) where ``L(jw)`` is real and negative.
    omega_gain_margin_up, omega_gain_margin_down : float or None
        The phase crossovers that set the two gain margins (None where there is none).
    stable : bool
        Whether the loop is stable at ``k = 1`` (always True for the grid version, which
        cannot tell).

    See Also
    --------
    siso_margins, loop_margins : The two ways of computing it.
    gncrepro.lq.margins.FeedbackMargins : Several loops of a state feedback.
    control.stability_margins : python-control's (gridded or exact) equivalent.

    References
    ----------
    Safonov & Athans, IEEE Trans. Autom. Control 22 (1977) (the margins an LQR keeps).
    """

    gain_margin_up: float
    gain_margin_down: float
    phase_margin_deg: float
    gain_crossover_w: list = field(default_factory=list)
    phase_crossover_w: list = field(default_factory=list)
    stable: bool = True
    omega_gain_margin_up: float | None = None
    omega_gain_margin_down: float | None = None

    def to_dict(self) -> dict:
        """Plain-data representation (the fields by name; for the JSON boundary)."""
        return asdict(self)


def frequency_grid(*eigenvalue_sets, points: int = 1500, zero: bool = True) -> np.ndarray:
    """Log grid around a system's eigenvalues, for frequency responses of lightly damped modes.

    Two decades beyond the smallest and largest eigenvalue magnitudes, plus points at each
    eigenvalue's imaginary part and magnitude (where lightly damped features sit), and ``w = 0``
    if ``zero``.

    Parameters
    ----------
    *eigenvalue_sets : array_like of complex, each of any shape
        Eigenvalues (e.g. of ``A`` and of ``A - B K``); zeros are ignored for the range.
    points : int
        Points of the log grid.
    zero : bool
        Include ``w = 0``.

    Returns
    -------
    ndarray, shape (N,)
        Sorted, unique frequencies (rad/s); ``1e-3 .. 1e3`` when every eigenvalue is 0.

    See Also
    --------
    gncrepro.linsys.mode_dense_grid : A grid dense within the modes' half-power bandwidths.

    References
    ----------
    Campbell & Crawley, Section II: lightly damped modes, whose features sit at the eigenvalues'
    imaginary parts.

    Examples
    --------
    >>> import numpy as np
    >>> ev = [-0.01 + 2j, -0.01 - 2j]
    >>> w = frequency_grid(ev, points=50)
    >>> float(w[0]), bool(2.0 in w), bool(np.isclose(w[-1], 100 * abs(ev[0])))
    (0.0, True, True)
    """
    ev = np.concatenate([np.ravel(np.asarray(e, dtype=complex)) for e in eigenvalue_sets])
    mags = np.abs(ev)
    mags = mags[mags > 0]
    lo, hi = (mags.min() / 100, mags.max() * 100) if mags.size else (1e-3, 1e3)
    extra = np.concatenate([np.abs(ev.imag), mags])
    extra = extra[(extra > lo) & (extra < hi)]
    parts = [np.logspace(np.log10(lo), np.log10(hi), points), extra]
    if zero:
        parts.append([0.0])
    return np.unique(np.concatenate(parts))


def user_grid(omega, allow_empty: bool = False) -> np.ndarray:
    """A frequency grid given by the user, checked: ``omega`` as a 1-D float array of finite
    frequencies ``>= 0`` (rad/s; a scalar is a grid of one point), or a ``ValueError`` naming
    ``omega`` (a ragged, non-numeric, boolean, complex, 2-D, non-finite or negative one, or
    an empty one unless ``allow_empty``).

    Returns
    -------
    ndarray, shape (N,)
    """
    w = real_array("omega", omega, ndim=1, allow_empty=allow_empty)
    if np.any(w < 0):
        raise ValueError(f"omega must hold frequencies >= 0 (rad/s), got min {w.min()!r}")
    return w


def off_undamped_modes(grid, ev, scale: float) -> np.ndarray:
    """``grid`` (N,) without the frequencies of the undamped modes of ``ev`` (``jwI - A``
    singular): ``|ev| > 1e-12 scale`` and ``|Re ev| <= 1e-12 scale``; points within ``1e-12 scale``
    of such an ``|Im ev|`` leave (:func:`frequency_grid` adds them)."""
    ev = np.asarray(ev)
    undamped = np.abs(ev.imag[(np.abs(ev.real) <= 1e-12 * scale) & (np.abs(ev) > 1e-12 * scale)])
    return grid[np.all(np.abs(grid[:, None] - undamped[None, :]) > 1e-12 * scale, axis=1)]


def _response(A, B, C, w):
    """``C (jwI - A)^-1 B`` for scalar or array ``w`` (SISO: returns complex array); ``inf``
    where ``jwI - A`` is singular (a pole on the axis, e.g. a root refinement converging to an
    undamped mode's frequency, which is also a zero of ``L(s) - L(-s)``)."""
    w = np.atleast_1d(np.asarray(w, dtype=float))
    n = A.shape[0]
    S = 1j * w[:, None, None] * np.eye(n)[None] - A[None]
    try:
        X = np.linalg.solve(S, np.broadcast_to(B, (w.size, *B.shape)))
    except np.linalg.LinAlgError:  # some jwI - A singular: L is infinite there
        if w.size == 1:
            return np.array([complex(np.inf)])
        return np.concatenate([_response(A, B, C, x) for x in w])
    return (C[None] @ X)[:, 0, 0]


def _imag_axis(values, scale, tol=1e-6):
    """Nonnegative imaginary parts of the ``values`` within ``tol`` (relative) of the axis."""
    v = np.asarray(values)
    v = v[np.isfinite(v)]
    on = np.abs(v.real) <= tol * np.maximum(scale, np.abs(v))
    return np.abs(v[on].imag)


def _refine_roots(f, candidates, grid):
    """Roots of the real function ``f(w)`` near ``candidates`` and at sign changes on ``grid``.

    Each candidate is bracketed within a relative 1e-3 window (or the neighbouring grid
    cells) and refined by Brent's method; duplicates (relative 1e-9) are merged.  A grid cell
    or window with ``f`` exactly 0 at an end counts as a bracket (that end is a root): near a
    multiple root ``f`` rounds to 0 at grid points, and a sign change through such zeros must
    not be lost.
    """
    brackets = []
    vals = f(grid)
    for j in np.nonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) <= 0)[0]:
        brackets.append((grid[j], grid[j + 1]))
    for w0 in candidates:
        if w0 <= 0:
            try:
                if abs(f(np.array([0.0]))[0]) <= 1e-9:
                    brackets.append((0.0, 0.0))  # a root at w = 0 itself
            except np.linalg.LinAlgError:
                pass  # A singular: L(0) is infinite, no root there
            continue
        for h in (1e-9, 1e-6, 1e-3):
            a, b = w0 * (1 - h), w0 * (1 + h)
            fa, fb = f(np.array([a, b]))
            if np.sign(fa) * np.sign(fb) <= 0:
                brackets.append((a, b))
                break
        else:
            if abs(f(np.array([w0]))[0]) <= 1e-9:
                brackets.append((w0, w0))  # a tangency: keep the candidate itself
    roots = []
    for a, b in brackets:
        if a == b:
            r = a
        else:
            from scipy.optimize import brentq  # 0.25 s to import: only when a root is bracketed

            r = brentq(lambda x: f(np.array([x]))[0], a, b, xtol=1e-14, rtol=1e-13)
        if all(abs(r - q) > 1e-9 * max(1.0, abs(q)) for q in roots):
            roots.append(float(r))
    return sorted(roots)


def siso_margins(A, B, C, omega=None) -> LoopMargins:
    """Exact gain and phase margins of ``L(s) = C (sI - A)^-1 B`` in negative feedback.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, 1) or (n,)
    C : array_like, shape (1, n) or (n,)
        For state feedback ``u = -K x`` with one input: ``B`` the input column, ``C = K``.
    omega : array_like, shape (N,), optional
        Grid used only as a safety net for sign changes (default :func:`frequency_grid` of
        the open- and closed-loop eigenvalues).

    Returns
    -------
    LoopMargins
        With ``stable`` False (closed loop ``A - B C`` unstable) the margins are ``nan``.

    Raises
    ------
    ValueError
        Naming the argument: ``A`` not square, ``B``/``C`` of the wrong shape, non-finite
        entries, ``omega`` not a grid of finite frequencies ``>= 0`` (:func:`user_grid`).

    See Also
    --------
    loop_margins : The same from a response known only on a grid.
    gncrepro.lq.margins.state_feedback_margins : Several inputs, each loop with the others closed.
    control.stability_margins : python-control's equivalent (from a frequency response).

    References
    ----------
    The gain crossovers as imaginary Hamiltonian eigenvalues: Boyd, Balakrishnan & Kabamba,
    "A bisection method for computing the H-infinity norm", Math. Control Signals Systems 2
    (1989).  The margins an LQR keeps (``gain_margin_down <= 1/2``, ``gain_margin_up = inf``,
    phase margin >= 60 deg): Safonov & Athans, IEEE Trans. Autom. Control 22 (1977); the reason
    the first note of the seed wants ``Q >= 0`` (its Conclusions).

    Examples
    --------
    >>> m = siso_margins([[0.0]], [[1.0]], [[2.0]])   # L = 2/s
    >>> m.gain_margin_down, m.gain_margin_up, round(m.phase_margin_deg, 6)
    (0.0, inf, 90.0)

    A double integrator with PD state feedback ``K = [1, 1]``, ``L = (1 + s) / s^2``: the gain
    crossover solves ``w^4 = 1 + w^2``, the phase margin is ``atan(w_c)``:

    >>> import numpy as np
    >>> m = siso_margins([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 1.0]])
    >>> wc = np.sqrt((1 + np.sqrt(5)) / 2)
    >>> bool(np.isclose(m.gain_crossover_w[0], wc)), bool(np.isclose(m.phase_margin_deg,
    ...     np.degrees(np.arctan(wc))))
    (True, True)
    """
    A = square_matrix("A", A)
    B = real_array("B", B)  # checked before any reshape: [0, 0, True] is refused as [[True]] is
    B = real_matrix("B", B.reshape(-1, 1) if B.ndim == 1 else B, rows=A.shape[0])
    C = real_matrix("C", C, cols=A.shape[0])  # a 1-D C becomes the row (1, n)
    n = A.shape[0]
    if B.shape != (n, 1) or C.shape != (1, n):  # one input, one output
        raise ValueError(f"B must be ({n}, 1) and C (1, {n}); got {B.shape} and {C.shape}")
    cl = np.linalg.eigvals(A - B @ C)
    stable = bool(np.max(cl.real) < 0)
    if not stable:
        nan = float("nan")
        return LoopMargins(nan, nan, nan, [], [], False)
    ev = np.linalg.eigvals(A)
    scale = max(1.0, np.abs(ev).max(), np.abs(cl).max())
    grid = frequency_grid(ev, cl) if omega is None else user_grid(omega, allow_empty=True)
    if np.any(np.abs(ev) <= 1e-12 * scale):
        grid = grid[grid > 0]
    grid = off_undamped_modes(grid, ev, scale)  # as w = 0 leaves for an integrator
    # gain crossovers: imaginary eigenvalues of the Hamiltonian of 1 - L(s) L(-s)
    BC = B @ C
    ham = np.block([[-A, BC], [-BC, A]])
    cand_g = _imag_axis(np.linalg.eigvals(ham), scale)
    wg = _refine_roots(lambda w: np.abs(_response(A, B, C, w)) - 1.0, cand_g, grid)
    # phase crossovers: imaginary finite zeros of L(s) - L(-s) (Rosenbrock pencil)
    Z = np.zeros((n, n))
    A2 = np.block([[A, Z], [Z, -A]])
    M = np.block([[A2, np.vstack([B, B])], [np.hstack([C, C]), np.zeros((1, 1))]])
    N = np.zeros_like(M)
    N[: 2 * n, : 2 * n] = np.eye(2 * n)
    with np.errstate(all="ignore"):
        zeros = sla.eigvals(M, N)
    cand_p = _imag_axis(zeros[np.isfinite(zeros)], scale)
    singular = bool(np.abs(ev).min() <= 1e-12 * scale)
    wp = _refine_roots(lambda w: _response(A, B, C, w).imag, cand_p, grid)
    wp = [w for w in wp if w > 0 or not singular]  # L(0) is infinite when A is singular
    up, down, wneg, w_up, w_down = np.inf, 0.0, [], None, None
    for w in wp:
        Lw = _response(A, B, C, w)[0]
        if not np.isfinite(Lw) or Lw.real >= 0 or abs(Lw.imag) > 1e-6 * abs(Lw):
            continue
        k = -1.0 / Lw.real
        wneg.append(w)
        if 1 < k < up:
            up, w_up = k, w
        elif down < k <= 1:
            down, w_down = k, w
    pm = np.inf
    for w in wg:
        pm = min(pm, 180.0 - abs(np.angle(_response(A, B, C, w)[0], deg=True)))
    return LoopMargins(float(up), float(down), float(pm), wg, wneg, True, w_up, w_down)


def loop_margins(omega, L) -> LoopMargins:
    """Gain and phase margins from a loop response known only on a grid (interpolated).

    Parameters
    ----------
    omega : array_like, shape (N,)
        Increasing frequencies (rad/s).
    L : array_like of complex, shape (N,)
        ``L(j omega)`` (negative feedback: ``u = -K(s) y`` gives ``L = K g_yu``).

    Returns
    -------
    LoopMargins
        Crossings between grid points are located by interpolation of ``log|L|`` and the
        unwrapped phase; ``stable`` is not checked (True).  Use :func:`siso_margins` when a
        realisation is available.

    See Also
    --------
    siso_margins : Exact, from a state-space realisation.
    gncrepro.lq.lqg.low_gain_asymptote, gncrepro.lq.lqg.high_gain_asymptote : Compensators
        known on a grid only (seed Eqs. 25-29).
    control.stability_margins : python-control's equivalent for a ``FrequencyResponseData``.

    References
    ----------
    Campbell & Crawley, Eqs. 25-29: the asymptotic compensators known only on a grid, whose
    margins this gives.

    Examples
    --------
    ``L = 2 / (jw)`` crosses 1 at ``w = 2`` with phase -90 deg (found to about 1e-4 here, by
    interpolation between grid points):

    >>> import numpy as np
    >>> w = np.logspace(-1, 1, 201)
    >>> m = loop_margins(w, 2 / (1j * w))
    >>> round(m.gain_crossover_w[0], 3), round(m.phase_margin_deg, 6), m.gain_margin_up
    (2.0, 90.0, inf)
    """
    omega = np.asarray(omega, dtype=float)
    L = np.asarray(L)
    ph = np.unwrap(np.angle(L))
    mag = np.abs(L)
    up, down, wneg, w_up, w_down = np.inf, 0.0, [], None, None
    k = (ph + np.pi) / (2 * np.pi)
    for j in np.nonzero(np.floor(k[:-1]) != np.floor(k[1:]))[0]:
        target = max(np.floor(k[j]), np.floor(k[j + 1]))  # the crossed multiple
        t = (target - k[j]) / (k[j + 1] - k[j])
        m = np.exp(np.log(mag[j]) + t * (np.log(mag[j + 1]) - np.log(mag[j])))
        wj = float(omega[j] + t * (omega[j + 1] - omega[j]))
        wneg.append(wj)
        factor = 1.0 / max(m, 1e-300)
        if 1 < factor < up:
            up, w_up = factor, wj
        elif down < factor <= 1:
            down, w_down = factor, wj
    pm, wg = np.inf, []
    for j in np.nonzero(np.diff(np.sign(mag - 1.0)))[0]:
        t = -np.log(mag[j]) / (np.log(mag[j + 1]) - np.log(mag[j]))
        phase = np.angle(L[j]) + t * np.angle(L[j + 1] / L[j])
        wg.append(float(omega[j] + t * (omega[j + 1] - omega[j])))
        pm = min(pm, 180.0 - abs(np.degrees(np.angle(np.exp(1j * phase)))))
    return LoopMargins(float(up), float(down), float(pm), wg, wneg, True, w_up, w_down)
