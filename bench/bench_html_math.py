"""LaTeX -> MathML for the HTML format: robodyn's pipeline against its peers, one run.

Converters, each on the constructs robodyn's documents use (transposed matrices, nested
matrices, accents, integrals with limits, aligned rows, a DH table with rules, stretchy
fences, bold Greek vectors):
- robodyn: latex2mathml + :mod:`robodyn.templates.mathml_core` (what ``render --format
  html`` writes; pure Python);
- latex2mathml alone (what robodyn wrote before the MathML Core rewrite);
- temml and KaTeX (``output: "mathml"``) in node, when ``--node-modules DIR`` holds them
  (``npm install temml katex`` in any folder). Bench only: robodyn never runs node.

Prints a table of conversion time per construct (median of ``--repeat`` runs, in process
for the Python converters, inside one node process for the JS ones). ``--page FILE``
writes one HTML page per converter (``FILE-<converter>.html``) with every construct, to be
looked at in a browser: ``chromium --headless --screenshot``. The verdicts from those
screenshots are recorded in docs/notation.md ("Mathematics in the browser").
Run: ``python bench/bench_html_math.py [--node-modules DIR] [--page /tmp/math]``.
"""

from __future__ import annotations

import argparse
import html
import json
import shutil
import statistics
import subprocess
import time
from pathlib import Path

# (name, display rows): a single row, or an aligned chain's rows (split at "&").
CONSTRUCTS = [
    ("transposed matrix", [r"\boldsymbol{\omega}_{1}^{1} = \begin{pmatrix}1 & 0 & 0\\0 & 1 & 0"
                           r"\\0 & 0 & 1\end{pmatrix}^{T} \boldsymbol{\omega}_{0}^{0}"]),
    ("transposed symbol", [r"\left(R_{1}^{0}\right)^{T} = R_{0}^{1}"]),
    ("nested matrices", [r"\begin{pmatrix}\begin{pmatrix}a\\b\end{pmatrix} & \mathbf{0}\\"
                         r"\mathbf{0}^{T} & \begin{pmatrix}c & d\end{pmatrix}\end{pmatrix}"]),
    ("accents", [r"\dot{q}_{2} + \ddot{\theta}_{3} + \dot{\boldsymbol{\omega}}_{1}^{1}"]),
    ("integral with limits", [r"m = \int\limits_{0}^{h} \int\limits_{0}^{2 \pi} \rho \, d\varphi"
                              r" \, dz = \int_{V} \rho \, dV"]),
    ("aligned rows", [r"\tau_{1} &= m_{1} \ddot{d}_{1} + g", r"&= \frac{1}{2} m L^{2}",
                      r"&\quad + m_{3} L_{3} s_{2} \ddot{\theta}_{2}"]),
    ("DH table", [r"\begin{array}{c|cccc} i & \alpha_{i-1} & a_{i-1} & d_{i} & \theta_{i} \\"
                  r" \hline 1 & 0 & L_{1} & d_{1} & 0 \\ 2 & -90^{\circ} & 0 & L_{2} & \theta_{2}"
                  r" \end{array}"]),
    ("stretchy fences", [r"I = \left(z - h\right)^{2} + \left(\frac{a}{2}\right)^{2}"]),
    ("bold Greek", [r"\boldsymbol{\omega}_{2}^{2} = R_{1}^{2} \boldsymbol{\omega}_{1}^{1}"
                    r" + \dot{\theta}_{2} \mathbf{z}_{2}^{2}"]),
]

