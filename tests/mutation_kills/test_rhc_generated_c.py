"""Kill tests (docs/mutation.md) for the C text of a problem (``gncrepro.rhc.codegen.module_source``
and the function printers of ``gncrepro.rhc.cfunctions``), read back without a compiler.

The generated problem functions are straight-line C over doubles (``const double a = expr;``,
``arr[i] = expr;``), which mean in Python what they mean in C (IEEE doubles, left-to-right
``+ - * /``, ``sin``/``exp``/``sqrt``/``pow`` of the same libm), so this file executes them as
Python and compares the results with the problem's own sympy expressions evaluated by mpmath at
30 digits: ``prob_f`` with ``f``, ``prob_euler`` with ``x + dtau f`` (and the values it hands
to the costate step, through ``prob_costate``), ``prob_costate`` with ``H_w`` and ``lam + dtau
H_x``, ``prob_phix`` with ``phi_x``, ``prob_time``'s table with the time's own values, the
condensed bounds' ``prob_local`` with the bound rows' derivatives (taken here with
``sympy.diff``), ``prob_costate_g`` with the rows ``GIDX`` of ``H_w``, ``prob_brows`` with the
bounds' own rows; ``prob_project`` with :meth:`OCP.project` (the numpy reference).  The
interface is checked against the prototypes ``kernel.c`` declares between its ``<problem>``
markers (the kernel calls exactly those), every ``(void)`` of a stub names one of its
parameters, and every name an expression reads is a parameter or a local defined before
(otherwise the C compiler would refuse it: C is not looked up by name at run time).

The C file is built once per problem by a module fixture (the generation is the code under
test; the tests then only read it).  Built without the cache: ``compile_problem``'s cache would
hand back the library of the unmutated text.
"""

import dataclasses
import math
import re

import mpmath
import numpy as np
import pytest
import sympy as sp

from gncrepro.rhc import OCP, codegen

# --------------------------------------------------------------------------------------------
# reading the C text back

C_MATH = {"sin": math.sin, "cos": math.cos, "exp": math.exp, "sqrt": math.sqrt, "pow": math.pow,
          "log": math.log, "fabs": math.fabs, "tan": math.tan}  # fmt: skip
FUNC = re.compile(r"^static inline (void (\w+)\(([^)]*)\))\n\{\n(.*?)^\}\n", re.S | re.M)


def functions(text):
    """``{name: (signature, [(ctype, param)], [body lines])}`` of the ``static inline``
    definitions (not the prototypes) of ``text``."""
    out = {}
    for sig, name, params, body in FUNC.findall(text):
        ps = []
        for p in params.split(","):
            m = re.fullmatch(r"\s*((?:const )?(?:double|long)\s*\*?)\s*(\w+)\s*", p)
            assert m, (name, p)
            ps.append((m.group(1).replace(" ", ""), m.group(2)))
        assert name not in out, f"{name} defined twice"
        out[name] = (sig, ps, body.rstrip("\n").split("\n") if body else [])
    return out


def python_of(name, params, lines):
    """The body as Python source (``for`` of ``prob_project`` included), with the checks a C
    compiler would make of names (every read name defined before, locals assigned once)."""
    names = {p for _, p in params}
    out, depth = [], 1
    for line in lines:
        s = line.strip()
        if not s:
            continue
        m = re.fullmatch(r"\(void\)(\w+);", s)
        if m:
            assert m.group(1) in names, f"{name}: (void){m.group(1)} is not a parameter"
            continue
        m = re.fullmatch(r"for \(long i = 0; i < n / (\d+); i\+\+\) \{", s)
        if m:
            out.append("    " * depth + f"for i in range(n // {m.group(1)}):")
            depth += 1
            continue
        if s == "}":
            depth -= 1
            continue
        m = re.fullmatch(r"(?:const double (\w+)|(\w+)\[([^\]]+)\]) = (.+);", s)
        assert m, f"{name}: not a statement of the generator: {s!r}"
        local, arr, idx, expr = m.groups()
        assert "?" not in expr and not re.search(r"(?<![\w.])\d+/\d", expr), (name, expr)
        for ident in re.findall(r"\b[A-Za-z_]\w*\b", expr + " " + (idx or "")):
            assert ident in names or ident in C_MATH or ident == "i", f"{name}: {ident} undeclared"
        if local is not None:
            assert local not in names, f"{name}: {local} defined twice"
            names.add(local)
            out.append("    " * depth + f"{local} = {expr}")
        else:
            assert arr in names, f"{name}: {arr} is not a parameter"
            out.append("    " * depth + f"{arr}[{idx}] = {expr}")
    assert depth == 1, name
    return "\n".join(out) or "    pass"


