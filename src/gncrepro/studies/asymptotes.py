"""Campbell & Crawley Section III: exact vs asymptotic LQR and Kalman gains (seed Eqs. 8-17).

Numerics only (figures in :mod:`gncrepro.figures.asymptotes`).  Gains are ``K`` of
``u = -K x``.  Single-mode sweeps use the vectorised closed form of
:mod:`gncrepro.lq.single_mode`; multi-mode plants use the verified Riccati layer.
"""

from __future__ import annotations

import numpy as np

from gncrepro.linsys import fit_slope, log_sweep, no_rhp_zero, rel_error, siso_zeros
from gncrepro.lq import asymptotes as asy
from gncrepro.lq import single_mode
from gncrepro.lq.riccati import RiccatiError, kalman, lqr
from gncrepro.models.modal import ModalModel

__all__ = [
    "run_expensive",
    "run_readings",
    "run_multimode",
    "run_hankel",
    "run_cheap",
    "run_low_noise",
    "expensive_gain_sweep",
    "damping_readings",
    "multimode_study",
    "hankel_study",
    "cheap_control_study",
    "low_noise_study",
]

THRESHOLD = 0.05  # the seed's "<5% error"


def _single(model: ModalModel):
    if model.n_modes != 1 or model.Bu.shape[1] != 1 or model.Cz.shape[0] != 1:
        raise ValueError("a single-mode, single-input, single-output plant is required")
    return (
        float(model.omega[0]),
        float(model.b_u[0, 0]),
        float(model.c_zq[0, 0]),
        float(model.c_zqd[0, 0]),
    )


def _errors(K, Kref):
    """Gain-vector relative error and velocity-gain relative error, shape (len,)."""
    return rel_error(K, Kref, axis=-1), rel_error(K[..., 1], Kref[..., 1], axis=())


def expensive_gain_sweep(model: ModalModel, zetas, rhos) -> dict:
    """Study 1: exact, Eq. 11, Eq. 14 and uniform gains of one mode vs rho and damping.

    Returns
    -------
    dict
        Arrays (nz, nr): ``kappa`` (crossover parameter), ``zeta_cl`` (closed-loop damping
        ``a1 / (2 sqrt(a0))``), ``err_eq11_vec``/``_vel``, ``err_eq14_vec``/``_vel``,
        ``err_uniform_vec``; ``crossover_kappa`` per damping (where the Eq. 11 and Eq. 14
        velocity-gain errors are equal), ``position_gain_ratio`` per damping (exact
        ``|K_q| / (|K_qdot| omega)`` at the largest rho: what Eq. 14 sets to zero).
    """
    w, b, cq, cd = _single(model)
    zetas = np.asarray(zetas, dtype=float)
    rhos = np.asarray(rhos, dtype=float)
    shape = (zetas.size, rhos.size)
    out = {k: np.full(shape, np.nan) for k in _SWEEP_KEYS}
    cross, pos_ratio, hsv_err = [], [], []
    for i, z in enumerate(zetas):
        K = _sweep_row(out, i, (w, z, b, cq, cd), rhos)
        cross.append(_crossover_kappa(out, i) if z > 0 else None)
        pos_ratio.append(float(abs(K[-1, 0]) / (abs(K[-1, 1]) * w)))
        if z > 0:  # Hankel singular values: Lyapunov solves vs the closed-form gramians
            hsv_err.append(_hsv_closed_form_error(model, w, z, b, cq, cd))
    out.update(
        {
            "plant": model.name,
            "rho": rhos,
            "zeta": zetas,
            "crossover_kappa": cross,
            "position_gain_ratio": pos_ratio,
            "position_gain_ratio_predicted": [
                float(2 * z * cq**2 / (w**2 * (cq**2 / w**2 + cd**2))) for z in zetas
            ],
        }
    )
    out["summary"] = _sweep_summary(out, (w, b, cq, cd), zetas, rhos, cross, pos_ratio, hsv_err)
    return out


_SWEEP_KEYS = (
    "kappa",
    "zeta_cl",
    "err_eq11_vec",
    "err_eq11_vel",
    "err_eq14_vec",
    "err_eq14_vel",
    "err_uniform_vec",
    "err_uniform_vel",
)


