"""The Python backend: a NumPy-only module with tau(q, qd, qdd), M(q), C(q, qd), G(q).

In: a :class:`~robodyn.solvers.robots.cse.model.CSEModel`. Out: the module's text
(:func:`python_module`). Each public function takes one state (N,) or a batch (B, N),
reshapes it to joint-first (N, count) arrays and runs a kernel -- the straight-line
program, one NumPy operation per arithmetic operation -- over chunks of :data:`CHUNK`
states. Free parameters are keyword arguments.
"""

from __future__ import annotations

import keyword
from pathlib import Path

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from robodyn.solvers.errors import OutputError
from robodyn.solvers.export.names import DOCS, QUANTITIES, Names, header_lines
from robodyn.solvers.robots.cse.model import CSEModel

__all__ = ["python_module", "CHUNK", "standalone", "files"]

_RESERVED_PYTHON = {"numpy", "q", "qd", "qdd"}


class _PlainPowers:
    """Small integer powers as products, square roots through ``_module``; floats as Python
    writes them (shared by the NumPy and the plain-float printers)."""

    _module = "math"

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.base, expr.exp
        if exp.is_Integer and 1 < exp <= 4:
            factor = self.parenthesize(base, 60)
            return "*".join([factor] * int(exp))
        if exp == sp.S.Half:
            return f"{self._module}.sqrt({self._print(base)})"
        return super()._print_Pow(expr, rational)

    def _print_Float(self, expr):
        return repr(float(expr))


class _NumpyPrinter(_PlainPowers, NumPyPrinter):
    """Elementwise NumPy (``numpy.sin`` ...), small integer powers as products."""

    _module = "numpy"


class _MathPrinter(_PlainPowers, PythonCodePrinter):
    """Plain-float Python (``math.sin`` ...), small integer powers as products."""


def _check_python_names(names: Names) -> None:
    for name in names.parameters:
        if not name.isidentifier() or keyword.iskeyword(name) or name in _RESERVED_PYTHON \
                or name.startswith("_"):
            raise OutputError(f"parameter '{name}' cannot be a Python keyword argument; "
                              "give it a value in 'values' or rename it")


# States per kernel call: the live temporaries of one chunk (64 kB arrays) stay in L2 cache,
# and the per-call cost of each NumPy operation is spread over enough states (Puma τ, 10^5
# states: 4096 -> 21 ms, 8192 -> 19 ms, 16384 -> 22 ms, 32768 -> 32 ms on a 2-core machine
# with 2 MiB of L2 cache per core).
CHUNK = 8192

