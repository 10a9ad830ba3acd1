"""Split a PDF that pdfTeX wrote into PDFs of page ranges, in pure Python.

For ``robodyn sheets``: the class is typeset as one document and each student gets their
pages. poppler's ``pdfunite`` copies the fonts once per page (a 3-page sheet carried every
font three times, ~600 KB) and costs a process per student; this copies, for each range,
the objects its pages reach (contents, resources, fonts, figures) once each, byte for byte,
under their own numbers, with a new page tree and catalogue.

It reads only what pdfTeX writes with ``\\pdfobjcompresslevel=0``: one classic
cross-reference table (no object streams, no incremental updates), a page tree whose inner
nodes carry no inherited attributes. Anything else raises :class:`UnsupportedPdf`, and the
caller splits another way.
"""

from __future__ import annotations

import re

__all__ = ["UnsupportedPdf", "PdfPages"]


class UnsupportedPdf(ValueError):
    """The PDF is not of the simple form this splitter reads."""


_STARTXREF = re.compile(rb"startxref\s+(\d+)\s+%%EOF\s*$")
_SUBSECTION = re.compile(rb"(\d+) (\d+)\s*\r?\n")
_ENTRY = re.compile(rb"(\d{10}) (\d{5}) ([nf])")
_STREAM = re.compile(rb">>\s*stream\r?\n")
_REFERENCE = re.compile(rb"(?<![\w.])(\d+) 0 R(?!\w)")
_PAGE = re.compile(rb"/Type\s*/Page(?![A-Za-z])")
_PAGES = re.compile(rb"/Type\s*/Pages(?![A-Za-z])")
_KIDS = re.compile(rb"/Kids\s*\[([^\]]*)\]")
_PARENT = re.compile(rb"/Parent\s+\d+ 0 R")
_ROOT = re.compile(rb"/Root\s+(\d+) 0 R")
_CATALOG_PAGES = re.compile(rb"/Pages\s+(\d+) 0 R")
_INHERITED = re.compile(rb"/(Resources|MediaBox|CropBox|Rotate)(?![A-Za-z])")