def _sweep_row(out: dict, i: int, mode: tuple, rhos) -> np.ndarray:
    """Fill row ``i`` (one damping) of the sweep's arrays; return the exact gains (nr, 2)."""
    w, z, b, cq, cd = mode
    K = single_mode.lqr_gain(w, z, b, cq, cd, rhos)
    a0, a1, _, _ = single_mode.closed_loop_coefficients(w, z, b, cq, cd, rhos)
    out["zeta_cl"][i] = a1 / (2 * np.sqrt(a0))
    s = cq**2 / w**2 + cd**2
    with np.errstate(divide="ignore"):
        out["kappa"][i] = abs(b) * np.sqrt(s) / (2 * z * w * np.sqrt(rhos))
    k11, k14, ku = asy.single_mode_asymptotic_gains(w, z, b, cq, cd, rhos)
    out["err_eq11_vec"][i], out["err_eq11_vel"][i] = _errors(k11, K)
    out["err_uniform_vec"][i], out["err_uniform_vel"][i] = _errors(ku, K)
    if z > 0:
        out["err_eq14_vec"][i], out["err_eq14_vel"][i] = _errors(k14, K)
    return K


def _crossover_kappa(out: dict, i: int) -> float | None:
    """Where the Eq. 11 and Eq. 14 velocity-gain errors of row ``i`` are equal (interpolated
    in log kappa), or ``None`` if they never cross."""
    d = np.log(out["err_eq11_vel"][i]) - np.log(out["err_eq14_vel"][i])
    j = np.nonzero(np.diff(np.sign(d)))[0]
    if not j.size:
        return None
    lk = np.log(out["kappa"][i][j[0] : j[0] + 2])
    dd = d[j[0] : j[0] + 2]
    return float(np.exp(lk[0] - dd[0] * (lk[1] - lk[0]) / (dd[1] - dd[0])))


def _hsv_closed_form_error(model: ModalModel, w, z, b, cq, cd) -> float:
    mz = model.with_damping(z)
    Wc = np.diag([b**2 / (4 * z * w**3), b**2 / (4 * z * w)])
    Wo = asy.gramian_single_mode_exact(w, z, cq, cd)
    cf = np.sort(np.sqrt(np.abs(np.linalg.eigvals(Wc @ Wo))))[::-1]
    return float(np.max(np.abs(asy.hankel_singular_values(mz) - cf) / cf))


def _sweep_summary(out, mode, zetas, rhos, cross, pos_ratio, hsv_err) -> dict:
    """Regime checks: where each asymptote must hold, and the crossover's spread."""
    w, b, cq, cd = mode
    shape = (zetas.size, rhos.size)
    kap = out["kappa"]
    exp_ok = (b**2 / rhos * (cq**2 / w**2 + cd**2) <= 1e-4 * w**2)[None, :] & np.ones(shape, bool)
    m14 = exp_ok & (kap <= 0.1) & (zetas[:, None] > 0)
    m11 = exp_ok & (zetas[:, None] == 0)
    found = [c for c in cross if c is not None]
    predicted = out["position_gain_ratio_predicted"]
    return {
        "max_eq14_vel_error_kappa_le_0p1": _masked_max(out["err_eq14_vel"], m14),
        "max_eq11_error_undamped_expensive": _masked_max(out["err_eq11_vec"], m11),
        "max_uniform_error_expensive": float(
            np.nanmax(np.where(exp_ok, out["err_uniform_vec"], np.nan))
        ),
        "crossover_kappa_spread": _spread(found),
        "max_hsv_closed_form_error": float(max(hsv_err)) if hsv_err else None,
        "crossover_kappa_mean": float(np.mean(found)) if found else None,
        "max_position_gain_ratio_error": float(
            max(abs(r - p) / p for r, p in zip(pos_ratio, predicted, strict=True) if p > 0)
            if any(p > 0 for p in predicted)
            else 0.0
        ),
    }


def _masked_max(values, mask) -> float | None:
    return float(np.nanmax(np.where(mask, values, np.nan))) if mask.any() else None


