"""The Unit 05 HTML in headless Chromium: no MathML errors, every exercise drawn.

One page load dumps the DOM, with a probe of each exercise's box (the page's
Content-Security-Policy forbids scripts, so the probe copy drops it), and screenshots the
whole page, cut into one PNG per exercise. With ROBODYN_UPDATE_GOLDEN=1
the PNGs are written to tests/golden/html/ at full size, to be looked at; otherwise the shot
is taken at half size (the page is ~49 000 px tall: a quarter of the pixels, a few seconds
less). The test asserts the DOM and that every exercise's screenshot has ink (the math and
text drew), never pixel equality (fonts differ between machines).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solution_cache import cached_solve
from robodyn.templates.rendering import render_document

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "html"
WIDTH, HEIGHT = 1000, 52000     # the window: taller than the page, so one shot holds it
UPDATE = os.environ.get("ROBODYN_UPDATE_GOLDEN") == "1"
SCALE = 1 if UPDATE else 0.5

pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed")

_PROBE = """<script>
window.addEventListener('load', () => {
  const boxes = [...document.querySelectorAll('section.exercise')].map(s => {
    const r = s.getBoundingClientRect();
    return s.id + ':' + Math.round(r.top + scrollY) + ':' + Math.ceil(r.height); });
  const out = document.createElement('pre'); out.id = 'probe';
  out.textContent = 'HEIGHT=' + Math.ceil(document.documentElement.scrollHeight) +
                    ' BOXES=' + boxes.join(',');
  document.body.appendChild(out);
});
</script>"""


def _chromium(*args: str) -> str:
    with tempfile.TemporaryDirectory() as profile:
        return subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", f"--user-data-dir={profile}", "--hide-scrollbars",
             *args],
            capture_output=True, text=True, timeout=120, check=True).stdout


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    files = sorted(p for p in UNIT.glob("u05-e*.yaml"))
    solutions = [cached_solve(load_exercise(file)) for file in files]
    folder = tmp_path_factory.mktemp("html")
    html = render_document(solutions, "html", "es", title="Unidad 05", out=folder / "u05.html")
    return Path(html), [s.exercise.id for s in solutions]


@pytest.fixture(scope="module")
def loaded(page):
    """The DOM after load and the screenshot of the page (its path)."""
    path, _ = page
    html = re.sub(r'<meta http-equiv="Content-Security-Policy"[^>]*>', "",
                  path.read_text(encoding="utf-8"))
    probe = path.with_name("probe.html")
    probe.write_text(html.replace("</body>", _PROBE + "</body>"), encoding="utf-8")
    shot = path.with_name("page.png")
    dom = _chromium(f"--window-size={WIDTH},{HEIGHT}", f"--force-device-scale-factor={SCALE}",
                    f"--screenshot={shot}", "--dump-dom", probe.as_uri())
    return dom, shot


@pytest.fixture(scope="module")
def dom(loaded):
    return loaded[0]


def _boxes(dom: str) -> tuple[int, dict[str, tuple[int, int]]]:
    match = re.search(r"HEIGHT=(\d+) BOXES=([^<\s]*)", dom)
    assert match, dom[-2000:]
    boxes = {}
    for entry in match.group(2).split(","):
        anchor, top, height = entry.rsplit(":", 2)
        boxes[anchor] = (int(top), int(height))
    return int(match.group(1)), boxes


def test_the_browser_finds_no_mathml_error(page, dom):
    path, _ = page
    assert "<merror" not in dom
    assert dom.count("<math") == path.read_text(encoding="utf-8").count("<math") > 100


def test_each_exercise_is_a_section_of_its_own(page, dom):
    _, ids = page
    _, boxes = _boxes(dom)
    assert list(boxes) == [f"ex-{exercise_id}" for exercise_id in ids]
    assert all(height > 100 for _, height in boxes.values())


def test_each_exercise_screenshot_has_ink(loaded):
    from PIL import Image, ImageOps

    dom, shot = loaded
    height, boxes = _boxes(dom)
    assert height <= HEIGHT, "the page outgrew the window: raise HEIGHT"
    image = Image.open(shot).convert("L")
    if UPDATE:
        GOLDEN.mkdir(parents=True, exist_ok=True)
    for anchor, (top, box_height) in boxes.items():
        top, bottom = round(top * SCALE), round((top + box_height) * SCALE)
        assert bottom <= image.height, anchor
        part = image.crop((0, top, image.width, bottom))
        dark = sum(ImageOps.invert(part).point(lambda v: 255 if v > 128 else 0).histogram()[255:])
        # text and math cover far more than a blank or a mostly empty screenshot
        assert dark > 0.002 * part.width * part.height, anchor
        if UPDATE:
            part.save(GOLDEN / f"{anchor.removeprefix('ex-')}.png", optimize=True)
