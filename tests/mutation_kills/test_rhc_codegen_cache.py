"""Kill tests (docs/mutation.md) for the build and the cache of ``gncrepro.rhc.codegen``: where the
cache lives (``cache_dir``, its docstring's order), what the key depends on (``problem_key``:
the generator version, the compiler command, the expressions, the sizes and projection), the
per-object memo of the expressions' text (``_expressions_text``: remembered, bounded), the
build (``_build``: a tiny C file built by the real compiler and loaded; a compiler error with
the compiler's own message; a "compiler" that exits 0 without writing, or writes a Mach-O
file), the atomic write (``_replace``: a temporary file beside the target, renamed, removed on
failure) and ``compile_problem``'s files (the source 0644, the library 0755, a manifest that
lets the next process load the library without building it)."""

import ctypes
import os
import stat
import tempfile
from pathlib import Path
from types import SimpleNamespace

import pytest
import sympy as sp

from gncrepro.rhc import OCP, codegen

x1, x2, u1 = sp.symbols("x1 x2 u1")


# --------------------------------------------------------------------------------------------
# cache_dir


def test_cache_dir_order(monkeypatch, tmp_path):
    monkeypatch.setenv("GNCREPRO_CACHE_DIR", str(tmp_path / "env"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert codegen.cache_dir(tmp_path / "given") == tmp_path / "given"  # the argument first
    assert codegen.cache_dir() == tmp_path / "env"  # then GNCREPRO_CACHE_DIR
    monkeypatch.delenv("GNCREPRO_CACHE_DIR")
    assert codegen.cache_dir() == tmp_path / "xdg" / "gncrepro"  # then $XDG_CACHE_HOME/gncrepro
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert codegen.cache_dir() == tmp_path / "home" / ".cache" / "gncrepro"  # ~/.cache/gncrepro


# --------------------------------------------------------------------------------------------
# problem_key and the memo of the expressions' text


@pytest.fixture(scope="module")
def specs():
    def dummy(project):
        ocp = OCP.from_sympy([x1, x2], [u1], [x2, -x1 + u1], (x1**2 + u1**2) / 2, x1**2,
                             u_bounds=[(-1, 1)], bound="dummy", project_dummy=project)  # fmt: skip
        return ocp.spec

    plain = OCP.from_sympy([x1, x2], [u1], [x2, -x1 + u1], (x1**2 + u1**2) / 2, x1**2).spec
    other = OCP.from_sympy([x1, x2], [u1], [x2, -2 * x1 + u1], (x1**2 + u1**2) / 2, x1**2).spec
    return {"plain": plain, "other": other, "projected": dummy(True), "free": dummy(False)}


def test_the_key_changes_with_what_the_library_depends_on(specs, monkeypatch):
    key = codegen.problem_key
    k0 = key(specs["plain"])
    assert len(k0) == 20 and int(k0, 16) >= 0  # hex digits (a file name's part)
    assert key(specs["plain"]) == k0  # the same problem, the same key
    assert key(specs["other"]) != k0  # another f
    # the same expressions, the dummy input projected or not: another kernel
    assert specs["projected"].hw == specs["free"].hw
    assert key(specs["projected"]) != key(specs["free"])
    monkeypatch.setattr(codegen, "GENERATOR_VERSION", codegen.GENERATOR_VERSION + 1)
    assert key(specs["plain"]) != k0  # the generator's version
    monkeypatch.undo()
    monkeypatch.setenv("CC", "cc -O0")  # another compiler command
    assert key(specs["plain"]) != k0


def test_the_expressions_text_is_remembered_per_object_and_bounded(monkeypatch):
    calls = []
    real = sp.srepr

    def counting(e):
        calls.append(e)
        return real(e)

    monkeypatch.setattr(codegen.sp, "srepr", counting)
    monkeypatch.setattr(codegen, "_EXPRESSIONS", {})
    spec = SimpleNamespace(f=(x1,), hx=(x2,), hw=(u1,), phix=(x1 + x2,))
    text = codegen._expressions_text(spec)
    assert text == [real((x1,)), real((x2,)), real((u1,)), real((x1 + x2,))]
    n = len(calls)
    assert codegen._expressions_text(spec) == text and len(calls) == n  # not printed again
    assert codegen._EXPRESSIONS[id(spec)][0] is spec  # kept alive with its text
    # another object with equal expressions: printed (the memo is by identity)
    twin = SimpleNamespace(**vars(spec))
    assert codegen._expressions_text(twin) == text and len(calls) == 2 * n
    # bounded: never more than _EXPRESSIONS_KEPT objects remembered
    keep = [SimpleNamespace(**vars(spec)) for _ in range(codegen._EXPRESSIONS_KEPT + 1)]
    for s in keep:
        codegen._expressions_text(s)
        assert len(codegen._EXPRESSIONS) <= codegen._EXPRESSIONS_KEPT


# --------------------------------------------------------------------------------------------
# _build and _replace


def test_a_small_source_is_built_into_a_loadable_library(tmp_path):
    src = tmp_path / "tiny.c"
    src.write_text("int gnc_tiny(int a) { return 3 * a + 1; }\n")
    out = tmp_path / "tiny.so"
    data = codegen._build(src, out)
    assert data == out.read_bytes() and data[:4] == b"\x7fELF"
    lib = ctypes.CDLL(str(out))
    lib.gnc_tiny.argtypes, lib.gnc_tiny.restype = [ctypes.c_int], ctypes.c_int
    assert lib.gnc_tiny(4) == 13


def test_a_compiler_error_is_raised_with_the_compilers_message(tmp_path):
    src = tmp_path / "bad.c"
    src.write_text("int gnc_bad(void) { return undeclared_name; }\n")
    with pytest.raises(RuntimeError) as info:
        codegen._build(src, tmp_path / "bad.so")
    msg = str(info.value)
    assert msg.startswith("building bad.c failed (")
    stderr = msg.split("):\n", 1)[1]
    # the compiler's own text (lines, not a bytes repr): it names the file and the name
    assert "undeclared_name" in stderr and "bad.c" in stderr and not stderr.startswith("b'")


def fake_compiler(tmp_path, payload: bytes | None):
    """A "compiler" that writes ``payload`` to its ``-o`` file (or nothing) and exits 0."""
    script = tmp_path / "fakecc"
    octal = "".join(f"\\{b:03o}" for b in payload or b"")  # printf's escapes
    write = "" if payload is None else f"printf '{octal}' > \"$out\""
    loop = 'while [ $# -gt 0 ]; do\n  if [ "$1" = -o ]; then out="$2"; fi; shift\ndone\n'
    script.write_text("#!/bin/sh\nout=\n" + loop + write + "\n")
    script.chmod(0o755)
    return str(script)


def test_a_compiler_that_writes_no_library_is_an_error(tmp_path, monkeypatch):
    src = tmp_path / "tiny.c"
    src.write_text("int gnc_tiny(void) { return 1; }\n")
    monkeypatch.setenv("CC", fake_compiler(tmp_path, None))
    with pytest.raises(RuntimeError, match=r"exited 0 but wrote no shared library \(0 bytes at"):
        codegen._build(src, tmp_path / "none.so")
    monkeypatch.setenv("CC", fake_compiler(tmp_path, b"text"))  # 4 bytes, not a library
    with pytest.raises(RuntimeError, match=r"wrote no shared library \(4 bytes at"):
        codegen._build(src, tmp_path / "text.so")


@pytest.mark.parametrize("magic", [b"\xcf\xfa\xed\xfe", b"\xca\xfe\xba\xbe"])
def test_a_mach_o_library_is_accepted(tmp_path, monkeypatch, magic):
    # macOS's 64-bit and universal (fat) binaries begin with these four bytes
    src = tmp_path / "tiny.c"
    src.write_text("int gnc_tiny(void) { return 1; }\n")
    monkeypatch.setenv("CC", fake_compiler(tmp_path, magic + b"rest"))
    assert codegen._build(src, tmp_path / "lib.dylib") == magic + b"rest"


def test_replace_writes_by_a_temporary_file_beside_the_target(tmp_path, monkeypatch):
    target = tmp_path / "lib.so"
    target.write_bytes(b"old")
    seen = []
    real = os.replace

    def spy(src, dst):
        seen.append(Path(src))
        return real(src, dst)

    monkeypatch.setattr(codegen.os, "replace", spy)
    # the system's temporary folder is not used (it may be another file system)
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "no-such-folder"))
    codegen._replace(target, b"new bytes", 0o640)
    assert target.read_bytes() == b"new bytes"
    assert stat.S_IMODE(target.stat().st_mode) == 0o640
    (tmp,) = seen
    assert tmp.parent == tmp_path and tmp.name.startswith(".lib.so.") and tmp.suffix == ".tmp"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lib.so"]