def _spread(vals):
    if not vals:
        return None
    return float(np.max(vals) / np.min(vals) - 1.0)


def _range_below(x, err, thr=THRESHOLD):
    """Largest x (x ascending) up to which err < thr holds continuously from the start."""
    bad = np.nonzero(~(err < thr))[0]
    if bad.size == 0:
        return float(x[-1])
    if bad[0] == 0:
        return None
    return float(x[bad[0] - 1])


def damping_readings(models: list[ModalModel], rhos, zeta_grid, zeta_light: float = 0.01) -> dict:
    """Study 2: every reasonable reading of the seed's two damping statements.

    Statement A: "For an undamped, single mode system, Eq. (11) accurately predicts the LQR
    gain (<5% error) for 0-10% damping."  Statement B: "In the lightly damped case (1%),
    Eq. (14) predicts the LQR gain to the same accuracy for only a 1-1.5% range of damping."

    Readings: *which damping* -- ``closed-loop`` (the damping the LQR reaches as rho decreases,
    plant damping fixed at 0 for A and at ``zeta_light`` for B) or ``open-loop`` (the plant's
    damping, varied at a fixed rho) -- times *which error* -- ``vel`` (relative error of the
    velocity gain, the only entry Eq. 11/14 predict) or ``vec`` (relative error of the whole
    gain vector, which counts the position gain Eq. 14 sets to zero).

    Returns
    -------
    dict
        Per plant and reading, the damping range over which the error stays below 5%, and the
        verdict inputs: ``A.<reading>.hi_min`` (the range end shared by every plant) and
        ``B.<reading>.hi_max`` etc.
    """
    rhos = np.asarray(rhos, dtype=float)[::-1]  # descending: closed-loop damping ascending
    zeta_grid = np.asarray(zeta_grid, dtype=float)
    res = {
        "A": {},
        "B": {},
        "plants": [m.name for m in models],
        "zeta_light": zeta_light,
        "zeta_grid": zeta_grid,
        "rho": rhos[::-1],
    }
    for err in ("vel", "vec"):
        a_cl, b_cl = _closed_loop_readings(models, rhos, zeta_light, err)
        res["A"][f"closed_loop_{err}"] = a_cl
        res["B"][f"closed_loop_{err}"] = b_cl
        a_ol, b_ol = _open_loop_readings(models, rhos, zeta_grid, zeta_light, err)
        res["A"][f"open_loop_{err}"] = a_ol
        res["B"][f"open_loop_{err}"] = b_ol
    return res


def _reading_error(err: str, K, Kref):
    """The relative error of one reading: ``vec`` (gain vector) or ``vel`` (velocity gain)."""
    return _errors(K, Kref)[0 if err == "vec" else 1]


def _closed_loop_readings(models, rhos, zeta_light, err):
    """Closed-loop damping as rho decreases, plant damping 0 (A) and ``zeta_light`` (B)."""
    a_rng, b_rng = [], []
    for m in models:
        w, b, cq, cd = _single(m)
        for z, store in ((0.0, a_rng), (zeta_light, b_rng)):
            K = single_mode.lqr_gain(w, z, b, cq, cd, rhos)
            a0, a1, _, _ = single_mode.closed_loop_coefficients(w, z, b, cq, cd, rhos)
            zcl = a1 / (2 * np.sqrt(a0))
            k11, k14, _ = asy.single_mode_asymptotic_gains(w, z, b, cq, cd, rhos)
            e = _reading_error(err, k11 if z == 0 else k14, K)
            hi = _range_below(zcl, e)
            store.append({"plant": m.name, "lo": float(zcl[0]), "hi": hi})
    a = {"ranges": a_rng, "hi_min": _min_or_none([r["hi"] for r in a_rng])}
    b = {
        "ranges": b_rng,
        "hi_max": _max_or_none([r["hi"] for r in b_rng]),
        "hi_min": _min_or_none([r["hi"] for r in b_rng]),
    }
    return a, b


