"""Where a fleet's drives run: Ray (local cluster or an existing one), or this process.

The engine maps one function over the drives and yields each result as it completes. With Ray
(the ``fleet`` extra) every drive is one Ray task: Ray schedules them over its workers, retries a
drive once when its worker dies (``max_retries=1``), and the run's shared inputs (models, DSS
configuration, decoder, settings: :class:`~replay.setup.EstimatorSetup`) go into Ray's object
store once; each worker process unpickles them once and keeps them for every drive it runs (maps
stay in the worker's map cache the same way). Without Ray, or with one worker, the same function
runs here, drive after drive. No scheduler, pool or queue of our own.

``--address auto`` joins the Ray cluster this machine belongs to; ``ray://HOST:PORT`` connects a
Ray client to a remote one (every node needs this package installed, same version).
"""

from __future__ import annotations

import importlib.util
import itertools
import logging
import os
import traceback
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, TypeVar

from replay.errors import UsageError
from replay.outputs import check_interrupted

log = logging.getLogger(__name__)

Item = TypeVar("Item")
Shared = TypeVar("Shared")
Result = TypeVar("Result")

INSTALL_HINT = "pip install 'maneuver-replay[fleet]'"
#: Set to 0, Ray treats the machine as a single-node, loopback-only cluster (ray_constants).
LOOPBACK_ENV = "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"


@dataclass(frozen=True)
class TaskFailure:
    """A drive whose task did not return: its worker died (twice) or the task raised."""

    reason: str


class Engine(Protocol):
    name: str
    workers: int

    def map(
        self, fn: Callable[[Any, Any], Any], items: Sequence[Any], shared: Any
    ) -> Iterator[tuple[int, Any]]:
        """``(index, fn(items[index], shared))`` for every item, in the order they complete; a
        :class:`TaskFailure` in place of a result whose task could not finish."""
        ...

    def close(self) -> None: ...


class InProcessEngine:
    """Every drive in this process, one after the other."""

    name = "in-process"

    def __init__(self) -> None:
        self.workers = 1

    def map(
        self, fn: Callable[[Any, Any], Any], items: Sequence[Any], shared: Any
    ) -> Iterator[tuple[int, Any]]:
        for i, item in enumerate(items):
            check_interrupted()  # a signal whose first raise a finalizer swallowed
            yield i, fn(item, shared)

    def close(self) -> None:
        pass


def ray_available() -> bool:
    return importlib.util.find_spec("ray") is not None


