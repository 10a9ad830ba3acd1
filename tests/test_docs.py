"""The repository documents itself: no tracked file points outside it, and every relative
link of README.md and docs/*.md leads to a file that exists.

A person who clones robodyn sees only the repository, so a reference to a design brief or
to a path on the machine where robodyn was written would be a dead end for them.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path
from urllib.parse import unquote

import pytest

ROOT = Path(__file__).resolve().parents[1]
THIS = Path(__file__).resolve().relative_to(ROOT).as_posix()

# Spelled in pieces so that this file does not contain what it forbids.
FORBIDDEN = ("DESIGN" + ".md", "/wo" + "rk/", "../sha" + "red")

# [text](target) and [text]: target; images ![alt](target) too.
_INLINE_LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
_REFERENCE_LINK = re.compile(r"^\s*\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$", re.M)
_FENCE = re.compile(r"^(```|~~~).*?^\1", re.M | re.S)
_CODE_SPAN = re.compile(r"`[^`\n]*`")


def _tracked_files() -> list[Path]:
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout: the tracked files are unknown")
    listing = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                             check=True).stdout.decode("utf-8")
    return [ROOT / name for name in listing.split("\0") if name]


def _text(path: Path) -> str | None:
    """The file as text, or None for a binary (or missing) file."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    if b"\0" in data[:8192]:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def test_no_tracked_file_points_outside_the_repository():
    offenders = []
    for path in _tracked_files():
        relative = path.relative_to(ROOT).as_posix()
        if relative == THIS:
            continue
        text = _text(path)
        if text is None:
            continue
        for number, line in enumerate(text.splitlines(), start=1):
            for needle in FORBIDDEN:
                if needle in line:
                    offenders.append(f"{relative}:{number}: mentions {needle!r}")
    assert not offenders, "files that point outside the repository:\n" + "\n".join(offenders)


def _markdown_files() -> list[Path]:
    files = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    return [path for path in files if path.exists()]


def _links(text: str) -> list[str]:
    """Link targets outside code blocks and code spans."""
    prose = _CODE_SPAN.sub("", _FENCE.sub("", text))
    return _INLINE_LINK.findall(prose) + _REFERENCE_LINK.findall(prose)


def _is_relative(target: str) -> bool:
    return not (re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith(("#", "/")))


def test_the_docs_exist():
    names = {path.name for path in (ROOT / "docs").glob("*.md")}
    for name in ("README.md", "exercise-format.md", "answers.md", "json-output.md",
                 "export.md", "notation.md", "cli.md", "limits.md"):
        assert name in names, f"docs/{name} is missing"


@pytest.mark.parametrize("path", _markdown_files(), ids=lambda p: p.relative_to(ROOT).as_posix())
def test_relative_links_lead_to_existing_files(path: Path):
    broken = []
    for target in _links(path.read_text(encoding="utf-8")):
        if not _is_relative(target):
            continue
        file_part = unquote(target.split("#", 1)[0].split("?", 1)[0])
        if not file_part:
            continue
        if not (path.parent / file_part).exists():
            broken.append(target)
    assert not broken, f"{path.relative_to(ROOT)} links to missing files: {', '.join(broken)}"


def test_the_link_finder_sees_links():
    """Guard the guard: a link finder that finds nothing would let every dead link pass."""
    sample = "See [the format](docs/exercise-format.md#body) and ![fig](a.png).\n\n[ref]: cli.md\n"
    assert _links(sample) == ["docs/exercise-format.md#body", "a.png", "cli.md"]
    assert _links("`[not](a link)`\n```\n[no](link.md)\n```\n") == []
    assert not _is_relative("https://example.org") and not _is_relative("#anchor")
    assert _links((ROOT / "README.md").read_text(encoding="utf-8")), "README.md should link to docs/"
