"""LQR pole assignment with Q >= 0: examples, comparison with plain pole placement, a sweep.

Everything here is numerics on top of :mod:`gncrepro.lq.poles`; figures live in
:mod:`gncrepro.figures.pole_assignment`.  Sign convention ``u = -K x``.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
from scipy.signal import place_poles

from gncrepro.lq.poles import (
    PoleAssignmentError,
    lqr_pole_assignment,
    margins,
    single_input_spectral_factor,
)
from gncrepro.lq.riccati import RiccatiError, lqr

__all__ = ["targets_from_spec", "run_example", "sweep", "LQR_MARGIN_TOL"]

#: Tolerance on the guaranteed LQR margins (sigma_min >= 1, GM_low <= 1/2, PM >= 60 deg):
#: the frequency grid and the Riccati solve are accurate to far better than this.
LQR_MARGIN_TOL = 1e-6


def targets_from_spec(spec: dict, A: np.ndarray, omega=None, zeta=None) -> np.ndarray:
    """Target poles from a config entry.

    ``targets: [[re, im], ...]`` (``im > 0`` adds the conjugate), or ``target_damping: z``
    for a modal plant: each mode's pole pair moves to real part ``-z omega_n``, keeping its
    imaginary part (damping added, frequency nearly unchanged).
    """
    if "targets" in spec:
        out = []
        for re, im in spec["targets"]:
            out.append(complex(re, im))
            if im > 0:
                out.append(complex(re, -im))
        return np.array(out)
    z = spec["target_damping"]
    out = []
    for w, zo in zip(omega, zeta, strict=True):
        wd = w * np.sqrt(1 - zo * zo)
        out += [complex(-z * w, wd), complex(-z * w, -wd)]
    return np.array(out)


def _impulse_response(Acl, B, K, t):
    """States and inputs after a unit impulse on every input channel / sqrt(m)."""
    w0 = B @ np.ones(B.shape[1]) / np.sqrt(B.shape[1])
    dt = t[1] - t[0]
    Phi = sla.expm(Acl * dt)
    x = np.zeros((t.size, Acl.shape[0]))
    x[0] = w0
    for k in range(1, t.size):
        x[k] = Phi @ x[k - 1]
    u = x @ K.T
    return np.linalg.norm(x, axis=1), np.linalg.norm(u, axis=1)


def _feedback_summary(A, B, K, omega, t):
    mg = margins(A, B, K, omega=omega)
    xn, un = _impulse_response(A - B @ K, B, K, t)
    dt = t[1] - t[0]
    return {
        "K": K,
        "gain_norm": float(np.linalg.norm(K)),
        "sigma_min": mg["sigma_min"],
        "sigma_min_return_difference": mg["sigma_min_return_difference"],
        "loops": mg["loops"],
        "state_norm": xn,
        "input_norm": un,
        "state_energy": float(np.sum(xn**2) * dt),
        "input_energy": float(np.sum(un**2) * dt),
    }


def run_example(A, B, targets, *, name: str, t_final: float = 20.0, n_time: int = 801) -> dict:
    """Assign ``targets`` with Q >= 0, compare with ``scipy.signal.place_poles``.

    Returns
    -------
    dict
        ``Q`` (n, n), ``eig_q``, ``K`` (m, n), ``poles_open``, ``targets``, ``poles_achieved``,
        ``pole_error``, ``min_eig_q_rel`` (``min eig(Q) / ||Q||``), ``lqr`` and ``place``
        summaries (gain norm, ``sigma_min(I + L(jw))`` on ``omega``, per-loop margins, impulse
        response norms and energies), ``margins_met`` (the LQR guarantees, computed), and for a
        single input ``spectral_factor_gain_error`` (against the closed form) and
        ``place_gain_error`` (the single-input gain is unique).
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    targets = np.asarray(targets, dtype=complex)
    Q, K, info = lqr_pole_assignment(A, B, targets)
    Kp = place_poles(A, B, targets).gain_matrix
    mags = np.abs(np.concatenate([np.linalg.eigvals(A), targets]))
    mags = mags[mags > 0]
    omega = np.concatenate(
        [[0.0], np.logspace(np.log10(mags.min() / 100), np.log10(mags.max() * 100), 1500)]
    )
    t = np.linspace(0.0, t_final, n_time)
    lq = _feedback_summary(A, B, K, omega, t)
    pl = _feedback_summary(A, B, Kp, omega, t)
    loops = lq["loops"]
    met = bool(
        lq["sigma_min_return_difference"] >= 1 - LQR_MARGIN_TOL
        and all(lp["gain_margin_low"] <= 0.5 + LQR_MARGIN_TOL for lp in loops)
        and all(lp["gain_margin_high"] == np.inf for lp in loops)
        and all(lp["phase_margin_deg"] >= 60 - 1e-6 for lp in loops)
    )
    q_norm = float(np.linalg.norm(Q))
    out = {
        "name": name,
        "n_states": A.shape[0],
        "n_inputs": B.shape[1],
        "method": info.method,
        "Q": Q,
        "eig_q": np.linalg.eigvalsh(Q),
        "min_eig_q_rel": float(info.min_eig_q / q_norm) if q_norm else 0.0,
        "poles_open": np.linalg.eigvals(A),
        "targets": targets,
        "poles_achieved": info.poles,
        "pole_error": info.pole_error,
        "omega": omega,
        "time": t,
        "lqr": lq,
        "place": pl,
        "margins_met": met,
        "place_margins_met": bool(pl["sigma_min_return_difference"] >= 1 - LQR_MARGIN_TOL),
        "spectral_factor_gain_error": None,
        "place_gain_error": float(np.linalg.norm(K - Kp) / np.linalg.norm(Kp)),
    }
    if B.shape[1] == 1:
        Qs, _ = single_input_spectral_factor(A, B, targets)
        Ks, _, _ = lqr(A, B, Qs, 1.0)
        out["spectral_factor_gain_error"] = float(np.linalg.norm(K - Ks) / np.linalg.norm(Ks))
    return out