_PYTHON_PRELUDE = [
    "def _one_state(arrays, params):",
    "    \"\"\"Each array as a list of N numbers when every array is one state and every",
    "    parameter a number (the plain-float path), else None.\"\"\"",
    "    for p in params:",
    "        if not isinstance(p, _NUMBERS):",
    "            return None",
    "    states = []",
    "    for a in arrays:",
    "        if type(a) is numpy.ndarray:",
    "            if a.shape != (N,) or a.dtype.kind not in 'biuf':",
    "                return None",
    "            states.append(a.tolist())",
    "        elif type(a) in (list, tuple) and len(a) == N and all(isinstance(x, _NUMBERS) for x in a):",
    "            states.append(a)",
    "        else:",
    "            return None",
    "    return states",
    "",
    "",
    "def _inputs(*arrays):",
    "    \"\"\"Arrays (N,) or (B, N) -> state-first (count, N) arrays (views where they can be),",
    "    and the batch shape.\"\"\"",
    "    arrays = [numpy.asarray(a, dtype=float) for a in arrays]",
    "    for a in arrays:",
    "        if a.ndim not in (1, 2) or a.shape[-1] != N:",
    "            raise ValueError(f'expected shape ({N},) or (B, {N}), got {a.shape}')",
    "    batch = numpy.broadcast_shapes(*(a.shape[:-1] for a in arrays))",
    "    return [numpy.broadcast_to(a, batch + (N,)).reshape(-1, N) for a in arrays], batch",
    "",
    "",
    "def _run(kernel, inputs, batch, shape, params):",
    "    \"\"\"``kernel`` over chunks of CHUNK states; the result shaped batch + shape.",
    "    Each chunk is turned joint-first (each q[i] one contiguous array over its states) and",
    "    the kernel writes into one reused buffer, so the transposes on the way in and out",
    "    stay in cache and no array of the whole batch is made but the result.\"\"\"",
    "    count = inputs[0].shape[0]",
    "    scalars = all(numpy.ndim(p) == 0 for p in params)",
    "    if count == 1 and scalars:",
    "        # One state: plain floats, far cheaper than NumPy operations on 1-element arrays.",
    "        out = numpy.zeros(shape + (1,))",
    "        kernel(*(a[0].tolist() for a in inputs), out[..., 0], *(float(p) for p in params))",
    "        return out[..., 0].reshape(batch + shape)",
    "    # Array-valued parameters broadcast against the whole batch: one call then.",
    "    step = CHUNK if scalars else max(count, 1)",
    "    result = numpy.empty((count,) + shape)",
    "    buffer = numpy.zeros(shape + (min(step, count),))   # entries never written stay 0",
    "    for start in range(0, count, step):",
    "        part = slice(start, start + step)",
    "        width = min(step, count - start)",
    "        chunk = buffer if width == buffer.shape[-1] else numpy.zeros(shape + (width,))",
    "        kernel(*(numpy.ascontiguousarray(a[part].T) for a in inputs), chunk, *params)",
    "        result[part] = numpy.moveaxis(chunk, -1, 0)",
    "    return result.reshape(batch + shape)",
]


def _released(lines: list[tuple[str, set[str]]], temps: set[str]) -> list[str]:
    """Code lines with ``del`` after each temporary's last use, so that NumPy reuses the
    freed (still cached) buffers instead of keeping every temporary of the chunk alive."""
    last = {}
    for k, (_, reads) in enumerate(lines):
        for name in reads & temps:
            last[name] = k
    dead: dict[int, list[str]] = {}
    for name, k in last.items():
        dead.setdefault(k, []).append(name)
    out = []
    for k, (text, _) in enumerate(lines):
        out.append(text)
        if k in dead:
            out.append("    del " + ", ".join(sorted(dead[k], key=lambda s: (len(s), s))))
    return out


def _accumulated(temp: str, expr, printer, reads: set[str], varying: set[str]
                 ) -> list[tuple[str, set[str]]]:
    """``temp = t0 + t1 + ...`` as ``temp = t0`` then ``temp += t1`` ...: one fresh array per
    sum instead of one per addition (NumPy elides temporaries only for arrays over 256 kB).
    The first term must make a fresh array of the state's shape (a product or negation
    reading a varying name), so the in-place updates never touch an input or a parameter."""
    if not expr.is_Add or not reads & varying:
        return [(f"    {temp} = {printer.doprint(expr)}", reads)]
    terms = list(expr.args)

    def fresh(term):
        negation = len(term.args) == 2 and term.args[0] is sp.S.NegativeOne
        return term.is_Mul and not negation and bool({s.name for s in term.free_symbols} & varying)

    first = next((t for t in terms if fresh(t)), None)
    if first is None:
        return [(f"    {temp} = {printer.doprint(expr)}", reads)]
    terms.remove(first)
    lines = [(f"    {temp} = {printer.doprint(first)}", {s.name for s in first.free_symbols})]
    for term in terms:
        negative = term.is_Mul and term.args[0].is_Number and term.args[0] < 0
        body = -term if negative else term
        lines.append((f"    {temp} {'-=' if negative else '+='} {printer.doprint(body)}",
                      {s.name for s in term.free_symbols} | {temp}))
    return lines


