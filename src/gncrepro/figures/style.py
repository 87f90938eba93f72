"""Shared matplotlib style and byte-stable SVG output.

Figures are written with a fixed ``svg.hashsalt`` and no date metadata, so that the same data
gives the same bytes; text is drawn as paths so the SVG needs no fonts at view time.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["apply_style", "save_svg", "plt", "damping_colors"]

_RC = {
    "svg.hashsalt": "gncrepro",
    "svg.fonttype": "path",
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 7.5,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.4,
    "figure.dpi": 100,
    "savefig.bbox": "tight",
    "path.simplify": False,
}


def apply_style() -> None:
    """Apply the gncrepro rcParams (idempotent)."""
    plt.rcParams.update(_RC)


def damping_colors(n: int):
    """``n`` colours of a sequential map (low damping dark), for curves indexed by damping."""
    cmap = plt.get_cmap("viridis")
    return [cmap(0.9 * k / max(n - 1, 1)) for k in range(n)]


def save_svg(fig, path: str | Path) -> None:
    """Save ``fig`` as a byte-stable SVG and close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)
