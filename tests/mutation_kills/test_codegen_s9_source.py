"""Kill tests (docs/mutation.md) for the text of ``gncrepro.rhc.codegen.module_source`` (no C is
built): the kernel template's code after its problem block is copied whole (``kernel.c``'s
header: the generated file is the problem's functions "followed by the code of this file after
the markers", so a later mention of the end marker is kernel code like any other), and a value
of the time's table is a real number for the printed arithmetic (``sqrt(y**2)`` is ``fabs(y)``,
stored by the forward step for the costate step)."""

import re

import pytest
import sympy as sp

from gncrepro.rhc import OCP, codegen

a, b, u, t = sp.symbols("a b u t")


@pytest.fixture(scope="module")
def spec():
    """``f`` holds ``sqrt((a + sqrt(t))**2)``: ``sqrt(t)`` is a value of the time's table
    (``tq_0``), and sympy cannot simplify ``sqrt((a + sqrt(t))**2)`` (``sqrt(t)`` of a real
    ``t`` may be imaginary) until ``sqrt(t)`` is the real ``tq_0``."""
    f = [b, -a + u + sp.sqrt((a + sp.sqrt(t)) ** 2)]
    return OCP.from_sympy([a, b], [u], f, (a**2 + u**2) / 2, a**2, t=t).spec


def function(source, name):
    """The body of the generated C function ``name``."""
    return re.search(rf"void {name}\(.*?\n\{{\n(.*?)\n\}}\n", source, re.S).group(1)


def test_the_kernel_after_its_problem_block_is_copied_whole(spec, tmp_path, monkeypatch):
    """A template whose code after the problem block mentions the end marker again (in a
    comment) is copied from the first end marker to its end, then ``kernel_ms.c`` and
    ``kernel_cb.c``: nothing of the template's problem block, nothing of its code lost."""
    begin, end = codegen._BEGIN, codegen._END
    code = f"int first_part;\n/* a note on {end} */\nint second_part;\n"
    template = tmp_path / "kernel.c"
    template.write_text(f"/* header */\n{begin}\n#define NX 1\n{end}\n{code}")
    monkeypatch.setattr(codegen, "KERNEL", template)
    src = codegen.module_source(spec)
    tail = "\n".join(["\n" + code, codegen.KERNEL_MS.read_text(), codegen.KERNEL_CB.read_text()])
    assert src.endswith("\n" + tail)
    assert "/* header */" not in src and "#define NX 1\n" not in src
    assert src.count("int first_part;") == 1 and src.count("int second_part;") == 1


def test_a_value_of_the_time_table_is_real_for_the_printed_arithmetic(spec):
    """``tq_0 = sqrt(t)`` (the time's table) is a real double, so ``sqrt((tq_0 + x_0)**2)`` is
    ``fabs(tq_0 + x_0)`` (exact, where the square would overflow for |y| > 1.3e154), which the
    forward step stores (``NQ 1``) and the costate step reads instead of evaluating it again."""
    src = codegen.module_source(spec)
    assert "#define NT 1 " in src and "ct[0] = sqrt(t);" in function(src, "prob_time")
    assert "#define NQ 1 " in src
    euler, costate = function(src, "prob_euler"), function(src, "prob_costate")
    assert "fabs(tq_0 + x_0)" in euler and "sqrt(" not in euler
    assert "const double q_0 = cq[0];" in costate and "sqrt(" not in costate
