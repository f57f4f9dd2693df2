"""Running steps 1-7 ahead in a child process gives the very blocks, warnings and report of
running them here.

The bundled drives and damaged copies of one (cut in the middle, a corrupt chunk), each read both
ways through the whole pipeline; an error in the child reaches the parent as the same exception;
a run that stops early leaves no reading process behind; and ``replay DRIVE`` writes the same
recording either way.
"""

from __future__ import annotations

import contextlib
import functools
import logging
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Generator
from pathlib import Path

import numpy as np
import pytest
from drive_variants import T0_NS, RichDrive, mcap_chunk_bounds, rich_drive, write_drive
from rrd_helpers import read_recording

from estimator.dss_config import DssConfiguration
from estimator.models import MetastateModels
from replay.ahead import Ahead, worth_running_ahead
from replay.can import CanDecoder
from replay.errors import DriveError
from replay.pipeline import DrivePipeline, ResultBlock
from replay.settings import Settings
from replay.setup import EstimatorSetup, map_source, shipped_models_path, truth_for
from replay.sources import open_drive
from replay.terminal import collect_warnings

RECORDINGS = Path(__file__).resolve().parents[1] / "recordings"

pytestmark = pytest.mark.skipif("fork" not in __import__("multiprocessing").get_all_start_methods(),
                                reason="running ahead forks")


@functools.cache
def setup() -> EstimatorSetup:
    return EstimatorSetup(CanDecoder.from_files(), MetastateModels.load(shipped_models_path()),
                          DssConfiguration.load(), Settings())


def replay_blocks(path: Path, *, ahead: bool) -> tuple[list[ResultBlock], dict[str, object], list[str]]:
    """Every result block of *path*, what the drive says once read, and the pipeline's warnings."""
    with open_drive(path) as drive:
        pipeline = DrivePipeline(drive, setup(), road_map=map_source(None, path), truth=truth_for(None, path),
                                 explain=True, ahead=ahead)
        try:
            blocks = list(pipeline.blocks())
        finally:
            pipeline.close()
        return blocks, drive.reading_state(), pipeline.warnings()


def assert_same_run(here: tuple[list[ResultBlock], dict[str, object], list[str]],
                    ahead: tuple[list[ResultBlock], dict[str, object], list[str]]) -> None:
    blocks, state, warnings = here
    blocks_ahead, state_ahead, warnings_ahead = ahead
    assert len(blocks_ahead) == len(blocks)
    for a, b in zip(blocks, blocks_ahead, strict=True):
        for name in ("t_ns", "index", "signals", "ages_s"):
            np.testing.assert_array_equal(getattr(a.observations, name), getattr(b.observations, name))
        assert a.aligned.fixes == b.aligned.fixes
        assert a.aligned.images == b.aligned.images
        assert a.aligned.texts == b.aligned.texts
        assert a.aligned.projection == b.aligned.projection
        assert a.gap == b.gap
        np.testing.assert_array_equal(a.css.x, b.css.x)
        np.testing.assert_array_equal(a.css.variances, b.css.variances)
        np.testing.assert_array_equal(a.features, b.features)
        assert (a.road is None) == (b.road is None)
        if a.road is not None and b.road is not None:
            assert a.road.state.tolist() == b.road.state.tolist()
            assert a.road.basis.tolist() == b.road.basis.tolist()
        for name in ("rc", "ecs", "tcs"):
            assert getattr(a.external, name) == getattr(b.external, name)
        assert (a.context is None) == (b.context is None)
        if a.context is not None and b.context is not None:
            assert a.context.projection == b.context.projection
            assert (a.context.road_map is None) == (b.context.road_map is None)
            if a.context.road_map is not None and b.context.road_map is not None:
                assert a.context.road_map.path == b.context.road_map.path
                assert len(a.context.road_map.ways) == len(b.context.road_map.ways)
        assert a.dss.estimate == b.dss.estimate
        assert a.dss.members == b.dss.members and a.dss.predicted_next == b.dss.predicted_next
        np.testing.assert_array_equal(a.dss.loglik, b.dss.loglik)
        np.testing.assert_array_equal(a.dss.posterior, b.dss.posterior)
        assert a.truth == b.truth
        assert a.explain is not None and b.explain is not None
        np.testing.assert_array_equal(a.explain.parts, b.explain.parts)
        assert [(e.frame, e.kind) for e in a.events] == [(e.frame, e.kind) for e in b.events]
    assert state_ahead == state
    assert warnings_ahead == warnings


