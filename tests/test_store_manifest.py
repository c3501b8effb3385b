"""The manifest can no longer let another study's rows in (issue 24, items 3 and 4): a
deleted or replaced manifest, two processes creating one store at once, and a store=
that is not a directory."""

import json
import os
import pathlib
import re
import subprocess
import sys
import time

import pytest

import modalcpp as mc
import store_helpers as s


@pytest.fixture(scope="module")
def reference():
    """Clean tables (no store) at the helpers' t_end and dt, at the other t_end, at dt 2e-5."""
    out = {"base": s.run(None), "t_end": s.run(None, t_end=s.OTHER_T_END),
           "dt": s.run(None, dt=2e-5)}
    metrics = ["peak_force", "peak_time", "min_force", "contact_loss_time", "p2_force"]
    for k in ("t_end", "dt"):  # distinct studies: every row of one is wrong for the other
        assert (out[k][metrics] != out["base"][metrics]).any(axis=1).all(), k
    assert out["base"].peak_force.nunique() == s.TOTAL
    return out


@pytest.mark.parametrize("change", ["t_end", "dt"])
def test_a_deleted_manifest_does_not_let_another_study_reuse_the_rows(tmp_path, reference,
                                                                     change):
    # reproducer 3: run, delete the manifest, run with another t_end (or dt)
    store = tmp_path / "st"
    s.run(store)
    (store / "manifest.json").unlink()
    kw = {"t_end": s.OTHER_T_END} if change == "t_end" else {"dt": 2e-5}
    with pytest.warns(mc.StoreWarning, match=r"^store: 6 case file\(s\) .* written by another "
                                             r"study \(fingerprint differs\)"):
        df = s.run(store, **kw)
    assert df.attrs == {"computed": 6, "invalid": 6, "unsaved": 0}
    s.same_table(df, reference[change])
    manifest = s.read(store / "manifest.json")
    assert (manifest["t_end"], manifest["simulate_options"]["dt"]) == (
        kw.get("t_end", s.T_END), kw.get("dt", s.DT))
    # and the first study, run again here, is refused by the new manifest
    with pytest.raises(ValueError, match=r"^store: .* holds a different study"):
        s.run(store)


def test_a_deleted_manifest_of_the_same_study_is_written_again_and_the_rows_kept(tmp_path,
                                                                               reference):
    store = tmp_path / "st"
    first = s.run(store)
    (store / "manifest.json").unlink()
    df = s.run(store)
    assert df.attrs == {"computed": 0, "invalid": 0, "unsaved": 0}
    s.same_table(df, reference["base"])
    s.same_table(df, first)


def test_another_studys_manifest_copied_in_is_refused_and_its_rows_never_used(tmp_path,
                                                                            reference):
    a, b = tmp_path / "a", tmp_path / "b"
    s.run(a)
    s.run(b, t_end=s.OTHER_T_END)
    # the manifest of b put into a: the study of b (the other t_end) is accepted by the
    # manifest, but every row of a carries a's fingerprint
    (a / "manifest.json").write_bytes((b / "manifest.json").read_bytes())
    with pytest.warns(mc.StoreWarning, match=r"^store: 6 case file\(s\)"):
        df = s.run(a, t_end=s.OTHER_T_END)
    assert df.attrs["computed"] == 6
    s.same_table(df, reference["t_end"])


def test_a_manifest_edited_to_claim_another_t_end_is_refused(tmp_path):
    store = tmp_path / "st"
    s.run(store)
    m = s.read(store / "manifest.json")
    m["t_end"] = s.OTHER_T_END
    (store / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(ValueError, match=r"^store: .* holds a different study \(fingerprint "
                                         r"differ\)"):
        s.run(store, t_end=s.OTHER_T_END)


def test_a_manifest_that_is_not_one_is_refused(tmp_path):
    store = tmp_path / "st"
    s.run(store)
    for text in ("not json", "[1, 2]", "null", ""):
        (store / "manifest.json").write_text(text)
        with pytest.raises(ValueError, match=r"^store: .*manifest\.json is not a modalcpp study "
                                             r"manifest"):
            s.run(store)


def test_store_naming_a_file_or_not_a_path_is_refused_naming_store(tmp_path):
    f = tmp_path / "a_file"
    f.write_text("mine")
    with pytest.raises(ValueError, match=rf"^store: {re.escape(str(f))} is a file, not a "
                                         "directory"):
        s.run(f)
    assert f.read_text() == "mine"
    d = tmp_path / "st"
    d.mkdir()
    (d / "cases").write_text("mine")
    with pytest.raises(ValueError, match=r"^store: .*cases is a file, not a directory"):
        s.run(d)
    with pytest.raises(TypeError, match=r"^store: must be a directory path"):
        s.run(42)
    with pytest.raises(ValueError, match=r"^store: cannot create the directory"):
        s.run(f / "below_a_file")


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(pathlib.Path(__file__).parent),
                                         str(pathlib.Path(mc.__file__).parents[1]),
                                         env.get("PYTHONPATH", "")])
    return env


def _race(store: pathlib.Path, t_ends, tmp: pathlib.Path):
    """Start one process per t_end on ``store`` at the same moment (each imported and
    spinning on a go file); their exit statuses and stderr."""
    go = tmp / "go"
    procs = []
    for k, t in enumerate(t_ends):
        ready = tmp / f"ready{k}"
        procs.append((ready, subprocess.Popen(
            [sys.executable, s.__file__, "race", str(store), str(t), str(go), str(ready)],
            env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)))
    try:
        for ready, p in procs:
            while not ready.exists():
                assert p.poll() is None, p.stderr.read().decode()
                time.sleep(0.005)
        go.touch()
        out = [(p.wait(timeout=300), p.stderr.read().decode()) for _, p in procs]
    finally:
        for _, p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
            p.stderr.close()
    go.unlink()
    for ready, _ in procs:
        ready.unlink()
    return out


ROUNDS = 6


def test_two_processes_creating_one_store_with_different_t_end(tmp_path, reference):
    # reproducer 4: in every round exactly one process runs its study; the other is
    # refused with the store's error, however the two interleave
    winners = []
    for r in range(ROUNDS):
        store = tmp_path / f"st{r}"
        t_ends = (s.T_END, s.OTHER_T_END)
        out = _race(store, t_ends, tmp_path)
        codes = [c for c, _ in out]
        assert sorted(codes) == [0, s.REFUSED], out
        loser = out[codes.index(s.REFUSED)][1]
        assert re.search(r"^store: .* holds a different study \(.*t_end", loser, re.M), loser
        winner = t_ends[codes.index(0)]
        winners.append(winner)
        # a later rerun at either t_end: the winner's rows, or a clean refusal
        df = s.run(store, t_end=winner)
        assert df.attrs == {"computed": 0, "invalid": 0, "unsaved": 0}
        s.same_table(df, reference["base" if winner == s.T_END else "t_end"])
        with pytest.raises(ValueError, match=r"^store: .* holds a different study"):
            s.run(store, t_end=t_ends[1 - codes.index(0)])
    print("winners:", winners)


def test_two_processes_running_one_study_at_once_share_the_store(tmp_path, reference):
    store = tmp_path / "st"
    out = _race(store, (s.T_END, s.T_END), tmp_path)
    assert [c for c, _ in out] == [0, 0], out
    df = s.run(store)
    assert df.attrs == {"computed": 0, "invalid": 0, "unsaved": 0}
    s.same_table(df, reference["base"])
    assert not [p for p in (store / "cases").iterdir() if p.name.endswith(".tmp")]
