"""Campbell & Crawley Section IV: LQG compensator, SISO form, asymptotes, Eq. 30, selection.

Numerics only (figures in :mod:`gncrepro.figures.lqg`).  Compensators are used as
``u = -K(s) y``; loop gain ``L = g_yu K``.
"""

from __future__ import annotations

import numpy as np

from gncrepro.lq import asymptotes as asy
from gncrepro.lq import lqg
from gncrepro.lq.margins import loop_margins, siso_margins
from gncrepro.models.modal import ModalModel, modal_model
from gncrepro.studies.asymptotes import no_rhp_zero, siso_zeros
from gncrepro.studies.root_locus import fit_slope

__all__ = ["mode_dense_grid", "bode_study", "selection_study", "loop_realisation", "eq27_response"]


def mode_dense_grid(
    model: ModalModel,
    lo: float,
    hi: float,
    base: int = 400,
    per_mode: int = 200,
    width: float = 20.0,
) -> np.ndarray:
    """Log grid on ``[lo, hi]`` plus ``per_mode`` points within ``+- width zeta omega`` of each
    mode (lightly damped peaks are ``2 zeta omega`` wide), sorted and unique, shape (N,)."""
    pts = [np.logspace(np.log10(lo), np.log10(hi), base)]
    for w, z in zip(model.omega, model.zeta, strict=True):
        half = max(width * z * w, 1e-3 * w)
        pts.append(np.linspace(max(w - half, lo), min(w + half, hi), per_mode))
    return np.unique(np.concatenate(pts))


def _crossover(omega, L):
    """Loop crossover: the *highest* frequency where ``|L|`` falls through 1 (the loop's
    bandwidth; lightly damped notches can make ``|L|`` dip below 1 earlier), ``nan`` if none."""
    mag = np.abs(L)
    idx = np.nonzero((mag[:-1] >= 1) & (mag[1:] < 1))[0]
    if idx.size == 0:
        return float("nan")
    j = idx[-1]
    t = np.log(mag[j]) / (np.log(mag[j]) - np.log(mag[j + 1]))
    return float(np.exp(np.log(omega[j]) + t * (np.log(omega[j + 1]) - np.log(omega[j]))))


def loop_realisation(model: ModalModel, F, H):
    """State-space realisation ``(A_L, B_L, C_L)`` of the loop ``L(s) = K(s) g_yu(s)`` broken at
    the plant input (first input and sensor), states ``[x, xhat]``:
    ``A_L = [[A, 0], [H Cy, A - Bu F - H Cy]]``, ``B_L = [Bu; 0]``, ``C_L = [0, F]``."""
    A, Bu, Cy = model.A, model.Bu[:, :1], model.Cy[:1]
    n = A.shape[0]
    Ak = model.A - model.Bu @ F - H @ model.Cy
    AL = np.block([[A, np.zeros((n, n))], [H[:, :1] @ Cy, Ak]])
    BL = np.vstack([Bu, np.zeros((n, 1))])
    CL = np.hstack([np.zeros((1, n)), F[:1]])
    return AL, BL, CL


def _design(model, rho, theta, omega, g):
    F, H = lqg.lqg_gains(model, rho, theta)
    K18 = lqg.compensator_response(model, F, H, omega)
    K24 = lqg.siso_compensator_form(model, F, H, omega)
    L = g["g_yu"] * K18
    return F, H, K18, K24, L


def _rel(a, b):
    return np.abs(a - b) / np.abs(b)


