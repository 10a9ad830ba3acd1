"""HTML output: one self-contained file whose MathML renders in a headless browser."""

import re
import shutil
import subprocess
import tempfile

import pytest

from support.render_fixtures import concept_solution, prism_solution, prr_solution
from robodyn.templates.rendering import render_document

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def _document() -> str:
    return render_document([prism_solution(), prr_solution(), concept_solution("Tensor")],
                           "html", "es", title="Unidad 05")


def test_html_is_self_contained_with_mathml_and_an_embedded_figure():
    html = _document()
    assert html.count("<math") > 10
    assert not re.search(r"(src|href)=\"(https?:)?//", html)      # no network resources
    assert "<script" not in html
    assert 'src="data:image/svg+xml;base64,' in html            # robot and prism figures
    assert html.index("Ejercicio 8") < html.index("Ejercicio 10") < html.index("Ejercicio 2.")


# Writes the size of every <math> element into the DOM, so --dump-dom shows it.
_PROBE = """<script>
window.addEventListener('load', () => {
  const sizes = [...document.querySelectorAll('math')].map(m => {
    const r = m.getBoundingClientRect(); return r.width + 'x' + r.height; });
  const out = document.createElement('pre'); out.id = 'probe';
  out.textContent = 'MATHCOUNT=' + sizes.length + ' SIZES=' + sizes.join(',');
  document.body.appendChild(out);
});
</script>"""


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed")
def test_math_renders_with_nonzero_size_in_headless_chromium(tmp_path):
    # The page's Content-Security-Policy forbids scripts; the probe copy drops it.
    html = re.sub(r'<meta http-equiv="Content-Security-Policy"[^>]*>', "", _document())
    page = tmp_path / "page.html"
    page.write_text(html.replace("</body>", _PROBE + "</body>"), encoding="utf-8")
    with tempfile.TemporaryDirectory() as profile:
        dom = subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", f"--user-data-dir={profile}", "--virtual-time-budget=5000",
             "--dump-dom", page.as_uri()],
            capture_output=True, text=True, timeout=120).stdout
    match = re.search(r"MATHCOUNT=(\d+) SIZES=([\d.x,]*)", dom)
    assert match, dom[-2000:]
    count, sizes = int(match.group(1)), match.group(2).split(",")
    assert count == html.count("<math")
    areas = [float(w) * float(h) for w, h in (s.split("x") for s in sizes)]
    assert all(area > 0 for area in areas)
    # a displayed 3x3 matrix chain is taller than one line of text
    assert max(float(s.split("x")[1]) for s in sizes) > 60
