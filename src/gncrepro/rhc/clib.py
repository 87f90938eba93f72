"""The ctypes face of a problem's built C/GMRES library (built by
:func:`gncrepro.rhc.codegen.compile_problem`, driven by
:class:`gncrepro.rhc.compiled.CompiledCGMRES`).

Every entry point of ``kernel.c`` takes raw pointers and trusts its sizes, so each wrapper here
checks the arrays (float64, C-contiguous, large enough) before the call.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np

__all__ = ["CompiledProblem"]


def _ptr(a: np.ndarray, name: str, size: int | None = None) -> int:
    """The address of a float64 C-contiguous array (checked: the kernel trusts its sizes)."""
    if not (isinstance(a, np.ndarray) and a.dtype == np.float64 and a.flags.c_contiguous):
        raise TypeError(f"{name} must be a C-contiguous float64 array")
    if size is not None and a.size < size:
        raise ValueError(f"{name} must hold at least {size} values, it holds {a.size}")
    return a.ctypes.data


class CompiledProblem:
    """A problem's compiled C/GMRES (the library built by :func:`compile_problem`).

    The entry points take the kernel's memory ``mem`` (``memory_size(N, kcap)`` floats: the
    settings, parameters, ``U``, ``Udot`` and the workspace, ``kernel.c``) and ``VA``
    (``(min(kcap, N NW) + 3, N NW)``: the Krylov basis, then two scratch rows), as
    :class:`gncrepro.rhc.compiled.CompiledCGMRES` lays them out.  Every array is float64 and
    C-contiguous; sizes are checked before the call.

    Attributes
    ----------
    __name__ : str
        The problem's name (``gncrepro_ocp_<key>``).
    __file__ : str
        The generated C source.
    library : str
        The shared library.
    NX, NU, NW, NP, NQ : int
        States, inputs, unknowns per step, parameters, shared values per step.
    PROJECT : bool
        Whether the dummy inputs are projected after each update.

    See Also
    --------
    gncrepro.rhc.codegen.compile_problem : Builds and loads it.
    gncrepro.rhc.compiled.CompiledCGMRES : Drives it.

    References
    ----------
    Ohtsuka, "A continuation/GMRES method for fast computation of nonlinear receding horizon
    control", Automatica 40(4), 563-574 (2004) (the algorithm of ``kernel.c``).
    """

    def __init__(self, name: str, source: Path, library: Path):
        self.__name__ = name
        self.__file__ = str(source)
        self.library = str(library)
        lib = ctypes.CDLL(str(library))
        P, L, D = ctypes.c_void_p, ctypes.c_long, ctypes.c_double
        for fn, args, res in (
            ("gnc_memory_size", [L, L], L),
            ("gnc_sizes", [P], None),
            ("gnc_residual_into", [P, P, P, D, D, P], None),
            ("gnc_update", [P, P, L, P, D, D], D),
            ("gnc_closed_loop", [P, P, L, P, P, P, L, L, D, P], L),
            ("gnc_continuation", [P, P, L, P, P, D, L, L], L),
            ("gnc_ms_size", [L], L),
            ("gnc_ms_consistent", [P, P, P, D], None),
            ("gnc_ms_update", [P, P, L, P, P, D, D], D),
            ("gnc_ms_closed_loop", [P, P, L, P, P, P, P, L, L, D, P], L),
            ("gnc_cb_size", [L, P], L),
            ("gnc_cb_update", [P, P, L, P, P, D, D], D),
            ("gnc_cb_closed_loop", [P, P, L, P, P, P, P, L, L, D, P], L),
        ):
            f = getattr(lib, fn)
            f.argtypes, f.restype = args, res
        self.lib = lib
        sizes = np.zeros(6, dtype=np.int64)
        lib.gnc_sizes(sizes.ctypes.data)
        self.NX, self.NU, self.NW, self.NP, project, self.NQ = (int(v) for v in sizes)
        self.PROJECT = bool(project)

    def memory_size(self, N: int, kcap: int) -> int:
        """Floats of ``mem`` for ``N`` steps and Krylov dimensions up to ``kcap``."""
        return int(self.lib.gnc_memory_size(int(N), int(kcap)))

    def _mem(self, mem) -> tuple[int, int]:
        """``mem``'s address (checked to hold the problem's floats) and the unknowns ``N NW``."""
        N, kcap = int(mem[7]), int(mem[8])
        return _ptr(mem, "mem", self.memory_size(N, kcap)), N * self.NW

    def _mem_va(self, mem, VA) -> tuple[int, int, int, int]:
        """:meth:`_mem` and the Krylov basis ``VA`` of an entry point that needs one: its
        address and rows (required: ``None`` would reach the kernel as a NULL basis)."""
        if not isinstance(VA, np.ndarray):
            raise TypeError("VA must be a C-contiguous float64 array")
        pm, n = self._mem(mem)
        kcap = int(mem[8])
        if VA.ndim != 2 or VA.shape[1] != n or VA.shape[0] < min(kcap, n) + 3:
            raise ValueError(f"VA must have shape ({min(kcap, n) + 3}, {n}), got {VA.shape}")
        return pm, _ptr(VA, "VA"), VA.shape[0], n

    def residual_into(self, mem, U, x, T, F, t=0.0) -> None:
        """``F`` (N NW,) = the stacked stationarity residual of ``U`` (N NW,) at ``x`` (NX,)
        and the time ``t`` for the horizon length ``T``."""
        pm, n = self._mem(mem)
        self.lib.gnc_residual_into(pm, _ptr(U, "U", n), _ptr(x, "x", self.NX), float(T),
                                   float(t), _ptr(F, "F", n))  # fmt: skip

    def update(self, mem, VA, x, t, dt) -> float:
        """One real-time update in place at the state ``x`` (NX,); returns ``||F||`` before it
        (NaN or above the bound: nothing changed)."""
        pm, pv, rows, _ = self._mem_va(mem, VA)
        return self.lib.gnc_update(pm, pv, rows, _ptr(x, "x", self.NX), float(t), float(dt))

    def closed_loop(self, mem, VA, X, Ucmd, NF, k0, k1, dt, plant) -> int:
        """Steps ``k0 .. k1 - 1`` of the closed loop (``X`` (>= k1 + 1, NX), ``Ucmd``
        (>= k1, NU), ``NF`` (>= k1,), ``plant`` ``[gain, low_0, high_0, ..., method]``,
        method 0 RK4, 1 Euler); returns the first diverged step or ``-1``."""
        pm, pv, rows, _ = self._mem_va(mem, VA)
        k0, k1 = int(k0), int(k1)
        if X.ndim != 2 or X.shape[1] != self.NX or not 0 <= k0 <= k1 < X.shape[0]:
            raise ValueError(f"X must have shape (> {k1}, {self.NX}) and 0 <= k0 <= k1")
        if Ucmd.ndim != 2 or Ucmd.shape[1] != self.NU:
            raise ValueError(f"Ucmd must have {self.NU} columns")
        return int(self.lib.gnc_closed_loop(
            pm, pv, rows, _ptr(X, "X"), _ptr(Ucmd, "Ucmd", k1 * self.NU), _ptr(NF, "NF", k1),
            k0, k1, float(dt), _ptr(plant, "plant", 2 + 2 * self.NU)))  # fmt: skip

    def continuation(self, mem, VA, U, x, T_target, steps, inner) -> None:
        """The stabilized continuation in the horizon length at ``x``, ``U`` (N NW,) in place
        (``kernel.c``)."""
        pm, pv, rows, n = self._mem_va(mem, VA)
        if self.lib.gnc_continuation(pm, pv, rows, _ptr(U, "U", n), _ptr(x, "x", self.NX),
                                     float(T_target), int(steps), int(inner)) != 0:  # fmt: skip
            raise MemoryError("the continuation's work array could not be allocated")

    # multiple shooting (kernel_ms.c): XL holds the states and costates along the horizon
    def ms_size(self, N: int) -> int:
        """Floats of the multiple-shooting array ``XL`` for ``N`` steps."""
        return int(self.lib.gnc_ms_size(int(N)))

    def _xl(self, mem, XL) -> int:
        return _ptr(XL, "XL", self.ms_size(int(mem[7])))

    def ms_consistent(self, mem, XL, x, t) -> None:
        """The states and costates of ``XL`` consistent with ``mem``'s ``U`` at ``x``, ``t``."""
        pm, _ = self._mem(mem)
        self.lib.gnc_ms_consistent(pm, self._xl(mem, XL), _ptr(x, "x", self.NX), float(t))

    def ms_update(self, mem, VA, XL, x, t, dt) -> float:
        """:meth:`update` by multiple shooting; returns ``||[F, E]||`` before it."""
        pm, pv, rows, _ = self._mem_va(mem, VA)
        return self.lib.gnc_ms_update(pm, pv, rows, self._xl(mem, XL), _ptr(x, "x", self.NX),
                                      float(t), float(dt))  # fmt: skip

    def ms_closed_loop(self, mem, VA, XL, X, Ucmd, NF, k0, k1, dt, plant) -> int:
        """:meth:`closed_loop` by multiple shooting."""
        pm, pv, rows, _ = self._mem_va(mem, VA)
        k0, k1 = int(k0), int(k1)
        if X.ndim != 2 or X.shape[1] != self.NX or not 0 <= k0 <= k1 < X.shape[0]:
            raise ValueError(f"X must have shape (> {k1}, {self.NX}) and 0 <= k0 <= k1")
        if Ucmd.ndim != 2 or Ucmd.shape[1] != self.NU:
            raise ValueError(f"Ucmd must have {self.NU} columns")
        pp = _ptr(plant, "plant", 2 + 2 * self.NU)
        return int(self.lib.gnc_ms_closed_loop(
            pm, pv, rows, self._xl(mem, XL), _ptr(X, "X"), _ptr(Ucmd, "Ucmd", k1 * self.NU),
            _ptr(NF, "NF", k1), k0, k1, float(dt), pp))  # fmt: skip

    # the bounds condensed (kernel_cb.c): CB holds their local derivatives and rates
    def cb_size(self, N: int) -> tuple[int, int]:
        """Floats of the array ``CB`` for ``N`` steps, and the number of bounds condensed."""
        nb = np.zeros(1, dtype=np.int64)
        size = int(self.lib.gnc_cb_size(int(N), nb.ctypes.data))
        return size, int(nb[0])

    def cb_update(self, mem, VA, CB, x, t, dt) -> float:
        """:meth:`update` with the bounds condensed; returns ``||F||`` before it."""
        pm, pv, rows, _ = self._mem_va(mem, VA)
        pc = _ptr(CB, "CB", self.cb_size(int(mem[7]))[0])
        return self.lib.gnc_cb_update(pm, pv, rows, pc, _ptr(x, "x", self.NX), float(t),
                                      float(dt))  # fmt: skip

    def cb_closed_loop(self, mem, VA, CB, X, Ucmd, NF, k0, k1, dt, plant) -> int:
        """:meth:`closed_loop` with the bounds condensed."""
        pm, pv, rows, _ = self._mem_va(mem, VA)
        k0, k1 = int(k0), int(k1)
        if X.ndim != 2 or X.shape[1] != self.NX or not 0 <= k0 <= k1 < X.shape[0]:
            raise ValueError(f"X must have shape (> {k1}, {self.NX}) and 0 <= k0 <= k1")
        if Ucmd.ndim != 2 or Ucmd.shape[1] != self.NU:
            raise ValueError(f"Ucmd must have {self.NU} columns")
        pc = _ptr(CB, "CB", self.cb_size(int(mem[7]))[0])
        pp = _ptr(plant, "plant", 2 + 2 * self.NU)
        return int(self.lib.gnc_cb_closed_loop(
            pm, pv, rows, pc, _ptr(X, "X"), _ptr(Ucmd, "Ucmd", k1 * self.NU),
            _ptr(NF, "NF", k1), k0, k1, float(dt), pp))  # fmt: skip
