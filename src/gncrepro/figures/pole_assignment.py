"""Figures of the pole-assignment study (tables from :mod:`gncrepro.studies.pole_assignment`)."""

from __future__ import annotations

import numpy as np

from gncrepro.figures.style import apply_style, plt
from gncrepro.io import complex_array, float_array

__all__ = ["plot_examples", "plot_vs_place", "plot_sweep", "EXAMPLE_TITLES"]

EXAMPLE_TITLES = {
    "single_input": "single input (two modes)",
    "multi_input_real": "two inputs, real targets",
    "multi_input_structural": "two inputs, structural damping",
}
_FLOOR = 1e-17


def plot_examples(table: dict):
    """Open-loop poles, targets and achieved poles (top); the spectrum of Q (bottom)."""
    apply_style()
    ex = table["examples"]
    fig, axes = plt.subplots(
        2, len(ex), figsize=(3.4 * len(ex), 5.6), squeeze=False, layout="constrained"
    )
    for col, (name, e) in enumerate(ex.items()):
        ax = axes[0, col]
        ol = complex_array(e["poles_open"])
        tg = complex_array(e["targets"])
        ach = complex_array(e["poles_achieved"])
        ax.plot(ol.real, ol.imag, "kx", ms=7, label="open loop")
        ax.plot(tg.real, tg.imag, "o", mfc="none", mec="tab:blue", ms=9, label="target")
        ax.plot(
            ach.real, ach.imag, "+", color="tab:red", ms=9, mew=1.3, label="achieved (LQR of Q)"
        )
        ax.axvline(0, color="k", lw=0.6)
        ax.set_xlabel("Re s (rad/s)")
        ax.set_ylabel("Im s (rad/s)")
        ax.set_title(f"{EXAMPLE_TITLES.get(name, name)}\npole error {e['pole_error']:.1e}")
        ax = axes[1, col]
        eq = np.maximum(float_array(e["eig_q"]), _FLOOR)
        ax.semilogy(np.arange(1, eq.size + 1), eq, "s", color="tab:green")
        ax.axhline(_FLOOR * 2, color="0.6", lw=0.6, ls=":")
        ax.set_xticks(np.arange(1, eq.size + 1))
        ax.set_xlabel("eigenvalue index of Q")
        ax.set_ylabel("eig(Q) (dimensionless; 0 drawn at 1e-17)")
        ax.set_title(f"min eig(Q)/||Q|| = {e['min_eig_q_rel']:.1e}")
    axes[0, 0].legend(loc="best", framealpha=0.9)
    fig.suptitle(
        "LQR pole assignment with Q >= 0: targets reached, Q nonnegative definite", fontsize=9
    )
    return fig


def plot_vs_place(table: dict):
    """sigma_min(I + L(jw)) and the impulse response: LQR weight (solid) vs place (dashed)."""
    apply_style()
    ex = table["examples"]
    fig, axes = plt.subplots(
        2, len(ex), figsize=(3.4 * len(ex), 5.6), squeeze=False, layout="constrained"
    )
    for col, (name, e) in enumerate(ex.items()):
        w = float_array(e["omega"])[1:]
        ax = axes[0, col]
        ax.loglog(
            w,
            float_array(e["lqr"]["sigma_min"])[1:],
            color="tab:blue",
            label="LQR gain of the assigned Q",
        )
        ax.loglog(
            w,
            float_array(e["place"]["sigma_min"])[1:],
            "--",
            color="tab:orange",
            label="scipy place_poles",
        )
        ax.axhline(1.0, color="k", lw=0.7, ls=":")
        ax.set_xlabel("frequency w (rad/s)")
        ax.set_ylabel("sigma_min(I + K (jwI - A)^-1 B)")
        ax.set_title(EXAMPLE_TITLES.get(name, name))
        ax = axes[1, col]
        t = float_array(e["time"])
        ax.semilogy(t, np.maximum(float_array(e["lqr"]["state_norm"]), 1e-12), color="tab:blue")
        ax.semilogy(
            t, np.maximum(float_array(e["place"]["state_norm"]), 1e-12), "--", color="tab:orange"
        )
        ax.set_xlabel("time t (s)")
        ax.set_ylabel("||x(t)|| after an input impulse")
    axes[0, 0].legend(loc="lower right", framealpha=0.9)
    fig.suptitle(
        "Same poles, different robustness: the return difference stays >= 1 only for "
        "the LQR gain (dotted line: 1)",
        fontsize=9,
    )
    return fig


def plot_sweep(table: dict):
    """Outcomes of the random sweep per target family, and the achieved pole errors."""
    apply_style()
    fams = ["shifted", "lqr", "infeasible"]
    labels = {
        "shifted": "mirrored + shifted\n(block-wise feasible)",
        "lqr": "LQR poles of a\nrandom Q0 (feasible)",
        "infeasible": "scaled below the\nreturn-difference bound",
    }
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6), layout="constrained")
    ax = axes[0]
    x = np.arange(len(fams))
    assigned = [table[f]["assigned_fraction"] for f in fams]
    refused = [table[f]["refused_fraction"] for f in fams]
    wrong = [table[f]["wrong"] / max(table[f]["tried"], 1) for f in fams]
    ax.bar(x, assigned, color="tab:green", label="assigned (pole error < 1e-8)")
    ax.bar(x, refused, bottom=assigned, color="tab:gray", label="refused with a reason")
    ax.bar(x, wrong, bottom=np.add(assigned, refused), color="tab:red", label="returned but wrong")
    ax.set_xticks(x, [labels[f] for f in fams], fontsize=7.5)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("fraction of cases")
    ax.set_title(
        f"{table['samples']} random systems, n = {table['n_states']}, m = {table['n_inputs']}"
    )
    ax.legend(loc="lower left", fontsize=7, framealpha=0.95)
    ax = axes[1]
    for f, c in (("shifted", "tab:blue"), ("lqr", "tab:purple")):
        errs = np.array(table[f]["pole_errors"], dtype=float)
        if errs.size:
            ax.hist(
                np.log10(np.maximum(errs, _FLOOR)),
                bins=30,
                range=(-17, -8),
                color=c,
                alpha=0.6,
                label=labels[f].replace("\n", " "),
            )
    ax.set_xlabel("log10 relative pole error of the assigned cases")
    ax.set_ylabel("count")
    ax.legend(loc="upper left", fontsize=7)
    fig.suptitle(
        "Pole-assignment sweep: what the step-wise method reaches, and that it never "
        "returns a wrong or indefinite Q",
        fontsize=9,
    )
    return fig
