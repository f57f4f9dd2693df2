"""Finding the drives of a fleet: files, folders, glob patterns, ``@lists`` and object-store URLs.

Every command that takes drives expands its arguments with :func:`expand_drives`:

* a drive itself: an ``.mcap`` file, a ROS 1 ``.bag`` file, a rosbag2 directory (it holds
  ``metadata.yaml``);
* a folder: searched recursively (hidden folders skipped, symbolic links to folders not
  followed) for those three kinds; a rosbag2 directory is one drive, never searched inside; a
  drive name that is not a regular file (a broken link, a FIFO) is skipped with a warning, and
  the output folder of a ``replay batch`` is not searched;
* a glob pattern (quoted, so the tool expands it; ``**`` recurses): each match as above;
* ``@drives.txt``: a text file with one of the above per line (``#`` comments; relative paths are
  relative to the list file's folder);
* a URL of an object store (``s3://bucket/prefix/``, any fsspec protocol): the same rules over its
  keys; the drive is fetched to a local folder by the worker that replays it
  (:func:`materialise`), with the labels and maps beside it.

The result is sorted and free of duplicates; a specification that names nothing is an error naming
it. Each drive gets a stable short name (its file stem, made unique with its parent folders), used
for its outputs.
"""

from __future__ import annotations

import glob
import hashlib
import importlib.util
import logging
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any

from replay.beside import is_file, is_map_name, maps_in
from replay.errors import DriveError, UsageError

DRIVE_SUFFIXES = (".mcap", ".bag")
ROSBAG2_MARKER = "metadata.yaml"
LABELS_SUFFIX = ".labels.csv"
_GLOB_CHARS = set("*?[")

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class DriveRef:
    """One drive of a fleet, before it is opened."""

    uri: str  #: a local path, or a URL such as s3://bucket/key.mcap
    kind: str  #: "mcap", "bag" or "rosbag2"
    name: str = ""  #: the short unique name of its outputs (assigned by expand_drives)
    size: int = 0  #: bytes (all files, for a rosbag2 directory)
    stamp: str = ""  #: mtime (local) or ETag/LastModified (remote): with size, the input's fingerprint
    #: files beside the drive that shape its results: the labels and the maps (uri -> stamp)
    beside: Mapping[str, str] = field(default_factory=dict)

    @property
    def remote(self) -> bool:
        return "://" in self.uri

    @property
    def stem(self) -> str:
        name = PurePosixPath(self.uri.rstrip("/")).name
        for suffix in DRIVE_SUFFIXES:
            if name.endswith(suffix):
                return name[: -len(suffix)]
        return name

    def fingerprint(self) -> str:
        """Changes when the drive or its labels or maps change (size + modification time / ETag)."""
        beside = [f"{k}={v}" for k, v in sorted(self.beside.items())]
        text = "|".join([self.uri, str(self.size), self.stamp, *beside])
        return hashlib.sha256(text.encode()).hexdigest()


def expand_drives(
    specs: Iterable[str | os.PathLike[str]], storage_options: Mapping[str, Any] | None = None
) -> list[DriveRef]:
    """Every drive the specifications name (see the module docstring), sorted, named, no duplicates."""
    found: dict[str, DriveRef] = {}
    for spec in specs:
        refs = list(_expand(str(spec), storage_options or {}, depth=0))
        if not refs:
            raise DriveError(f"{spec}: no drive found (no .mcap, .bag or rosbag2 directory)")
        for ref in refs:
            # One drive reached by several paths (symbolic links; a `**` pattern follows a link
            # back up the tree to depth 40) is one drive, under its shortest path.
            key = ref.uri if ref.remote else os.path.realpath(ref.uri)
            if key not in found or (len(ref.uri), ref.uri) < (len(found[key].uri), found[key].uri):
                found[key] = ref
    return _named(sorted(found.values(), key=lambda r: r.uri))


