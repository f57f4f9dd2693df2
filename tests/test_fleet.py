"""`replay batch`, eval and train over fleets: real drives, a real local Ray cluster, a real S3 server.

The fleet is a folder tree of bundled and simulated drives with one corrupt file among them. The
batch runs on a local Ray cluster of two workers (started once for this module, on 127.0.0.1);
its pooled figures must equal ``replay eval`` run in this process on the good drives; a second
run skips everything; touching one drive redoes only it; killing a worker retries its drive
once; Ctrl-C keeps what finished and leaves no partial file; the same batch reads from and writes
to a real S3-compatible server (moto's server mode, on loopback).
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pandas as pd
import pytest
from rrd_helpers import read_recording, short_route, write_labelled_drive

from replay import entities as ep
from replay.cli import main
from replay.fleet.inputs import expand_drives

ray = pytest.importorskip("ray", reason="the fleet extra (Ray) is not installed")

RECORDINGS = Path(__file__).resolve().parents[1] / "recordings"
T0_NS = 1_767_225_600_000_000_000


@pytest.fixture(scope="module")
def ray_cluster() -> Iterator[None]:
    """A local Ray cluster of two workers on loopback, shared by this module's tests."""
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, _node_ip_address="127.0.0.1",
             logging_level="ERROR")
    yield
    ray.shutdown()


