"""Saving figures faster draws the same figures: the same SVG, byte for byte."""

import io
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from matplotlib.axis import Axis

from gncrepro.papers import style
from gncrepro.papers.style import apply_style, compact_svg, plt, save_svg


def _busy_figure():
    """Shared log and linear axes, a symlog axis, a twin axis, inverted axes, long labels
    and a legend: the cases where matplotlib recomputes ticks most often."""
    apply_style()
    fig, axes = plt.subplots(3, 2, figsize=(7, 7), layout="constrained", sharex="col")
    w = np.logspace(-3, 4, 300)
    for k, ax in enumerate(axes[:, 0]):
        ax.loglog(w, 1 / np.abs(1 - w**2 + 0.02j * w) * 10**k, label=f"mode {k}")
        ax.set_ylabel(f"|g| (row {k})\nsecond line")
        ax.legend(fontsize=6)
    axes[2, 0].set_xlabel("frequency w (rad/s)")
    axes[0, 1].plot(np.linspace(-3, 3, 50), np.linspace(-3, 3, 50) ** 3, "o-", ms=2)
    axes[0, 1].set_xscale("symlog", linthresh=1.0)
    axes[1, 1].plot([0, 1], [1e-3, 2e5])
    axes[1, 1].invert_yaxis()
    axes[1, 1].twinx().semilogy([0, 1], [1e-6, 1e-1], "r--")
    axes[2, 1].bar(np.arange(4), [3.0, 1e2, 0.5, 7.0])
    axes[2, 1].set_yscale("log")
    axes[2, 1].set_xticks(np.arange(4), [f"pair {i}" for i in range(4)])
    fig.suptitle("a figure with many axes", fontsize=9)
    return fig


def _plain_svg(fig):
    """What :func:`save_svg` writes, drawn by matplotlib without the tick memo."""
    style._lean_log_ticks(fig)
    buf = io.StringIO()
    fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)
    return compact_svg(buf.getvalue())


def test_memoized_ticks_draw_the_same_bytes(tmp_path):
    save_svg(_busy_figure(), tmp_path / "memo.svg")
    assert (tmp_path / "memo.svg").read_text() == _plain_svg(_busy_figure())


def test_the_tick_memo_is_undone_after_each_save(tmp_path):
    compute, extents = Axis._update_ticks, Axis._get_ticklabel_bboxes
    save_svg(_busy_figure(), tmp_path / "a.svg")
    assert Axis._update_ticks is compute and Axis._get_ticklabel_bboxes is extents
    fig = _busy_figure()
    fig.axes[0].set_title("$\\notacommand$")  # mathtext error while drawing
    with pytest.raises(ValueError):
        save_svg(fig, tmp_path / "b.svg")
    assert Axis._update_ticks is compute and Axis._get_ticklabel_bboxes is extents


_DRAW = """
import sys
{prelude}
from gncrepro.papers.style import apply_style, plt, save_svg
apply_style()
fig, ax = plt.subplots(figsize=(3, 2), layout="constrained")
line, = ax.semilogx([1, 10, 100], [3, 1, 2], "o--", label="a")
line.set(color="tab:red", lw=2.0)  # the artists' set() works as usual
ax.legend()
save_svg(fig, sys.argv[1])
"""


def test_lean_matplotlib_import_draws_the_same_figure(tmp_path):
    lean = (
        "from gncrepro.papers.matplotlib_import import lean_matplotlib_import\n"
        "with lean_matplotlib_import():\n"
    )
    lean += "    import gncrepro.papers.style"
    for name, prelude in (("plain", ""), ("lean", lean)):
        code = textwrap.dedent(_DRAW.format(prelude=prelude))
        subprocess.run([sys.executable, "-c", code, str(tmp_path / f"{name}.svg")], check=True)
    assert (tmp_path / "lean.svg").read_bytes() == (tmp_path / "plain.svg").read_bytes()


def _text_figure(title="$\\omega_n$ and $\\zeta$"):
    """Mathtext and plain labels of several sizes, a multi-line label, a legend, a suptitle,
    a log axis and one text at several rotations and alignments: the texts whose extents,
    parses and layouts :func:`lean_svg_save` shares."""
    apply_style()
    fig, axes = plt.subplots(1, 2, figsize=(6, 3), layout="constrained")
    w = np.logspace(-2, 2, 80)
    axes[0].loglog(w, 1 / (1 + w**2), label="$|g(j\\omega)|$")
    axes[0].set_xlabel("$\\omega$ (rad/s)")
    axes[0].set_ylabel("gain\n(second line)")
    axes[0].legend(title="$\\zeta = 0.01$")
    axes[1].plot([0, 1, 2], [2, 0.5, 1], "s-")
    axes[1].set_title(title, fontsize=8)
    axes[1].text(0.5, 1.0, "$\\sqrt{x^2 + 1}$", fontsize=12)
    for k, (rot, ha, va, size) in enumerate(
        ((0, "left", "baseline", 8), (30, "left", "baseline", 8), (30, "right", "baseline", 8))
        + ((90, "center", "baseline", 8), (0, "left", "top", 8), (0, "left", "baseline", 11))
    ):
        axes[1].text(1, 0.3 * k, "one text\ntwo lines", rotation=rot, ha=ha, va=va, fontsize=size)
    fig.suptitle("same text, $\\omega$, again", fontsize=9)
    return fig


def test_lean_save_draws_what_matplotlib_draws_across_figures_and_settings(tmp_path):
    # the tables of text extents and mathtext parses outlive a save: the second and third
    # figures reuse the first's entries; the third is drawn under other math settings, which
    # change the parses without changing the font properties (the tables' rcParams key)
    for k, rc in enumerate(({}, {}, {"mathtext.default": "regular", "font.size": 11})):
        with plt.rc_context(rc):
            save_svg(_text_figure(), tmp_path / f"lean{k}.svg")
            plain = _plain_svg(_text_figure())
        assert (tmp_path / f"lean{k}.svg").read_text() == plain, rc


def test_lean_save_is_undone_after_each_save(tmp_path):
    from matplotlib import mathtext, text

    metrics, parse = text._get_text_metrics_with_cache, mathtext.MathTextParser._parse_cached
    fig = _text_figure()
    save_svg(fig, tmp_path / "a.svg")
    assert "draw" not in vars(fig)
    fig = _text_figure(title="$\\notacommand$")  # mathtext error while laying out
    with pytest.raises(ValueError):
        save_svg(fig, tmp_path / "b.svg")
    assert "draw" not in vars(fig)
    assert text._get_text_metrics_with_cache is metrics
    assert mathtext.MathTextParser._parse_cached is parse


def test_lean_save_leaves_the_disabled_draw_out(tmp_path):
    # the first, disabled draw is replaced by the layout alone: the figure is drawn once
    from gncrepro.papers.svg_save_speedups import lean_svg_save

    fig = _text_figure()
    style._lean_log_ticks(fig)
    draws = []
    real = type(fig).draw

    def counting(self, renderer):
        draws.append(renderer)
        return real(self, renderer)

    type(fig).draw = counting
    try:
        with lean_svg_save(fig):
            fig.savefig(io.StringIO(), format="svg")
    finally:
        type(fig).draw = real
    plt.close(fig)
    assert len(draws) == 1