_NODE_SCRIPT = r"""
const [dir, repeat] = [process.argv[1], Number(process.argv[2])];
const temml = require(dir + '/temml/dist/temml.cjs'), katex = require(dir + '/katex');
const items = JSON.parse(require('fs').readFileSync(0, 'utf8'));
const run = {
  temml: tex => temml.renderToString(tex, {displayMode: true, throwOnError: false}),
  katex: tex => katex.renderToString(tex, {displayMode: true, output: 'mathml',
                                           throwOnError: false}),
};
const out = {};
for (const [name, convert] of Object.entries(run)) {
  out[name] = items.map(tex => {
    const times = [];
    let mathml = '';
    for (let k = 0; k < repeat; k++) {
      const start = process.hrtime.bigint(); mathml = convert(tex);
      times.push(Number(process.hrtime.bigint() - start) / 1e6);
    }
    times.sort((a, b) => a - b);
    return {mathml, ms: times[Math.floor(times.length / 2)]};
  });
}
process.stdout.write(JSON.stringify(out));
"""


def _aligned(rows: list[str]) -> str:
    """One LaTeX source for the JS converters, which read ``aligned`` themselves."""
    if len(rows) == 1:
        return rows[0]
    return r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"


def _timed(convert, rows, repeat: int) -> tuple[str, float]:
    times, mathml = [], ""
    for _ in range(repeat):
        start = time.perf_counter()
        mathml = convert(rows)
        times.append((time.perf_counter() - start) * 1000)
    return mathml, statistics.median(times)


def python_converters() -> dict:
    from latex2mathml.converter import convert

    from robodyn.templates.html_math import rows_mathml

    def robodyn(rows):
        return rows_mathml(rows if len(rows) > 1 else ["&" + rows[0]])

    def plain(rows):
        try:
            return convert(_aligned(rows), display="block")
        except Exception as error:   # noqa: BLE001 - a construct it cannot read is a result
            return f"<merror><mtext>{html.escape(repr(error))}</mtext></merror>"
    return {"robodyn": robodyn, "latex2mathml": plain}


def node_results(node_modules: Path, repeat: int) -> dict:
    node = shutil.which("node")
    if node is None:
        raise SystemExit("node is not installed")
    items = [_aligned(rows) for _, rows in CONSTRUCTS]
    done = subprocess.run([node, "-e", _NODE_SCRIPT, str(node_modules), str(repeat)],
                          input=json.dumps(items), capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def write_pages(prefix: Path, results: dict) -> None:
    style = (Path(__file__).resolve().parents[1] / "templates" / "html" / "style.css").read_text()
    for converter, outputs in results.items():
        rows = "\n".join(f"<tr><th>{html.escape(name)}</th><td class=\"equation\">{mathml}</td></tr>"
                         for (name, _), (mathml, _) in zip(CONSTRUCTS, outputs))
        page = (f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><style>{style}"
                "table.cmp td, table.cmp th { border-bottom: 1px solid #ddd; padding: 0.3em; }"
                f"</style></head><body><h1>{converter}</h1><table class=\"cmp\">{rows}</table>"
                "</body></html>")
        Path(f"{prefix}-{converter}.html").write_text(page, encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--node-modules", type=Path, help="a folder with temml and katex")
    parser.add_argument("--repeat", type=int, default=21)
    parser.add_argument("--page", type=Path, help="write FILE-<converter>.html pages")
    args = parser.parse_args()
    results = {name: [_timed(convert, rows, args.repeat) for _, rows in CONSTRUCTS]
               for name, convert in python_converters().items()}
    if args.node_modules:
        for name, outputs in node_results(args.node_modules, args.repeat).items():
            results[name] = [(item["mathml"], item["ms"]) for item in outputs]
    names = list(results)
    print(f"{'construct (ms per conversion, median)':<38}" + "".join(f"{n:>14}" for n in names))
    for index, (construct, _) in enumerate(CONSTRUCTS):
        print(f"{construct:<38}" + "".join(f"{results[n][index][1]:>14.3f}" for n in names))
    print(f"{'total':<38}" + "".join(f"{sum(t for _, t in results[n]):>14.3f}" for n in names))
    if args.page:
        write_pages(args.page, results)
        print(f"pages: {args.page}-<converter>.html for {', '.join(names)}")


if __name__ == "__main__":
    main()
