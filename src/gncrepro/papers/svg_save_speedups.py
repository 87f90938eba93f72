"""Less work per SVG save, the same bytes: text metrics shared across renderers, and the
constrained layout run without matplotlib's wasted draw.

matplotlib draws a figure with a layout engine twice when it saves it (``print_figure``): once
with every ``draw_*`` call of the renderer disabled, only to run the layout at the start of
that draw, then once for real with the layout switched off.  It also makes three renderers per
save (one to find the renderer, one inside the constrained layout, one that writes), and its
caches of text extents and parsed mathtext are kept per renderer, so every label is measured
(and every mathtext label parsed, by pyparsing) up to three times per figure and again for
every figure of a job.  For the SVG renderer a text's extent depends only on the text, its
font properties and whether it is mathtext (``TextToPath`` measures at a fixed size, without
hinting, whatever the renderer), so :func:`lean_svg_save` keeps

- one table of text extents for all SVG renderers of the process, and one of parsed mathtext
  for all parsers, each keyed as matplotlib keys its own cache plus the ``text.*``,
  ``font.*`` and ``mathtext.*`` rcParams (a figure drawn under other settings gets its own
  entries);
- the first, disabled draw down to the part of it that counts: the layout, run at the same
  moment, with the same renderer and dpi (72, the SVG renderer's) as matplotlib runs it.  The
  draws that follow recompute everything they show, so leaving that one out changes nothing;
- with the matplotlib versions this was checked against (:data:`VERIFIED_MATPLOTLIB`), also
  each text's layout (``Text._get_layout``: its lines' extents and offsets, a pure function
  of the text, its font, alignment, rotation and line spacing for the SVG renderer), and a
  cheaper copy of a marker style where matplotlib deep-copies one (``Line2D.update_from``,
  once per tick line of every new tick): the copy shares the source's path and transform,
  which nothing changes after a marker is made (a marker with a user transform, which
  ``MarkerStyle.rotated`` changes in place, is still deep-copied).

The SVG written is the same, byte for byte (``tests/test_figures.py`` compares it with what
matplotlib's own path writes).  With another matplotlib, whose private functions are not the
ones patched here, saving goes matplotlib's own way.
"""

from __future__ import annotations

import contextlib

import matplotlib as mpl

__all__ = ["lean_svg_save", "VERIFIED_MATPLOTLIB"]

#: matplotlib versions (major.minor) whose ``Text._get_layout`` and ``MarkerStyle._set_marker``
#: the layout memo and the marker copy were checked against (byte-identical SVGs); with any
#: other version both are left out
VERIFIED_MATPLOTLIB = ("3.11",)

# rc key -> {metric or parse key -> result}; kept for the life of the process (a job draws
# all its figures in one process, and they share most labels)
_METRICS: dict[tuple, dict] = {}
_PARSES: dict[tuple, dict] = {}
_LAYOUTS: dict[tuple, dict] = {}
_RC_PREFIXES = ("text.", "font.", "mathtext.")


def _rc_key() -> tuple:
    """The rcParams that text extents and mathtext depend on, as a hashable key."""
    items = []
    for name in sorted(k for k in mpl.rcParams if k.startswith(_RC_PREFIXES)):
        value = mpl.rcParams[name]
        items.append((name, tuple(value) if isinstance(value, list) else value))
    return tuple(items)


def _patched_text_metrics(original, table, svg_renderer):
    """matplotlib's ``text._get_text_metrics_with_cache``, sharing one table across every SVG
    renderer (any other renderer keeps matplotlib's per-renderer cache)."""

    def text_metrics(renderer, text, fontprop, ismath, dpi):
        vector = getattr(renderer, "_renderer", renderer)  # a MixedModeRenderer's SVG renderer
        if type(vector) is not svg_renderer:
            return original(renderer, text, fontprop, ismath, dpi)
        prop = fontprop.copy()  # FontProperties hash by their (mutable) value: key on a copy
        key = (text, prop, ismath, dpi)
        hit = table.get(key)
        if hit is None:
            hit = table[key] = renderer.get_text_width_height_descent(text, prop, ismath)
        return hit

    return text_metrics


def _patched_parse(original, table):
    """``MathTextParser._parse_cached`` with one table for all parsers (matplotlib keys its
    50-entry cache on the parser, and each renderer has its own parser)."""

    def parse_cached(self, s, dpi, prop, antialiased, load_glyph_flags):
        key = (self._output_type, s, dpi, prop, antialiased, load_glyph_flags)
        hit = table.get(key)
        if hit is None:
            hit = table[key] = original(self, s, dpi, prop, antialiased, load_glyph_flags)
        return hit

    return parse_cached


