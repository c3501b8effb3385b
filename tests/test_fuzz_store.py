"""Store corruption fuzz (issue 24): hypothesis corrupts a finished study's files in
random ways (deletions, truncations, random bytes or JSON, edited, removed or added
fields, perturbed numbers, flipped bytes, files copied, swapped or renamed, the manifest
deleted, files reformatted), then the study runs again on that store.

The truth it is checked against is independent of the store's own checks: the table
must equal the clean run's (every column but wall_time, exactly), and the files that may
be used are exactly those whose content (as JSON values) is still what the study wrote
under that name; every other case file is counted in df.attrs["invalid"] and its case
computed again. A bounded budget (a few seconds)."""

import json
import pathlib
import shutil
import tempfile
import warnings

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import modalcpp as mc
import store_helpers as s

KEYS = ["format", "study", "case", "index", "params", "status", "error", "wall_time",
        "metrics", "checksum"]
METRICS = ["peak_force", "peak_time", "min_force", "contact_loss_time", "p2_force"]

json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-10**6, 10**6) | st.floats() |
    st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner,
                                                                max_size=3),
    max_leaves=6)
index = st.integers(0, s.TOTAL - 1)


@pytest.fixture(scope="module")
def pristine():
    d = pathlib.Path(tempfile.mkdtemp(prefix="modalcpp-fuzz-store-"))
    df = s.run(d / "st")
    assert df.attrs["computed"] == s.TOTAL and (df.status == "ok").all()
    texts = {p.name: p.read_text() for p in s.case_files(d / "st")}
    yield d / "st", df, texts
    shutil.rmtree(d)


def _name(i):
    return f"{i:06d}.json"


def _edit_json(path, change):
    try:
        rec = json.loads(path.read_text())
    except (OSError, ValueError):
        return
    if isinstance(rec, dict):
        change(rec)
        path.write_text(json.dumps(rec))


def _set_metric(rec, name, value):
    if isinstance(rec.get("metrics"), dict):
        rec["metrics"][name] = value


def _scale_metric(rec, name, factor):
    m = rec.get("metrics")
    if isinstance(m, dict) and isinstance(m.get(name), float):
        m[name] = m[name] * factor


def _flip(path, pos, byte):
    data = bytearray(path.read_bytes())
    if data:
        data[pos % len(data)] = byte
        path.write_bytes(bytes(data))


def _swap(a, b):
    if a.exists() and b.exists() and a != b:
        tmp = a.with_suffix(".swap")
        a.rename(tmp)
        b.rename(a)
        tmp.rename(b)


def _reformat(path):
    try:
        path.write_text(json.dumps(json.loads(path.read_text()), indent=2))
    except (OSError, ValueError):
        pass


def _copy(a, b):
    if a.exists() and a != b:
        shutil.copy(a, b)


def _at(i):
    return lambda store: store / "cases" / _name(i)


def _on(i, f, *args):
    """A corruption applying ``f(path, *args)`` to case file i when it exists."""
    def apply(store):
        path = store / "cases" / _name(i)
        if path.exists():
            f(path, *args)
    return apply


#: One corruption: a function of the store directory that applies it.
CORRUPTION = st.one_of(
    st.builds(lambda i: lambda store: _at(i)(store).unlink(missing_ok=True), index),
    st.builds(lambda i, k: _on(i, lambda p: p.write_text(p.read_text()[:k])), index,
              st.integers(0, 400)),
    st.builds(lambda i, b: lambda store: _at(i)(store).write_bytes(b), index,
              st.binary(max_size=40)),
    st.builds(lambda i, v: lambda store: _at(i)(store).write_text(json.dumps(v)), index,
              json_values),
    st.builds(lambda i, k, v: _on(i, _edit_json, lambda r: r.__setitem__(k, v)), index,
              st.sampled_from(KEYS + ["x"]), json_values),
    st.builds(lambda i, k: _on(i, _edit_json, lambda r: r.pop(k, None)), index,
              st.sampled_from(KEYS)),
    st.builds(lambda i, k, v: _on(i, _edit_json, lambda r: _set_metric(r, k, v)), index,
              st.sampled_from(METRICS + ["x"]), json_values),
    st.builds(lambda i, k, f: _on(i, _edit_json, lambda r: _scale_metric(r, k, f)), index,
              st.sampled_from(METRICS), st.sampled_from([1.0 + 2.0**-52, 0.999, 2.0, -1.0, 1.0])),
    st.builds(lambda i, pos, byte: _on(i, _flip, pos, byte), index, st.integers(0, 10**4),
              st.integers(0, 255)),
    st.builds(lambda i, j: lambda store: _copy(_at(j)(store), _at(i)(store)), index, index),
    st.builds(lambda i, j: lambda store: _swap(_at(i)(store), _at(j)(store)), index, index),
    st.builds(lambda i, n: lambda store: _copy(_at(i)(store), store / "cases" / n), index,
              st.sampled_from(["000099.json", "0000001.json", "123456.json"])),
    st.just(lambda store: (store / "manifest.json").unlink(missing_ok=True)),
    st.builds(lambda i: _on(i, _reformat), index),
)


def expected_counts(cases: pathlib.Path, texts: dict) -> tuple[int, int]:
    """(computed, invalid) by the independent rule: a case file is usable exactly when it
    holds what the study wrote under that name, as JSON values."""
    usable, invalid = 0, 0
    for p in cases.iterdir():
        if not p.name.endswith(".json") or not p.name[:-5].isdigit():
            continue
        try:
            same = p.name in texts and (json.loads(p.read_bytes().decode()) ==
                                        json.loads(texts[p.name]))
        except (OSError, ValueError):
            same = False
        usable += same
        invalid += not same
    return s.TOTAL - usable, invalid


@settings(max_examples=100, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(data=st.data())
def test_a_corrupted_store_gives_the_clean_table(pristine, data):
    source, clean, texts = pristine
    with tempfile.TemporaryDirectory() as tmp:
        store = pathlib.Path(tmp) / "st"
        shutil.copytree(source, store)
        for apply in data.draw(st.lists(CORRUPTION, min_size=1, max_size=5),
                               label="corruptions"):
            apply(store)
        computed, invalid = expected_counts(store / "cases", texts)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            df = s.run(store)
        assert [w for w in caught if not issubclass(w.category, mc.StoreWarning)] == []
        s.same_table(df, clean)
        assert df.attrs == {"computed": computed, "invalid": invalid, "unsaved": 0}
        assert len(caught) == (invalid > 0)
        # the store is whole again: only the files outside the grid are still refused
        outside = sum(p.name[:-5].isdigit() and p.name not in texts
                      for p in (store / "cases").glob("*.json"))
        with warnings.catch_warnings(record=True):
            warnings.simplefilter("always")
            again = s.run(store)
        assert again.attrs == {"computed": 0, "invalid": outside, "unsaved": 0}