def bode_study(model: ModalModel, omega, low: dict, high: dict, sweep) -> dict:
    """Study 1, 2 and 4 for one plant.

    Parameters
    ----------
    model : ModalModel
        SISO, rate sensor and rate performance (relative degree one) for Eq. 29.
    omega : array_like
        Frequency grid (rad/s), dense around the modes.
    low, high : dict
        ``{"rho": ..., "theta": ...}`` of the low-gain (expensive, low noise) and high-gain
        (cheap, low noise) designs.
    sweep : array_like
        Weights for the convergence study: the low-gain design uses ``rho = 1/w``,
        ``theta = w``; the high-gain design ``rho = theta = w``.

    Returns
    -------
    dict
        Responses (exact Eq. 18, Eq. 24, Eq. 26, Eq. 28, Eq. 29), errors in dB, crossover
        frequencies, Eq. 30 closed-loop responses, margins of each design and asymptote, and
        the convergence of each asymptote with its fitted rate.
    """
    omega = np.asarray(omega, dtype=float)
    g = lqg.plant_responses(model, omega)
    out = {"plant": model.name, "omega": omega, "g": g, "determinant": lqg.determinant(g)}
    # identity, on both designs and on random gains
    for key, d in (("low", low), ("high", high)):
        F, H, K18, K24, L = _design(model, d["rho"], d["theta"], omega, g)
        wc = _crossover(omega, L)
        if key == "low":
            F14 = asy.expensive_gain_damped(model, d["rho"])
            Ka = lqg.low_gain_asymptote(model, F14, omega)
            Ka28 = lqg.low_gain_asymptote(model, F14, omega, dominant_only=True)
            out["low_eq28"] = Ka28
            F_lqg = lqg.lqg_gains(model, d["rho"], d["theta"])[0]
            Ka25 = lqg.low_gain_asymptote(model, F_lqg, omega, form="eq25")
            out["low_eq25_err_db"] = 20 * np.log10(np.abs(Ka25) / np.abs(K18))
            out["low_eq25_median_error"] = float(np.median(_rel(Ka25, K18)))
            out["low_eq28_err_db"] = 20 * np.log10(np.abs(Ka28) / np.abs(K18))
        else:
            Ka = lqg.high_gain_asymptote(model, d["rho"], d["theta"], omega)
        err = _rel(Ka, K18)
        above = omega > wc if np.isfinite(wc) else np.zeros_like(omega, bool)
        below = omega < wc if np.isfinite(wc) else np.ones_like(omega, bool)
        cl = lqg.closed_loop_performance(g, K18)
        cl_asym = lqg.closed_loop_performance(g, Ka)
        out[key] = {
            "rho": d["rho"],
            "theta": d["theta"],
            "K": K18,
            "K_eq24": K24,
            "K_asym": Ka,
            "identity_error": float(np.max(_rel(K24, K18))),
            "err_db": 20 * np.log10(np.abs(Ka) / np.abs(K18)),
            "phase_deg": np.degrees(np.angle(K18)),
            "phase_asym_deg": np.degrees(np.angle(Ka)),
            "phase_err_deg": np.degrees(np.angle(Ka / K18)),
            "crossover": wc,
            "median_error_above_crossover": float(np.median(err[above])) if above.any() else None,
            "median_error_below_crossover": float(np.median(err[below])) if below.any() else None,
            "g_zw_cl": cl,
            "g_zw_cl_asym": cl_asym,
            "numerator": g["g_zw"] + out["determinant"] * K18,
            "return_difference": 1 + L,
            # exact margins from the loop's realisation (the grid only as a safety net)
            "margins": siso_margins(*loop_realisation(model, F, H), omega=omega).to_dict(),
            # min |1 + L|: distance of the Nyquist curve from -1 (1 / peak sensitivity); LQR
            # state feedback guarantees >= 1, an LQG loop does not.
            "min_return_difference": float(np.min(np.abs(1 + L))),
            # the asymptote is known only on the grid: interpolated margins
            "margins_asym": loop_margins(omega, g["g_yu"] * Ka).to_dict(),
        }
    # Eq. 18's sign: with F = K_lqr (u = -F x) the loop has the LQG poles; with Eq. 5's
    # F = -K_lqr the compensator matrix sI - A + Bu F + H Cy is a different (here unstable) one.
    F, H = lqg.lqg_gains(model, 1.0, 1.0)
    Ak = model.A - model.Bu @ F - H @ model.Cy
    Acl = np.block([[model.A, -model.Bu @ F], [H @ model.Cy, Ak]])
    want = np.concatenate(
        [np.linalg.eigvals(model.A - model.Bu @ F), np.linalg.eigvals(model.A - H @ model.Cy)]
    )
    got = np.linalg.eigvals(Acl)
    out["eq18_pole_mismatch"] = float(
        max(np.min(np.abs(got - p)) for p in want) / np.max(np.abs(want))
    )
    out["eq18_eq5_sign_spectral_abscissa"] = float(
        np.max(np.linalg.eigvals(model.A + model.Bu @ F - H @ model.Cy).real)
    )
    # Eq. 27 (dominant-mode form precursor) against Eq. 26, with the product's indices
    F14 = asy.expensive_gain_damped(model, low["rho"])
    k26 = lqg.low_gain_asymptote(model, F14, omega)
    out["eq27_error"] = float(np.max(_rel(eq27_response(model, F14, omega), k26)))
    out["eq27_as_printed_error"] = float(
        np.median(_rel(eq27_response(model, F14, omega, as_printed=True), k26))
    )
    rng = np.random.default_rng(1)
    F = rng.normal(size=(1, model.n_states))
    H = rng.normal(size=(model.n_states, 1))
    out["identity_error_random_gains"] = float(
        np.max(
            _rel(
                lqg.siso_compensator_form(model, F, H, omega),
                lqg.compensator_response(model, F, H, omega),
            )
        )
    )
    # convergence toward the limits
    sweep = np.asarray(sweep, dtype=float)
    conv_low, conv_high = [], []
    for w in sweep:
        F, H, K18, _, L = _design(model, 1.0 / w, w, omega, g)
        Ka = lqg.low_gain_asymptote(model, asy.expensive_gain_damped(model, 1.0 / w), omega)
        wc = _crossover(omega, L)
        sel = omega > wc if np.isfinite(wc) else np.ones_like(omega, bool)
        conv_low.append(float(np.median(_rel(Ka, K18)[sel])))
        F, H, K18, _, L = _design(model, w, w, omega, g)
        Ka = lqg.high_gain_asymptote(model, w, w, omega)
        wc = _crossover(omega, L)
        sel = omega < wc if np.isfinite(wc) else np.ones_like(omega, bool)
        conv_high.append(float(np.median(_rel(Ka, K18)[sel])))
    out["convergence"] = {
        "weight": sweep,
        "low_gain_error": conv_low,
        "high_gain_error": conv_high,
        "low_gain_slope": fit_slope(sweep[-3:], np.array(conv_low[-3:])),
        "high_gain_slope": fit_slope(sweep[-3:], np.array(conv_high[-3:])),
    }
    out["identity_error_max"] = float(
        max(
            out["low"]["identity_error"],
            out["high"]["identity_error"],
            out["identity_error_random_gains"],
        )
    )
    return out