@pytest.fixture(scope="module")
def fleet(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """city/short_city (bundled, with its map), sim/day1/a, sim/day2/b (simulated, labelled),
    sim/day2/broken.mcap (not a drive), and an unlabelled simulated drive."""
    root = tmp_path_factory.mktemp("fleet")
    city = root / "city"
    city.mkdir()
    for name in ("short_city.mcap", "short_city.labels.csv", "helsinki_centre.osm.pbf"):
        shutil.copy(RECORDINGS / name, city / name)
    for folder, seed in (("sim/day1", 5), ("sim/day2", 6)):
        (root / folder).mkdir(parents=True)
        t0_ns = T0_NS + seed * 10**12
        write_labelled_drive(root / folder / "drive.mcap", short_route(), seed=seed, t0_ns=t0_ns)
    write_labelled_drive(root / "sim" / "unlabelled.mcap", short_route(), seed=7, labels=False)
    (root / "sim" / "day2" / "broken.mcap").write_bytes(b"\x89MCAP0\r\n" + os.urandom(5000))
    return root


def batch(*args: object) -> int:
    return main(["batch", *map(str, args), "-q"])


def test_fleet_inputs_folders_globs_lists(fleet: Path, tmp_path: Path) -> None:
    names = {r.name for r in expand_drives([fleet])}
    assert names == {"short_city", "day1__drive", "day2__drive", "unlabelled", "broken"}
    assert {r.name for r in expand_drives([str(fleet / "sim" / "**" / "drive.mcap")])} == {
        "day1__drive", "day2__drive"}
    listing = tmp_path / "drives.txt"
    listing.write_text(f"# two drives\n{fleet / 'city' / 'short_city.mcap'}\n{fleet / 'sim' / 'day1'}\n")
    assert sorted(r.name for r in expand_drives([f"@{listing}"])) == ["drive", "short_city"]
    with pytest.raises(Exception, match="no drive found"):
        expand_drives([tmp_path])


def test_broken_links_fifos_and_link_loops_in_a_tree(fleet: Path, tmp_path: Path,
                                                     caplog: pytest.LogCaptureFixture) -> None:
    """A dangling ``.mcap`` link (it crashed the listing with a traceback), a FIFO (never opened)
    and a link back up the tree (``**`` followed it 40 levels deep: 41 copies of one drive)."""

    def tree_at(tree: Path) -> Path:
        (tree / "sub").mkdir(parents=True)
        shutil.copy(fleet / "sim" / "day1" / "drive.mcap", tree / "sub" / "drive.mcap")
        shutil.copy(fleet / "sim" / "day1" / "drive.labels.csv", tree / "sub" / "drive.labels.csv")
        (tree / "dangling.mcap").symlink_to(tmp_path / "gone.mcap")
        os.mkfifo(tree / "fifo.mcap")
        (tree / "sub" / "loop").symlink_to(tree)
        return tree

    # two trees: the CLI's logging prints each warning once per process (replay.terminal)
    for tree, spec in ((tree_at(tmp_path / "a"), "{tree}"), (tree_at(tmp_path / "b"), "{tree}/**/*.mcap")):
        caplog.clear()
        refs = expand_drives([spec.format(tree=tree)])
        assert [r.uri for r in refs] == [str(tree / "sub" / "drive.mcap")]
        warned = [r.getMessage() for r in caplog.records if r.levelname == "WARNING"]
        assert sorted(warned) == [f"{tree / 'dangling.mcap'}: a broken symbolic link, skipped",
                                  f"{tree / 'fifo.mcap'}: not a regular file, skipped"]
        assert main(["eval", str(tree), str(tree / "**" / "*.mcap"), "-q"]) == 0


def test_names_the_file_system_cannot_hold(fleet: Path, tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    """A drive named with 248 characters has no room for ``<stem>.labels.csv`` beside it: looking
    for it raised ENAMETOOLONG (a traceback; in a folder the drive was skipped), and the recording
    beside it was refused (the writer's pipe, ``<name>.pipe``, did not fit). A name of 256 or more,
    and a link to itself, are one line and exit 2."""
    folder = tmp_path / "drives"
    folder.mkdir()
    long_drive = folder / f"{'d' * 248}.mcap"
    shutil.copy(fleet / "sim" / "day1" / "drive.mcap", long_drive)
    assert [r.uri for r in expand_drives([folder])] == [str(long_drive)]
    assert main([str(long_drive), "-o", str(tmp_path / "long.rrd"), "-q"]) == 0
    assert (tmp_path / "long.rrd").is_file()
    assert main([str(long_drive), "-q"]) == 0  # beside it: 252 characters (its pipe was 257)
    assert long_drive.with_suffix(".rrd").is_file()
    (tmp_path / "self.mcap").symlink_to(tmp_path / "self.mcap")
    for spec, reason in ((folder / f"{'e' * 256}.mcap", "File name too long"),
                         (tmp_path / "self.mcap", "Too many levels of symbolic links")):
        capsys.readouterr()
        assert main([str(spec), "-q"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert err == [f"replay: error: {spec}: {reason}"]


def test_an_object_store_listing_groups_rosbag2_directories(tmp_path: Path) -> None:
    """The listing of a URL (here ``file://``, the same code as ``s3://``): a rosbag2 directory is
    one drive with its files' total size, the files inside it are not drives of their own."""
    (tmp_path / "bag").mkdir()
    (tmp_path / "bag" / "metadata.yaml").write_text("rosbag2_bagfile_information: {}\n")
    (tmp_path / "bag" / "bag_0.mcap").write_bytes(b"12345")
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "drive.mcap").write_bytes(b"123")
    refs = {r.uri.removeprefix(f"file://{tmp_path}/"): (r.kind, r.size) for r in expand_drives([f"file://{tmp_path}"])}
    metadata_size = (tmp_path / "bag" / "metadata.yaml").stat().st_size
    assert refs == {"bag": ("rosbag2", 5 + metadata_size), "sub/drive.mcap": ("mcap", 3)}


def test_an_out_dir_inside_the_input_tree_is_not_read_as_drives(fleet: Path, tmp_path: Path) -> None:
    """The second run found the first one's recordings/*.replay.mcap as drives and failed on them."""
    tree = tmp_path / "tree"
    tree.mkdir()
    for name in ("drive.mcap", "drive.labels.csv"):
        shutil.copy(fleet / "sim" / "day1" / name, tree / name)
    out = tree / "results"
    assert batch(tree, "--out-dir", out, "--workers", "1", "--mcap-out") == 0
    assert (out / "recordings" / "drive.replay.mcap").is_file()
    for spec in (tree, str(tree / "**" / "*.mcap")):
        assert [r.uri for r in expand_drives([spec])] == [str(tree / "drive.mcap")]
    assert batch(tree, "--out-dir", out, "--workers", "1", "--mcap-out") == 0  # all skipped, none failed
    assert {p.stem for p in (out / "manifests").glob("*.json")} == {"drive"}


@pytest.fixture(scope="module")
def batch_run(fleet: Path, tmp_path_factory: pytest.TempPathFactory, ray_cluster: None) -> Path:
    out = tmp_path_factory.mktemp("batch") / "out"
    assert batch(fleet, "--out-dir", out, "--workers", "2") == 3  # one drive failed
    return out


def test_batch_outputs_and_failures(batch_run: Path) -> None:
    good = {"short_city", "day1__drive", "day2__drive", "unlabelled"}
    for name in good:
        assert (batch_run / "recordings" / f"{name}.rrd").is_file(), name
        assert (batch_run / "frames" / f"{name}.parquet").is_file(), name
        assert (batch_run / "manifests" / f"{name}.json").is_file(), name
    failures = pd.read_parquet(batch_run / "failures.parquet")
    assert failures["drive"].tolist() == ["broken"]
    assert "broken.mcap" in failures["reason"][0]
    drives = pd.read_parquet(batch_run / "drives.parquet")
    assert set(drives["drive"]) == good
    assert drives.set_index("drive")["frame_accuracy"].isna().tolist().count(True) == 1  # unlabelled
    frames = pd.read_parquet(batch_run / "frames")
    assert set(frames["drive"]) == good
    assert int(drives["frames"].sum()) == len(frames)
    assert not list(batch_run.rglob(".replay-partial-*"))


def test_pooled_figures_equal_eval_in_one_process(batch_run: Path, fleet: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    labelled = [fleet / "city" / "short_city.mcap", fleet / "sim" / "day1" / "drive.mcap",
                fleet / "sim" / "day2" / "drive.mcap"]
    capsys.readouterr()
    assert main(["eval", *map(str, labelled), "--json", "--workers", "1", "-q"]) == 0
    alone = json.loads(capsys.readouterr().out)
    pooled = json.loads((batch_run / "evaluation.json").read_text())
    assert pooled["failed"] and pooled["failed"][0]["drive"] == "broken"
    for key in ("drives", "frames", "frame_accuracy", "macro_f1", "events", "confusion", "per_maneuver"):
        assert pooled[key] == alone[key], key


def test_frames_table_matches_the_recording(batch_run: Path) -> None:
    frames = pd.read_parquet(batch_run / "frames" / "short_city.parquet")
    entities = read_recording(batch_run / "recordings" / "short_city.rrd")

    def lane(path: str) -> list[str]:
        changes = {row["frame"]: row["StateChange:state"][0] for row in entities[path].rows}
        shown, current = [], None
        for frame in frames["frame"]:
            current = changes.get(frame, current)
            shown.append(current)
        return shown

    assert lane(ep.DSS_ESTIMATE) == frames["estimate"].tolist()
    assert lane(ep.TRUTH_MANEUVER) == frames["truth"].tolist()
    speed = {row["frame"]: row["Scalars:scalars"][0] for row in entities[ep.css_path("speed")].rows}
    finite = frames[frames["css_speed"].notna()]  # no row before the filter has a speed
    assert set(speed) == set(finite["frame"])
    assert [speed[f] for f in finite["frame"]] == pytest.approx(finite["css_speed"].tolist())


def test_resume_skips_what_is_done_and_redoes_a_touched_drive(batch_run: Path, fleet: Path) -> None:
    manifests = {p.name: p.stat().st_mtime_ns for p in (batch_run / "manifests").iterdir()}
    assert batch(fleet, "--out-dir", batch_run, "--workers", "2") == 3  # the broken drive is tried again
    assert {p.name: p.stat().st_mtime_ns for p in (batch_run / "manifests").iterdir()} == manifests
    drive = fleet / "sim" / "day1" / "drive.mcap"
    stamp = time.time() + 5
    os.utime(drive, (stamp, stamp))
    assert batch(fleet, "--out-dir", batch_run, "--workers", "2") == 3
    after = {p.name: p.stat().st_mtime_ns for p in (batch_run / "manifests").iterdir()}
    assert [n for n in after if after[n] != manifests[n]] == ["day1__drive.json"]


def _task_workers() -> list[int]:
    """PIDs of Ray worker processes running one of our tasks (Ray names them after the task)."""
    pids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmdline = (entry / "cmdline").read_bytes()
            except OSError:
                continue
            if cmdline.startswith(b"ray::_run_task"):
                pids.append(int(entry.name))
    return pids


def _kill_workers_while(run: threading.Thread, kills: int) -> int:
    killed = 0
    seen: set[int] = set()
    while run.is_alive() and killed < kills:
        for pid in _task_workers():
            if pid not in seen:
                seen.add(pid)
                time.sleep(0.2)  # let it get into the drive
                os.kill(pid, signal.SIGKILL)
                killed += 1
                break
        time.sleep(0.05)
    return killed


@pytest.mark.parametrize("kills, expected", [(1, 0), (2, 3)])
def test_a_killed_worker_retries_its_drive_once(fleet: Path, tmp_path: Path, ray_cluster: None,
                                                kills: int, expected: int) -> None:
    out = tmp_path / "out"
    drive = RECORDINGS / "demo_helsinki.mcap"  # a few seconds of work: time to find its worker
    codes: list[int] = []
    # --address auto: the module's cluster, and Ray even for one drive
    run = threading.Thread(target=lambda: codes.append(batch(drive, "--out-dir", out, "--address", "auto")))
    run.start()
    killed = _kill_workers_while(run, kills)
    run.join(timeout=300)
    assert killed == kills
    assert codes == [expected]
    if expected == 0:
        assert (out / "recordings" / "demo_helsinki.rrd").is_file()
    else:
        reason = pd.read_parquet(out / "failures.parquet")["reason"][0]
        assert "worker died" in reason
    assert not list(out.rglob(".replay-partial-*"))


def test_ctrl_c_keeps_what_finished_and_no_partial_file(fleet: Path, tmp_path: Path) -> None:
    # ten drives, so that several are still to do when the first manifest appears (with four short
    # ones all could finish between that and the signal)
    drives = tmp_path / "drives"
    drives.mkdir()
    names = {f"drive_{k:02d}" for k in range(10)}
    for k, name in enumerate(sorted(names)):
        source = fleet / "sim" / ("day1" if k % 2 else "day2") / "drive.mcap"
        shutil.copy(source, drives / f"{name}.mcap")
        shutil.copy(source.with_suffix(".labels.csv"), drives / f"{name}.labels.csv")
    out = tmp_path / "out"
    env = {**os.environ, "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0"}
    command = [sys.executable, "-m", "replay.cli", "batch", str(drives), "--out-dir", str(out),
               "--workers", "1"]
    proc = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 120
    while time.time() < deadline and not list((out / "manifests").glob("*.json")):
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err.decode()
    done = {p.stem for p in (out / "manifests").glob("*.json")}
    assert 1 <= len(done) < len(names)
    assert not list(out.rglob(".replay-partial-*"))
    again = subprocess.run([*command, "-q"], env=env, capture_output=True, timeout=300)
    assert again.returncode == 0, again.stderr.decode()
    assert {p.stem for p in (out / "manifests").glob("*.json")} == names


# ---- object storage: a real S3-compatible server on loopback -------------------------------------------


@pytest.fixture(scope="module")
def s3_server() -> Iterator[str]:
    moto_server = pytest.importorskip("moto.server")
    pytest.importorskip("s3fs")
    server = moto_server.ThreadedMotoServer(ip_address="127.0.0.1", port=0)
    server.start()
    host, port = server.get_host_and_port()
    os.environ.update(AWS_ACCESS_KEY_ID="test", AWS_SECRET_ACCESS_KEY="test", AWS_DEFAULT_REGION="us-east-1")
    yield f"http://{host}:{port}"
    server.stop()


def test_batch_from_and_to_s3(fleet: Path, s3_server: str, ray_cluster: None, tmp_path: Path) -> None:
    import s3fs

    # credentials in the options: the workers (started before this test) do not see its environment
    options = {"key": "test", "secret": "test", "client_kwargs": {"endpoint_url": s3_server}}
    fs = s3fs.S3FileSystem(**options)
    fs.mkdir("drives")
    fs.mkdir("results")
    for name in ("short_city.mcap", "short_city.labels.csv", "helsinki_centre.osm.pbf"):
        fs.put_file(str(fleet / "city" / name), f"drives/city/{name}")
    fs.put_file(str(fleet / "sim" / "day1" / "drive.mcap"), "drives/sim/day1/drive.mcap")
    fs.put_file(str(fleet / "sim" / "day1" / "drive.labels.csv"), "drives/sim/day1/drive.labels.csv")
    code = batch("s3://drives/", "--out-dir", "s3://results/run1", "--workers", "2",
                 "--storage-options", json.dumps(options))
    assert code == 0
    keys = set(fs.find("results/run1"))
    for name in ("short_city", "drive"):
        assert f"results/run1/recordings/{name}.rrd" in keys
        assert f"results/run1/frames/{name}.parquet" in keys
    local = tmp_path / "local"
    assert batch(fleet / "city" / "short_city.mcap", fleet / "sim" / "day1", "--out-dir", local,
                 "--workers", "1") == 0
    remote = json.loads(fs.cat_file("results/run1/evaluation.json"))
    assert remote["frame_accuracy"] == json.loads((local / "evaluation.json").read_text())["frame_accuracy"]
    frames = pd.read_parquet("s3://results/run1/frames", storage_options=options)
    assert set(frames["drive"]) == {"short_city", "drive"}
    # a second run finds everything done in the bucket
    assert batch("s3://drives/", "--out-dir", "s3://results/run1", "--workers", "2",
                 "--storage-options", json.dumps(options)) == 0
    # an out-dir under the input prefix: its recordings/*.replay.mcap are not drives the next time
    inside = ["s3://drives/", "--out-dir", "s3://drives/out", "--workers", "1", "--mcap-out",
              "--storage-options", json.dumps(options)]
    assert batch(*inside) == 0 and fs.exists("drives/out/recordings/drive.replay.mcap")
    assert batch(*inside) == 0
    assert sorted(fs.ls("drives/out/manifests")) == ["drives/out/manifests/drive.json",
                                                     "drives/out/manifests/short_city.json"]


def test_mcap_out_holds_the_estimate_topics(fleet: Path, tmp_path: Path) -> None:
    """--mcap-out: the estimate, log-likelihoods, RC and events as ROS 2 topics a tool can plot."""
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    out = tmp_path / "out"
    assert batch(fleet / "city" / "short_city.mcap", "--out-dir", out, "--workers", "1", "--mcap-out") == 0
    frames = pd.read_parquet(out / "frames" / "short_city.parquet")
    path = out / "recordings" / "short_city.replay.mcap"
    store = get_typestore(Stores.ROS2_HUMBLE)
    with AnyReader([path], default_typestore=store) as reader:
        topics = {c.topic: c.msgtype for c in reader.connections}
        assert topics["/replay/estimate"] == "std_msgs/msg/String"
        assert topics["/replay/loglik/Straight"] == "std_msgs/msg/Float64"
        assert {"/replay/rc", "/replay/truth", "/replay/margin", "/replay/events"} <= set(topics)
        estimate = [c for c in reader.connections if c.topic == "/replay/estimate"]
        rows = [(t, reader.deserialize(raw, c.msgtype).data) for c, t, raw in reader.messages(estimate)]
    assert [t for t, _ in rows] == frames["t_ns"].tolist()
    assert [text for _, text in rows] == frames["estimate"].tolist()


def test_train_on_ray_gives_the_models_of_training_in_one_process(fleet: Path, tmp_path: Path,
                                                                   ray_cluster: None) -> None:
    """Features per drive and every Baum-Welch restart run as Ray tasks on two workers; the seeds
    are per job, so the model file's parameters equal (to round-off) those of the same training here."""
    import numpy as np

    from estimator.models import MetastateModels

    labelled = [fleet / "city" / "short_city.mcap", fleet / "sim" / "day1" / "drive.mcap",
                fleet / "sim" / "day2" / "drive.mcap"]
    small = ["--min-examples", "1", "--states", "2", "--mix", "2", "-q"]
    here, there = tmp_path / "here.npz", tmp_path / "there.npz"
    assert main(["train", *map(str, labelled), "-o", str(here), "--workers", "1", *small]) == 0
    assert main(["train", *map(str, labelled), "-o", str(there), "--workers", "2", *small]) == 0
    a, b = MetastateModels.load(here), MetastateModels.load(there)
    assert a.maneuvers == b.maneuvers and len(a.maneuvers) >= 3
    for maneuver in a.maneuvers:
        for field in ("startprob", "transmat", "weights", "means", "covars"):
            # Equal to round-off: a Ray worker runs BLAS on one thread, this process on all cores,
            # and a threaded sum may add in another order (seen: 2e-13 relative on a CI machine).
            np.testing.assert_allclose(getattr(a.params[maneuver], field),
                                       getattr(b.params[maneuver], field), rtol=1e-9, atol=1e-300,
                                       err_msg=f"{maneuver} {field}")
    here_ll, there_ll = a.provenance["restart_final_loglik"], b.provenance["restart_final_loglik"]
    assert here_ll.keys() == there_ll.keys()
    for maneuver in here_ll:
        np.testing.assert_allclose(here_ll[maneuver], there_ll[maneuver], rtol=1e-9)


def test_the_engine_runs_more_tasks_than_it_keeps_in_flight(ray_cluster: None) -> None:
    """The Ray engine submits at most ``in_flight`` tasks at a time: every one of a longer list
    still runs exactly once and comes back with its index."""
    import operator

    from replay.fleet.engine import RayEngine

    engine = RayEngine()
    items = list(range(5 * engine.in_flight + 3))
    seen = list(engine.map(operator.add, items, 1000))
    engine.close()
    assert sorted(i for i, _ in seen) == items
    assert all(result == i + 1000 for i, result in seen)
