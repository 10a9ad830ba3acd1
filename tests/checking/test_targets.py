"""Item paths -> key values: whole results, 1-based entries, the list of known items."""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.checking.targets import known_items, resolve


def test_item_paths_resolve_whole_results_and_one_based_entries(unit_keys):
    keys = unit_keys
    key = keys["u05-e10"]
    assert resolve(key, "M").value == key.results["M"]
    assert resolve(key, "M.1.2").value == key.results["M"][0, 1]
    assert resolve(key, "tau.3").value == key.results["tau"][2]
    assert resolve(key, "M.0.1") is None and resolve(key, "tau.4") is None and resolve(key, "M.1") is None
    cone = keys["u05-e09"]
    assert resolve(cone, "inertia.1.3.3").value == cone.results["inertia"]["1"][2, 2]
    assert resolve(cone, "numeric.inertia.1.1.1").quantity == "inertia"


def test_known_items_list_the_contract_paths_first(unit_keys):
    items = known_items(unit_keys["u05-e10"])
    assert {"tau", "M", "C", "G"} <= set(items)
    contract = [n for n, p in enumerate(items) if p.split(".")[0] in ("tau", "M", "C", "G", "numeric")]
    extras = [n for n, p in enumerate(items) if p.split(".")[0] not in
              ("mass", "center_of_mass", "inertia_com", "inertia", "tau", "M", "C", "G",
               "kinetic_energy", "potential_energy", "numeric")]
    assert not extras or max(contract) < min(extras)


def test_a_small_key_resolves_vectors_and_refuses_what_it_does_not_have():
    m = sp.Symbol("m", positive=True)
    key = AnswerKey("e1", "body", {"m": m}, {"center_of_mass": sp.ImmutableMatrix([0, 0, m]),
                                             "flag": True}, {"mass": sp.Integer(3)}, {})
    assert resolve(key, "center_of_mass.3").value == m and resolve(key, "center_of_mass.3").entry == (3,)
    assert resolve(key, "numeric.mass").numeric and resolve(key, "numeric.mass").quantity == "mass"
    assert resolve(key, "flag") is None and resolve(key, "center_of_mass.x") is None
    assert known_items(key) == ["center_of_mass", "numeric.mass"]