def runner(text):
    """``call(name, **args)``: runs the function ``name`` of ``text`` on Python floats and lists
    (the lists written in place, as C writes its arrays)."""
    fns = functions(text)
    code = {}
    for name, (_, params, lines) in fns.items():
        src = f"def {name}({', '.join(p for _, p in params)}):\n" + python_of(name, params, lines)
        scope = dict(C_MATH)
        exec(compile(src, f"<{name}>", "exec"), scope)  # noqa: S102
        code[name] = scope[name]

    def call(name, **args):
        params = [p for _, p in fns[name][1]]
        assert sorted(args) == sorted(params), (name, params)
        code[name](**args)

    return fns, call


def prototypes():
    """The problem functions ``kernel.c`` declares (``<problem>`` block): name -> normalised
    signature."""
    block = codegen.KERNEL.read_text().split(codegen._BEGIN, 1)[1].split(codegen._END, 1)[0]
    block = re.sub(r"/\*.*?\*/", "", block, flags=re.S)
    out = {}
    for m in re.finditer(r"static inline (void (\w+)\([^)]*\));", block):
        out[m.group(2)] = " ".join(m.group(1).split())
    return out


def defines(text):
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^#define (\w+) (\d+)", text, re.M)}


def arrays(text):
    table = re.compile(r"static const long (\w+)\[\w+ \+ 1\] = \{([^}]*)\};")
    return {m.group(1): [int(v) for v in m.group(2).split(", ")] for m in table.finditer(text)}


# --------------------------------------------------------------------------------------------
# reference values


def mp_functions(ocp, **rows):
    """``{name: fn}``, ``fn(x, w, lam, t)`` the list of ``rows[name]`` (sympy expressions of the
    canonical symbols) by mpmath at 30 digits, at the problem's parameter values."""
    s = ocp.spec
    args = [*s.x, *s.w, *s.lam, *s.p, s.t]
    fns = {k: sp.lambdify(args, list(v), modules="mpmath") for k, v in rows.items()}
    p = [mpmath.mpf(v) for v in ocp.p.tolist()]

    def at(name, x, w, lam, t):
        with mpmath.workdps(30):
            return fns[name](*map(mpmath.mpf, (*x, *w, *lam)), *p, mpmath.mpf(t))

    return at


def close(got, ref, what):
    # the C text rounds each operation once: a few dozen roundings of values of order 1
    # (relative 1e-16 each) stay far below 1e-12; a wrong row, sign or index is off by O(1)
    for i, (g, r) in enumerate(zip(got, ref, strict=True)):
        assert abs(g - r) <= 1e-12 * (1 + abs(r)), (what, i, g, r)


# --------------------------------------------------------------------------------------------
# the problems

x1, x2, u1, u2, tt, a, b = sp.symbols("x1 x2 u1 u2 t a b")


def rich_problem():
    """Time (table values sin t, exp(-t), sqrt(1 + t), 1 / (2 + t); sin(t)^2 a product of the
    table's sin t), values both passes share (sin x1, 1 / (1 + x2^2), cos(a x1 + t): a
    parameter and the time with the state), reciprocal powers, a parameter, a dummy-bounded
    second input (projected, condensable)."""
    f = [x2 + sp.sin(tt) * sp.sqrt(1 + tt) + sp.sin(tt) ** 2 * x1,
         -a * sp.sin(x1) / (1 + x2**2) ** 2 + u1 + u2 * sp.exp(-tt) + x1 / (2 + tt)
         + x2 * sp.cos(a * x1 + tt)]  # fmt: skip
    l = (x1**2 + x2**2 + u1**2 + b * u2**2) / 2 + sp.cos(2 * tt) * x1  # noqa: E741
    phi = x2**2 / (2 + x1**2) + sp.sin(tt) * x1
    return OCP.from_sympy([x1, x2], [u1, u2], f, l, phi, u_bounds=[None, (-1, 2)],
                          bound="dummy", params={a: 1.5, b: 0.7}, t=tt)  # fmt: skip