def _open_loop_readings(models, rhos, zeta_grid, zeta_light, err):
    """Open-loop (plant) damping varied at fixed rho: A's widest accurate range of Eq. 11 over
    rho, B's window of Eq. 14 around ``zeta_light`` where it first becomes accurate."""
    a_best, b_best = [], []
    for m in models:
        w, b, cq, cd = _single(m)
        e11 = np.zeros((rhos.size, zeta_grid.size))
        e14 = np.zeros((rhos.size, zeta_grid.size))
        for j, z in enumerate(zeta_grid):
            K = single_mode.lqr_gain(w, z, b, cq, cd, rhos)
            k11, k14, _ = asy.single_mode_asymptotic_gains(w, z, b, cq, cd, rhos)
            e11[:, j] = _reading_error(err, k11, K)
            e14[:, j] = _reading_error(err, k14, K) if z > 0 else np.inf
        # A: the widest damping range [0, hi] with Eq. 11 accurate, over rho
        his = [_range_below(zeta_grid, e11[r]) for r in range(rhos.size)]
        a_best.append(
            {
                "plant": m.name,
                "hi": _max_or_none(his),
                "rho": float(rhos[int(np.nanargmax([h if h is not None else -1 for h in his]))]),
            }
        )
        b_best.append({"plant": m.name, **_eq14_window(e14, rhos, zeta_grid, zeta_light)})
    a = {"ranges": a_best, "hi_min": _min_or_none([r["hi"] for r in a_best])}
    b = {
        "ranges": b_best,
        "hi_max": _max_or_none([r["hi"] for r in b_best if not r["open_ended"]]),
        "hi_min": _min_or_none([r["hi"] for r in b_best]),
        "any_open_ended": any(bool(r["open_ended"]) for r in b_best),
    }
    return a, b


def _eq14_window(e14, rhos, zeta_grid, zeta_light) -> dict:
    """At the rho where Eq. 14 first becomes accurate at ``zeta_light`` (scanning rho upward),
    the window of open-loop damping around ``zeta_light`` with error < 5%."""
    jl = int(np.argmin(np.abs(zeta_grid - zeta_light)))
    ok = e14[::-1, jl] < THRESHOLD  # rho ascending
    if not ok.any():
        return {"rho": None, "lo": None, "hi": None, "open_ended": None}
    r = rhos.size - 1 - int(np.argmax(ok))
    good = e14[r] < THRESHOLD
    lo_idx, hi_idx = jl, jl
    while lo_idx > 0 and good[lo_idx - 1]:
        lo_idx -= 1
    while hi_idx < zeta_grid.size - 1 and good[hi_idx + 1]:
        hi_idx += 1
    return {
        "rho": float(rhos[r]),
        "lo": float(zeta_grid[lo_idx]),
        "hi": float(zeta_grid[hi_idx]),
        "open_ended": bool(hi_idx == zeta_grid.size - 1),
    }


def _min_or_none(v):
    v = [x for x in v if x is not None]
    return float(min(v)) if v else None


def _max_or_none(v):
    v = [x for x in v if x is not None]
    return float(max(v)) if v else None


