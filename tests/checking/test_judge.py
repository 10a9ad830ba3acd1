"""Judging a parsed symbolic answer: shapes, partial credit, confirmation, Coriolis."""

from __future__ import annotations

import contextlib

import sympy as sp

from robodyn.solvers.checking.judge import as_shape, confirm_all, judge, sampler_for
from robodyn.solvers.checking.results import Settings
from robodyn.solvers.checking.targets import resolve
from robodyn.solvers.expressions.parser import parse_expression


def _judge(keys, item, text):
    key = keys["u05-e10"]
    return judge(key, resolve(key, item), parse_expression(text, key.symbols), Settings())


def test_a_row_vector_counts_for_a_column_and_other_shapes_do_not():
    column = sp.ImmutableMatrix([1, 2, 3])
    assert as_shape(sp.ImmutableMatrix([[1, 2, 3]]), column.shape) == column
    assert as_shape(sp.ImmutableMatrix([[1, 2]]), column.shape) is None
    assert as_shape(sp.Integer(1), column.shape) is None


def test_judge_gives_the_fraction_of_right_considered_entries(unit_keys):
    # G_1 = 0 left zero does not count; G_3 = 0 filled in counts as a wrong entry
    verdict, fraction, diagnoses, notes = _judge(unit_keys, "G", "[0, g*m3*(L3 + l3)*cos(theta2), 1]")
    assert (verdict, round(fraction, 4), notes) == ("partial", 0.5, [])
    assert [(d.kind, d.entry) for d in diagnoses] == [("extra_term", (3,))]
    verdict, fraction, diagnoses, _ = _judge(unit_keys, "G", "[0, 0]")
    assert (verdict, fraction, diagnoses[0].kind) == ("incorrect", 0.0, "shape")


def test_confirm_all_accepts_identities_and_notes_rounded_constants(unit_keys):
    key = unit_keys["u05-e10"]
    sampler = sampler_for(key, Settings())
    t2 = key.symbols["theta2"]
    assert confirm_all([sp.sin(t2) ** 2], [1 - sp.cos(t2) ** 2], sampler, Settings()) == []
    rounded = confirm_all([sp.Float("0.3333333333") * t2], [t2 / 3], sampler, Settings())
    assert [d.kind for d in rounded] == ["within_tolerance"]


def test_the_sampler_of_a_key_is_built_once_per_settings(unit_keys):
    key = unit_keys["u05-e10"]
    assert sampler_for(key, Settings()) is sampler_for(key, Settings())
    assert sampler_for(key, Settings(points=8)).count == 8


def test_a_confirmation_that_runs_out_of_time_keeps_its_note(unit_keys, monkeypatch):
    import robodyn.solvers.checking.judge as judge_module
    from robodyn.solvers import time_limit as limits

    opened = []

    @contextlib.contextmanager
    def recorded(seconds):
        with limits.time_limit(seconds) as limit:
            opened.append(limit)
            yield limit

    def out_of_time(expr):   # the budget runs out during the trig zero test
        raise limits.TimeLimitExceeded(opened[-1])

    monkeypatch.setattr(judge_module, "time_limit", recorded)
    monkeypatch.setattr(judge_module, "vanishes", out_of_time)
    key = unit_keys["u05-e10"]
    t2 = key.symbols["theta2"]
    notes = confirm_all([t2, sp.Float("0.3333333333") * t2], [t2 + 0, t2 / 3],
                        sampler_for(key, Settings()), Settings())
    assert opened[0].expired
    assert [d.kind for d in notes] == ["within_tolerance"]