def _expand(spec: str, storage_options: Mapping[str, Any], depth: int) -> Iterable[DriveRef]:
    if depth > 8:
        raise UsageError(f"{spec}: @-lists nested too deep")
    if spec.startswith("@"):
        yield from _from_list(Path(spec[1:]), storage_options, depth)
    elif "://" in spec:
        yield from _remote(spec, storage_options)
    elif _GLOB_CHARS & set(spec):
        yield from _from_glob(spec)
    else:
        path = Path(spec)
        try:
            path.stat()
        except FileNotFoundError:
            raise DriveError(f"{path}: no such file or directory") from None
        except OSError as err:  # a name too long for the file system, a loop of links ...
            raise DriveError(f"{path}: {err.strerror or err}") from None
        if not (path.is_file() or path.is_dir()):  # a FIFO or a device: refused, never opened
            from replay.outputs import check_drive

            check_drive(path)
        yield from _local(path, explicit=True)


def _from_glob(spec: str) -> Iterable[DriveRef]:
    """The drives a glob pattern matches (``**`` recursing), each real file once."""
    # `**` follows symbolic links to folders, so a link back up the tree repeats it down to the
    # system's limit: each real file once, under its shortest path
    seen: set[str] = set()
    output: dict[Path, bool] = {}  # folder -> is a batch output (matches share their folders)

    def in_output(match: Path) -> bool:
        for folder in match.parents:
            if folder not in output:
                output[folder] = is_batch_output(folder)
            if output[folder]:
                return True
        return False

    for match in sorted(glob.glob(spec, recursive=True), key=lambda m: (len(m), m)):
        real = os.path.realpath(match)
        if real in seen or in_output(Path(match)):
            continue
        seen.add(real)
        yield from _local(Path(match), explicit=False)


def _from_list(path: Path, storage_options: Mapping[str, Any], depth: int) -> Iterable[DriveRef]:
    try:
        lines = path.read_text(encoding="utf-8-sig").splitlines()
    except (OSError, UnicodeDecodeError) as err:
        raise UsageError(f"{path}: cannot read the list of drives: {err}") from err
    for number, line in enumerate(lines, 1):
        entry = line.split("#", 1)[0].strip()
        if not entry:
            continue
        if "://" not in entry and not entry.startswith("@") and not Path(entry).is_absolute():
            entry = str(path.parent / entry)
        refs = list(_expand(entry, storage_options, depth + 1))
        if not refs:
            raise DriveError(f"{path}:{number}: {entry}: no drive found")
        yield from refs


#: What marks a ``replay batch --out-dir`` (replay/fleet/batch.py): its manifests folder, beside
#: one of its recordings or per-frame tables folders.
BATCH_MANIFESTS = "manifests"
BATCH_OUTPUT_FOLDERS = ("recordings", "frames")


def is_batch_output(folder: Path) -> bool:
    """A ``replay batch --out-dir`` (its manifests and recordings or tables): never searched for
    drives, since its ``recordings/*.replay.mcap`` are outputs (an out-dir inside the input tree
    made the next run fail on them)."""
    return (folder / BATCH_MANIFESTS).is_dir() and any((folder / d).is_dir() for d in BATCH_OUTPUT_FOLDERS)


def _local(path: Path, explicit: bool) -> Iterable[DriveRef]:
    if path.is_dir():
        if (path / ROSBAG2_MARKER).is_file():
            yield _local_ref(path, "rosbag2")
            return
        if is_batch_output(path):
            log.info("%s: the output folder of a batch run, not searched for drives", path)
            return
        for root, dirs, files in os.walk(path):
            dirs.sort()
            here = Path(root)
            keep = []
            for d in dirs:
                if d.startswith("."):
                    continue
                if is_batch_output(here / d):
                    log.info("%s: the output folder of a batch run, not searched for drives", here / d)
                    continue
                if (here / d / ROSBAG2_MARKER).is_file():
                    yield _local_ref(here / d, "rosbag2")
                else:
                    keep.append(d)
            dirs[:] = keep
            for name in sorted(files):
                if name.endswith(DRIVE_SUFFIXES) and not name.startswith("."):
                    yield from _found(here / name)
    elif path.is_file() and (path.name.endswith(DRIVE_SUFFIXES) or explicit):
        # an explicit file is tried whatever its name (the reader says if it is not a drive)
        yield _local_ref(path, "bag" if path.name.endswith(".bag") else "mcap")
    elif path.name.endswith(DRIVE_SUFFIXES):  # a glob's match that is not a regular file
        yield from _found(path)