def plain_problem():
    """No time, no bounds, nothing shared: the stubs; x1 in no row of f (its Euler step still
    reads it)."""
    return OCP.from_sympy([x1, x2], [u1], [x2, -x2 / 4 + u1],
                          (x1**2 + x2**2 + u1**2) / 2, x1**2 + x2**2)  # fmt: skip


def point(ocp, seed):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-1, 1, ocp.nx).tolist(), rng.uniform(0.3, 1.2, ocp.nw).tolist(),
            rng.uniform(-1, 1, ocp.nx).tolist(), float(rng.uniform(0, 2)))  # fmt: skip


def references(ocp):
    """The rows the generated functions must compute, by mpmath (see :func:`mp_functions`):
    the time's own values and the values both passes share named by the generated comments are
    checked against these lists (as sets) in the tests."""
    s = ocp.spec
    rows = {"f": s.f, "hw": s.hw, "hx": s.hx, "phix": s.phix}
    if s.bounded:  # one bound: input 1, its unknowns 2, 3 (rows 2, 3 of H_w)
        r0, r1, a1, a2, uj = s.hw[2], s.hw[3], s.w[2], s.w[3], s.w[1]
        block = [sp.diff(r, q) for r in (r0, r1) for q in (a1, a2)]
        rows["J"] = block + [sp.diff(r0, uj), sp.diff(r1, uj)]
        rows["timed"] = TIMED(s)
        rows["shared"] = SHARED(s)
    at = mp_functions(ocp, **rows)
    out = {}
    for seed in SEEDS:
        x, w, lam, t = point(ocp, seed)
        t = t if s.uses_time else 0.0
        out[seed] = {name: [float(v) for v in at(name, x, w, lam, t)] for name in rows}
    return out


SEEDS = (0, 1)


def TIMED(s):  # noqa: N802
    t = s.t
    return sorted([sp.exp(-t), sp.sqrt(t + 1), sp.sin(t), sp.cos(2 * t), 1 / (t + 2)],
                  key=sp.default_sort_key)  # fmt: skip


def SHARED(s):  # noqa: N802
    x, p0 = s.x, s.p[0]
    return sorted([sp.sin(x[0]), 1 / (x[1] ** 2 + 1), sp.cos(p0 * x[0] + s.t)],
                  key=sp.default_sort_key)  # fmt: skip


@pytest.fixture(scope="module")
def rich():
    ocp = rich_problem()
    return ocp, codegen.module_source(ocp.spec), references(ocp) | {
        "TIMED": TIMED(ocp.spec), "SHARED": SHARED(ocp.spec)}  # fmt: skip


@pytest.fixture(scope="module")
def plain():
    ocp = plain_problem()
    return ocp, codegen.module_source(ocp.spec), references(ocp)


def uncondensable_problem():
    """A bound whose rows involve the state (built by hand: ``OCP.from_sympy``'s bound rows are
    of the step's unknowns and parameters only), so ``bound_blocks`` refuses it."""
    ocp = OCP.from_sympy([x1], [u1], [-x1 + u1], (x1**2 + u1**2) / 2, x1**2,
                         u_bounds=[(-1, 1)], bound="fb")  # fmt: skip
    s = ocp.spec
    hw = list(s.hw)
    hw[1] = hw[1] + s.x[0] * s.w[1]  # the first bound row now reads x_0
    return dataclasses.replace(s, hw=tuple(hw))


@pytest.fixture(scope="module")
def uncondensable():
    spec = uncondensable_problem()
    return spec, codegen.module_source(spec)


@pytest.fixture(scope="module", params=["rich", "plain"])
def either(request, rich, plain):
    return {"rich": rich, "plain": plain}[request.param]


