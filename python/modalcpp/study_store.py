"""The resumable store of a study (:func:`modalcpp.sweep`), a directory that verifies what
it reads.

Layout: ``manifest.json`` (what the study is: factory, cases, end time, method, options,
metrics, modalcpp version, and their fingerprint) and ``cases/NNNNNN.json``, one file per
finished case. Every case file carries the study's fingerprint, its own case key (its
index and parameters) and a checksum of its content, and is checked against a schema when
read (:func:`case_problem`): a file that does not pass is never used, its case is computed
again and the file replaced. So neither a deleted or edited manifest, nor a file of
another study, a truncated, edited or hand-written one can bring a row into the table that
this study did not compute. The checksum catches corruption and edits by hand; it is not
a signature (whoever recomputes it on purpose can forge a row).

Writes are atomic (a temporary name in the same directory, then ``os.replace``), so a
process killed at any moment leaves only whole files behind; the temporary files of a
killed process are removed by the next run. The manifest is created exclusively (a hard
link, which fails if the name exists), so of two processes starting one store at once
with different studies, the second is refused. Files get the user's umask.
"""

from __future__ import annotations

import errno
import hashlib
import json
import math
import os
import pathlib
import re
import secrets
import socket
import time

import numpy as np

FORMAT = "modalcpp-study-2"
#: Statuses a case file may hold.
STATUSES = ("ok", "failed")
#: A temporary file older than this (s) is stale whoever wrote it (one of this host's is
#: stale as soon as its writing process is gone).
STALE_TMP_AGE = 3600.0
#: Case files named at most this many times in a warning (the count is always complete).
SHOWN_PROBLEMS = 5

_HOST = socket.gethostname().replace("/", "_") or "host"
_CASE_NAME = re.compile(r"^(\d{6,})\.json$")
_TMP_NAME = re.compile(r"^\..+\.(\d+)@(.+)\.[0-9a-f]{8}\.tmp$")
_CASE_KEYS = frozenset(("format", "study", "case", "index", "params", "status", "error",
                        "wall_time", "metrics", "checksum"))


class StoreWarning(UserWarning):
    """A study store (``sweep(store=...)``) that could not be written, or that held case
    files which were not used (the message names the store and the files)."""


def jsonable(value, name: str):
    """``value`` as plain JSON types (numpy scalars and arrays converted); TypeError naming
    ``name`` for anything a JSON file cannot hold exactly."""
    if isinstance(value, (np.generic, np.ndarray)):
        value = value.tolist()
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, (list, tuple)):
        return [jsonable(v, name) for v in value]
    if isinstance(value, dict):
        return {str(k): jsonable(v, name) for k, v in value.items()}
    raise TypeError(f"{name}: a {type(value).__name__} cannot be recorded in a study store; use "
                    "numbers, strings, booleans or lists of them (or run without store=)")