def multimode_study(model: ModalModel, rhos) -> dict:
    """Study 3: exact gramian vs Eq. 13, exact per-mode velocity gains vs Eq. 14 and Eq. 11.

    Returns
    -------
    dict
        ``diag_block_error`` (modes,): relative error of each mode's diagonal block of P1;
        ``offdiag_ratio`` (modes, modes): ``||P1_ij|| / sqrt(||P1_ii|| ||P1_jj||)``;
        ``max_offdiag_ratio``; and, vs rho (nr, modes), the relative errors of each mode's
        velocity gain for Eq. 14 and Eq. 11 and of each mode's block of the gain for Eq. 14.
    """
    P1 = asy.observability_gramian(model.A, model.Cz)
    P13 = asy.gramian_block_diagonal(model)
    m = model.n_modes
    blk = [slice(2 * i, 2 * i + 2) for i in range(m)]
    diag_err = np.array(
        [np.linalg.norm(P1[b, b] - P13[b, b]) / np.linalg.norm(P1[b, b]) for b in blk]
    )
    off = np.zeros((m, m))
    for i in range(m):
        for j in range(m):
            off[i, j] = np.linalg.norm(P1[blk[i], blk[j]]) / np.sqrt(
                np.linalg.norm(P1[blk[i], blk[i]]) * np.linalg.norm(P1[blk[j], blk[j]])
            )
    rhos = np.asarray(rhos, dtype=float)
    e14 = np.zeros((rhos.size, m))
    e11 = np.zeros((rhos.size, m))
    eu = np.zeros((rhos.size, m))
    Q = model.Cz.T @ model.Cz
    for r, rho in enumerate(rhos):
        K, _, _ = lqr(model.A, model.Bu, Q, rho)
        K14 = asy.expensive_gain_damped(model, rho)
        K11 = asy.expensive_gain_undamped(model, rho)
        Ku = asy.expensive_gain_uniform(model, rho)
        for i in range(m):
            kv = np.linalg.norm(K[:, 2 * i + 1])
            e14[r, i] = np.linalg.norm(K14[:, 2 * i + 1] - K[:, 2 * i + 1]) / kv
            e11[r, i] = np.linalg.norm(K11[:, 2 * i + 1] - K[:, 2 * i + 1]) / kv
            eu[r, i] = np.linalg.norm(Ku[:, 2 * i + 1] - K[:, 2 * i + 1]) / kv
    offd = off - np.diag(np.diag(off))
    return {
        "plant": model.name,
        "omega": model.omega,
        "zeta": model.zeta,
        "rho": rhos,
        "P1": P1,
        "P1_eq13": P13,
        "diag_block_error": diag_err,
        "offdiag_ratio": off,
        "max_offdiag_ratio": float(offd.max()) if m > 1 else 0.0,
        "max_diag_block_error": float(diag_err.max()),
        "err_eq14_velocity": e14,
        "err_eq11_velocity": e11,
        "err_uniform_velocity": eu,
        "eq14_velocity_error_at_rho_max": float(e14[-1].max()),
        "kappa": np.array([asy.crossover_parameter(model, r) for r in rhos]),
    }


def hankel_study(model: ModalModel, rhos, factor: float = 2.0) -> dict:
    """Study 4: exact HSV vs Eq. 15, and whether LQR controls the largest-HSV modes first.

    A mode counts as "controlled" at the largest rho at which its closed-loop damping exceeds
    ``factor`` times its open-loop damping (rho swept downward).

    Returns
    -------
    dict
        ``hsv_exact`` (2 modes,), ``hsv_eq15`` (modes,), ``hsv_pair_mean`` (the mean of the two
        exact values nearest each mode's Eq. 15 value), ``hsv_rel_error`` (modes,),
        ``rho_controlled`` (modes,), ``order_hsv`` and ``order_lqr`` (mode indices, first =
        largest HSV / controlled first), ``order_agrees``.
    """
    exact = asy.hankel_singular_values(model)
    eq15 = asy.hankel_singular_values_asymptotic(model)
    # pair the exact values (two per lightly damped mode) with the modes by sorted order
    order15 = np.argsort(eq15)[::-1]
    pair_mean = asy.pair_hankel_values(exact, eq15)
    rel = rel_error(eq15, pair_mean, axis=())
    rhos = np.sort(np.asarray(rhos, dtype=float))[::-1]
    Q = model.Cz.T @ model.Cz
    ol = np.array(
        [
            complex(-z * w, w * np.sqrt(1 - z * z))
            for w, z in zip(model.omega, model.zeta, strict=True)
        ]
    )
    controlled = np.full(model.n_modes, np.nan)
    zcl_hist = np.zeros((rhos.size, model.n_modes))
    for r, rho in enumerate(rhos):
        K, _, _ = lqr(model.A, model.Bu, Q, rho)
        ev = np.linalg.eigvals(model.A - model.Bu @ K)
        ev = ev[ev.imag > 0]
        for i, p in enumerate(ol):
            q = ev[np.argmin(np.abs(ev - p))] if ev.size else p
            zcl = -q.real / abs(q)
            zcl_hist[r, i] = zcl
            if np.isnan(controlled[i]) and zcl > factor * model.zeta[i]:
                controlled[i] = rho
    order_hsv = [int(i) for i in order15]
    order_lqr = [int(i) for i in np.argsort(-np.nan_to_num(controlled, nan=0.0))]
    return {
        "plant": model.name,
        "hsv_exact": exact,
        "hsv_eq15": eq15,
        "hsv_pair_mean": pair_mean,
        "hsv_rel_error": rel,
        "max_hsv_rel_error": float(rel.max()),
        "rho": rhos,
        "zeta_cl": zcl_hist,
        "rho_controlled": controlled,
        "order_hsv": order_hsv,
        "order_lqr": order_lqr,
        "order_agrees": bool(order_hsv == order_lqr),
    }