def _found(path: Path) -> Iterable[DriveRef]:
    """A drive file met in a folder or by a glob pattern; what is not a regular file (a broken
    link, a FIFO, a device) or vanished meanwhile is skipped with a warning, so that one such
    entry does not cost the fleet its other drives (it is never opened: a FIFO would hang)."""
    if not path.is_file():
        kind = "a broken symbolic link" if path.is_symlink() and not path.exists() else "not a regular file"
        log.warning("%s: %s, skipped", path, kind)
        return
    try:
        ref = _local_ref(path, "mcap" if path.name.endswith(".mcap") else "bag")
    except OSError as err:
        log.warning("%s: cannot be read (%s), skipped", path, err.strerror or err)
        return
    yield ref


def _local_ref(path: Path, kind: str) -> DriveRef:
    path = path.absolute()
    if kind == "rosbag2":
        stats = [p.stat() for p in path.rglob("*") if p.is_file()]
        size = sum(s.st_size for s in stats)
        stamp = str(max((s.st_mtime_ns for s in stats), default=0))
        folder = path.parent
    else:
        stat = path.stat()
        size, stamp = stat.st_size, str(stat.st_mtime_ns)
        folder = path.parent
    ref = DriveRef(str(path), kind, size=size, stamp=stamp)
    beside = {}
    labels = folder / f"{ref.stem}{LABELS_SUFFIX}"
    if is_file(labels):
        beside[str(labels)] = str(labels.stat().st_mtime_ns)
    for candidate in maps_in(folder):
        beside[str(candidate)] = str(candidate.stat().st_mtime_ns)
    return DriveRef(ref.uri, kind, size=size, stamp=stamp, beside=beside)


def filesystem(uri: str, storage_options: Mapping[str, Any] | None = None) -> Any:
    """The fsspec filesystem of *uri* (s3:// needs s3fs: ``pip install 'maneuver-replay[s3]'``)."""
    import fsspec

    protocol = uri.split("://", 1)[0]
    try:
        return fsspec.filesystem(protocol, **dict(storage_options or {}))
    except ImportError as err:
        raise UsageError(f"{uri}: reading {protocol}:// needs its fsspec driver ({err}); for S3: "
                         "pip install 'maneuver-replay[s3]'") from err
    except ValueError as err:
        raise UsageError(f"{uri}: unknown storage protocol {protocol!r}") from err


def _outside_batch_outputs(keys: list[str]) -> list[str]:
    """*keys* without those under a ``replay batch --out-dir`` (:func:`is_batch_output`, by its keys)."""
    folders = {k.rsplit("/", 1)[0] for k in keys if "/" in k}
    marker = "/" + BATCH_MANIFESTS
    roots = [f[: -len(marker)] for f in folders if f.endswith(marker)]
    roots = [r for r in roots if any(f"{r}/{d}" in folders for d in BATCH_OUTPUT_FOLDERS)]
    if not roots:
        return keys
    for root in roots:
        log.info("%s: the output folder of a batch run, not searched for drives", root)
    return [k for k in keys if not any(k.startswith(root + "/") for root in roots)]