def _patched_layout(original, table, svg_renderer, text_class, bbox_class):
    """``Text._get_layout`` kept per layout state for SVG renderers: the text, its font
    properties (all of them, as their hash takes them), alignments, rotation (mode), line
    spacing, math parsing and the figure's dpi.  Wrapped and TeX texts, subclasses that
    lay out their own way and other renderers go matplotlib's way.  Each call returns a new
    ``Bbox`` (callers may change it) and a new list of lines."""

    def get_layout(self, renderer):
        vector = getattr(renderer, "_renderer", renderer)
        if (
            type(vector) is not svg_renderer
            or self.get_wrap()
            or self.get_usetex()
            or type(self)._get_layout is not text_class._get_layout
        ):
            return original(self, renderer)
        key = (
            type(self),
            self.get_text(),
            tuple(vars(self._fontproperties).items()),
            self._linespacing,
            self._multialignment,
            self._horizontalalignment,
            self._verticalalignment,
            self.get_rotation(),
            self.get_rotation_mode(),
            self._parse_math,
            self.get_figure(root=True).dpi,
        )
        hit = table.get(key)
        if hit is None:
            hit = table[key] = original(self, renderer)
        bbox, lines, box = hit
        return bbox_class(bbox.get_points().copy()), list(lines), box

    return get_layout


def _patched_set_marker(original, marker_class):
    """``MarkerStyle._set_marker`` copying a source ``MarkerStyle`` without a user transform
    by sharing its attributes (matplotlib deep-copies them); anything else as matplotlib
    does."""

    def set_marker(self, marker):
        if type(marker) is marker_class and marker._user_transform is None:
            self.__dict__ = dict(vars(marker))
            return None
        return original(self, marker)

    return set_marker


def _drawing_disabled(renderer) -> bool:
    """Whether ``renderer`` is inside ``RendererBase._draw_disabled`` (which shadows its
    ``draw_*`` methods with no-ops set on the instance)."""
    vector = getattr(renderer, "_renderer", renderer)
    return "draw_path" in vars(vector)


@contextlib.contextmanager
def _layout_without_disabled_draw(fig, placeholder, layout_class):
    """While ``fig`` is saved, replace the first, disabled draw of ``print_figure`` by the
    layout alone (what ``Figure.draw`` does before drawing); every other draw is the figure's
    own.  The layout runs as in ``Figure.draw``: only with axes, a ``ValueError`` ignored."""
    own = vars(fig).get("draw")  # normally none: the class's draw
    draw = fig.draw
    done = []

    def layout_or_draw(renderer):
        engine = fig.get_layout_engine()
        if (
            not done
            and isinstance(engine, layout_class)
            and not isinstance(engine, placeholder)
            and _drawing_disabled(renderer)
            and fig.get_visible()
        ):
            done.append(True)
            if fig.axes:
                try:
                    engine.execute(fig)
                except ValueError:
                    pass
            fig.stale = False
            return None
        return draw(renderer)

    fig.draw = layout_or_draw
    try:
        yield
    finally:
        if own is None:
            del fig.draw
        else:
            fig.draw = own


@contextlib.contextmanager
def lean_svg_save(fig):
    """Within this context, ``fig.savefig(..., format="svg")`` does less work and writes the
    same bytes (the module's docstring says how).  Falls back to matplotlib's own path if its
    private functions are not there.

    Not for a save with ``bbox_inches="tight"``: matplotlib measures that box after its full
    first draw, which this context leaves out (with ``savefig.bbox: tight`` in the rcParams
    the draw is kept; :func:`gncrepro.papers.style.svg_text` never asks for a tight box).
    """
    from matplotlib import mathtext, text
    from matplotlib.backends.backend_svg import RendererSVG

    try:
        from matplotlib.layout_engine import ConstrainedLayoutEngine, PlaceHolderLayoutEngine
    except ImportError:
        ConstrainedLayoutEngine = PlaceHolderLayoutEngine = None
    if mpl.rcParams["savefig.bbox"] == "tight":
        ConstrainedLayoutEngine = None
    metrics = getattr(text, "_get_text_metrics_with_cache", None)
    parse = vars(mathtext.MathTextParser).get("_parse_cached")
    if metrics is None or parse is None or ConstrainedLayoutEngine is None:
        yield
        return
    from matplotlib.markers import MarkerStyle
    from matplotlib.transforms import Bbox

    verified = ".".join(mpl.__version__.split(".")[:2]) in VERIFIED_MATPLOTLIB
    layout = vars(text.Text).get("_get_layout") if verified else None
    set_marker = vars(MarkerStyle).get("_set_marker") if verified else None
    rc = _rc_key()
    text._get_text_metrics_with_cache = _patched_text_metrics(
        metrics, _METRICS.setdefault(rc, {}), RendererSVG
    )
    mathtext.MathTextParser._parse_cached = _patched_parse(parse, _PARSES.setdefault(rc, {}))
    if layout is not None:
        text.Text._get_layout = _patched_layout(
            layout, _LAYOUTS.setdefault(rc, {}), RendererSVG, text.Text, Bbox
        )
    if set_marker is not None:
        MarkerStyle._set_marker = _patched_set_marker(set_marker, MarkerStyle)
    try:
        with _layout_without_disabled_draw(fig, PlaceHolderLayoutEngine, ConstrainedLayoutEngine):
            yield
    finally:
        text._get_text_metrics_with_cache = metrics
        mathtext.MathTextParser._parse_cached = parse
        if layout is not None:
            text.Text._get_layout = layout
        if set_marker is not None:
            MarkerStyle._set_marker = set_marker