def _fit(rhos, y):
    return fit_slope(rhos, np.abs(y))


def cheap_control_study(model: ModalModel, rhos) -> dict:
    """Study 5: sqrt(rho) K vs +-Cz (Eq. 16) and the power laws of K and ||P|| as rho -> 0.

    Uses the single-mode closed form (exact at any rho).  Predicted exponents (from the
    closed form): relative degree one, minimum phase: ``K ~ rho^-1/2`` (both entries),
    ``||P|| ~ rho^1/2``; relative degree two (position): ``K_q ~ rho^-1/2``,
    ``K_qdot ~ rho^-1/4``, ``||P|| ~ rho^1/4``; nonminimum phase: ``K ~ rho^-1/2``,
    ``P -> P_inf != 0``.
    """
    w, b, cq, cd = _single(model)
    z = float(model.zeta[0])
    rhos = np.sort(np.asarray(rhos, dtype=float))
    K = single_mode.lqr_gain(w, z, b, cq, cd, rhos)
    P = np.array([single_mode.lqr_riccati(w, z, b, cq, cd, r) for r in rhos])
    normP = np.linalg.norm(P, axis=(1, 2))
    zero = None if cd == 0 else -cq / cd
    rel_deg = 2 if cd == 0 else 1
    nmp = zero is not None and zero > 0
    lo = rhos <= rhos[0] * 100  # the bottom two decades
    slope_k = [_fit(rhos[lo], K[lo, j]) for j in range(2)]
    slope_p = _fit(rhos[lo], normP[lo])
    if rel_deg == 1 and not nmp:
        pred_k, pred_p = [-0.5, -0.5], 0.5
    elif rel_deg == 2:
        pred_k, pred_p = [-0.5, -0.25], 0.25
    else:
        pred_k, pred_p = [-0.5, -0.5], 0.0
    out = {
        "plant": model.name,
        "rho": rhos,
        "K": K,
        "norm_P": normP,
        "zero": zero,
        "relative_degree": rel_deg,
        "nonminimum_phase": bool(nmp),
        "slope_K": slope_k,
        "slope_K_predicted": pred_k,
        "slope_P": slope_p,
        "slope_P_predicted": pred_p,
        "max_slope_error": float(
            max(abs(a - p) for a, p in zip([*slope_k, slope_p], [*pred_k, pred_p], strict=True))
        ),
    }
    if rel_deg == 1:
        Klim = np.array([asy.cheap_gain_limit(model, r)[0] for r in rhos])
        err = np.linalg.norm(np.sqrt(rhos)[:, None] * (K - Klim), axis=1) / np.linalg.norm(model.Cz)
        out["eq16_error"] = err
        out["eq16_error_at_rho_min"] = float(err[0])
        out["eq16_error_slope"] = _fit(rhos[lo], err[lo])
    if nmp:
        # From the closed form: p12, p22 = O(sqrt(rho)) and p11 = -c_q c_qd + rho k1 k2 ->
        # -c_q c_qd + |c_q c_qd|, so P -> P_inf = diag(2 |c_q c_qd|, 0) for a zero in the
        # right half-plane (and -> 0 for a minimum-phase zero).
        P_inf = np.diag([2 * abs(cq * cd), 0.0])
        out["P_limit"] = P_inf
        out["P_at_rho_min"] = P[0]
        out["P_limit_error_at_rho_min"] = float(
            np.linalg.norm(P[0] - P_inf) / np.linalg.norm(P_inf)
        )
        out["P_limit_error_slope"] = _fit(rhos[lo], np.linalg.norm(P[lo] - P_inf, axis=(1, 2)))
        _, P_s, _ = lqr(model.A, model.Bu, model.Cz.T @ model.Cz, rhos[0])
        out["P_solver_vs_closed_form_at_rho_min"] = float(
            np.linalg.norm(P_s - P[0]) / np.linalg.norm(P[0])
        )
    return out


