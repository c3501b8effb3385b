"""Case files that parse but are wrong (issue 24, item 5) are never used and never crash the
sweep: each manipulation below gives the clean table, the case computed again, the count
in df.attrs["invalid"] and a StoreWarning naming the store and the file; the next run
finds the store whole again.

"edited" changes a file by hand (its checksum no longer matches); "forged" also rewrites
the checksum, so that only the schema check can refuse the file."""

import importlib
import json
import re
import shutil

import pytest

import modalcpp as mc
import store_helpers as s
from modalcpp import study_store

DEFAULT_METRICS = tuple(importlib.import_module("modalcpp.sweep").DEFAULT_METRICS)


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    d = tmp_path_factory.mktemp("clean") / "store"
    df = s.run(d)
    assert df.attrs == {"computed": s.TOTAL, "invalid": 0, "unsaved": 0}
    assert (df.status == "ok").all()
    return d, df


@pytest.fixture
def store(clean, tmp_path):
    d = tmp_path / "store"
    shutil.copytree(clean[0], d)
    return d


def write_json(path, value):
    path.write_text(json.dumps(value))


def forge(path, **changes):
    """Change fields and recompute the checksum (a file only the schema can refuse)."""
    rec = s.read(path)
    rec.update(changes)
    body = {k: v for k, v in rec.items() if k != "checksum"}
    rec["checksum"] = study_store.digest(body)
    write_json(path, rec)


def edit(path, change):
    rec = s.read(path)
    change(rec)
    write_json(path, rec)


def without(key):
    return lambda rec: rec.pop(key)


def set_metric(name, value):
    return lambda rec: rec["metrics"].__setitem__(name, value)


def set_field(name, value):
    return lambda rec: rec.__setitem__(name, value)


def other_study_file(tmp_path, index):
    other = tmp_path / "other"
    s.run(other, t_end=2 * s.T_END)
    return other / "cases" / f"{index:06d}.json"


# name -> manipulation of case file 1 (index 1 of the grid)
MANIPULATIONS = {
    "list": lambda p, t: write_json(p, [1, 2, 3]),
    "null": lambda p, t: write_json(p, None),
    "number": lambda p, t: write_json(p, 3.5),
    "empty file": lambda p, t: p.write_text(""),
    "truncated": lambda p, t: p.write_text(p.read_text()[:57]),
    "not UTF-8": lambda p, t: p.write_bytes(b"\xff\xfe{\x00"),
    "missing status": lambda p, t: edit(p, without("status")),
    "missing metrics": lambda p, t: edit(p, without("metrics")),
    "missing checksum": lambda p, t: edit(p, without("checksum")),
    "extra key": lambda p, t: edit(p, set_field("note", "mine")),
    "edited peak": lambda p, t: edit(p, set_metric("peak_force", 1.0)),
    "edited peak_force 'big'": lambda p, t: edit(p, set_metric("peak_force", "big")),
    "edited status 5": lambda p, t: edit(p, set_field("status", 5)),
    "edited metrics {}": lambda p, t: edit(p, set_field("metrics", {})),
    "forged peak_force 'big'": lambda p, t: forge(p, metrics={
        **s.read(p)["metrics"], "peak_force": "big"}),
    "forged peak_force true": lambda p, t: forge(p, metrics={
        **s.read(p)["metrics"], "peak_force": True}),
    "forged peak_force null": lambda p, t: forge(p, metrics={
        **s.read(p)["metrics"], "peak_force": None}),
    "forged status 5": lambda p, t: forge(p, status=5),
    "forged status 'done'": lambda p, t: forge(p, status="done"),
    "forged metrics {}": lambda p, t: forge(p, metrics={}),
    "forged metrics list": lambda p, t: forge(p, metrics=[1.0]),
    "forged metric missing": lambda p, t: forge(p, metrics={
        k: v for k, v in s.read(p)["metrics"].items() if k != "p2_force"}),
    "forged unknown metric": lambda p, t: forge(p, metrics={
        **s.read(p)["metrics"], "extra": 1.0}),
    "forged failed with metrics": lambda p, t: forge(p, status="failed", error="X: y"),
    "forged ok with an error": lambda p, t: forge(p, error="ValueError: no"),
    "forged failed without error": lambda p, t: forge(p, status="failed", error="",
                                                     metrics={}),
    "forged wall_time -1": lambda p, t: forge(p, wall_time=-1.0),
    "forged wall_time '0.1'": lambda p, t: forge(p, wall_time="0.1"),
    "forged index true": lambda p, t: forge(p, index=True),
    "forged index 2": lambda p, t: forge(p, index=2),
    "forged params": lambda p, t: forge(p, params={"speed_kmh": 80.0, "angle_mrad": 40.0}),
    "forged case key": lambda p, t: forge(p, case="0" * 64),
    "forged study": lambda p, t: forge(p, study="0" * 64),
    "forged format": lambda p, t: forge(p, format="modalcpp-study-1"),
    "old format (study-1)": lambda p, t: write_json(p, {
        "index": 1, "params": s.read(p)["params"], "metrics": s.read(p)["metrics"],
        "status": "ok", "error": "", "wall_time": 0.1}),
    "another case's file": lambda p, t: shutil.copy(p.with_name("000004.json"), p),
    "another study's file": lambda p, t: shutil.copy(other_study_file(t, 1), p),
}