def canonical(value) -> str:
    """The canonical JSON text of ``value`` (sorted keys, no spaces; NaN as ``NaN``): what
    fingerprints and checksums are taken of, and how values are compared (NaN is unequal
    to itself, its text is not)."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=True)


def digest(value) -> str:
    """SHA-256 (hex) of :func:`canonical` ``(value)``."""
    return hashlib.sha256(canonical(value).encode()).hexdigest()


def case_key(index: int, params: dict) -> str:
    """The key of case ``index`` of a grid: a digest of its index and parameters."""
    return digest({"index": index, "params": params})


def _tmp_name(path: pathlib.Path) -> pathlib.Path:
    # The writer's pid and host are in the name, so that a later run can tell whether
    # the writer is gone (see clean_stale_tmp).
    return path.parent / f".{path.name}.{os.getpid()}@{_HOST}.{secrets.token_hex(4)}.tmp"


def _write_tmp(path: pathlib.Path, text: str) -> pathlib.Path:
    """``text`` in a new temporary file beside ``path`` (mode 0666 less the umask, as
    ``open`` gives), flushed to disk; its path."""
    tmp = _tmp_name(path)
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
    except BaseException:
        _unlink(tmp)
        raise
    return tmp


def _unlink(path: pathlib.Path) -> None:
    try:
        os.unlink(path)
    except FileNotFoundError:
        pass


def write_atomic(path: pathlib.Path, text: str) -> None:
    """Write ``text`` to ``path`` so that readers see the old file or the whole new one."""
    tmp = _write_tmp(path, text)
    try:
        os.replace(tmp, path)
    except BaseException:
        _unlink(tmp)
        raise


def create_exclusive(path: pathlib.Path, text: str) -> bool:
    """Create ``path`` holding ``text`` unless it exists (then False, ``path`` untouched).
    Atomic against a concurrent creator, and readers never see a partial file: the whole
    file is written under a temporary name and hard-linked to ``path`` (``link`` fails if
    the name exists). On a file system without hard links: ``O_EXCL``."""
    tmp = _write_tmp(path, text)
    try:
        os.link(tmp, path)
        return True
    except FileExistsError:
        return False
    except OSError as e:
        if e.errno not in (errno.EPERM, errno.ENOTSUP, errno.EOPNOTSUPP, errno.ENOSYS,
                           errno.EMLINK):
            raise
    finally:
        _unlink(tmp)
    try:  # no hard links here
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    except FileExistsError:
        return False
    with os.fdopen(fd, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    return True


def _writer_gone(pid: int, host: str) -> bool:
    if host != _HOST:
        return False  # another machine's process: only its age tells
    if pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except OSError:  # e.g. another user's live process
        return False
    return False


def clean_stale_tmp(directory: pathlib.Path, now: float | None = None) -> int:
    """Remove the temporary files in ``directory`` left by writers that were killed (this
    host's, whose process is gone) or that are older than :data:`STALE_TMP_AGE`; the
    number removed. A live writer's file is left alone. Files that cannot be removed
    (a read-only store) stay: they are never read."""
    now = time.time() if now is None else now
    removed = 0
    try:
        entries = list(os.scandir(directory))
    except OSError:
        return 0
    for entry in entries:
        if not (entry.name.startswith(".") and entry.name.endswith(".tmp")):
            continue
        try:
            if not entry.is_file(follow_symlinks=False):
                continue
            m = _TMP_NAME.match(entry.name)
            stale = (m is not None and _writer_gone(int(m.group(1)), m.group(2))) or \
                now - entry.stat(follow_symlinks=False).st_mtime > STALE_TMP_AGE
            if stale:
                os.unlink(entry.path)
                removed += 1
        except OSError:
            continue
    return removed


def _is_real(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def case_problem(record, *, index: int, params, study: str, metrics: tuple[str, ...],
                 optional_metrics: tuple[str, ...] = ()) -> str | None:
    """Why ``record`` (a parsed case file) cannot be case ``index`` of the study with
    fingerprint ``study``, or None when it can. The schema: a JSON object with exactly
    the keys ``format`` (:data:`FORMAT`), ``study`` (the fingerprint), ``case``
    (:func:`case_key`), ``index``, ``params`` (the grid's entry), ``status`` (one of
    :data:`STATUSES`), ``error`` (a string, empty exactly when the status is "ok"),
    ``wall_time`` (finite s >= 0), ``metrics`` (for "ok": real numbers named ``metrics``,
    with or without all of ``optional_metrics``; for "failed": empty) and ``checksum``
    (:func:`digest` of the rest)."""
    if not isinstance(record, dict):
        return f"a JSON {type(record).__name__}, not an object"
    if set(record) != _CASE_KEYS:
        missing, extra = sorted(_CASE_KEYS - set(record)), sorted(set(record) - _CASE_KEYS)
        return ", ".join(([f"no {', '.join(missing)}"] if missing else [])
                         + ([f"unknown {', '.join(extra)}"] if extra else []))
    rest = {k: v for k, v in record.items() if k != "checksum"}
    if record["checksum"] != digest(rest):
        return "checksum does not match the content (edited or corrupted)"
    if record["format"] != FORMAT:
        return f"format {record['format']!r}, not {FORMAT!r}"
    if record["study"] != study:
        return "written by another study (fingerprint differs)"
    if record["index"] != index or isinstance(record["index"], bool) or \
            canonical(record["params"]) != canonical(params) or \
            record["case"] != case_key(index, params):
        return f"holds another case than {index} (index, params or case key differ)"
    status, error, wall, values = (record[k] for k in ("status", "error", "wall_time",
                                                         "metrics"))
    if not isinstance(status, str) or status not in STATUSES:
        return f"status {status!r} is not one of {', '.join(STATUSES)}"
    if not isinstance(error, str) or (error == "") != (status == "ok"):
        return f"error {error!r} does not go with status {status!r}"
    if not _is_real(wall) or not (math.isfinite(wall) and wall >= 0):
        return f"wall_time {wall!r} is not a duration in s"
    if not isinstance(values, dict):
        return f"metrics is a {type(values).__name__}, not an object"
    if status == "failed":
        return None if not values else "a failed case with metrics"
    names = set(values)
    if names not in (set(metrics), set(metrics) | set(optional_metrics)):
        return f"metrics {sorted(names)} are not this study's ({', '.join(metrics)})"
    bad = [k for k in sorted(values) if not _is_real(values[k])]
    if bad:
        return f"metric {bad[0]!r} is {values[bad[0]]!r}, not a number"
    return None


class StudyStore:
    """A study's directory (see the module's docstring).

    directory : the store (created if missing).
    manifest : what the study is (JSON values); its digest is the study's fingerprint.
    metrics, optional_metrics : the metric names every "ok" case holds, and those it
        holds all or none of (several wheels).

    Opening a directory that holds another study (any manifest entry differs) raises
    ValueError naming the entries, so results are never mixed; a path that is not a
    directory, or a store that cannot be created, raises ValueError naming ``store``.
    """

    def __init__(self, directory, manifest: dict, *, metrics: tuple[str, ...] = (),
                 optional_metrics: tuple[str, ...] = ()) -> None:
        if not isinstance(directory, (str, os.PathLike)):
            raise TypeError(f"store: must be a directory path (str or os.PathLike), got "
                            f"{type(directory).__name__}")
        self.path = pathlib.Path(directory)
        body = {"format": FORMAT, **manifest}
        self.fingerprint = digest(body)
        self.manifest = {**body, "fingerprint": self.fingerprint}
        self.metrics, self.optional_metrics = tuple(metrics), tuple(optional_metrics)
        self.cases_dir = self.path / "cases"
        self.unsaved: list[tuple[int, str]] = []
        self._make_directories()
        self._open_manifest(self.path / "manifest.json")
        clean_stale_tmp(self.path)
        clean_stale_tmp(self.cases_dir)

    def _make_directories(self) -> None:
        for d in (self.path, self.cases_dir):
            if d.exists() and not d.is_dir():
                raise ValueError(f"store: {d} is a file, not a directory; give a directory "
                                 "(it is created if missing)")
            try:
                d.mkdir(parents=True, exist_ok=True)
            except OSError as e:
                raise ValueError(f"store: cannot create the directory {d} ({type(e).__name__}: "
                                 f"{e.strerror or e}); give a writable directory") from None

    def _open_manifest(self, mpath: pathlib.Path) -> None:
        text = json.dumps(self.manifest, indent=1, sort_keys=True)
        if not mpath.exists():
            try:
                if create_exclusive(mpath, text):
                    return
            except OSError as e:
                raise ValueError(f"store: cannot write {mpath} ({type(e).__name__}: "
                                 f"{e.strerror or e}); give a writable directory") from None
        # It exists (maybe created by a concurrent process a moment ago): the same study?
        try:
            old = json.loads(mpath.read_text())
        except (OSError, ValueError) as e:
            raise ValueError(f"store: {mpath} is not a modalcpp study manifest ({e}); give "
                             "another directory") from None
        if not isinstance(old, dict):
            raise ValueError(f"store: {mpath} is not a modalcpp study manifest; give "
                             "another directory")
        differ = [k for k in sorted(set(old) | set(self.manifest))
                  if canonical(old.get(k)) != canonical(self.manifest.get(k))]
        # the fingerprint follows the other entries: named only when they agree (an
        # edited manifest)
        differ = [k for k in differ if k != "fingerprint"] or differ
        if differ:
            raise ValueError(
                f"store: {self.path} holds a different study ({', '.join(differ)} "
                "differ); give a new directory, or delete this one to start again")

    def _case_path(self, index: int) -> pathlib.Path:
        return self.cases_dir / f"{index:06d}.json"

    def load(self, grid: list) -> tuple[dict[int, dict], list[tuple[str, str]]]:
        """The usable finished cases, index -> record (``metrics``, ``status``,
        ``error``, ``wall_time``), and the case files that were not used, (file name,
        why). ``grid`` is the study's cases (as JSON values)."""
        out: dict[int, dict] = {}
        rejected: list[tuple[str, str]] = []
        try:
            entries = sorted(os.scandir(self.cases_dir), key=lambda e: e.name)
        except OSError as e:
            raise ValueError(f"store: cannot read {self.cases_dir} ({type(e).__name__}: "
                             f"{e.strerror or e})") from None
        for entry in entries:
            m = _CASE_NAME.match(entry.name)
            if m is None:
                continue  # not a case file (temporary files, the user's own notes)
            index = int(m.group(1))
            if not 0 <= index < len(grid) or entry.name != self._case_path(index).name:
                rejected.append((entry.name, f"not the name of a case of this study (it has "
                                             f"{len(grid)}, {self._case_path(0).name} on)"))
                continue
            try:
                with open(entry.path, "rb") as f:
                    record = json.loads(f.read().decode("utf-8"))
            except (OSError, ValueError) as e:  # UnicodeDecodeError is a ValueError
                rejected.append((entry.name, f"unreadable: {type(e).__name__}: {e}"))
                continue
            problem = case_problem(record, index=index, params=grid[index],
                                   study=self.fingerprint, metrics=self.metrics,
                                   optional_metrics=self.optional_metrics)
            if problem is not None:
                rejected.append((entry.name, problem))
                continue
            out[index] = {k: record[k] for k in ("metrics", "status", "error", "wall_time")}
        return out, rejected

    def save(self, index: int, params, record: dict) -> bool:
        """Write one finished case (atomically); False (and the reason kept in
        :attr:`unsaved`) when it cannot be written, e.g. a read-only store."""
        body = {"format": FORMAT, "study": self.fingerprint, "case": case_key(index, params),
                "index": index, "params": params,
                **{k: record[k] for k in ("status", "error", "wall_time", "metrics")}}
        try:
            write_atomic(self._case_path(index),
                         json.dumps({**body, "checksum": digest(body)}, sort_keys=True))
        except OSError as e:
            self.unsaved.append((index, f"{type(e).__name__}: {e}"))
            return False
        return True

    def problems_text(self, items: list[tuple[str, str]]) -> str:
        """``items`` ((name, why) pairs) as text for a warning, at most
        :data:`SHOWN_PROBLEMS` of them."""
        shown = "; ".join(f"{n}: {why}" for n, why in items[:SHOWN_PROBLEMS])
        more = len(items) - SHOWN_PROBLEMS
        return shown + (f"; and {more} more" if more > 0 else "")