def low_noise_study(model: ModalModel, thetas) -> dict:
    """Study 6: sqrt(theta) H vs +-Bw (Eq. 17) as theta -> 0, and the fitted rate of ||H||.

    Eq. 17 applies when ``Cy Bw`` has full rank (relative degree one); for position sensors
    with force disturbances ``Cy Bw = 0`` and the position-state gains grow only as
    ``theta^-1/4`` (the velocity-state gains as ``theta^-1/2`` in both cases).
    """
    thetas = np.sort(np.asarray(thetas, dtype=float))
    H, solved, refused = [], [], []
    for th in thetas:
        try:
            L, _, _ = kalman(
                model.A,
                model.Bw,
                model.Cy,
                np.eye(model.Bw.shape[1]),
                th * np.eye(model.Cy.shape[0]),
            )
        except RiccatiError as exc:
            # e.g. a nonminimum-phase g_yw: S does not vanish and the conditioning grows as
            # 1/theta until the verified solver refuses; recorded, not hidden.
            refused.append({"theta": float(th), "reason": str(exc)})
            continue
        H.append(L)
        solved.append(th)
    thetas = np.array(solved)
    H = np.array(H)
    normH = np.linalg.norm(H, axis=(1, 2))
    CB = model.Cy @ model.Bw
    rel1 = np.linalg.matrix_rank(CB) == min(CB.shape)
    lo = thetas <= thetas[0] * 100
    zeros = siso_zeros(model.A, model.Bw, model.Cy)
    pos_rows = np.linalg.norm(H[:, 0::2, :], axis=(1, 2))
    vel_rows = np.linalg.norm(H[:, 1::2, :], axis=(1, 2))
    out = {
        "plant": model.name,
        "theta": thetas,
        "norm_H": normH,
        "refused": refused,
        "zeros_g_yw": zeros,
        "minimum_phase": no_rhp_zero(zeros),
        "smallest_theta_solved": float(thetas[0]),
        "norm_H_position_rows": pos_rows,
        "norm_H_velocity_rows": vel_rows,
        "relative_degree_one": bool(rel1),
        "slope_H": _fit(thetas[lo], normH[lo]),
        "slope_H_position_rows": _fit(thetas[lo], pos_rows[lo]),
        "slope_H_velocity_rows": _fit(thetas[lo], vel_rows[lo]),
        # Velocity-state gains ~ theta^-1/2 always.  Position-state gains: relative degree one
        # -> H ~ Bw W / sqrt(theta) has zero position rows, so they stay bounded (slope 0);
        # relative degree two (position sensor, force disturbance) -> theta^-1/4 (the dual of
        # the cheap-control K_qdot ~ rho^-1/4 of a position output).
        "slope_H_predicted": -0.5,
        "slope_H_position_rows_predicted": 0.0 if rel1 else -0.25,
        "slope_H_velocity_rows_predicted": -0.5,
    }
    if rel1:
        lim = np.array([asy.kalman_low_noise_limit(model, th) for th in thetas])
        err = np.linalg.norm(
            np.sqrt(thetas)[:, None, None] * (H - lim), axis=(1, 2)
        ) / np.linalg.norm(model.Bw)
        out["eq17_error"] = err
        out["eq17_error_at_theta_min"] = float(err[0])
        out["eq17_error_slope"] = _fit(thetas[lo], err[lo])
    out["slope_error"] = float(
        max(
            abs(out[k] - out[k + "_predicted"])
            for k in ("slope_H", "slope_H_position_rows", "slope_H_velocity_rows")
        )
    )
    return out


def _sweep_grid(r: dict) -> np.ndarray:
    return log_sweep(r["min"], r["max"], r["points_per_decade"])


def _agg(tables: dict, key: str, fn=max):
    vals = [t[key] for t in tables.values() if t.get(key) is not None]
    return float(fn(vals)) if vals else None


