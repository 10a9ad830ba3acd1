"""Result paths -> the worked-solution step that produced them (solvers/checking/departure)."""

from __future__ import annotations

import pickle


def test_entries_point_at_the_step_that_computes_them(unit_keys):
    cone = unit_keys["u05-e09"].departures
    assert (cone["center_of_mass.3"].step, dict(cone["center_of_mass.3"].labels)) == (
        "body.com.integral", {"axis": "z"})
    assert cone["center_of_mass.3"].section == "body.center_of_mass" and not cone["center_of_mass.3"].whole
    assert cone["center_of_mass"].step == "body.com.result"
    # two entries with one value, two steps giving it: matched in order (I_xx, I_yy)
    assert [cone[f"inertia_com.{n}.{n}"].labels["entry"] for n in (1, 2, 3)] == ["xx", "yy", "zz"]
    # a zero entry names the whole result's step, never an unrelated zero
    assert cone["inertia_com.1.3"].step == "body.inertia_com.result" and cone["inertia_com.1.3"].whole
    assert cone["inertia.1"].step == "body.frame.steiner" and cone["inertia.1"].labels["frame"] == "1"
    assert cone["numeric.mass"].step == "body.numeric.mass"


def test_a_robot_s_joint_forces_and_matrices(unit_keys):
    prr = unit_keys["u05-e10"].departures
    assert (prr["tau.1"].step, prr["tau.1"].labels["i"]) == ("ne.inward.tau.prismatic", "1")
    assert prr["tau"].step == "ne.result" and prr["M"].step == "fact.M"
    assert prr["M.1.1"].step == "fact.M" and prr["M.1.1"].value == unit_keys["u05-e10"].results["M"][0, 0]
    assert prr["G.2"].value == unit_keys["u05-e10"].results["G"][1]


def test_departures_pickle_with_the_key(unit_keys):
    key = pickle.loads(pickle.dumps(unit_keys["u05-e10"]))
    assert key.departures["tau.1"] == unit_keys["u05-e10"].departures["tau.1"]
