"""Shared matplotlib style and byte-stable, compact SVG output.

Figures are written with a fixed ``svg.hashsalt`` and no date metadata, so that the same data
gives the same bytes.  Text stays text (``svg.fonttype: none``), set in DejaVu Sans or Verdana,
whichever the browser has; log-axis tick labels are plain text with superscript digits rather
than mathtext (:func:`plain_log_label`).  Margins come from each figure's constrained layout
alone (no second, "tight" bounding-box pass at save time): together with the plain labels this
halved the figure jobs' time (39 s -> 19 s for all areas, one core).  While a figure is saved,
each axis' ticks and tick-label extents are computed once per layout state instead of a dozen
times (:func:`_memoized_ticks`; the same SVG bytes), about a quarter of the jobs' time.
The save itself goes through :func:`gncrepro.papers.svg_save_speedups.lean_svg_save`: text
extents, mathtext parses and text layouts shared across renderers and figures, and the
constrained layout without matplotlib's wasted disabled draw (the same SVG bytes again; the
seven figure jobs' CPU, user+sys, about 26-29 % less, 26.6 s -> 19.8 s on the slow machine).

Two steps keep the files small without changing what a reader sees:

- matplotlib's path simplification (``path.simplify``) drops the vertices of a curve that lie
  within ``path.simplify_threshold`` points of the line through their neighbours.  It keeps the
  vertex of every turn larger than that, so the peaks and troughs of lightly damped responses
  stay where they are, to within the threshold (0.05 pt, a fraction of a screen pixel).
- :func:`compact_svg` rounds the coordinates matplotlib writes with six decimals to
  ``SVG_DECIMALS`` decimals of a point (0.01 pt = 1/7200 inch), in the path data, positions and
  translations only; scale factors and styles are left exactly as written.
"""

from __future__ import annotations

import contextlib
import io
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import LogFormatterSciNotation  # noqa: E402

from gncrepro.papers.svg_save_speedups import lean_svg_save  # noqa: E402

__all__ = [
    "apply_style",
    "save_svg",
    "svg_text",
    "compact_svg",
    "plt",
    "damping_colors",
    "damping_styles",
    "figsize",
    "SVG_DECIMALS",
    "COLUMN_PX",
    "FULL_WIDTH",
    "MIN_TEXT_PT",
    "EXACT",
    "APPROX",
    "PALETTE",
]

SVG_DECIMALS = 2

#: The report's figure column in CSS pixels (the page's ``max-width``, ``report/template.html.j2``).
COLUMN_PX = 1120
#: The width, in inches, a full-column figure is drawn at: 96 CSS px per inch, so 11.5 in is
#: 1104 px, the column less the figure's border.  The page shows every figure at the size it is
#: drawn (``figure svg { max-width: 100% }`` shrinks one only in a window narrower than the
#: column), so a 9 pt label is 9 pt (12 px) on screen.
FULL_WIDTH = 11.5
#: The smallest text size, in points at the figure's displayed width (checked by
#: :mod:`gncrepro.papers.legibility`; over a build: ``python -m gncrepro.pipeline.figure_check``).
MIN_TEXT_PT = 9.0
#: The house convention: the exact solution solid, approximations (asymptotes, formulae) dashed.
EXACT = "-"
APPROX = "--"
#: Okabe & Ito's (2008) colour-blind-safe palette, for distinctions that are not ordered
PALETTE = {
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "green": "#009E73",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "purple": "#CC79A7",
    "black": "#000000",
}

_RC = {
    "svg.hashsalt": "gncrepro",
    "svg.fonttype": "none",
    "font.sans-serif": ["DejaVu Sans", "Verdana", "sans-serif"],
    "font.size": 10,
    "axes.titlesize": 10,
    "axes.labelsize": 10,
    "figure.titlesize": 10.5,
    "legend.fontsize": 9,
    "legend.title_fontsize": 9,
    "xtick.labelsize": 9,
    "ytick.labelsize": 9,
    "legend.framealpha": 0.92,
    "legend.handlelength": 2.6,
    "mathtext.fontset": "dejavusans",
    "lines.markersize": 5,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.4,
    "figure.dpi": 100,
    "path.simplify": True,
    "path.simplify_threshold": 0.05,
}


def apply_style() -> None:
    """Apply the gncrepro rcParams (idempotent)."""
    plt.rcParams.update(_RC)


def figsize(height: float, width: float = FULL_WIDTH) -> tuple[float, float]:
    """A figure size in inches, ``width`` at most the column's (:data:`FULL_WIDTH`)."""
    if not 0 < width <= FULL_WIDTH:
        raise ValueError(f"figsize: width must be in (0, {FULL_WIDTH}] inches, got {width}")
    return (width, height)


def damping_colors(n: int):
    """``n`` colours of a sequential map (low damping dark), for curves indexed by damping."""
    cmap = plt.get_cmap("viridis")
    return [cmap(0.9 * k / max(n - 1, 1)) for k in range(n)]


