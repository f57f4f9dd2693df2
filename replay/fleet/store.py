"""The output folder of a fleet run, on local disk or in an object store (fsspec).

Every output is complete or absent: a local file is written under a temporary name in its final
folder, fsynced and renamed; an object-store object is uploaded whole (a PUT is atomic). A
drive's manifest is written last, so it marks the drive's outputs as done.
"""

from __future__ import annotations

import contextlib
import os
import shutil
from collections.abc import Iterator, Mapping
from pathlib import Path, PurePosixPath
from typing import Any

from replay.errors import UsageError
from replay.fleet.inputs import filesystem

#: Temporary outputs carry this in their name; a run removes those a killed worker left behind.
PARTIAL_MARK = ".partial-"


class OutputStore:
    """Files under *root* (a local folder or a URL such as ``s3://bucket/prefix``)."""

    def __init__(self, root: str, storage_options: Mapping[str, Any] | None = None) -> None:
        self.root = root.rstrip("/") if "://" in root else str(Path(root).absolute())
        self.remote = "://" in root
        self.storage_options = dict(storage_options or {})
        self._fs: Any = filesystem(root, storage_options) if self.remote else None
        if not self.remote:
            path = Path(self.root)
            if path.exists() and not path.is_dir():
                raise UsageError(f"{path}: --out-dir is not a folder")
            try:
                path.mkdir(parents=True, exist_ok=True)
            except OSError as err:
                raise UsageError(f"{path}: cannot create the output folder: {err.strerror}") from err
            if not os.access(path, os.W_OK):
                raise UsageError(f"{path}: the output folder is not writable")

    def uri(self, rel: str) -> str:
        return f"{self.root}/{rel}"

    def local_path(self, rel: str) -> Path:
        assert not self.remote
        return Path(self.root) / rel

    def exists(self, rel: str) -> bool:
        if self.remote:
            return bool(self._fs.exists(self.uri(rel)))
        return self.local_path(rel).exists()

    def read_text(self, rel: str) -> str | None:
        try:
            if self.remote:
                return str(self._fs.cat_file(self.uri(rel)).decode())
            return self.local_path(rel).read_text(encoding="utf-8")
        except (FileNotFoundError, UnicodeDecodeError):
            return None

    def list(self, folder: str, suffix: str = "") -> list[str]:
        """Relative paths of the files directly in *folder* ending in *suffix*."""
        if self.remote:
            try:
                names = [PurePosixPath(p).name for p in self._fs.ls(self.uri(folder), detail=False)]
            except FileNotFoundError:
                return []
        else:
            path = self.local_path(folder)
            names = sorted(p.name for p in path.iterdir()) if path.is_dir() else []
        return [f"{folder}/{n}" for n in names if n.endswith(suffix) and PARTIAL_MARK not in n]

    @contextlib.contextmanager
    def writing(self, rel: str, scratch: Path) -> Iterator[Path]:
        """A local path to write *rel* to; it becomes the output only if the block succeeds.

        Local store: a temporary name in the final folder (renamed into place). Object store: a
        file in *scratch*, uploaded whole.
        """
        if self.remote:
            temp = scratch / f"{PurePosixPath(rel).name}{PARTIAL_MARK}{os.getpid()}"
        else:
            final = self.local_path(rel)
            final.parent.mkdir(parents=True, exist_ok=True)
            temp = final.with_name(f".{final.name}{PARTIAL_MARK}{os.getpid()}")
        try:
            yield temp
            if self.remote:
                self._fs.put_file(str(temp), self.uri(rel))
            else:
                with temp.open("rb+") as handle:
                    os.fsync(handle.fileno())
                os.replace(temp, self.local_path(rel))
                _fsync_folder(self.local_path(rel).parent)
        finally:
            temp.unlink(missing_ok=True)

    def write_text(self, rel: str, text: str, scratch: Path) -> None:
        with self.writing(rel, scratch) as temp:
            temp.write_text(text, encoding="utf-8")

    def remove(self, rel: str) -> None:
        if self.remote:
            with contextlib.suppress(FileNotFoundError):
                self._fs.rm(self.uri(rel))
        else:
            self.local_path(rel).unlink(missing_ok=True)

    def sweep_partials(self) -> int:
        """Remove temporary files a killed run left behind (local store); how many."""
        if self.remote:
            return 0
        removed = 0
        for path in Path(self.root).rglob(f"*{PARTIAL_MARK}*"):
            if path.is_file():
                path.unlink(missing_ok=True)
                removed += 1
            elif path.is_dir():
                shutil.rmtree(path, ignore_errors=True)
                removed += 1
        return removed


def _fsync_folder(folder: Path) -> None:
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