class RayEngine:
    """Drives as Ray tasks on a local Ray cluster of *workers* CPUs, or on the cluster at *address*."""

    name = "ray"

    def __init__(self, workers: int | None = None, address: str | None = None) -> None:
        if not address:
            # A local cluster binds loopback only: Ray reads this when it is imported (here and in
            # every worker process it starts), and then takes 127.0.0.1 as every node's address.
            os.environ.setdefault(LOOPBACK_ENV, "0")
        import ray

        self._ray = ray
        options: dict[str, Any] = {
            "include_dashboard": False, "log_to_driver": False, "logging_level": logging.ERROR,
            "ignore_reinit_error": True,
        }
        if address:
            self._owned = not ray.is_initialized()
            # one BLAS thread per worker, as in the CLI (replay.cli.single_threaded_blas); a local
            # cluster's workers inherit it from this process (a runtime_env would cost seconds per worker)
            threads = {v: "1" for v in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS")}
            ray.init(address=address, runtime_env={"env_vars": threads}, **options)
        else:
            self._owned = not ray.is_initialized()
            if self._owned:
                # A local cluster listens on this machine only.
                ray.init(num_cpus=workers or os.cpu_count() or 1, _node_ip_address="127.0.0.1", **options)
        self.workers = int(ray.cluster_resources().get("CPU", 1))
        self._remote = ray.remote(num_cpus=1, max_retries=1)(_run_task)

    def map(
        self, fn: Callable[[Any, Any], Any], items: Sequence[Any], shared: Any
    ) -> Iterator[tuple[int, Any]]:
        """Items go to Ray in tasks of :meth:`chunk_size` items, at most :attr:`in_flight` tasks at a
        time (Ray's "limit pending tasks" pattern: a new task goes in as each finishes). Ray does
        all the scheduling. The chunks amortise Ray's cost per task (~5 ms here from one task's end
        to the next one's start on the same worker: 15 % of a 30 ms drive) over several small
        items; the bound keeps ``ray.wait`` short and the object store small."""
        ray = self._ray
        boxed = [ray.put(shared)]  # in a list: handed to the task unresolved, resolved once per worker
        upcoming = iter(_strided_chunks(len(items), self.chunk_size(len(items))))
        chunk_of: dict[Any, list[int]] = {}

        def submit(count: int) -> list[Any]:
            refs = []
            for chunk in itertools.islice(upcoming, count):
                refs.append(self._remote.remote(fn, [(i, items[i]) for i in chunk], boxed))
                chunk_of[refs[-1]] = chunk
            return refs

        pending = submit(self.in_flight)
        try:
            while pending:
                check_interrupted()
                done, pending = ray.wait(pending, num_returns=1)
                pending += submit(len(done))
                for ref in done:
                    chunk = chunk_of.pop(ref)
                    try:
                        results = ray.get(ref)
                    except ray.exceptions.RayError as err:  # the worker died twice, or the task raised
                        failure = TaskFailure(_reason(err))
                        results = [(i, failure) for i in chunk]
                    yield from results
        finally:
            for ref in pending:  # interrupted: stop what has not finished (it cleans up after itself)
                ray.cancel(ref)

    @property
    def in_flight(self) -> int:
        """Tasks submitted at once: enough to keep every CPU busy while results are collected."""
        return max(8, 4 * self.workers)

    def chunk_size(self, items: int) -> int:
        """Items per task: 1 unless there are many items per worker (then up to :data:`MAX_CHUNK`),
        so a small fleet, or a few long Baum-Welch runs, still spread over every worker."""
        return max(1, min(MAX_CHUNK, items // (8 * self.workers)))

    def close(self) -> None:
        if self._owned:
            self._ray.shutdown()


def make_engine(workers: int | None, address: str | None, drives: int) -> Engine:
    """Ray when installed and there is parallel work (or an address); else this process."""
    if workers is not None and workers < 1:
        raise UsageError(f"--workers must be >= 1, got {workers}")
    if address is None and (workers == 1 or drives <= 1):
        return InProcessEngine()
    if not ray_available():
        if address is not None:
            raise UsageError(f"--address {address} needs Ray: {INSTALL_HINT}")
        log.warning("Ray is not installed: the drives run one after another in this process "
                    "(for parallel workers: %s)", INSTALL_HINT)
        return InProcessEngine()
    return RayEngine(workers, address)


#: At most this many items per Ray task (a dead worker's task is retried whole: keep it short).
MAX_CHUNK = 8

#: Per worker process: the run's shared inputs, unpickled once (keyed by their object id).
_SHARED_CACHE: dict[str, Any] = {}


def _strided_chunks(count: int, size: int) -> list[list[int]]:
    """Indices 0..count-1 in chunks of about *size*, strided (chunk k holds k, k + n, k + 2n ...)
    so items given largest first, like the Baum-Welch runs, spread over the chunks."""
    n = max(1, -(-count // size))
    return [list(range(k, count, n)) for k in range(min(n, count))]


def _run_task(fn: Callable[[Any, Any], Any], chunk: list[tuple[int, Any]], boxed: list[Any]) -> list[Any]:
    """One Ray task: *fn* over a chunk of ``(index, item)``; an item that raises (a bug: *fn*
    turns bad inputs into results) becomes its TaskFailure and the chunk goes on."""
    import ray

    (ref,) = boxed
    key = ref.hex()
    shared = _SHARED_CACHE.get(key)
    if shared is None:
        shared = ray.get(ref)
        _SHARED_CACHE.clear()  # one run at a time per worker
        _SHARED_CACHE[key] = shared
    results: list[tuple[int, Any]] = []
    for index, item in chunk:
        try:
            results.append((index, fn(item, shared)))
        except Exception as err:  # reported as this item's failure; the chunk's others still run
            detail = "".join(traceback.format_exception_only(type(err), err)).strip()
            log.error("internal error on item %d:\n%s", index, traceback.format_exc())
            results.append((index, TaskFailure(f"internal error: {detail}")))
    return results


def _reason(err: BaseException) -> str:
    name = type(err).__name__
    text = str(err).strip().splitlines()
    if "WorkerCrashed" in name or "ActorDied" in name or "NodeDied" in name:
        return "its worker died twice (killed or out of memory): " + (text[0] if text else name)
    cause = getattr(err, "cause", None)
    if cause is not None:
        detail = "".join(traceback.format_exception_only(type(cause), cause)).strip()
        return f"internal error: {detail}"
    return f"{name}: {text[-1] if text else ''}"
