"""C source from sympy expressions, built by the C compiler, and the on-disk cache of compiled
problems.

:func:`compile_problem` writes one C file per problem *structure* (the expressions, with
parameters left symbolic, and the bound treatment): the problem's generated functions (common
subexpressions eliminated by ``sympy.cse``, printed by sympy's C99 printer) followed by the
generic C/GMRES of ``gncrepro/rhc/kernel.c``.  The system's C compiler (``$CC``, else ``cc``)
builds it into a shared library beside it (:data:`CFLAGS`: optimised, strict IEEE arithmetic, no
fused multiply-adds), which :class:`CompiledProblem` loads with :mod:`ctypes`.  Parameter values
are a run-time array: changing a weight does not rebuild.  A build takes a few tenths of a
second; loading a built library, milliseconds.

Where the cache lives: ``cache_dir`` if given, else the environment variable
``GNCREPRO_CACHE_DIR``, else ``$XDG_CACHE_HOME/gncrepro`` (``~/.cache/gncrepro``).  The
pipeline sets ``GNCREPRO_CACHE_DIR`` to ``results/cache`` (whatever the shell says, unless the
config's ``tether.cache`` is ``environment``) so a cold build in a fresh clone builds each
problem once (in one job, before the jobs that use it).  The file names are a hash of the
problem's expressions, the generator, the kernel and the compiler command
(:func:`problem_key`).  What is checked before a library is loaded (the folder's owner and
permissions, a manifest with the library's SHA-256, the compiler's identity and version) is
:mod:`gncrepro.cache_trust`; a library that fails a check is rebuilt, and every file is
written to a temporary file and renamed into place, so concurrent processes either find a
complete file or write identical ones.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import tempfile
from pathlib import Path

import sympy as sp

from gncrepro.cache_trust import (
    checked_cache_dir,
    compiler_command,
    library_manifest,
    load_private_copy,
    verified_library,
    write_manifest,
)
from gncrepro.rhc import cfunctions
from gncrepro.rhc.cexpr import check_printable
from gncrepro.rhc.cfunctions import (
    _bound_parts,
    _function,
    _shared_atoms,
    _stub,
    _time_atoms,
    _use_atoms,
)
from gncrepro.rhc.clib import CompiledProblem

__all__ = [
    "CFLAGS",
    "CompiledProblem",
    "cache_dir",
    "compile_problem",
    "compiler",
    "module_source",
    "problem_key",
]

#: Read by the workflow's dependency scan (:mod:`gncrepro.pipeline.depgraph`): an edit to the kernel
#: template reruns every job that runs the compiled C/GMRES.
__depends__ = ("kernel.c", "kernel_ms.c", "kernel_cb.c")

#: Bumped when the generated text changes meaning (part of every problem's hash).
GENERATOR_VERSION = 9

#: The kernel template (C99).
KERNEL = Path(__file__).with_name("kernel.c")
#: Multiple shooting (C99), appended after the kernel (:mod:`gncrepro.rhc.multiple_shooting`).
KERNEL_MS = Path(__file__).with_name("kernel_ms.c")
#: The bounds' unknowns condensed (C99), appended last (:mod:`gncrepro.rhc.condensed_bounds`).
KERNEL_CB = Path(__file__).with_name("kernel_cb.c")

#: Compiler flags: optimised, position-independent shared library; no contraction of
#: ``a * b + c`` into fused multiply-adds and no fast-math, so that the results are those of
#: IEEE double arithmetic in the order the source gives (as the numpy reference computes);
#: ``-fno-math-errno`` only lets ``sqrt`` be one instruction (the same correctly rounded value).
#: ``-O3`` (was ``-O2``): 20-25 % less time per update on the hexacopter and the mobile robot
#: (interleaved, the same trajectories bit for bit, as the tether's); no ``-march=native``, so
#: that a cached library runs on any machine of the architecture.
CFLAGS = ("-std=c99", "-O3", "-fPIC", "-shared", "-ffp-contract=off", "-fno-math-errno")

_BEGIN, _END = "/* <problem> */", "/* </problem> */"


def cache_dir(path: str | os.PathLike | None = None) -> Path:
    """The directory of generated problems (module docstring).

    See Also
    --------
    compile_problem : Builds into it.

    References
    ----------
    XDG Base Directory Specification, version 0.8, freedesktop.org (2021).
    """
    if path is not None:
        return Path(path)
    env = os.environ.get("GNCREPRO_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "gncrepro"


def compiler() -> str:
    """The C compiler's path: the first word of ``$CC`` if set (the rest are flags), else
    ``cc`` (:func:`gncrepro.cache_trust.compiler_command`).

    Raises
    ------
    RuntimeError
        If it is not found (with what to do instead).

    See Also
    --------
    compile_problem : Builds with it.
    gncrepro.cache_trust.compiler_command : The command it reads.

    References
    ----------
    ISO/IEC 9899:1999, *Programming languages - C* (C99); IEEE Standard for Floating-Point
    Arithmetic, IEEE Std 754-2019 (2019) (why :data:`CFLAGS` forbids contracted multiply-adds).
    """
    return compiler_command()[0]


def module_source(spec) -> str:
    """The C source of a problem ``spec`` (:class:`gncrepro.rhc.ocp.ProblemSpec`): its
    functions (the interface documented in ``kernel.c``), then the kernel.

    Raises
    ------
    ValueError
        If a row cannot be printed in C (:func:`gncrepro.rhc.cexpr.check_printable`).

    See Also
    --------
    problem_key : The cache key of the same problem.
    gncrepro.rhc.cexpr.check_printable : The check it makes first.

    References
    ----------
    Meurer et al., "SymPy: symbolic computing in Python", PeerJ Comput. Sci. 3, e103 (2017) (``cse``
    and the C99 printer); Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear
    receding horizon control", Automatica 40(4), 563-574 (2004) (the algorithm of the kernel).
    """
    check_printable(spec)
    xs, ws, lams, ps = spec.x, spec.w, spec.lam, spec.p
    nx = len(xs)
    f, hw, hx, phix = list(spec.f), list(spec.hw), list(spec.hx), list(spec.phix)
    timed = _time_atoms(f + hw + hx + phix, spec.t, set(ps))
    ts = [sp.Symbol(f"tq_{j}", real=True) for j in range(len(timed))]
    if timed:  # the time's own values read from the kernel's table
        f, hw, hx, phix = (_use_atoms(e, timed, ts) for e in (f, hw, hx, phix))
    allowed = set(xs) | set(ws) | set(ps) | {spec.t} | set(ts)  # the time prints as t
    shared = _shared_atoms(f, hw + hx, allowed)
    qs = [sp.Symbol(f"q_{j}", real=True) for j in range(len(shared))]
    back_hw = _use_atoms(hw, shared, qs)
    back_hx = _use_atoms(hx, shared, qs)
    in_q = {q: f"cq[{j}]" for j, q in enumerate(qs)}
    in_t = {s: f"ct[{j}]" for j, s in enumerate(ts)}
    in_w = {s: f"w[{i}]" for i, s in enumerate(ws)}
    in_p = {s: f"p[{i}]" for i, s in enumerate(ps)}
    in_lam = {s: f"lt[{i}]" for i, s in enumerate(lams)}

    def reads(name):
        return {s: f"{name}[{i}]" for i, s in enumerate(xs)}

    sig_time = "void prob_time(double t, const double *p, double *ct)"
    costate = {
        "signature": "void prob_costate(const double *x, const double *w, double *lt, "
        "const double *p, double t, double dtau, double *hw, const double *cq, const double *ct)",
        "inputs": {**reads("x"), **in_lam, **in_w, **in_p, **in_q, **in_t},
        "hw": back_hw, "hx": back_hx, "lams": lams,
    }  # fmt: skip
    parts = [
        "/* Generated by gncrepro.rhc.codegen from sympy expressions: do not edit. */",
        "/* The problem's functions, then the generic C/GMRES of gncrepro/rhc/kernel.c. */",
        "#include <math.h>",
        "#include <stdlib.h>",
        "",
        f"#define NX {nx}",
        f"#define NU {spec.nu}",
        f"#define NW {len(ws)}",
        f"#define NP {len(ps)}",
        f"#define PROJECT {int(bool(spec.project))}",
        f"#define NQ {len(qs)}  /* values the forward step stores for the costate step: "
        + (", ".join(str(a) for a in shared) or "none") + " */",
        f"#define NT {len(ts)}  /* values of the time alone, from the kernel's table: "
        + (", ".join(str(a) for a in timed) or "none") + " */",
        "",
        _function(sig_time, in_p, writes=[("ct", timed)]) if timed
        else _stub(sig_time, ["t", "p", "ct"]),
        _function("void prob_f(const double *x, const double *w, const double *p, double t, "
                  "double *out)", {**reads("x"), **in_w, **in_p}, writes=[("out", list(spec.f))]),
        _function("void prob_euler(double *xt, const double *w, const double *p, double t, "
                  "double dtau, double *cq, const double *ct)", {**reads("xt"), **in_w, **in_p,
                  **in_t}, writes=[("cq", shared)], updates=("xt", f, xs)),
        _function(costate["signature"], costate["inputs"], writes=[("hw", back_hw)],
                  updates=("lt", back_hx, lams)),
        _function("void prob_phix(const double *xt, const double *p, double t, double *lt, "
                  "const double *ct)", {**reads("xt"), **in_p, **in_t}, writes=[("lt", phix)]),
        "static inline void prob_project(double *U, long n)",
        "{",
    ]  # fmt: skip
    if spec.project:
        parts.append(f"    for (long i = 0; i < n / {len(ws)}; i++) {{")
        for j in spec.project:
            k = f"{len(ws)} * i + {j}"
            parts.append(f"        U[{k}] = fabs(U[{k}]);")
        parts.append("    }")
    else:
        parts.append("    (void)U;")
        parts.append("    (void)n;")
    parts.append("}")
    parts += _bound_parts(spec, {**in_w, **in_p}, costate)
    body = KERNEL.read_text().split(_END, 1)[1]
    return "\n".join([*parts, body, KERNEL_MS.read_text(), KERNEL_CB.read_text()])


def problem_key(spec) -> str:
    """The cache key of a problem: a hash of its expressions (``srepr``), the generator, the
    kernel template (and the C printing of :mod:`gncrepro.rhc.cfunctions`) and the compiler
    command (name and :data:`CFLAGS`), cheap to compute (the
    source itself is generated only when the cache does not hold it).

    See Also
    --------
    compile_problem : Looks the key up.

    References
    ----------
    NIST, *Secure Hash Standard (SHS)*, FIPS PUB 180-4 (2015) (SHA-256).
    """
    parts = [str(GENERATOR_VERSION), Path(__file__).read_text(),
             Path(cfunctions.__file__).read_text(), KERNEL.read_text(),
             KERNEL_MS.read_text(), KERNEL_CB.read_text(), os.environ.get("CC") or "cc",
             " ".join(CFLAGS)]  # fmt: skip
    parts += _expressions_text(spec)
    parts += [repr((len(spec.x), spec.nu, len(spec.w), len(spec.p), tuple(spec.project)))]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:20]


#: ``srepr`` of a problem's expressions, by problem object (:func:`_expressions_text`): a
#: run's every solver start asks for the key of the same problem, and printing its expressions
#: is most of the key's cost (about 10 ms for the tether).
_EXPRESSIONS: dict = {}
_EXPRESSIONS_KEPT = 64


def _expressions_text(spec) -> list[str]:
    """``srepr`` of ``spec.f``, ``hx``, ``hw``, ``phix`` (the key's parts from the problem),
    remembered per problem object (by identity, the object kept alive with its text: a
    :class:`~gncrepro.rhc.ocp_spec.ProblemSpec` is frozen and its sympy expressions are
    immutable, so its text cannot change)."""
    hit = _EXPRESSIONS.get(id(spec))
    if hit is not None and hit[0] is spec:
        return list(hit[1])
    text = [sp.srepr(tuple(getattr(spec, name))) for name in ("f", "hx", "hw", "phix")]
    if len(_EXPRESSIONS) >= _EXPRESSIONS_KEPT:
        _EXPRESSIONS.clear()
    _EXPRESSIONS[id(spec)] = (spec, text)
    return list(text)


def _build(source: Path, tmp: Path) -> bytes:
    """Build ``source`` into ``tmp``; return the library's bytes (a compiler that exits 0
    without writing a library is an error)."""
    cmd = [*compiler_command(), *CFLAGS, "-o", str(tmp), str(source), "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"building {source.name} failed ({' '.join(cmd)}):\n{proc.stderr}")
    data = tmp.read_bytes() if tmp.is_file() else b""
    if data[:4] not in (b"\x7fELF", b"\xcf\xfa\xed\xfe", b"\xca\xfe\xba\xbe"):
        raise RuntimeError(
            f"building {source.name}: {' '.join(cmd)} exited 0 but wrote no shared library "
            f"({len(data)} bytes at {tmp.name}); is CC={os.environ.get('CC', 'cc')!r} a C "
            "compiler? Nothing was cached"
        )
    return data


def _replace(path: Path, data: bytes, mode: int) -> None:
    """Write ``data`` to ``path`` by a temporary file and a rename (replacing what is there)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