def _trig_pairs(assignments) -> dict:
    """{angle: (cos temp, sin temp)} for every angle whose cosine and sine are both named."""
    found: dict = {}
    for temp, expr in assignments:
        if expr.func in (sp.cos, sp.sin):
            found.setdefault(expr.args[0], {})[expr.func] = temp
    return {arg: (both[sp.cos], both[sp.sin]) for arg, both in found.items() if len(both) == 2}


def _half_angle(angle: str, cos_temp, sin_temp, reads: set[str]) -> list[tuple[str, set[str]]]:
    """cos and sin of one angle from t = tan(angle / 2): c = (1 - t²)/(1 + t²),
    s = 2t/(1 + t²). NumPy's float64 tan is vectorised where its sin and cos are not, so
    this is about three times cheaper; |t| stays below ~1e16 for any finite double angle,
    so t² cannot overflow, and both results keep a relative error of a few ulp."""
    t, u = f"_t{sin_temp}", f"_u{sin_temp}"
    return [(f"    {t} = numpy.tan(0.5*{angle})", reads),
            (f"    {t}2 = {t}*{t}", {t}),
            (f"    {u} = 1/(1 + {t}2)", {f"{t}2"}),
            (f"    {cos_temp} = (1 - {t}2)*{u}", {f"{t}2", u}),
            (f"    {sin_temp} = 2*{t}*{u}", {t, u})]


def python_module(model: CSEModel, source: str = "an exercise") -> str:
    """A NumPy-only module with ``tau(q, qd, qdd)``, ``M(q)``, ``C(q, qd)``, ``G(q)``.

    Each public function reshapes its inputs to joint-first (N, count) arrays and runs a
    kernel (the straight-line program, one NumPy operation per arithmetic operation) over
    chunks of :data:`CHUNK` states.
    """
    names = Names.of(model)
    _check_python_names(names)
    printer = _NumpyPrinter()
    n = model.n
    kwargs = "".join(f", {name}" for name in names.parameters)
    star = ", *" if names.parameters else ""
    out = ['"""' + "\n".join(header_lines(model, names, source)),
           "",
           "Each function takes arrays of shape (N,) or a batch (B, N) and returns (N,), (N, N)",
           "or (B, N), (B, N, N). NumPy only.", '"""', "", "import math", "", "import numpy", "",
           f"N = {n}", f"PARAMETERS = {names.parameters!r}", f"CHUNK = {CHUNK}",
           "_NUMBERS = (int, float, numpy.integer, numpy.floating)",
           "_FLOAT_ERRORS = (ValueError, OverflowError, ZeroDivisionError)", "", "",
           *_PYTHON_PRELUDE]
    params = dict(zip(names.parameters, (f"p{i}" for i in range(1, len(names.parameters) + 1))))
    idents = ", ".join(params.values())
    for quantity, inputs in QUANTITIES:
        block = getattr(model, quantity)
        assignments, outputs = names.block(block)
        used = names.used(assignments, outputs)
        signature = ", ".join(inputs) + ", out" + "".join(f", {p}" for p in params.values())
        out += ["", "", f"def _{quantity}_kernel({signature}):",
                f"    \"\"\"{quantity} of count states: inputs (N, count), out {_SHAPES[quantity]}.\"\"\""]
        lines: list[tuple[str, set[str]]] = []
        for kind in inputs:
            for i in range(1, n + 1):
                if f"{kind}{i}" in used:
                    lines.append((f"    {kind}{i} = {kind}[{i - 1}]", set()))
        pairs = _trig_pairs(assignments)
        done = set()
        # Names whose value varies with the state: full (count,) arrays, safe to update in place.
        varying = {f"{kind}{i}" for kind in inputs for i in range(1, n + 1)}
        varying |= {str(t) for t, e in assignments if e.func in (sp.cos, sp.sin)}
        for temp, expr in assignments:
            if temp in done:
                continue
            reads = {s.name for s in expr.free_symbols}
            arg = expr.args[0] if expr.func in (sp.cos, sp.sin) else None
            if arg is not None and arg in pairs:
                cos_temp, sin_temp = pairs[arg]
                lines += _half_angle(printer.doprint(arg), cos_temp, sin_temp, reads)
                done |= {cos_temp, sin_temp}
            else:
                lines += _accumulated(str(temp), expr, printer, reads, varying)
                if reads & varying:
                    varying.add(str(temp))
        for i in range(outputs.rows):
            for j in range(outputs.cols):
                entry = outputs[i, j]
                if entry != 0:
                    index = f"{i}" if outputs.cols == 1 else f"{i}, {j}"
                    lines.append((f"    out[{index}] = {printer.doprint(entry)}",
                                  {s.name for s in entry.free_symbols}))
        temps = {name for _, reads in lines for name in reads}
        out += _released(lines, temps)
        out += _scalar_kernel(quantity, inputs, n, assignments, outputs, used, list(params.values()))
        shape = f"({n},)" if outputs.cols == 1 else f"({n}, {n})"
        raw = ", ".join(params)
        out += ["", "", f"def {quantity}({', '.join(inputs)}{star}{kwargs}):",
                f"    \"\"\"{DOCS[quantity]}\"\"\"",
                f"    _one = _one_state(({', '.join(inputs)},), ({raw}{',' if len(params) == 1 else ''}))",
                "    if _one is not None:",
                "        try:",
                f"            return numpy.array(_{quantity}_scalar(*_one{''.join(', ' + name for name in params)}))"
                + ("" if outputs.cols == 1 else f".reshape({n}, {n})"),
                "        except _FLOAT_ERRORS:",
                "            pass   # inf or nan in the state: NumPy's arithmetic gives inf and nan",
                f"    _arrays, _batch = _inputs({', '.join(inputs)})"]
        # Parameters first: a parameter may be named like an internal local (q1, x3).
        for name, ident in params.items():
            out.append(f"    {ident} = numpy.asarray({name}, dtype=float)")
        out.append(f"    return _run(_{quantity}_kernel, _arrays, _batch, {shape}, "
                   f"({idents}{',' if len(params) == 1 else ''}))")
    return "\n".join(out) + "\n"