#: markers that tell curves of one family apart without colour (open, so crossings stay visible)
FAMILY_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")


def damping_styles(n: int, markevery: float = 0.1) -> list[dict]:
    """Line properties for ``n`` curves indexed by damping: the sequential colours of
    :func:`damping_colors` and, for a reader who cannot tell them apart, a marker each
    (every ``markevery`` of the axes' diagonal, open faces).  Pass as ``ax.plot(..., **kw)``."""
    if n > len(FAMILY_MARKERS):
        raise ValueError(f"damping_styles: at most {len(FAMILY_MARKERS)} curves, got n={n}")
    return [
        dict(color=c, marker=m, markevery=markevery, markersize=4.5, markerfacecolor="white",
             markeredgewidth=1.0)
        for c, m in zip(damping_colors(n), FAMILY_MARKERS, strict=False)
    ]  # fmt: skip


_NUMBER = re.compile(r"-?\d+\.\d+")
# Attributes and transforms that hold positions in points (user units of the figure).
_PATH_DATA = re.compile(r' d="([^"]*)"')
_POSITION = re.compile(r' (x|y|width|height)="(-?\d+\.\d+)"')
_TRANSLATE = re.compile(r"(translate|rotate)\(([^)]*)\)")


def _round(match: re.Match) -> str:
    text = f"{float(match.group(0)):.{SVG_DECIMALS}f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def compact_svg(text: str) -> str:
    """Round matplotlib's SVG coordinates to ``SVG_DECIMALS`` decimals of a point.

    Only path data (``d``), ``x``/``y``/``width``/``height`` attributes and ``translate(...)``
    arguments are touched: they are positions in points.  Glyph outlines are integers in font
    units (their ``scale(...)`` is kept), so they are unchanged.  Whitespace inside path data
    is collapsed to single spaces.
    """
    text = _PATH_DATA.sub(
        lambda m: ' d="' + " ".join(_NUMBER.sub(_round, m.group(1)).split()) + '"', text
    )
    text = _POSITION.sub(lambda m: f' {m.group(1)}="{_NUMBER.sub(_round, m.group(2))}"', text)
    text = _TRANSLATE.sub(lambda m: f"{m.group(1)}({_NUMBER.sub(_round, m.group(2))})", text)
    return re.sub(r"\n +<", "\n<", text)


_SUPERSCRIPT = str.maketrans(
    "0123456789-", "\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079\u207b"
)
# matplotlib's log tick labels: $\mathdefault{10^{-2}}$, $\mathdefault{2\times10^{-1}}$,
# $\mathdefault{-10^{1}}$ (symlog), $\mathdefault{0}$
_MATH_LABEL = re.compile(r"^\$\\mathdefault\{(-?)(?:([\d.]+)\\times)?10\^\{(-?\d+)\}\}\$$")
_MATH_NUMBER = re.compile(r"^\$\\mathdefault\{(-?[\d.]+)\}\$$")


def plain_log_label(label: str) -> str:
    """A log tick label of matplotlib's mathtext form as plain text with superscript digits
    (``$\\mathdefault{2\\times10^{-3}}$`` -> ``2\u00d710\u207b\u00b3``); other labels unchanged."""
    m = _MATH_LABEL.match(label)
    if m is not None:
        sign, mant, exp = m.groups()
        minus, times = "\u2212", "\u00d7"
        return (
            f"{minus if sign else ''}{mant + times if mant else ''}10{exp.translate(_SUPERSCRIPT)}"
        )
    m = _MATH_NUMBER.match(label)
    return label if m is None else m.group(1).replace("-", "\u2212")


class _PlainLogFormatter(LogFormatterSciNotation):
    """matplotlib's log formatter, its labels as plain text (:func:`plain_log_label`)."""

    def __call__(self, x, pos=None):
        return plain_log_label(super().__call__(x, pos))


def _plain_formatter(fmt):
    """``fmt``, if it is matplotlib's log formatter, as a :class:`_PlainLogFormatter` with the
    same settings: the same ticks labelled, drawn without mathtext (its parser took about a
    third of the figure jobs' time, and the SVG's text stays selectable)."""
    if type(fmt) is not LogFormatterSciNotation:
        return fmt
    new = _PlainLogFormatter.__new__(_PlainLogFormatter)
    new.__dict__.update(fmt.__dict__)
    return new


def _lean_log_ticks(fig) -> None:
    """Minor ticks of every log axis at 2 and 5 times each power of ten (matplotlib's default
    puts eight per decade; with the dozens of log axes of a Bode figure their tick objects and
    layout took half of its drawing time, 2.7 s -> 1.7 s here, and the eye reads 2 and 5), and
    the tick labels of every log or symlog axis as plain text (:func:`_plain_formatter`)."""
    from matplotlib.ticker import LogLocator

    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            if axis.get_scale() == "log":
                axis.set_minor_locator(LogLocator(base=10.0, subs=(2.0, 5.0), numticks=12))
            if axis.get_scale() in ("log", "symlog"):
                axis.set_major_formatter(_plain_formatter(axis.get_major_formatter()))
                axis.set_minor_formatter(_plain_formatter(axis.get_minor_formatter()))