def test_replace_removes_its_temporary_file_when_the_rename_fails(tmp_path, monkeypatch):
    target = tmp_path / "lib.so"

    def fail(src, dst):
        raise OSError("rename refused")

    monkeypatch.setattr(codegen.os, "replace", fail)
    with pytest.raises(OSError, match="rename refused"):
        codegen._replace(target, b"data", 0o644)
    assert list(tmp_path.iterdir()) == []  # nothing left behind, the error is the rename's


# --------------------------------------------------------------------------------------------
# compile_problem's files


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """One problem built into an empty cache (no library of this process reused), then looked
    up again as a new process would (the loaded-library memo emptied, the build forbidden)."""
    spec = OCP.from_sympy([x1, x2], [u1], [x2, -x1 - x2 / 3 + u1], (x1**2 + u1**2) / 2,
                          x1**2 + x2**2).spec  # fmt: skip
    d = tmp_path_factory.mktemp("cache")
    os.chmod(d, 0o700)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(codegen, "_LOADED", {})
        first = codegen.compile_problem(spec, d)
        files = {p.name: stat.S_IMODE(p.stat().st_mode) for p in d.iterdir()}
        mp.setattr(codegen, "_LOADED", {})

        def no_build(*args):
            raise AssertionError("built again")

        mp.setattr(codegen, "_build", no_build)
        again = codegen.compile_problem(spec, d)
    return spec, d, first, again, files, codegen.module_source(spec)


def test_compile_problem_writes_source_library_and_manifest(built):
    spec, d, first, again, files, text = built
    name = f"gncrepro_ocp_{codegen.problem_key(spec)}"
    assert files == {f"{name}.c": 0o644, f"{name}.so": 0o755, f"{name}.manifest.json": 0o644}
    assert (d / f"{name}.c").read_text() == text  # the generated source, as built
    assert first.library == str(d / f"{name}.so") == again.library
    assert (first.NX, first.NU, first.NW) == (2, 1, 1) == (again.NX, again.NU, again.NW)
