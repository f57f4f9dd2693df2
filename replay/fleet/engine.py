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
        """Ray's "limit pending tasks" pattern: at most :attr:`in_flight` tasks are submitted at a
        time, and a new one goes in as each finishes. Ray still does all the scheduling; the bound
        keeps ``ray.wait`` short (it scans every ref it is given, once per completion: with all of a
        500-drive fleet pending that was a few ms per drive) and the object store small."""
        ray = self._ray
        boxed = [ray.put(shared)]  # in a list: handed to the task unresolved, resolved once per worker
        index: dict[Any, int] = {}
        upcoming = iter(enumerate(items))

        def submit(count: int) -> list[Any]:
            refs = []
            for i, item in itertools.islice(upcoming, count):
                refs.append(self._remote.remote(fn, item, boxed))
                index[refs[-1]] = i
            return refs

        pending = submit(self.in_flight)
        try:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                pending += submit(len(done))
                for ref in done:
                    i = index.pop(ref)
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayError as err:  # the worker died twice, or the task raised
                        result = TaskFailure(_reason(err))
                    yield i, result
        finally:
            for ref in pending:  # interrupted: stop what has not finished (it cleans up after itself)
                ray.cancel(ref)

    @property
    def in_flight(self) -> int:
        """Tasks submitted at once: enough to keep every CPU busy while results are collected."""
        return max(8, 4 * self.workers)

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


#: Per worker process: the run's shared inputs, unpickled once (keyed by their object id).
_SHARED_CACHE: dict[str, Any] = {}


def _run_task(fn: Callable[[Any, Any], Any], item: Any, boxed: list[Any]) -> Any:
    import ray

    (ref,) = boxed
    key = ref.hex()
    shared = _SHARED_CACHE.get(key)
    if shared is None:
        shared = ray.get(ref)
        _SHARED_CACHE.clear()  # one run at a time per worker
        _SHARED_CACHE[key] = shared
    return fn(item, shared)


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
