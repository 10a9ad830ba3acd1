"""The C backend: C99 with no dependency beyond libm.

In: a :class:`~robodyn.solvers.robots.cse.model.CSEModel`. Out: :func:`c_sources` (the
``.c`` source and its ``.h`` header) or :func:`c_single_file` (one self-contained
translation unit, for stdout), with ``<prefix>tau``, ``<prefix>M``, ``<prefix>C`` and
``<prefix>G``; M and C are row-major N x N arrays, free parameters a trailing
``const double params[]``.
"""

from __future__ import annotations

from pathlib import Path

from sympy.printing.c import C99CodePrinter

from robodyn.solvers.export.names import QUANTITIES, Names, header_lines, unpacked
from robodyn.solvers.robots.cse.model import CSEModel

__all__ = ["c_sources", "c_single_file", "standalone", "files"]


class _CPrinter(C99CodePrinter):
    def _print_Pow(self, expr):
        base, exp = expr.base, expr.exp
        if exp.is_Integer and 1 < exp <= 4:
            factor = self.parenthesize(base, 60)
            return "(" + "*".join([factor] * int(exp)) + ")"
        if exp == -1:
            return f"(1.0/{self.parenthesize(base, 60)})"
        return super()._print_Pow(expr)

    def _print_Float(self, expr):
        return repr(float(expr))


def _c_signature(prefix: str, quantity: str, inputs: tuple[str, ...], has_params: bool) -> str:
    args = [f"const double *{k}" for k in inputs] + [f"double *{quantity}"]
    if has_params:
        args.append("const double params[]")
    return f"void {prefix}{quantity}({', '.join(args)})"


def c_sources(model: CSEModel, header_name: str, prefix: str = "robodyn_",
              source: str = "an exercise") -> tuple[str, str]:
    """(C source, header) with ``<prefix>tau``, ``<prefix>M``, ``<prefix>C``, ``<prefix>G``."""
    names = Names.of(model)
    printer = _CPrinter()
    n, has_params = model.n, bool(names.parameters)
    comment = ["/*"] + [f" * {line}" for line in header_lines(model, names, source)] + [
        " * M and C are row-major N x N arrays. Only libm is needed.", " */"]
    guard = "".join(ch if ch.isalnum() else "_" for ch in header_name.upper())
    header = comment + [f"#ifndef {guard}", f"#define {guard}", "",
                        f"#define {prefix.upper()}N {n}", ""]
    body = comment + ["#include <math.h>", f'#include "{header_name}"', ""]
    for quantity, inputs in QUANTITIES:
        signature = _c_signature(prefix, quantity, inputs, has_params)
        header.append(signature + ";")
        assignments, outputs = names.block(getattr(model, quantity))
        body += [signature, "{"]
        used = names.used(assignments, outputs)
        body += [f"    const double {name} = {array}[{k}];"
                 for name, array, k in unpacked(inputs, n, len(names.parameters), used)]
        for temp, expr in assignments:
            body.append(f"    const double {temp} = {printer.doprint(expr)};")
        for i in range(outputs.rows):
            for j in range(outputs.cols):
                body.append(f"    {quantity}[{i * outputs.cols + j}] = "
                            f"{printer.doprint(outputs[i, j])};")
        body += ["}", ""]
    header += ["", f"#endif /* {guard} */"]
    return "\n".join(body), "\n".join(header) + "\n"


def c_single_file(model: CSEModel, prefix: str = "robodyn_", source: str = "an exercise") -> str:
    """One self-contained C translation unit: the header's declarations, then the code."""
    code, header = c_sources(model, "robodyn.h", prefix, source)
    code = code.replace('#include "robodyn.h"\n', "")
    declarations = [line for line in header.splitlines()
                    if line.startswith(("void ", "#define"))]
    return code.replace("#include <math.h>\n", "#include <math.h>\n\n"
                        + "\n".join(declarations) + "\n", 1)


def standalone(model: CSEModel, prefix: str, source: str) -> str:
    """The declarations and the code as one text (:func:`c_single_file`)."""
    return c_single_file(model, prefix, source)


def files(model: CSEModel, output: Path, prefix: str, source: str) -> dict[Path, str]:
    """{path: text} to write for ``-o output``: the header (``output`` with suffix .h) first,
    then the source that includes it."""
    header = output.with_suffix(".h")
    code, header_text = c_sources(model, header.name, prefix, source)
    return {header: header_text, output: code}