def _random_system(rng, n, m):
    A = rng.normal(size=(n, n)) / np.sqrt(n)
    B = rng.normal(size=(n, m))
    return A, B


def sweep(seed: int, samples: int, n_states: int, n_inputs: int, pole_tol: float = 1e-8) -> dict:
    """Random stabilizable systems and three families of targets (fixed seed).

    Families
    --------
    ``shifted``: each open-loop eigenvalue mirrored into the left half-plane and shifted left
    by a random ``d`` in [0.1, 3] (feasible for every one-mode block).
    ``lqr``: the LQR poles of a random ``Q0 = C^T C`` (feasible by construction).
    ``infeasible``: the ``lqr`` targets scaled towards the origin until the product of their
    magnitudes is half the open-loop one (violates the return-difference condition at
    ``w = 0``; must be refused).

    Returns
    -------
    dict
        Per family: ``tried``, ``assigned`` (pole error below ``pole_tol``), ``refused`` with
        the reasons counted, ``min_eig_q_rel`` (worst over assigned), ``margins_met``
        (fraction of assigned with all LQR margins), ``worst_sigma_min``, ``worst_phase_margin``,
        ``pole_errors`` (assigned), and ``wrong`` (returned but wrong: must be 0).
    """
    rng = np.random.default_rng(seed)
    fam = {
        k: {
            "tried": 0,
            "assigned": 0,
            "refused": 0,
            "wrong": 0,
            "reasons": {},
            "min_eig_q_rel": [],
            "margins_met": 0,
            "sigma_min": [],
            "phase_margin": [],
            "pole_errors": [],
        }
        for k in ("shifted", "lqr", "infeasible")
    }
    for _ in range(samples):
        A, B = _random_system(rng, n_states, n_inputs)
        ev = np.linalg.eigvals(A)
        d = rng.uniform(0.1, 3.0)
        C = rng.normal(size=(n_states, n_states))
        try:
            K0, _, _ = lqr(A, B, C.T @ C, np.eye(n_inputs))
        except RiccatiError:
            continue
        lqr_targets = np.linalg.eigvals(A - B @ K0)
        ratio = np.prod(np.abs(lqr_targets)) / np.prod(np.abs(ev))
        shrink = (0.5 / ratio) ** (1.0 / n_states)
        cases = {
            "shifted": -np.abs(ev.real) - d + 1j * ev.imag,
            "lqr": lqr_targets,
            "infeasible": lqr_targets * shrink,
        }
        for key, tg in cases.items():
            f = fam[key]
            f["tried"] += 1
            try:
                Q, K, info = lqr_pole_assignment(A, B, tg, pole_tol=pole_tol)
            except PoleAssignmentError as exc:
                f["refused"] += 1
                kind = (
                    "return-difference condition"
                    if "return-difference" in str(exc)
                    else type(exc).__name__
                )
                f["reasons"][kind] = f["reasons"].get(kind, 0) + 1
                continue
            if key == "infeasible" or info.pole_error > pole_tol:
                f["wrong"] += 1
                continue
            f["assigned"] += 1
            f["pole_errors"].append(info.pole_error)
            f["min_eig_q_rel"].append(info.min_eig_q / max(np.linalg.norm(Q), 1e-300))
            mg = margins(A, B, K)
            pm = min(lp["phase_margin_deg"] for lp in mg["loops"])
            gml = max(lp["gain_margin_low"] for lp in mg["loops"])
            f["sigma_min"].append(mg["sigma_min_return_difference"])
            f["phase_margin"].append(pm)
            f["margins_met"] += bool(
                mg["sigma_min_return_difference"] >= 1 - LQR_MARGIN_TOL
                and pm >= 60 - 1e-6
                and gml <= 0.5 + LQR_MARGIN_TOL
            )
    feas = [f for k, f in fam.items() if k != "infeasible"]
    out = {
        "seed": seed,
        "samples": samples,
        "n_states": n_states,
        "n_inputs": n_inputs,
        "pole_tol": pole_tol,
        "total_wrong": sum(f["wrong"] for f in fam.values()),
        "worst_min_eig_q_rel": min((v for f in feas for v in f["min_eig_q_rel"]), default=None),
        "worst_sigma_min": min((v for f in feas for v in f["sigma_min"]), default=None),
        "worst_phase_margin_deg": min((v for f in feas for v in f["phase_margin"]), default=None),
    }
    for key, f in fam.items():
        tried = max(f["tried"], 1)
        out[key] = {
            "tried": f["tried"],
            "assigned": f["assigned"],
            "assigned_fraction": f["assigned"] / tried,
            "refused": f["refused"],
            "refused_fraction": f["refused"] / tried,
            "wrong": f["wrong"],
            "reasons": f["reasons"],
            "worst_min_eig_q_rel": float(min(f["min_eig_q_rel"])) if f["min_eig_q_rel"] else None,
            "margins_met_fraction": f["margins_met"] / max(f["assigned"], 1),
            "worst_sigma_min": float(min(f["sigma_min"])) if f["sigma_min"] else None,
            "worst_phase_margin_deg": float(min(f["phase_margin"])) if f["phase_margin"] else None,
            "pole_errors": f["pole_errors"],
        }
    return out