def eq27_response(model: ModalModel, F, omega, as_printed: bool = False) -> np.ndarray:
    """Seed Eq. 27 on the grid: ``sum_i F_qdot_i b_wi s prod_{j != i} d_j(s) / n_yw(s)``.

    ``d_j(s) = s^2 + 2 zeta_j omega_j s + omega_j^2`` and ``n_yw`` is the numerator of ``g_yw``
    over the common denominator ``prod_j d_j``.  The seed prints ``zeta_i omega_i`` inside the
    product over ``j``; ``as_printed=True`` evaluates that literal form.
    """
    s = 1j * np.asarray(omega, dtype=float)
    w, z = model.omega, model.zeta
    d = [s**2 + 2 * z[j] * w[j] * s + w[j] ** 2 for j in range(model.n_modes)]
    num = np.zeros_like(s)
    nyw = np.zeros_like(s)
    for i in range(model.n_modes):
        prod = np.ones_like(s)
        for j in range(model.n_modes):
            if j != i:
                prod = prod * (d[i] if as_printed else d[j])
        num = num + F[0, 2 * i + 1] * model.Bw[2 * i + 1, 0] * s * prod
        prod_true = np.ones_like(s)
        for j in range(model.n_modes):
            if j != i:
                prod_true = prod_true * d[j]
        nyw = nyw + (model.c_yq[0, i] + model.c_yqd[0, i] * s) * model.Bw[2 * i + 1, 0] * prod_true
    return num / nyw


