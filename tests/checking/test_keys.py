"""Answer keys: built once per solved exercise, picklable, with the known wrong tensors."""

from __future__ import annotations

import pickle
import shutil
from pathlib import Path

import pytest

from robodyn.solvers.checking.keys import key_files, load_keys
from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.time_limit import current_stage

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


def test_keys_pickle_for_the_worker_processes(unit_keys):
    keys = unit_keys
    copy = pickle.loads(pickle.dumps(keys))
    assert copy["u05-e10"].results["M"] == keys["u05-e10"].results["M"]


def test_a_robot_key_has_its_joint_variables_and_mdot(unit_keys):
    key = unit_keys["u05-e10"]
    assert [q.name for q in key.q] == ["d1", "theta2", "theta3"]
    assert {q.name for q in key.revolute} == {"theta2", "theta3"}
    assert "theta2_ddot" in key.symbols and key.Mdot.shape == (3, 3)
    assert key.item_points("tau.1") == 1.0


def test_a_body_key_knows_the_wrong_tensors_of_each_frame(unit_keys):
    variants = unit_keys["t-cuboid"].variants
    kinds = [kind for kind, _, _ in variants["inertia.1"]]
    assert kinds[0] == "com_tensor"
    assert {"rotation_transposed", "no_steiner", "steiner_sign"} <= set(kinds)


def test_two_keys_with_one_id_are_an_error(tmp_path):
    for name in ("a.yaml", "b.yaml"):
        shutil.copy(EXERCISES / "u05-e09.yaml", tmp_path / name)
    with pytest.raises(ExerciseError, match="also used by"):
        load_keys([tmp_path])
    assert [p.name for p in key_files([tmp_path])] == ["a.yaml", "b.yaml"]


def test_solving_a_key_is_a_named_stage_of_the_command_time_limit(monkeypatch):
    from robodyn.solvers import solve as solving
    seen = []
    real = solving._dispatch

    def spy(exercise, form):
        seen.append(current_stage())
        return real(exercise, form)

    monkeypatch.setattr(solving, "_dispatch", spy)
    keys = load_keys([EXERCISES / "u05-e09.yaml"], cache=False)   # solved, not read from the cache
    assert seen == ["solving u05-e09"] and set(keys) == {"u05-e09"}