PROBLEM_FUNCTIONS = ["prob_time", "prob_f", "prob_euler", "prob_costate", "prob_phix",
                     "prob_project", "prob_local", "prob_costate_g", "prob_brows"]  # fmt: skip


# --------------------------------------------------------------------------------------------
# the tests


def test_interface_is_the_kernels_and_sizes_are_the_problems(either):
    ocp, text, _ = either
    fns = functions(text)
    assert sorted(fns) == sorted(PROBLEM_FUNCTIONS)
    proto = prototypes()
    for name, (sig, _, _) in fns.items():
        assert " ".join(sig.split()) == proto[name], name  # what the kernel calls
    d = defines(text)
    s = ocp.spec
    assert (d["NX"], d["NU"], d["NW"], d["NP"]) == (ocp.nx, ocp.nu, ocp.nw, len(ocp.p))
    assert d["PROJECT"] == int(bool(s.project))
    # the file: the problem's part, then the kernel after its <problem> block, then the others
    kernel = codegen.KERNEL.read_text().split(codegen._END, 1)[1]
    head, sep, rest = text.partition("\n" + kernel + "\n")
    assert sep and rest == codegen.KERNEL_MS.read_text() + "\n" + codegen.KERNEL_CB.read_text()
    assert head.startswith("/* Generated by gncrepro.rhc.codegen")
    assert "#include <math.h>\n#include <stdlib.h>\n" in head
    assert codegen._BEGIN not in head  # the template's own problem block is not copied
    for line in head.split("\n"):  # nothing but comments, includes, defines, tables, functions
        assert (not line or line.startswith(("/*", "#include <", "#define ", "static ", "{", "}",
                                             "    "))), line  # fmt: skip


def listed(text, name):
    """The values a ``#define`` comment lists (``NQ``, ``NT``), as sympy expressions of the
    canonical symbols."""
    m = re.search(rf"^#define {name} (\d+)  /\* [^:]*: (.*) \*/$", text, re.M)
    assert m, name
    return int(m.group(1)), [] if m.group(2) == "none" else m.group(2).split(", ")


def parsed(ocp, texts):
    s = ocp.spec
    syms = {str(v): v for v in (*s.x, *s.w, *s.lam, *s.p, s.t)}
    return [sp.sympify(e, locals=syms) for e in texts]


@pytest.fixture(scope="module")
def rich_run(rich):
    """The rich problem's functions read back (:func:`runner`: a name C would not know fails
    here) and the sizes of its tables."""
    ocp, text, ref = rich
    fns, call = runner(text)
    return ocp, text, ref, fns, call


def test_rich_problem_tables_and_text(rich_run):
    ocp, text, ref, fns, _ = rich_run
    d = defines(text)
    nq, shared = listed(text, "NQ")
    nt, timed = listed(text, "NT")
    assert (d["NQ"], d["NT"]) == (nq, nt) == (len(shared), len(timed))
    # the comments name the values (in the order of the tables: compared in the next test)
    timed_e, shared_e = parsed(ocp, timed), parsed(ocp, shared)
    assert sorted(map(str, timed_e)) == sorted(map(str, ref["TIMED"]))
    assert sorted(map(str, shared_e)) == sorted(map(str, ref["SHARED"]))
    assert (d["NB"], d["NG"]) == (1, 2)
    assert arrays(text) == {"BJ": [1, 0], "BK": [2, 0], "GIDX": [0, 1, 0]}  # 0: the pad
    # one division per reciprocal, hoisted (``const double rK = 1.0/...``), none inline and no
    # pow of a negative power; the costate steps read the forward step's values (cq: no sin of
    # x_0, no cos(a x1 + t), no division) and the steps read the time's own values from the table
    for name, (_, _params, lines) in fns.items():
        for line in lines if name != "prob_project" else ():
            assert "/" not in line or re.fullmatch(r"    const double r\d+ = 1\.0/.*;", line), line
            assert not re.search(r"pow\([^;]*, -\d", line), line
        body = "\n".join(lines)
        if name in ("prob_costate", "prob_costate_g"):  # sin(a x1 + t): the costate's own
            assert "sin(x_0)" not in body and "cos(p_0" not in body and "/" not in body, name
        if name in ("prob_euler", "prob_costate", "prob_costate_g", "prob_phix"):
            assert not re.search(r"sqrt|exp|sin\(t\)|cos\(2\*t\)", body), name