def _scalar_kernel(quantity: str, inputs, n: int, assignments, outputs, used: set[str],
                   params: list[str]) -> list[str]:
    """``_<quantity>_scalar``: one state in plain floats (``math``), the entries as a tuple
    (row-major for a matrix). Python's float arithmetic costs a few tens of nanoseconds an
    operation where a NumPy call on a 1-element array costs a microsecond."""
    printer = _MathPrinter()
    signature = ", ".join(inputs) + "".join(f", {p}" for p in params)
    lines = ["", "", f"def _{quantity}_scalar({signature}):",
             f"    \"\"\"{quantity} of one state: lists of N floats in, a flat tuple out.\"\"\""]
    for kind in inputs:
        targets = [f"{kind}{i}" if f"{kind}{i}" in used else "_" for i in range(1, n + 1)]
        if any(t != "_" for t in targets):
            lines.append(f"    {', '.join(targets)}{',' if n == 1 else ''} = {kind}")
    for temp, expr in assignments:
        lines.append(f"    {temp} = {printer.doprint(expr)}")
    entries = [printer.doprint(e) if e != 0 else "0.0" for e in outputs]
    lines.append(f"    return ({', '.join(entries)}{',' if len(entries) == 1 else ''})")
    return lines


_SHAPES = {"tau": "(N, count)", "M": "(N, N, count)", "C": "(N, N, count)", "G": "(N, count)"}


def standalone(model: CSEModel, prefix: str, source: str) -> str:
    """The module as one text (``prefix`` does not apply: Python has modules)."""
    return python_module(model, source)


def files(model: CSEModel, output: Path, prefix: str, source: str) -> dict[Path, str]:
    """{path: text} to write for ``-o output``: the module itself."""
    return {output: python_module(model, source)}
