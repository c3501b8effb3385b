"""Store files and permissions (issue 24, item 6): the user's umask, a read-only store
(the result is returned with a warning, never lost), temporary files left by a killed
writer removed by the next run."""

import os
import pathlib
import re
import signal
import socket
import stat
import subprocess
import sys
import time

import pytest

import modalcpp as mc
import store_helpers as s
from modalcpp import study_store


@pytest.fixture(scope="module")
def clean():
    return s.run(None)


def mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


@pytest.mark.parametrize("umask", [0o022, 0o027, 0o077])
def test_files_and_directories_follow_the_umask(tmp_path, umask):
    old = os.umask(umask)
    try:
        store = tmp_path / "st"
        s.run(store)
        (store / "cases" / "000002.json").unlink()
        s.run(store)  # a case written by a resumed run too
    finally:
        os.umask(old)
    assert mode(store) == mode(store / "cases") == 0o777 & ~umask
    files = [store / "manifest.json", *s.case_files(store)]
    assert len(files) == 1 + s.TOTAL
    assert {mode(f) for f in files} == {0o666 & ~umask}


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(pathlib.Path(__file__).parent),
                                         str(pathlib.Path(mc.__file__).parents[1]),
                                         env.get("PYTHONPATH", "")])
    return env


def _read_only(dirs, on: bool) -> bool:
    """Make ``dirs`` read-only (or writable again): by their mode for a normal user, by
    the immutable attribute for root (which ignores modes); False if that is not possible
    here."""
    if os.geteuid() != 0:
        for d in dirs:
            os.chmod(d, 0o555 if on else 0o755)
        return True
    for d in dirs:
        r = subprocess.run(["chattr", "+i" if on else "-i", str(d)], capture_output=True)
        if r.returncode != 0:
            return False
    return True


@pytest.fixture
def readonly_store(tmp_path):
    """A store with 5 of the 6 cases whose directories cannot be written."""
    store = tmp_path / "st"
    s.run(store)
    (store / "cases" / "000004.json").unlink()
    dirs = [store, store / "cases"]
    try:
        if not _read_only(dirs, True) or _can_create(store / "cases"):
            pytest.skip("cannot make a directory read-only here (root without chattr +i): "
                        "test_a_result_that_cannot_be_written_simulated covers the logic")
        yield store
    finally:
        _read_only(dirs, False)


def _can_create(d) -> bool:
    try:
        (d / "probe").touch()
    except OSError:
        return False
    (d / "probe").unlink()
    return True


def test_a_read_only_store_returns_the_missing_result_with_a_warning(readonly_store, clean):
    store = readonly_store
    with pytest.warns(mc.StoreWarning) as caught:
        df = s.run(store)
    s.same_table(df, clean)  # the computed case is in the table
    assert df.attrs == {"computed": 1, "invalid": 0, "unsaved": 1}
    assert len(caught) == 1, [str(w.message) for w in caught]
    assert re.match(rf"^store: 1 result\(s\) could not be written to {re.escape(str(store))} "
                    r"\(PermissionError: .*\); they are in the returned table only",
                    str(caught[0].message))
    assert not (store / "cases" / "000004.json").exists()
    assert _tmp_names(store / "cases") == []  # the failed write left nothing behind
    # the store is untouched: once writable, the case is computed and kept
    _read_only([store, store / "cases"], False)
    df = s.run(store)
    assert df.attrs == {"computed": 1, "invalid": 0, "unsaved": 0}
    s.same_table(df, clean)
    assert s.run(store).attrs["computed"] == 0


def test_a_result_that_cannot_be_written_simulated(tmp_path, clean, monkeypatch):
    store = tmp_path / "st"
    s.run(store)
    for p in s.case_files(store)[:3]:
        p.unlink()

    def refuse(path, text):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr(study_store, "write_atomic", refuse)
    with pytest.warns(mc.StoreWarning, match=r"^store: 3 result\(s\) could not be written to "
                                             rf"{re.escape(str(store))} \(PermissionError"):
        df = s.run(store)
    assert df.attrs == {"computed": 3, "invalid": 0, "unsaved": 3}
    s.same_table(df, clean)


def test_a_store_that_cannot_be_created_is_refused_before_any_case_runs(tmp_path,
                                                                       monkeypatch):
    def refuse(path, text):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr(study_store, "_write_tmp", refuse)
    with pytest.raises(ValueError, match=r"^store: cannot write .*manifest\.json "
                                         r"\(PermissionError: Permission denied\)"):
        s.run(tmp_path / "st")


def _tmp_names(d):
    return sorted(p.name for p in pathlib.Path(d).iterdir() if p.name.endswith(".tmp"))


def _hold_tmp(target):
    p = subprocess.Popen([sys.executable, s.__file__, "hold-tmp", str(target)], env=_env(),
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    name = p.stdout.readline().strip()
    assert name, p.stderr.read()
    return p, name


def test_the_tmp_file_of_a_killed_writer_is_removed_by_the_next_run(tmp_path, clean):
    store = tmp_path / "st"
    s.run(store)
    (store / "cases" / "000001.json").unlink()
    killed, name = _hold_tmp(store / "cases" / "000001.json")
    killed_m, name_m = _hold_tmp(store / "manifest.json")
    live, live_name = _hold_tmp(store / "cases" / "000003.json")
    try:
        for p in (killed, killed_m):
            os.kill(p.pid, signal.SIGKILL)
            assert p.wait(timeout=30) == -signal.SIGKILL
        assert _tmp_names(store / "cases") == sorted([name, live_name])
        assert _tmp_names(store) == [name_m]
        df = s.run(store)
        assert df.attrs["computed"] == 1
        s.same_table(df, clean)
        # the killed writers' files are gone, the live writer's is left alone
        assert _tmp_names(store / "cases") == [live_name]
        assert _tmp_names(store) == []
    finally:
        live.kill()
        live.wait()
        for p in (killed, killed_m, live):
            p.stdout.close()
            p.stderr.close()
    s.run(store)
    assert _tmp_names(store / "cases") == []


def test_old_tmp_files_are_removed_whoever_wrote_them(tmp_path):
    store = tmp_path / "st"
    s.run(store)
    cases = store / "cases"
    host = socket.gethostname()
    names = {
        "foreign_old": ".000002.json.abc.tmp",
        "foreign_new": ".000003.json.xyz.tmp",
        "other_host_old": ".000004.json.123@elsewhere.0123abcd.tmp",
        "other_host_new": ".000005.json.123@elsewhere.4567abcd.tmp",
        "own_pid_new": f".000000.json.{os.getpid()}@{host}.89abcdef.tmp",
    }
    old = time.time() - study_store.STALE_TMP_AGE - 60.0
    for key, n in names.items():
        (cases / n).write_text("{")
        if key.endswith("_old"):
            os.utime(cases / n, (old, old))
    (cases / ".tmp_dir.tmp").mkdir()  # not a file: left alone
    s.run(store)
    assert _tmp_names(cases) == sorted([".tmp_dir.tmp", names["foreign_new"],
                                        names["other_host_new"], names["own_pid_new"]])