def test_rich_problem_functions_equal_the_expressions(rich_run):
    ocp, text, ref, fns, call = rich_run
    nq, shared = listed(text, "NQ")
    nt, timed = listed(text, "NT")
    timed_e, shared_e = parsed(ocp, timed), parsed(ocp, shared)
    it = {str(e): i for i, e in enumerate(ref["TIMED"])}
    iq = {str(e): i for i, e in enumerate(ref["SHARED"])}
    dtau = 0.037
    p = ocp.p.tolist()
    for seed in SEEDS:
        x, w, lam, t = point(ocp, seed)
        at = ref[seed].__getitem__
        ct = [0.0] * nt
        call("prob_time", t=t, p=p, ct=ct)
        close(ct, [at("timed")[it[str(e)]] for e in timed_e], "ct")
        out = [0.0] * ocp.nx
        call("prob_f", x=list(x), w=w, p=p, t=t, out=out)
        fref = at("f")
        close(out, fref, "f")
        xt, cq = list(x), [0.0] * nq
        call("prob_euler", xt=xt, w=w, p=p, t=t, dtau=dtau, cq=cq, ct=ct)
        close(xt, [xi + dtau * fi for xi, fi in zip(x, fref, strict=True)], "euler")
        close(cq, [at("shared")[iq[str(e)]] for e in shared_e], "cq")
        lt, hw = list(lam), [0.0] * ocp.nw
        call("prob_costate", x=list(x), w=w, lt=lt, p=p, t=t, dtau=dtau, hw=hw, cq=cq, ct=ct)
        hwref = at("hw")
        close(hw, hwref, "hw")
        ltref = [li + dtau * h for li, h in zip(lam, at("hx"), strict=True)]
        close(lt, ltref, "lt")
        lt2 = [0.0] * ocp.nx
        call("prob_phix", xt=list(x), p=p, t=t, lt=lt2, ct=ct)
        close(lt2, at("phix"), "phix")
        # the condensed bounds: the 2 x 2 block and the input column, the other rows, the own
        J = [0.0] * 6
        call("prob_local", w=w, p=p, J=J)
        close(J, at("J"), "J")
        lt, hg = list(lam), [0.0] * 2
        call("prob_costate_g", x=list(x), w=w, lt=lt, p=p, t=t, dtau=dtau, hg=hg, cq=cq, ct=ct)
        close(hg, hwref[:2], "hg")
        close(lt, ltref, "lt of prob_costate_g")
        hb = [0.0] * 2
        call("prob_brows", w=w, p=p, hb=hb)
        close(hb, hwref[2:], "hb")
        # the projection: |v|, |mu| of every step, as the numpy reference
        U = np.random.default_rng(seed).normal(size=3 * ocp.nw)
        Ul = U.tolist()
        call("prob_project", U=Ul, n=len(Ul))
        np.testing.assert_array_equal(Ul, ocp.project(U.copy()))  # abs is exact