def _h2_closed_loop(model: ModalModel, rho, theta) -> float:
    """H2 norm from w to z of the LQG closed loop (u = -K(s) y), by a Lyapunov solve."""
    F, H = lqg.lqg_gains(model, rho, theta)
    n = model.n_states
    Ak = model.A - model.Bu @ F - H @ model.Cy
    Acl = np.block([[model.A, -model.Bu @ F], [H @ model.Cy, Ak]])
    Bcl = np.vstack([model.Bw, np.zeros_like(model.Bw)])
    Ccl = np.hstack([model.Cz, np.zeros((model.Cz.shape[0], n))])
    Wo = asy.observability_gramian(Acl, Ccl)
    return float(np.sqrt(np.trace(Bcl.T @ Wo @ Bcl)))


def selection_study(model: ModalModel, omega, rho: float, theta: float) -> dict:
    """Study 3: rank actuator/sensor pairs by the determinant and by achieved LQG performance.

    ``model`` carries every candidate: inputs = candidate actuators (columns of ``b_u``),
    sensors = candidate sensors (rows of ``c_y*``); one disturbance and one performance.
    The determinant's size relative to the disturbance path, ``|g_zw g_yu - g_zu g_yw| / |g_zw|``,
    is measured two ways that do not depend on the Bode grid: its median over the modal band
    ``[omega_min / 10, 10 omega_max]`` (2000 log-spaced points, plus ``omega`` restricted to the
    band) and its mean at the natural frequencies.  Performance is the closed-loop H2 norm from
    w to z at the same ``rho`` and ``theta`` (smaller is better), relative to the open loop.

    Returns
    -------
    dict
        ``pairs`` (list of dicts), the Spearman rank correlations between each determinant
        measure and the closed-loop H2 (``spearman`` for the band median, ``spearman_at_modes``),
        and ``insight_holds`` (positive: small determinant, better performance).
    """
    from scipy.stats import spearmanr

    lo, hi = model.omega.min() / 10, model.omega.max() * 10
    band = np.logspace(np.log10(lo), np.log10(hi), 2000)
    om = np.asarray(omega, dtype=float)
    band = np.unique(np.concatenate([band, om[(om >= lo) & (om <= hi)]]))
    pairs = []
    ol = None
    for a in range(model.b_u.shape[1]):
        for s in range(model.c_yq.shape[0]):
            m = modal_model(
                model.omega,
                model.zeta,
                model.b_u[:, a],
                b_w=model.b_w[:, 0],
                c_zq=model.c_zq[0],
                c_zqd=model.c_zqd[0],
                c_yq=model.c_yq[s],
                c_yqd=model.c_yqd[s],
                name=f"a{a + 1}s{s + 1}",
            )
            g = lqg.plant_responses(m, band)
            rel = np.abs(lqg.determinant(g)) / np.abs(g["g_zw"])
            gm = lqg.plant_responses(m, model.omega)
            at_modes = np.mean(np.abs(lqg.determinant(gm)) / np.abs(gm["g_zw"]))
            if ol is None:
                ol = float(np.sqrt(np.trace(m.Bw.T @ asy.observability_gramian(m.A, m.Cz) @ m.Bw)))
            h2 = _h2_closed_loop(m, rho, theta)
            pairs.append(
                {
                    "actuator": a + 1,
                    "sensor": s + 1,
                    "determinant": float(np.median(rel)),
                    "determinant_at_modes": float(at_modes),
                    "h2_closed_loop": h2,
                    "h2_ratio": h2 / ol,
                }
            )
    h = [p["h2_ratio"] for p in pairs]

    def rank_corr(key):
        rs = spearmanr([p[key] for p in pairs], h)
        return float(rs.statistic if hasattr(rs, "statistic") else rs[0])

    corr = rank_corr("determinant")
    return {
        "plant": model.name,
        "rho": rho,
        "theta": theta,
        "pairs": pairs,
        "h2_open_loop": ol,
        "spearman": corr,
        "spearman_at_modes": rank_corr("determinant_at_modes"),
        "insight_holds": bool(corr > 0),
    }