def _tick_space(axis, spaces):
    """``axis.get_tick_space()``, kept in ``spaces`` by what it is computed from: the axes'
    box in display units, the figure's dpi scaling and the tick labels' size (matplotlib
    builds two transforms and a font for it on every call).  Only for the cartesian axes,
    whose tick space is computed so; any other axis computes it every time."""
    from matplotlib import rcParams
    from matplotlib.axis import XAxis, YAxis

    if type(axis) not in (XAxis, YAxis):
        return axis.get_tick_space()
    name = axis.axis_name
    key = (
        type(axis),
        axis.axes.bbox.get_points().tobytes(),
        axis.get_figure(root=False).dpi_scale_trans.get_matrix().tobytes(),
        axis._major_tick_kw.get("labelsize"),
        rcParams[f"{name}tick.labelsize"],
        rcParams["font.size"],
    )
    hit = spaces.get(key)
    if hit is None:
        hit = spaces[key] = axis.get_tick_space()
    return hit


def _tick_state(axis, spaces=None):
    """What an axis' ticks are computed from: its view and data limits, the number of
    labels that fit along it (``get_tick_space``, the one way the axes' size enters the
    locators; kept in ``spaces`` if given, :func:`_tick_space`), and its locators and
    formatters.  Tick positions are data coordinates, so the axes' place in the figure does
    not enter (it does enter the labels' extents)."""
    return (
        tuple(axis.get_view_interval()),
        tuple(axis.get_data_interval()),
        axis.get_minpos(),
        axis.get_tick_space() if spaces is None else _tick_space(axis, spaces),
        id(axis.major.locator),
        id(axis.major.formatter),
        id(axis.minor.locator),
        id(axis.minor.formatter),
    )


@contextlib.contextmanager
def _memoized_ticks():
    """Compute each axis' ticks once per state while a figure is saved.

    matplotlib recomputes an axis' ticks (locator, formatter, tick objects) every time it
    needs them: for its tight bounding box in each constrained-layout pass, for the labels of
    every sibling axis, for each spine's extent and for drawing; that is a dozen times per
    axis and draw, most of the figures' drawing time.  Within one save nothing changes the
    ticks except the inputs in :func:`_tick_state` (the layout moves the axes between its
    passes), so the result is kept per state; a repeated request returns the same ticks and
    puts the formatters in the state a recomputation would leave them in (shared axes share
    their formatters).  The figure drawn is the same, byte for byte
    (``tests/test_figures.py``).
    """
    from matplotlib.axis import Axis

    compute = getattr(Axis, "_update_ticks", None)
    extents = getattr(Axis, "_get_ticklabel_bboxes", None)
    if compute is None or extents is None:  # another matplotlib: draw as it does
        yield
        return
    memo, boxes, spaces = {}, {}, {}

    def update_ticks(axis):
        key = (id(axis), _tick_state(axis, spaces))
        hit = memo.get(key)
        formatters = (axis.major.formatter, axis.minor.formatter)
        if hit is None:
            ticks = compute(axis)
            memo[key] = hit = (ticks, [dict(f.__dict__) for f in formatters])
        else:
            for f, state in zip(formatters, hit[1], strict=True):
                f.__dict__.update(state)
        return list(hit[0])

    def ticklabel_bboxes(axis, ticks, renderer):
        # the labels' extents follow from the same state (positions, texts, the axes' place)
        key = (id(axis), _tick_state(axis, spaces), axis.axes.bbox.bounds, id(renderer))
        key += tuple(map(id, ticks))
        hit = boxes.get(key)
        if hit is None:
            hit = boxes[key] = extents(axis, ticks, renderer)
        return list(hit[0]), list(hit[1])

    Axis._update_ticks, Axis._get_ticklabel_bboxes = update_ticks, ticklabel_bboxes
    try:
        yield
    finally:
        Axis._update_ticks, Axis._get_ticklabel_bboxes = compute, extents


def svg_text(fig) -> str:
    """``fig`` as the compact, byte-stable SVG :func:`save_svg` writes; closes the figure.

    A figure wider than the column (:data:`FULL_WIDTH`) is drawn at the column's width, its
    height scaled alike: the page would shrink it, and its text with it, below 9 pt.
    """
    width, height = fig.get_size_inches()
    if width > FULL_WIDTH:
        fig.set_size_inches(FULL_WIDTH, height * FULL_WIDTH / width)
    _lean_log_ticks(fig)
    buf = io.StringIO()
    with _memoized_ticks(), lean_svg_save(fig):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)
    return compact_svg(buf.getvalue())


def save_svg(fig, path: str | Path) -> None:
    """Save ``fig`` as a compact, byte-stable SVG and close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(svg_text(fig))