def test_plain_problem_functions_and_stubs(plain):
    ocp, text, ref = plain
    fns, call = runner(text)
    d = defines(text)
    assert (d["NQ"], d["NT"], d["NB"], d["NG"], d["PROJECT"]) == (0, 0, 0, ocp.nw, 0)
    assert listed(text, "NQ") == (0, []) and listed(text, "NT") == (0, [])
    assert arrays(text) == {"BJ": [0], "BK": [0], "GIDX": [*range(ocp.nw), 0]}
    for name in ("prob_time", "prob_project", "prob_local", "prob_costate_g", "prob_brows"):
        sig, params, lines = fns[name]
        # a stub: every parameter cast to void (no unused-parameter warning), nothing else
        assert lines == [f"    (void){p};" for _, p in params], name
    dtau = 0.05
    p = ocp.p.tolist()
    for seed in SEEDS:
        x, w, lam, _ = point(ocp, seed)
        at = ref[seed].__getitem__
        out = [0.0] * ocp.nx
        call("prob_f", x=list(x), w=w, p=p, t=0.0, out=out)
        fref = at("f")
        close(out, fref, "f")
        xt = list(x)
        call("prob_euler", xt=xt, w=w, p=p, t=0.0, dtau=dtau, cq=[], ct=[])
        close(xt, [xi + dtau * fi for xi, fi in zip(x, fref, strict=True)], "euler")
        lt, hw = list(lam), [0.0] * ocp.nw
        call("prob_costate", x=list(x), w=w, lt=lt, p=p, t=0.0, dtau=dtau, hw=hw, cq=[], ct=[])
        close(hw, at("hw"), "hw")
        close(lt, [li + dtau * h for li, h in zip(lam, at("hx"), strict=True)], "lt")
        lt2 = [0.0] * ocp.nx
        call("prob_phix", xt=list(x), p=p, t=0.0, lt=lt2, ct=[])
        close(lt2, at("phix"), "phix")


def test_bounds_that_cannot_be_condensed_give_no_blocks_and_stubs(uncondensable):
    spec, text = uncondensable
    fns, _ = runner(text)
    d = defines(text)
    # nothing condensed: GMRES runs on every unknown of a step (3: the input and the two
    # multipliers of its bound)
    assert (d["NW"], d["NB"], d["NG"]) == (3, 0, 3)
    assert arrays(text) == {"BJ": [0], "BK": [0], "GIDX": [0, 1, 2, 0]}
    for name in ("prob_local", "prob_costate_g", "prob_brows"):
        _, params, lines = fns[name]
        assert lines == [f"    (void){p};" for _, p in params], name


# --------------------------------------------------------------------------------------------
# the pieces, on small expressions (``gncrepro.rhc.cfunctions``)

X, Y, T = sp.symbols("X Y T", real=True)


def test_shared_values_are_those_of_every_row_of_both_passes():
    from gncrepro.rhc.cfunctions import _shared_atoms

    # sin X in the first forward row only, 1/(1 + Y^2) in the last backward row only
    forward = [sp.sin(X) + Y, Y / (1 + Y**2), X]
    backward = [sp.sin(X) * sp.cos(Y) / (1 + Y**2) ** 3, Y]
    got = _shared_atoms(forward, backward, {X, Y})
    assert sorted(map(str, got)) == sorted(map(str, [sp.sin(X), 1 / (1 + Y**2)]))
    # an atom of all the allowed symbols is shared; one of another symbol (the costate) is not
    assert _shared_atoms([sp.exp(X * Y)], [sp.exp(X * Y)], {X, Y}) == [sp.exp(X * Y)]
    assert _shared_atoms([sp.exp(X * T)], [sp.exp(X * T)], {X, Y}) == []


def test_time_values_are_the_time_alone_and_not_integer_powers():
    from gncrepro.rhc.cfunctions import _time_atoms

    # a value of the time and every parameter is the time's (the set equal to the allowed one)
    assert _time_atoms([sp.sin(T * Y)], T, {Y}) == [sp.sin(T * Y)]
    assert _time_atoms([X * sp.sin(T)], T, set()) == [sp.sin(T)]
    # sin(T)^2 is a product of the table's sin T (no 1/sin T); (1 + T)^2 is a product of T's
    got = _time_atoms([X * sp.sin(T) ** 2 + X * (1 + T) ** 2], T, set())
    assert got == [sp.sin(T)]
    assert _time_atoms([sp.sin(X * T)], T, set()) == []  # the state too: not the time alone


def test_an_euler_update_reads_its_base_that_no_row_reads():
    from gncrepro.rhc.cfunctions import _function

    text = _function("void prob_euler(double *xt, double dtau)", {X: "xt[0]", Y: "xt[1]"},
                     updates=("xt", [Y, sp.Integer(2)], [X, Y]))  # fmt: skip
    _, call = runner(text)
    xt = [0.25, -1.5]
    call("prob_euler", xt=xt, dtau=0.5)
    assert xt == [0.25 + 0.5 * -1.5, -1.5 + 0.5 * 2]  # exact: one product and one sum each