def run_bode(models: dict[str, ModalModel], cfg: dict) -> dict:
    """The Bode, Eq. 30, robustness and convergence studies for every configured plant.

    Returns ``plants`` (name -> :func:`bode_study` output) and a ``summary`` read by the claims.
    """
    om = cfg["omega"]
    tabs = {}
    for name in cfg["bode_plants"]:
        m = models[name]
        grid = mode_dense_grid(m, om["min"], om["max"], om["points"], om["per_mode"])
        tabs[name] = bode_study(
            m, grid, cfg["low_gain"], cfg["high_gain"], cfg["convergence_weights"]
        )
    per = {}
    for name, t in tabs.items():
        low, high = t["low"], t["high"]
        per[name] = {
            "low_gain_error": (
                low["median_error_above_crossover"]
                if low["median_error_above_crossover"] is not None
                else low["median_error_below_crossover"]
            ),
            "low_gain_has_crossover": bool(np.isfinite(low["crossover"])),
            "high_gain_error_below_crossover": high["median_error_below_crossover"],
            "high_gain_error_above_crossover": high["median_error_above_crossover"],
            "high_gain_slope": t["convergence"]["high_gain_slope"],
            "low_gain_phase_margin_deg": low["margins"]["phase_margin_deg"],
            "low_gain_gain_margin_up": low["margins"]["gain_margin_up"],
            "high_gain_phase_margin_deg": high["margins"]["phase_margin_deg"],
            "high_gain_gain_margin_up": high["margins"]["gain_margin_up"],
            "high_gain_gain_margin_down": high["margins"]["gain_margin_down"],
            "low_gain_min_return_difference": low["min_return_difference"],
            "high_gain_min_return_difference": high["min_return_difference"],
            "g_yw_minimum_phase": no_rhp_zero(
                siso_zeros(models[name].A, models[name].Bw, models[name].Cy)
            ),
        }
    summary = {
        "plants": per,
        "identity_error_max": max(t["identity_error_max"] for t in tabs.values()),
        "eq18_pole_mismatch_max": max(t["eq18_pole_mismatch"] for t in tabs.values()),
        "eq18_eq5_sign_spectral_abscissa_min": min(
            t["eq18_eq5_sign_spectral_abscissa"] for t in tabs.values()
        ),
        "eq27_error_max": max(t["eq27_error"] for t in tabs.values()),
        "eq27_as_printed_error_min": min(t["eq27_as_printed_error"] for t in tabs.values()),
        "high_gain_min_return_difference_max": max(
            p["high_gain_min_return_difference"] for p in per.values()
        ),
        "low_gain_min_return_difference_min": min(
            p["low_gain_min_return_difference"] for p in per.values()
        ),
    }
    mp = [p for p in per.values() if p["g_yw_minimum_phase"]]
    summary["high_gain_slope_minimum_phase_max_error"] = (
        max(abs(p["high_gain_slope"] - 0.5) for p in mp) if mp else None
    )
    return {"plants": tabs, "summary": summary}


def run_selection(model: ModalModel, cfg: dict) -> dict:
    """The actuator/sensor selection study for the configured candidate plant."""
    om = cfg["omega"]
    grid = mode_dense_grid(model, om["min"], om["max"], om["points"], om["per_mode"])
    t = selection_study(model, grid, cfg["selection"]["rho"], cfg["selection"]["theta"])
    t["summary"] = {
        "spearman": t["spearman"],
        "spearman_at_modes": t["spearman_at_modes"],
        "insight_holds": t["insight_holds"],
        "pairs": len(t["pairs"]),
    }
    return t
