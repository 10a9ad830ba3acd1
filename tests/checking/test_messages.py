"""The one message catalog and the one <<name>> filler, as checking and the documents use them."""

from __future__ import annotations

import jinja2
import pytest

from robodyn.templates import blocks, messages


def test_the_catalog_merges_every_domain_of_a_language():
    es = messages.catalog("es")
    assert {"sections", "steps", "notes", "document", "feedback", "verdicts",
            "feedback_document", "check_table"} <= set(es)
    assert es["document"]["exercise"] == "Ejercicio"          # document.yaml, not checking's
    assert es["feedback_document"]["exercise"] == "Ejercicio <<exercise>>"
    assert messages.catalog("en") is messages.catalog("en")  # read once


def test_blocks_reads_the_same_catalog():
    catalog = blocks.catalog("en")
    assert catalog.document is messages.catalog("en")["document"]
    assert catalog.formulas is messages.formulas()


def test_an_unknown_language_is_an_error():
    with pytest.raises(ValueError, match="xx"):
        messages.catalog("xx")


def test_fill_replaces_placeholders_and_refuses_missing_ones():
    assert messages.fill("<<a>> and <<b>>", {"a": 1, "b": "dos"}) == "1 and dos"
    assert messages.fill("no placeholder", {"unused": 3}) == "no placeholder"
    assert messages.fill("<<x>>", {"x": "<<y>>"}) == "<<y>>"           # values are not re-read
    with pytest.raises(jinja2.UndefinedError):
        messages.fill("<<missing>>", {})


def test_blocks_fill_prints_sympy_as_latex_through_the_one_filler():
    import sympy as sp
    assert blocks.fill(r"\{<<frame>>\}: <<m>>", {"frame": "1", "m": sp.Symbol("m_2")}) == r"\{1\}: m_{2}"
