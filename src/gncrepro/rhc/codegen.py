"""Numba source from sympy expressions, and the on-disk cache of compiled problems.

:func:`compile_problem` writes one Python module per problem *structure* (the expressions,
with parameters left symbolic, and the bound treatment): the problem's generated functions
(common subexpressions eliminated by ``sympy.cse``, printed with ``math`` functions) followed
by the generic C/GMRES of :mod:`gncrepro.rhc.kernel`.  numba compiles it on first use and
caches the machine code beside it (``cache=True``), so a new process loads it instead of
compiling.  Parameter values are a run-time array: changing a weight does not recompile.

Where the cache lives: ``cache_dir`` if given, else the environment variable
``GNCREPRO_CACHE_DIR``, else ``$XDG_CACHE_HOME/gncrepro`` (``~/.cache/gncrepro``).  The
pipeline sets ``GNCREPRO_CACHE_DIR`` to ``results/cache`` so a cold build in a fresh clone
compiles each problem once (in one job, before the jobs that use it).  The module's name is a
hash of the problem's expressions, the generator and the kernel (:func:`problem_key`); its text
is generated only when absent and written once (atomically: a temporary file renamed into
place), never rewritten, so concurrent processes either find it complete or write identical bytes;
numba keys its cache on the file, so an unchanged file keeps its machine code valid.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import tempfile
from pathlib import Path

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from gncrepro.rhc import kernel

__all__ = ["cache_dir", "compile_problem", "module_source", "problem_key"]

#: Bumped when the generated text changes meaning (part of every module's hash).
GENERATOR_VERSION = 6

#: The decorator of the generated functions: inlined into the kernel, numpy's error model (a
#: zero divisor gives inf or NaN, which the kernel's divergence check reports) as the kernel.
_JIT_INLINE = "@njit(cache=True, inline='always', error_model='numpy')"

_BEGIN, _END = "# <problem>", "# </problem>"


def cache_dir(path: str | os.PathLike | None = None) -> Path:
    """The directory of generated problem modules (module docstring)."""
    if path is not None:
        return Path(path)
    env = os.environ.get("GNCREPRO_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "gncrepro"


class _Printer(PythonCodePrinter):
    def __init__(self):
        super().__init__({"fully_qualified_modules": True, "standard": "python3"})

    def _print_Pow(self, expr, rational=False):  # small integer powers as products
        b, e = expr.as_base_exp()
        if e.is_Integer and 2 <= int(e) <= 4:
            s = self.parenthesize(b, 100)
            return "(" + "*".join([s] * int(e)) + ")"
        if e.is_Integer and int(e) == -1:
            return f"1.0/{self.parenthesize(b, 100)}"
        return super()._print_Pow(expr, rational=rational)


def _tuple(items: list[str]) -> str:
    return "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"


def _reciprocals(exprs: list) -> tuple[list, list]:
    """``exprs`` with every negative integer power ``b^-n`` written ``r^n``, ``r = 1 / b`` one
    new symbol per base: one division per base instead of one per occurrence (a division
    costs several multiplications and sits on the recursions' critical path).  Returns the
    rewritten expressions and the ``(r, 1 / b)`` definitions, to come first."""
    bases: dict = {}

    def is_recip(e):
        return e.is_Pow and e.exp.is_Integer and e.exp < 0 and not e.base.is_Number

    def to_power(e):
        r = bases.setdefault(e.base, sp.Symbol(f"r{len(bases)}", real=True))
        return r ** (-e.exp)

    out = [sp.sympify(e).replace(is_recip, to_power) for e in exprs]
    return out, [(r, sp.Pow(b, -1, evaluate=False)) for b, r in bases.items()]


def _function(name, args, inputs, writes=(), returns=None, unpack=()) -> str:
    """Source of one inlined ``@njit`` function of a problem.

    ``inputs`` maps each symbol to the array element it reads (``x[xo + 0]``...); ``unpack``
    holds ``(tuple argument, symbols)`` read from a tuple instead; ``writes`` holds
    ``(array, offset prefix, expressions)`` stored as ``array[offset + i]``; ``returns``, if
    given, is ``(expressions, base symbols or None)``, returned as a tuple (with base symbols
    ``b``: ``b_i + dtau expr_i``, an Euler step).  Everything is read before anything is
    written; common subexpressions are shared by all outputs.  Arrays are flat and addressed
    by offsets (no views), and states and costates travel as tuples, so the kernel's
    recursions keep them in registers.
    """
    pr = _Printer()
    rets = list(returns[0]) if returns else []
    flat, recips = _reciprocals([e for _, _, exprs in writes for e in exprs] + rets)
    subs, reduced = sp.cse(flat, symbols=sp.numbered_symbols("c"), optimizations="basic")
    subs = recips + subs
    used = set().union(*(e.free_symbols for e in flat)) | set().union(
        *(v.free_symbols for _, v in subs)
    ) if flat else set()  # fmt: skip
    lines = [_JIT_INLINE, f"def {name}({', '.join(args)}):"]
    for arg, syms in unpack:
        lines.append(f"    {_tuple([s.name for s in syms])[1:-1].rstrip(',')} = {arg}"
                     if len(syms) > 1 else f"    ({syms[0].name},) = {arg}")  # fmt: skip
    for sym, elem in inputs.items():
        if sym in used:
            lines.append(f"    {sym.name} = {elem}")
    for sym, v in subs:
        lines.append(f"    {sym.name} = {pr.doprint(v)}")
    k = 0
    for arr, off, exprs in writes:
        for i in range(len(exprs)):
            lines.append(f"    {arr}[{off}{i}] = {pr.doprint(reduced[k])}")
            k += 1
    if returns:
        base = returns[1]
        out = [pr.doprint(reduced[k + i]) for i in range(len(rets))]
        if base is not None:
            out = [f"{b.name} + dtau * ({o})" for b, o in zip(base, out, strict=True)]
        lines.append(f"    return {_tuple(out)}")
    if len(lines) == 2:
        lines.append("    pass")
    return "\n".join(lines) + "\n"


def _shared_atoms(forward: list, backward: list, allowed: set) -> list:
    """Expensive pieces (function calls such as sin or exp, and reciprocals ``1 / b``) that
    the forward step and the costate step both evaluate at the same point and that depend on
    the state, the inputs and the parameters only: the forward pass stores them per step and
    the costate pass reads them instead of evaluating them again."""

    def atoms(exprs):
        out = set()
        for e in exprs:
            e = sp.sympify(e)
            out |= {a for a in e.atoms(sp.Function) if isinstance(a, sp.Function)}
            out |= {sp.Pow(a.base, -1) for a in e.atoms(sp.Pow)
                    if a.exp.is_Integer and a.exp < 0 and not a.base.is_Number}  # fmt: skip
        return {a for a in out if a.free_symbols <= allowed}

    return sorted(atoms(forward) & atoms(backward), key=sp.default_sort_key)


def _use_atoms(exprs: list, shared: list, names: list) -> list:
    """``exprs`` with each shared atom replaced by its symbol (reciprocal powers ``b^-n`` by
    ``q^n``)."""
    fun = {a: q for a, q in zip(shared, names, strict=True) if not a.is_Pow}
    rec = {a.base: q for a, q in zip(shared, names, strict=True) if a.is_Pow}

    def is_rec(e):
        return e.is_Pow and e.exp.is_Integer and e.exp < 0 and e.base in rec

    out = []
    for e in exprs:
        e = sp.sympify(e).xreplace(fun)
        out.append(e.replace(is_rec, lambda e: rec[e.base] ** (-e.exp)))
    return out


def module_source(spec) -> str:
    """The module text of a problem ``spec`` (:class:`gncrepro.rhc.ocp.ProblemSpec`)."""
    xs, ws, lams, ps = spec.x, spec.w, spec.lam, spec.p
    nx = len(xs)
    allowed = set(xs) | set(ws) | set(ps)
    shared = _shared_atoms(list(spec.f), list(spec.hw) + list(spec.hx), allowed)
    qs = [sp.Symbol(f"q_{j}", real=True) for j in range(len(shared))]
    back_hw = _use_atoms(list(spec.hw), shared, qs)
    back_hx = _use_atoms(list(spec.hx), shared, qs)
    in_q = {q: f"cq[co + {j}]" for j, q in enumerate(qs)}
    in_x = {s: f"x[xo + {i}]" for i, s in enumerate(xs)}
    in_w = {s: f"w[wo + {i}]" for i, s in enumerate(ws)}
    in_p = {s: f"p[{i}]" for i, s in enumerate(ps)}
    xt = [sp.Symbol(f"{s.name}") for s in xs]
    parts = [
        "# Generated by gncrepro.rhc.codegen from sympy expressions: do not edit.",
        "# The problem's functions, then the generic C/GMRES of gncrepro/rhc/kernel.py.",
        "import math",
        "",
        "import numpy as np",
        "from numba import njit",
        "",
        f"NX = {nx}",
        f"NU = {spec.nu}",
        f"NW = {len(ws)}",
        f"NP = {len(ps)}",
        f"PROJECT = {bool(spec.project)}",
        f"NQ = {len(qs)}  # values the forward step stores for the costate step: "
        + (", ".join(str(a) for a in shared) or "none"),
        "",
        "",
        _JIT_INLINE,
        "def prob_load(x, xo):",
        f"    return {_tuple([f'x[xo + {i}]' for i in range(nx)])}",
        "",
        "",
        _JIT_INLINE,
        "def prob_store(xt, out, oo):",
        *[f"    out[oo + {i}] = xt[{i}]" for i in range(nx)],
        "",
        "",
        _function("prob_f", ["x", "xo", "w", "wo", "p", "out", "oo"], {**in_x, **in_w, **in_p},
                  writes=[("out", "oo + ", list(spec.f))]),
        "",
        _function("prob_euler", ["xt", "w", "wo", "p", "dtau", "cq", "co"], {**in_w, **in_p},
                  writes=[("cq", "co + ", shared)], returns=(list(spec.f), xt),
                  unpack=[("xt", xs)]),
        "",
        _function("prob_costate",
                  ["x", "xo", "w", "wo", "lt", "p", "dtau", "hw", "ho", "cq", "co"],
                  {**in_x, **in_w, **in_p, **in_q}, writes=[("hw", "ho + ", back_hw)],
                  returns=(back_hx, lams), unpack=[("lt", lams)]),
        "",
        _function("prob_phix", ["xt", "p"], in_p, returns=(list(spec.phix), None),
                  unpack=[("xt", xs)]),
        "",
        "@njit(cache=True, error_model='numpy')",
        "def prob_project(U, uo, n):",
    ]  # fmt: skip
    if spec.project:
        parts.append(f"    for i in range(n // {len(ws)}):")
        for j in spec.project:
            k = f"uo + {len(ws)} * i + {j}"
            parts.append(f"        U[{k}] = abs(U[{k}])")
    else:
        parts.append("    pass")
    text = Path(kernel.__file__).read_text()
    body = text.split(_END, 1)[1]
    return "\n".join(parts) + "\n\n" + body.lstrip("\n")


def problem_key(spec) -> str:
    """The cache key of a problem: a hash of its expressions (``srepr``), the generator and
    the kernel template, cheap to compute (the module text itself is generated only when the
    cache does not hold it)."""
    parts = [str(GENERATOR_VERSION), Path(__file__).read_text(), Path(kernel.__file__).read_text()]
    for name in ("f", "hx", "hw", "phix"):
        parts.append(sp.srepr(tuple(getattr(spec, name))))
    parts += [repr((len(spec.x), spec.nu, len(spec.w), len(spec.p), tuple(spec.project)))]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:20]


def compile_problem(spec, path: str | os.PathLike | None = None):
    """Import (writing it first if absent) the compiled module of a problem ``spec``.

    Returns the module; its functions compile on first call or load from numba's cache.
    """
    name = f"gncrepro_ocp_{problem_key(spec)}"
    if name in sys.modules:
        return sys.modules[name]
    d = cache_dir(path)
    d.mkdir(parents=True, exist_ok=True)
    file = d / f"{name}.py"
    if not file.is_file():
        src = module_source(spec)
        fd, tmp = tempfile.mkstemp(dir=d, prefix=f".{name}.", suffix=".tmp")
        with os.fdopen(fd, "w") as fh:
            fh.write(src)
        if file.is_file():  # another process was first: keep its file (and numba's cache)
            os.unlink(tmp)
        else:
            os.replace(tmp, file)
    spec_ = importlib.util.spec_from_file_location(name, file)
    mod = importlib.util.module_from_spec(spec_)
    sys.modules[name] = mod
    spec_.loader.exec_module(mod)
    return mod