@pytest.mark.parametrize("name", list(MANIPULATIONS))
def test_a_wrong_case_file_is_computed_again_with_a_warning(name, store, clean, tmp_path):
    path = store / "cases" / "000001.json"
    MANIPULATIONS[name](path, tmp_path)
    cases_dir = re.escape(str(store / "cases"))
    with pytest.warns(mc.StoreWarning,
                      match=rf"^store: 1 case file\(s\) in {cases_dir} not used .*000001\.json"):
        df = s.run(store)
    assert df.attrs == {"computed": 1, "invalid": 1, "unsaved": 0}
    s.same_table(df, clean[1])
    # the case was written again: the next run finds all of them valid
    assert study_store.case_problem(
        s.read(path), index=1, params=s.read(path)["params"],
        study=s.read(store / "manifest.json")["fingerprint"],
        metrics=DEFAULT_METRICS) is None
    again = s.run(store)
    assert again.attrs == {"computed": 0, "invalid": 0, "unsaved": 0}
    s.same_table(again, clean[1])


def test_the_warning_counts_every_file_and_names_the_first_few(store, clean):
    for p in s.case_files(store):
        write_json(p, None)
    with pytest.warns(mc.StoreWarning, match=r"^store: 6 case file\(s\) .*; and 1 more$"):
        df = s.run(store)
    assert df.attrs["computed"] == 6 and df.attrs["invalid"] == 6
    s.same_table(df, clean[1])


def test_files_outside_the_grid_are_counted_but_computed_nothing(store, clean):
    shutil.copy(store / "cases" / "000001.json", store / "cases" / "000099.json")
    shutil.copy(store / "cases" / "000002.json", store / "cases" / "0000002.json")
    (store / "cases" / "notes.txt").write_text("mine")
    (store / "cases" / "README.json").write_text("mine")  # not a case name: ignored
    with pytest.warns(mc.StoreWarning, match=r"^store: 2 case file\(s\) .*0000002\.json: not "
                                             r"the name of a case.*000099\.json"):
        df = s.run(store)
    assert df.attrs == {"computed": 0, "invalid": 2, "unsaved": 0}
    s.same_table(df, clean[1])
    assert (store / "cases" / "notes.txt").read_text() == "mine"


def test_a_directory_in_place_of_a_case_file(store, clean):
    path = store / "cases" / "000003.json"
    path.unlink()
    path.mkdir()
    with pytest.warns(mc.StoreWarning) as caught:
        df = s.run(store)
    messages = [str(w.message) for w in caught]
    assert len(messages) == 2, messages
    assert re.match(r"^store: 1 case file\(s\) .* 000003\.json: unreadable: IsADirectoryError",
                    messages[0])
    assert re.match(rf"^store: 1 result\(s\) could not be written to {re.escape(str(store))} "
                    r"\(IsADirectoryError: .*they are in the returned table only", messages[1])
    assert df.attrs == {"computed": 1, "invalid": 1, "unsaved": 1}
    s.same_table(df, clean[1])


def test_reformatting_a_file_keeps_it_valid(store, clean):
    # the checksum is of the content (canonical JSON), not of the bytes
    for p in s.case_files(store):
        p.write_text(json.dumps(s.read(p), indent=4))
    df = s.run(store)
    assert df.attrs == {"computed": 0, "invalid": 0, "unsaved": 0}
    s.same_table(df, clean[1])


def test_a_forged_checksum_is_trusted_as_documented(store, clean):
    # The checksum detects corruption and edits, it is not a signature: a file rewritten
    # with a valid schema and checksum is used. This pins the documented limit.
    path = store / "cases" / "000001.json"
    forge(path, metrics={**s.read(path)["metrics"], "peak_force": 1.0})
    df = s.run(store)
    assert df.attrs["computed"] == 0 and df.peak_force.iloc[1] == 1.0


def test_failed_cases_round_trip_through_the_schema(tmp_path):
    grid = [{"joint": "bogus"}, {"joint": "none"}]
    first = s.run(tmp_path / "st", grid=grid)
    assert first.status.tolist() == ["failed", "ok"]
    again = s.run(tmp_path / "st", grid=grid)
    assert again.attrs == {"computed": 0, "invalid": 0, "unsaved": 0}
    s.same_table(first, again)


def test_user_metrics_are_part_of_the_schema(tmp_path):
    import sweep_helpers as h

    kw = dict(metrics={"rail": h.max_rail_displacement})
    first = s.run(tmp_path / "st", **kw)
    path = tmp_path / "st" / "cases" / "000000.json"
    forge(path, metrics={k: v for k, v in s.read(path)["metrics"].items() if k != "rail"})
    with pytest.warns(mc.StoreWarning, match=r"000000\.json: metrics .* are not this study's"):
        again = s.run(tmp_path / "st", **kw)
    assert again.attrs["computed"] == 1
    s.same_table(first, again)