class PdfPages:
    """A parsed PDF: its objects' bytes, what each refers to, its pages in order."""

    def __init__(self, data: bytes):
        self.data = data
        xref = _STARTXREF.search(data[-64:])
        if xref is None:
            raise UnsupportedPdf("no startxref at the end")
        start = int(xref.group(1))
        if data[start:start + 4] != b"xref":
            raise UnsupportedPdf("not a classic cross-reference table (object streams?)")
        offsets, trailer = self._table(start)
        if b"/Prev" in trailer or b"/Encrypt" in trailer:
            raise UnsupportedPdf("an updated or encrypted PDF")
        self.header = data[:min(offsets.values())]
        ends = sorted(offsets.values()) + [start]
        following = {offset: ends[i + 1] for i, offset in enumerate(ends[:-1])}
        self.objects: dict[int, bytes] = {}
        self.heads: dict[int, bytes] = {}       # the object without its stream's bytes
        for number, offset in offsets.items():
            body = data[offset:following[offset]]
            if not body.startswith(b"%d 0 obj" % number):
                raise UnsupportedPdf(f"object {number} is not where the table says")
            self.objects[number] = body
            stream = _STREAM.search(body)
            self.heads[number] = body[:stream.start() + 2] if stream else body
        root = _ROOT.search(trailer)
        if root is None:
            raise UnsupportedPdf("no /Root")
        tree = _CATALOG_PAGES.search(self.heads.get(int(root.group(1)), b""))
        if tree is None:
            raise UnsupportedPdf("no page tree")
        self.pages = self._leaves(int(tree.group(1)), set())
        self.tree = {n for n, head in self.heads.items() if _PAGES.search(head) or _PAGE.search(head)}

    def _table(self, start: int) -> tuple[dict[int, int], bytes]:
        offsets: dict[int, int] = {}
        position = start + 4
        while True:
            while self.data[position:position + 1] in (b" ", b"\r", b"\n"):
                position += 1
            if self.data.startswith(b"trailer", position):
                break
            section = _SUBSECTION.match(self.data, position)
            if section is None:
                raise UnsupportedPdf("a malformed cross-reference table")
            first, count = int(section.group(1)), int(section.group(2))
            position = section.end()
            for index in range(count):
                entry = _ENTRY.match(self.data, position)
                if entry is None:
                    raise UnsupportedPdf("a malformed cross-reference entry")
                if entry.group(3) == b"n":
                    if entry.group(2) != b"00000":
                        raise UnsupportedPdf("an object of another generation")
                    offsets[first + index] = int(entry.group(1))
                position += 20
        if not offsets:
            raise UnsupportedPdf("no objects")
        return offsets, self.data[position:]

    def _leaves(self, node: int, seen: set) -> list[int]:
        if node in seen or node not in self.heads:
            raise UnsupportedPdf("a broken page tree")
        seen.add(node)
        head = self.heads[node]
        if _PAGES.search(head):
            if _INHERITED.search(head):
                raise UnsupportedPdf("a page tree with inherited attributes")
            kids = _KIDS.search(head)
            if kids is None:
                raise UnsupportedPdf("a page tree node without /Kids")
            return [page for kid in _REFERENCE.findall(kids.group(1)) for page in self._leaves(int(kid), seen)]
        if _PAGE.search(head):
            return [node]
        raise UnsupportedPdf(f"object {node} in the page tree is not a page")

    def extract(self, first: int, last: int) -> bytes:
        """A PDF of pages ``first``..``last`` (1-based, inclusive)."""
        if not 1 <= first <= last <= len(self.pages):
            raise ValueError(f"pages {first}-{last} of a {len(self.pages)}-page PDF")
        pages = self.pages[first - 1:last]
        kept, todo = set(pages), list(pages)
        while todo:
            number = todo.pop()
            for found in _REFERENCE.findall(self.heads[number]):
                target = int(found)
                # other pages and the page tree are reached only through /Parent, never copied
                if target in self.objects and target not in kept and target not in self.tree:
                    kept.add(target)
                    todo.append(target)
        tree_number = max(self.objects) + 1
        catalog_number = tree_number + 1
        parent = b"/Parent %d 0 R" % tree_number
        bodies = {n: self.objects[n] for n in kept}
        for page in pages:
            bodies[page] = _PARENT.sub(parent, self.objects[page], count=1)
        kids = b" ".join(b"%d 0 R" % page for page in pages)
        bodies[tree_number] = b"%d 0 obj\n<< /Type /Pages /Count %d /Kids [%s] >>\nendobj\n" % (
            tree_number, len(pages), kids)
        bodies[catalog_number] = b"%d 0 obj\n<< /Type /Catalog /Pages %d 0 R >>\nendobj\n" % (
            catalog_number, tree_number)
        return _written(self.header, bodies, catalog_number)


def _written(header: bytes, bodies: dict[int, bytes], root: int) -> bytes:
    """The file: header, objects, a table with one subsection per run of numbers, trailer."""
    out = bytearray(header)
    offsets = {}
    for number in sorted(bodies):
        offsets[number] = len(out)
        out += bodies[number]
        if not bodies[number].endswith(b"\n"):
            out += b"\n"
    table = len(out)
    out += b"xref\n0 1\n0000000000 65535 f \n"
    numbers = sorted(offsets)
    run_start = 0
    for index in range(1, len(numbers) + 1):
        if index == len(numbers) or numbers[index] != numbers[index - 1] + 1:
            run = numbers[run_start:index]
            out += b"%d %d\n" % (run[0], len(run))
            out += b"".join(b"%010d 00000 n \n" % offsets[n] for n in run)
            run_start = index
    out += b"trailer\n<< /Size %d /Root %d 0 R >>\nstartxref\n%d\n%%%%EOF\n" % (numbers[-1] + 1, root, table)
    return bytes(out)
