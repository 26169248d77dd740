"""Storage of sweep rows: an append-only CSV read back on resume, and Parquet from it.

Each finished point is one CSV row, flushed at once, so a crash loses at most the points in
flight; a row cut by a crash is dropped on reading. Floats are written with ``repr`` (exact
round trip), so a resumed sweep returns the same numbers as a fresh one.
"""

from __future__ import annotations

import csv
import os
import time
from collections.abc import Mapping
from pathlib import Path

from pigfem.core.errors import InputError
from pigfem.sweep.models import Model

__all__ = ["CsvStore", "columns_of", "write_parquet"]

#: the output file is fsync'ed at most this often [s] (rows are flushed one by one)
FSYNC_INTERVAL = 2.0
_META = ("status", "error", "runtime_s")


class CsvStore:
    """Append-only CSV of sweep rows; the last row of a key wins on reading."""

    def __init__(self, path: Path, columns: list[str], types: Mapping[str, type]):
        self.path, self.columns, self.types = path, columns, types
        self.rows: dict[str, dict] = {}
        path.parent.mkdir(parents=True, exist_ok=True)
        fresh = not path.exists() or path.stat().st_size == 0
        if not fresh:
            self._read()
        self._fh = path.open("a", newline="")
        self._writer = csv.writer(self._fh)
        if fresh:
            self._writer.writerow(columns)
            self._fh.flush()
        self._synced = time.monotonic()

    def _read(self) -> None:
        text = self.path.read_text()
        if not text.endswith("\n"):
            # a row cut by a crash was in flight: drop it so the next row starts clean
            text = text[: text.rfind("\n") + 1]
            self.path.write_text(text)
        lines = list(csv.reader(text.splitlines()))
        if not lines or lines[0] != self.columns:
            raise InputError(
                f"{self.path} holds a sweep with other columns (another model?); give "
                "another output file or remove it"
            )
        for cells in lines[1:]:
            if len(cells) == len(self.columns):
                row = {
                    c: _parse(v, self.types.get(c, str))
                    for c, v in zip(self.columns, cells, strict=True)
                }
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
        if not self._fh.closed:
            self._fh.flush()
            os.fsync(self._fh.fileno())
            self._fh.close()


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
        return text == "True"
    if typ is int:
        return int(text)
    if typ is float:
        return float(text)
    return text


def write_parquet(path: Path, rows: list[dict], columns: list[str]) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pylist([{c: r.get(c) for c in columns} for r in rows])
    tmp = path.with_name(path.name + ".tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def columns_of(model: Model) -> tuple[list[str], dict]:
    """Column names of a model's rows and the type of each (for reading them back)."""
    cols = ["key", *model.params, *(o for o in model.outputs if o not in model.params), *_META]
    types = {k: t for k, (t, _) in model.params.items()}
    types.update({k: t for k, t in model.outputs.items() if k not in types})
    types.update(key=str, status=str, error=str, runtime_s=float)
    return cols, types