def _plants(models, names):
    return {p: models[p] for p in names}


def run_expensive(models: dict[str, ModalModel], cfg: dict) -> dict:
    """Study 1 for every single-mode plant; ``summary``: maxima over plants (the claims')."""
    rh = _sweep_grid(cfg["rho"])
    tabs = {
        p: expensive_gain_sweep(m, cfg["zeta"], rh)
        for p, m in _plants(models, cfg["single_mode_plants"]).items()
    }
    summaries = {p: t["summary"] for p, t in tabs.items()}
    summ = {k: _agg(summaries, k) for k in next(iter(summaries.values()))}
    summ["crossover_kappa_min"] = _agg(summaries, "crossover_kappa_mean", min)
    return {"plants": tabs, "summary": summ}


def run_readings(models: dict[str, ModalModel], cfg: dict) -> dict:
    """Study 2 (the readings of the seed's damping statements)."""
    zg = np.linspace(0.0, cfg["readings_zeta_max"], cfg["readings_zeta_points"])
    res = damping_readings(
        [models[p] for p in cfg["single_mode_plants"]],
        _sweep_grid(cfg["readings_rho"]),
        zg,
        cfg["zeta_light"],
    )
    return {"plants": {}, "readings": res, "summary": {}}


def run_multimode(models: dict[str, ModalModel], cfg: dict) -> dict:
    """Study 3 for every multi-mode plant."""
    rh = _sweep_grid(cfg["multimode_rho"])
    tabs = {p: multimode_study(m, rh) for p, m in _plants(models, cfg["multimode_plants"]).items()}
    keys = ("max_offdiag_ratio", "max_diag_block_error", "eq14_velocity_error_at_rho_max")
    return {"plants": tabs, "summary": {p: {k: t[k] for k in keys} for p, t in tabs.items()}}


def run_hankel(models: dict[str, ModalModel], cfg: dict) -> dict:
    """Study 4 for every Hankel plant."""
    rh = _sweep_grid(cfg["hankel_rho"])
    tabs = {p: hankel_study(m, rh) for p, m in _plants(models, cfg["hankel_plants"]).items()}
    keys = ("max_hsv_rel_error", "order_agrees")
    return {"plants": tabs, "summary": {p: {k: t[k] for k in keys} for p, t in tabs.items()}}


def run_cheap(models: dict[str, ModalModel], cfg: dict) -> dict:
    """Study 5 for every cheap-control plant."""
    rh = _sweep_grid(cfg["cheap_rho"])
    tabs = {p: cheap_control_study(m, rh) for p, m in _plants(models, cfg["cheap_plants"]).items()}
    mp = {p: t for p, t in tabs.items() if not t["nonminimum_phase"]}
    nmp = {p: t for p, t in tabs.items() if t["nonminimum_phase"]}
    return {
        "plants": tabs,
        "summary": {
            "max_slope_error": _agg(tabs, "max_slope_error"),
            "max_eq16_error_at_rho_min_minimum_phase": _agg(mp, "eq16_error_at_rho_min"),
            "eq16_error_at_rho_min_nonminimum_phase": _agg(nmp, "eq16_error_at_rho_min"),
            "P_limit_error_at_rho_min": _agg(tabs, "P_limit_error_at_rho_min"),
        },
    }


def run_low_noise(models: dict[str, ModalModel], cfg: dict) -> dict:
    """Study 6 for every low-noise plant."""
    th = _sweep_grid(cfg["theta"])
    tabs = {p: low_noise_study(m, th) for p, m in _plants(models, cfg["low_noise_plants"]).items()}
    mp = {p: t for p, t in tabs.items() if t["minimum_phase"]}
    return {
        "plants": tabs,
        "summary": {
            "max_slope_error_minimum_phase": _agg(mp, "slope_error"),
            "nonminimum_phase_plants": sorted(p for p in tabs if p not in mp),
            "max_eq17_error_at_theta_min": _agg(tabs, "eq17_error_at_theta_min"),
            "relative_degree_one_plants": sorted(
                p for p, t in tabs.items() if t["relative_degree_one"]
            ),
        },
    }