@pytest.mark.parametrize("stem", ["short_city", "demo_helsinki"])
def test_a_bundled_drive_run_ahead_is_the_same_run(stem: str) -> None:
    path = RECORDINGS / f"{stem}.mcap"
    here = replay_blocks(path, ahead=False)
    assert len(here[0]) > 3 and here[0][0].aligned.projection is not None
    assert_same_run(here, replay_blocks(path, ahead=True))


def test_a_damaged_drive_run_ahead_says_what_running_here_says(tmp_path: Path) -> None:
    source = (RECORDINGS / "short_city.mcap").read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(source[: len(source) * 2 // 3])  # summary and footer lost, the rest read by a scan
    corrupt = tmp_path / "corrupt.mcap"
    bounds = mcap_chunk_bounds(RECORDINGS / "short_city.mcap")
    middle = (bounds[len(bounds) // 2] + bounds[len(bounds) // 2 + 1]) // 2
    data = bytearray(source)
    data[middle : middle + 16] = bytes(16)  # a corrupt chunk: its data is lost, the rest is read
    corrupt.write_bytes(bytes(data))
    for path in (cut, corrupt):
        here = replay_blocks(path, ahead=False)
        assert here[1]["partial"], path
        assert_same_run(here, replay_blocks(path, ahead=True))


@pytest.mark.parametrize(("fmt", "options"), [("mcap", {}), ("rosbag2", {"storage": "sqlite3"}),
                                               ("rosbag2", {}), ("ros1", {})])
def test_every_container_with_a_gap_and_every_stream_is_the_same_run(
        tmp_path: Path, fmt: str, options: dict[str, str]) -> None:
    """GPS (some without a fix), CAN (with RTR and error frames), camera, IMU and ECS/TCS strings,
    two parts 20 s apart (a gap: the estimator restarts), in each container the child reopens
    (an sqlite3 rosbag2 is opened anew, never shared across the fork)."""
    rng = np.random.default_rng(7)
    first, second = rich_drive(rng, 12.0), rich_drive(rng, 12.0, T0_NS + 32_000_000_000)
    both = RichDrive(first.gps + second.gps, first.can + second.can, first.images + second.images,
                     first.texts + second.texts, first.imu + second.imu)
    path = write_drive(both, tmp_path / ("drive.bag" if fmt == "ros1" else "drive"), fmt, **options)
    if fmt == "mcap":
        path = path.rename(tmp_path / "drive.mcap")
    here = replay_blocks(path, ahead=False)
    assert any(e.kind == "reset" for b in here[0] for e in b.events), "the gap should restart the DSS"
    assert any(b.gap is not None for b in here[0])
    assert_same_run(here, replay_blocks(path, ahead=True))


def test_an_error_in_the_reading_process_is_raised_here(tmp_path: Path) -> None:
    path = tmp_path / "drive.mcap"
    shutil.copy(RECORDINGS / "short_city.mcap", path)
    with open_drive(path) as drive:
        # the child opens the drive again: by then the file is no longer a drive
        path.write_bytes(b"not a drive at all")
        pipeline = DrivePipeline(drive, setup(), ahead=True)
        with pytest.raises(DriveError, match=r"drive\.mcap: not a drive"):
            list(pipeline.blocks())
        pipeline.close()


def test_a_run_that_stops_early_leaves_no_reading_process() -> None:
    path = RECORDINGS / "demo_helsinki.mcap"
    with open_drive(path) as drive:
        pipeline = DrivePipeline(drive, setup(), ahead=True)
        blocks = pipeline.blocks()
        next(blocks)
        process = pipeline._ahead._process  # type: ignore[union-attr]
        assert process.is_alive()
        blocks.close()  # the consumer gave up (an error in the sink, Ctrl-C)
        assert not process.is_alive()
        pipeline.close()  # and closing again is harmless


def test_replay_writes_the_same_recording_run_ahead_or_not(tmp_path: Path) -> None:
    """The CLI end to end (the child's fork included): every entity's rows, read back from the files."""
    recordings = {}
    for flag in ("0", "1"):
        out = tmp_path / f"ahead{flag}.rrd"
        env = {**os.environ, "REPLAY_AHEAD": flag, "RERUN_ANALYTICS": "0"}
        drive = RECORDINGS / "short_city.mcap"
        subprocess.run([sys.executable, "-m", "replay.cli", str(drive), "-o", str(out), "-q"],
                       check=True, env=env, timeout=120)
        recordings[flag] = {
            path: [{k: v for k, v in row.items() if not k.startswith("log_")}
                   for row in entity.static + entity.rows]
            for path, entity in read_recording(out).items()
            if path != "/__properties"  # the recording's own metadata: the wall clock at its start
        }
    wanted = os.environ.get("REPLAY_AHEAD", "1") != "0" and sys.platform.startswith("linux")
    assert worth_running_ahead() == (wanted and len(os.sched_getaffinity(0)) >= 2)  # what replay uses
    assert {"/dss/estimate", "/explain/hidden_state", "/vehicle/gps", "/css/speed"} <= recordings["1"].keys()
    assert recordings["1"].keys() == recordings["0"].keys()
    for path, rows in recordings["0"].items():
        assert recordings["1"][path] == rows, path


# ---- the mechanism alone (replay.ahead.Ahead) ------------------------------------------------------


def _counting(n: int) -> Generator[int, None, str]:
    logging.getLogger("estimator.dss").warning("a warning logged in the child")
    yield from range(n)
    return f"counted {n}"


def _failing() -> Generator[int, None, None]:
    yield 1
    raise DriveError("drive.mcap: read error: Input/output error")


class _Unpicklable(Exception):
    def __init__(self, a: int, b: int) -> None:  # pickles as (message,): cannot be rebuilt
        super().__init__(f"{a}/{b}")


def _failing_oddly() -> Generator[int, None, None]:
    yield 1
    raise _Unpicklable(1, 2)


def _dying() -> Generator[int, None, None]:
    yield 1
    os._exit(9)


def _drain(ahead: Ahead[int, object]) -> tuple[list[int], object]:
    got: list[int] = []
    items = ahead.items()
    while True:
        try:
            got.append(next(items))
        except StopIteration as stop:
            return got, stop.value


def test_items_their_result_and_what_the_child_logged_arrive_here() -> None:
    with collect_warnings() as logged:
        ahead = Ahead(functools.partial(_counting, 2000), path=Path("drive.mcap"), name="test")
        got, result = _drain(ahead)
    assert got == list(range(2000)) and result == "counted 2000"
    assert "a warning logged in the child" in logged  # as if logged here: the recording gets it


def test_errors_in_the_child_are_raised_here() -> None:
    with pytest.raises(DriveError, match="Input/output error"):
        _drain(Ahead(_failing, path=Path("drive.mcap"), name="test"))
    with pytest.raises(DriveError, match=r"drive\.mcap: .*cannot be read back"):
        _drain(Ahead(_failing_oddly, path=Path("drive.mcap"), name="test"))
    with pytest.raises(DriveError, match=r"drive\.mcap: the process .* ended unexpectedly \(exit code 9\)"):
        _drain(Ahead(_dying, path=Path("drive.mcap"), name="test"))


def test_without_a_process_to_spare_the_run_stays_in_this_process(monkeypatch: pytest.MonkeyPatch) -> None:
    """A fork that fails (a process limit; as root here one cannot be set, so the start is made to
    fail) costs nothing but the speed: the same run, in one process."""
    import multiprocessing.process

    def refuse(self: object) -> None:
        raise BlockingIOError(11, "Resource temporarily unavailable")

    path = RECORDINGS / "short_city.mcap"
    here = replay_blocks(path, ahead=False)
    monkeypatch.setattr(multiprocessing.process.BaseProcess, "start", refuse)
    with open_drive(path) as drive:
        pipeline = DrivePipeline(drive, setup(), road_map=map_source(None, path), truth=truth_for(None, path),
                                 explain=True, ahead=True)
        assert pipeline._ahead is None
        blocks = list(pipeline.blocks())
        assert_same_run(here, (blocks, drive.reading_state(), pipeline.warnings()))


def test_the_child_ends_when_the_parent_is_killed(tmp_path: Path) -> None:
    """SIGKILL of the parent (the OOM killer, a scheduler) leaves no child behind: with the pipe
    full, the child's next send fails as soon as no reader is left (it must not hold one itself)."""
    script = tmp_path / "parent.py"
    script.write_text(
        "import itertools, sys, time\n"
        "from pathlib import Path\n"
        "from replay.ahead import Ahead\n"
        "def endless():\n"
        "    yield from itertools.count()\n"
        "ahead = Ahead(endless, path=Path('drive.mcap'), name='test')\n"
        "print(ahead._process.pid, flush=True)\n"
        "time.sleep(60)\n"
    )
    parent = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    assert parent.stdout is not None
    child = int(parent.stdout.readline())
    time.sleep(0.5)  # the child fills the pipe and waits on it
    parent.kill()
    parent.wait(timeout=10)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        try:
            os.kill(child, 0)
        except ProcessLookupError:
            return
        _reap(child)
        time.sleep(0.05)
    os.kill(child, 9)
    raise AssertionError("the child outlived its parent by 10 s")


def _reap(pid: int) -> None:
    """The orphan is re-parented to init (or to this process, as a subreaper): reap it if ours."""
    with contextlib.suppress(ChildProcessError):
        os.waitpid(pid, os.WNOHANG)