def examples_table(specs: dict, plants: dict, damping_reach=()) -> dict:
    """Run every configured example, and the structural example's reach in target damping.

    Parameters
    ----------
    specs : dict
        Example name -> config entry (``plant`` or ``A``/``B``; ``targets`` or
        ``target_damping``).
    plants : dict
        Plant name -> :class:`gncrepro.models.modal.ModalModel` for the examples that name one.
    damping_reach : sequence of float
        Target damping ratios tried on the ``multi_input_structural`` example.

    Returns
    -------
    dict
        ``examples`` (name -> :func:`run_example` output) and ``damping_reach`` (list of
        ``{"target_damping", "assigned", "reason", "pole_error", "min_eig_q_rel"}``).
    """
    out = {"examples": {}, "damping_reach": []}
    for name, spec in specs.items():
        if "plant" in spec:
            m = plants[spec["plant"]]
            A, B = m.A, m.Bu
            tg = targets_from_spec(spec, A, m.omega, m.zeta)
        else:
            A, B = np.array(spec["A"], dtype=float), np.array(spec["B"], dtype=float)
            tg = targets_from_spec(spec, A)
        out["examples"][name] = run_example(A, B, tg, name=name)
    struct = specs.get("multi_input_structural")
    if struct is not None and "plant" in struct:
        m = plants[struct["plant"]]
        for z in damping_reach:
            tg = targets_from_spec({"target_damping": z}, m.A, m.omega, m.zeta)
            row = {
                "target_damping": float(z),
                "assigned": False,
                "reason": None,
                "pole_error": None,
                "min_eig_q_rel": None,
            }
            try:
                Q, _, info = lqr_pole_assignment(m.A, m.Bu, tg)
                row.update(
                    assigned=True,
                    pole_error=info.pole_error,
                    min_eig_q_rel=info.min_eig_q / np.linalg.norm(Q),
                )
            except PoleAssignmentError as exc:
                row["reason"] = str(exc)
            out["damping_reach"].append(row)
    out["all_examples_assigned"] = all(e["pole_error"] < 1e-8 for e in out["examples"].values())
    mi = [e for e in out["examples"].values() if e["n_inputs"] > 1]
    out["multi_input_examples_assigned"] = sum(e["pole_error"] < 1e-8 for e in mi)
    out["multi_input_examples"] = len(mi)
    out["worst_min_eig_q_rel"] = min(e["min_eig_q_rel"] for e in out["examples"].values())
    out["worst_sigma_min"] = min(
        e["lqr"]["sigma_min_return_difference"] for e in out["examples"].values()
    )
    out["worst_phase_margin_deg"] = min(
        lp["phase_margin_deg"] for e in out["examples"].values() for lp in e["lqr"]["loops"]
    )
    out["worst_gain_margin_low"] = max(
        lp["gain_margin_low"] for e in out["examples"].values() for lp in e["lqr"]["loops"]
    )
    out["worst_sigma_min_place"] = min(
        e["place"]["sigma_min_return_difference"] for e in out["examples"].values()
    )
    out["all_margins_met"] = all(e["margins_met"] for e in out["examples"].values())
    return out
