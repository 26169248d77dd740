"""Storage of sweep rows: an append-only CSV read back on resume, and Parquet from it.

Each finished point is one CSV row, flushed at once, so a crash loses at most the points in
flight; a row cut by a crash is dropped on reading. Floats are written with ``repr`` (exact
round trip), so a resumed sweep returns the same numbers as a fresh one.

A file that is not a sweep file of the same model (other columns, a partial or missing
header, binary content) is refused before anything is written to it: pigfem never modifies
a file it did not write. While a sweep runs it holds an exclusive lock on its CSV file
(``fcntl.flock``, advisory, released by the kernel when the process ends, also after
``kill -9``), so a second sweep on the same store stops at once with a clear message
instead of writing every row twice. On a filesystem without locks (some network mounts)
the store is used unlocked with a :class:`~pigfem.core.errors.CacheWarning`: two sweeps
on one store there are the user's to avoid.
"""

from __future__ import annotations

import csv
import errno
import os
import time
import warnings
from collections.abc import Mapping
from pathlib import Path

from pigfem.core.errors import CacheWarning, InputError
from pigfem.sweep.models import Model

__all__ = ["CsvStore", "columns_of", "write_parquet"]

#: the output file is fsync'ed at most this often [s] (rows are flushed one by one)
FSYNC_INTERVAL = 2.0
_META = ("status", "error", "runtime_s")
#: errno values of a filesystem that does not support locks
_NO_LOCKS = {errno.ENOLCK, errno.EOPNOTSUPP, errno.ENOSYS, errno.EINVAL}


class CsvStore:
    """Append-only CSV of sweep rows, locked while open; the last row of a key wins.

    Parameters
    ----------
    path : pathlib.Path
        The CSV file (created with its header when missing or empty).
    columns : list of str
        The header a file of this model has.
    types : mapping of str to type
        How each column is read back.

    Raises
    ------
    InputError
        The file is not a sweep file of these columns (it is left untouched), it cannot be
        opened, or another sweep holds its lock.
    """

    def __init__(self, path: Path, columns: list[str], types: Mapping[str, type]):
        self.path, self.columns, self.types = Path(path), columns, types
        self.rows: dict[str, dict] = {}
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            # "a+" creates a missing file and never changes an existing one by opening it
            self._fh = self.path.open("a+", newline="", encoding="utf-8")
        except OSError as exc:
            raise InputError(f"cannot open the sweep output {self.path}: {exc.strerror}") from None
        try:
            _lock(self._fh, self.path)
            self._fh.seek(0)
            try:
                text = self._fh.read()
            except UnicodeDecodeError:
                raise self._foreign("is not a text file") from None
            fresh = text == ""
            if not fresh:
                self._read(text)
        except BaseException:
            self._fh.close()
            raise
        self._writer = csv.writer(self._fh)
        if fresh:
            self._writer.writerow(columns)
            self._fh.flush()
        self._synced = time.monotonic()

    def _foreign(self, why: str) -> InputError:
        return InputError(
            f"{self.path} {why}; pigfem leaves it as it is: give another output file or remove it"
        )

    def _read(self, text: str) -> None:
        header, nl, body = text.partition("\n")
        if not nl or next(csv.reader([header.rstrip("\r")]), None) != self.columns:
            raise self._foreign("is not a sweep file of this model (other columns or no header)")
        if not text.endswith("\n"):
            # our own file with a row cut by a crash: drop that row so the next starts clean
            keep = text[: text.rfind("\n") + 1]
            self._fh.truncate(len(keep.encode("utf-8")))
            body = keep.partition("\n")[2]
        for cells in csv.reader(body.splitlines()):
            if len(cells) != len(self.columns):
                continue
            try:
                row = {
                    c: _parse(v, self.types.get(c, str))
                    for c, v in zip(self.columns, cells, strict=True)
                }
            except ValueError:
                continue  # a damaged row: its point runs again and its new row wins
            self.rows[row["key"]] = row

    def append(self, row: Mapping) -> None:
        cells = [_cell(row.get(c)) for c in self.columns]
        self._writer.writerow(cells)
        self._fh.flush()
        if time.monotonic() - self._synced > FSYNC_INTERVAL:
            os.fsync(self._fh.fileno())
            self._synced = time.monotonic()
        # kept as read back from disk, so fresh and resumed rows are alike
        self.rows[row["key"]] = {
            c: _parse(v, self.types.get(c, str)) for c, v in zip(self.columns, cells, strict=True)
        }

    def close(self) -> None:
        """Flush, sync and close the file; this releases the lock."""
        if not self._fh.closed:
            self._fh.flush()
            os.fsync(self._fh.fileno())
            self._fh.close()


def _lock(fh, path: Path) -> None:
    """An exclusive, non-blocking ``flock`` on ``fh``; see the module notes."""
    try:
        import fcntl
    except ImportError:  # not a POSIX system: no advisory locks
        warnings.warn(f"no file locks here: {path} is used unlocked", CacheWarning, stacklevel=3)
        return
    try:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise InputError(
            f"{path} is being written by another sweep right now; wait for it to finish "
            "(a rerun then resumes from its rows) or give another output file"
        ) from None
    except OSError as exc:
        if exc.errno not in _NO_LOCKS:
            raise InputError(f"cannot lock the sweep output {path}: {exc.strerror}") from None
        warnings.warn(
            f"the filesystem of {path} has no file locks: it is used unlocked",
            CacheWarning,
            stacklevel=3,
        )


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v)  # round-trips exactly
    return str(v)


def _parse(text: str, typ: type):
    if text == "":
        return None
    if typ is bool:
        if text not in ("True", "False"):
            raise ValueError(f"not a boolean: {text!r}")
        return text == "True"
    if typ is int:
        return int(text)
    if typ is float:
        return float(text)
    return text


def write_parquet(path: Path, rows: list[dict], columns: list[str]) -> None:
    """Write ``rows`` as a Parquet file atomically (a temporary file beside it, renamed)."""
    import tempfile

    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pylist([{c: r.get(c) for c in columns} for r in rows])
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        pq.write_table(table, tmp)
        os.replace(tmp, path)
    finally:
        Path(tmp).unlink(missing_ok=True)


def columns_of(model: Model) -> tuple[list[str], dict]:
    """Column names of a model's rows and the type of each (for reading them back)."""
    cols = ["key", *model.params, *(o for o in model.outputs if o not in model.params), *_META]
    types = {k: t for k, (t, _) in model.params.items()}
    types.update({k: t for k, t in model.outputs.items() if k not in types})
    types.update(key=str, status=str, error=str, runtime_s=float)
    return cols, types