_LOADED: dict[str, CompiledProblem] = {}


def compile_problem(spec, path: str | os.PathLike | None = None) -> CompiledProblem:
    """The compiled problem ``spec``, loaded (once per process) from the cache when the cache
    holds a library that :func:`gncrepro.cache_trust.verified_library` accepts (its
    manifest matches this problem and compiler, its bytes hash to the manifest's value), else
    generated, built and cached anew (the source, the library, then the manifest, each by a
    temporary file and a rename).

    Raises
    ------
    RuntimeError
        If no C compiler is found, the build fails (with the compiler's message) or writes no
        library; :class:`gncrepro.cache_trust.CacheTrustError` if the cache folder is not
        the user's own or is writable by others.

    See Also
    --------
    gncrepro.rhc.clib.CompiledProblem : What it returns.
    gncrepro.rhc.compiled.precompile : Builds ahead of the runs.
    gncrepro.cache_trust.verified_library : The checks of a cached library.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004); Meurer et al., "SymPy: symbolic computing in
    Python", PeerJ Comput. Sci. 3, e103 (2017); NIST, *Secure Hash Standard (SHS)*, FIPS PUB 180-4
    (2015).
    """
    name = f"gncrepro_ocp_{problem_key(spec)}"
    if name in _LOADED:
        return _LOADED[name]
    compiler_command()  # no compiler: say so before anything is written
    d = checked_cache_dir(cache_dir(path))
    source, library = d / f"{name}.c", d / f"{name}.so"
    data, _why = verified_library(name, source, library, CFLAGS)
    if data is None:
        text = module_source(spec).encode()
        _replace(source, text, 0o644)
        fd, tmp = tempfile.mkstemp(dir=d, prefix=f".{library.name}.", suffix=".tmp")
        os.close(fd)
        try:
            data = _build(source, Path(tmp))
        finally:
            os.unlink(tmp)
        _replace(library, data, 0o755)
        write_manifest(library, library_manifest(name, text, data, CFLAGS))
    problem = load_private_copy(data, name, lambda p: CompiledProblem(name, source, Path(p)), d)
    problem.library = str(library)
    _LOADED[name] = problem
    return problem