def _remote(spec: str, storage_options: Mapping[str, Any]) -> Iterable[DriveRef]:
    fs = filesystem(spec, storage_options)
    protocol = spec.split("://", 1)[0]
    root = spec.split("://", 1)[1].rstrip("/")
    try:
        infos = {root: fs.info(root)} if fs.isfile(root) else fs.find(root, detail=True)
    except storage_errors() as err:
        raise DriveError(f"{spec}: cannot list: {err}") from err
    keys = _outside_batch_outputs(sorted(infos))
    rosbag2 = sorted({k.rsplit("/", 1)[0] for k in keys if k.endswith("/" + ROSBAG2_MARKER)})
    by_folder: dict[str, list[str]] = {}
    for key in keys:
        by_folder.setdefault(key.rsplit("/", 1)[0] if "/" in key else "", []).append(key)

    def beside(folder: str, stem: str) -> dict[str, str]:
        found = {}
        for key in by_folder.get(folder, []):
            name = key.rsplit("/", 1)[-1]
            if name == f"{stem}{LABELS_SUFFIX}" or is_map_name(name):
                found[f"{protocol}://{key}"] = _stamp(infos[key])
        return found

    # each key's rosbag2 directory, if it lies in one: its nearest ancestor folder that is a bag
    # (a set lookup per folder level, not a scan of every bag per key)
    bags = set(rosbag2)
    bag_of: dict[str, str] = {}
    for key in keys:
        folder = key
        while "/" in folder:
            folder = folder.rsplit("/", 1)[0]
            if folder in bags:
                bag_of[key] = folder
                break
    members_of: dict[str, list[str]] = {bag: [] for bag in rosbag2}
    for key, bag in bag_of.items():
        members_of[bag].append(key)
    for bag in rosbag2:
        members = members_of[bag]
        size = sum(int(infos[k].get("size", 0)) for k in members)
        stamp = ";".join(_stamp(infos[k]) for k in members)
        ref = DriveRef(f"{protocol}://{bag}", "rosbag2", size=size, stamp=stamp)
        parent = bag.rsplit("/", 1)[0] if "/" in bag else ""
        yield DriveRef(ref.uri, ref.kind, size=size, stamp=stamp, beside=beside(parent, ref.stem))
    for key in keys:
        if key in bag_of or not key.endswith(DRIVE_SUFFIXES):
            continue
        info = infos[key]
        ref = DriveRef(f"{protocol}://{key}", "mcap" if key.endswith(".mcap") else "bag",
                       size=int(info.get("size", 0)), stamp=_stamp(info))
        folder = key.rsplit("/", 1)[0] if "/" in key else ""
        yield DriveRef(ref.uri, ref.kind, size=ref.size, stamp=ref.stamp, beside=beside(folder, ref.stem))


def _stamp(info: Mapping[str, Any]) -> str:
    return str(info.get("ETag") or info.get("etag") or info.get("LastModified") or info.get("mtime") or "")


def _named(refs: Sequence[DriveRef]) -> list[DriveRef]:
    """Name each drive by its stem; drives sharing a stem get their parent folder in front
    (``day1__drive``), and a short hash of their URI when that is not enough."""
    def parent_and_stem(ref: DriveRef) -> str:
        parent = PurePosixPath(ref.uri.split("://")[-1].rstrip("/")).parent.name
        return f"{_safe(parent)}__{_safe(ref.stem)}"

    first = [_safe(r.stem) for r in refs]
    second = [parent_and_stem(r) if first.count(first[i]) > 1 else first[i] for i, r in enumerate(refs)]
    names = [
        f"{name}__{hashlib.sha1(r.uri.encode()).hexdigest()[:8]}" if second.count(name) > 1 else name
        for name, r in zip(second, refs, strict=True)
    ]
    return [DriveRef(r.uri, r.kind, name, r.size, r.stamp, r.beside)
            for r, name in zip(refs, names, strict=True)]


def _safe(part: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in part) or "_"


def materialise(ref: DriveRef, workdir: Path, storage_options: Mapping[str, Any] | None = None) -> Path:
    """A local path to read *ref* from: the path itself, or the drive fetched into *workdir*
    together with its labels and maps (so the usual beside-the-drive rules find them)."""
    if not ref.remote:
        return Path(ref.uri)
    fs = filesystem(ref.uri, storage_options)
    target = workdir / PurePosixPath(ref.uri.split("://", 1)[1]).name
    try:
        if ref.kind == "rosbag2":
            fs.get(ref.uri.rstrip("/") + "/", str(target) + "/", recursive=True)
        else:
            fs.get(ref.uri, str(target))
        for uri in ref.beside:
            fs.get(uri, str(workdir / PurePosixPath(uri.split("://", 1)[1]).name))
    except storage_errors() as err:
        raise DriveError(f"{ref.uri}: cannot fetch: {err}") from err
    return target


def storage_errors() -> tuple[type[BaseException], ...]:
    """What an object store's client raises for a failed request (credentials, network, denied)."""
    errors: list[type[BaseException]] = [OSError, ValueError]
    if importlib.util.find_spec("botocore") is not None:
        from botocore.exceptions import BotoCoreError, ClientError

        errors += [BotoCoreError, ClientError]
    return tuple(errors)
