"""`--serve` listens on 127.0.0.1 unless `--bind` says otherwise (issue 10, item 12).

The recording holds the GPS track and camera images (personal data) and the gRPC server has no
authentication, so by default it must not be reachable from anywhere but this machine's loopback.
The test builds two network namespaces joined by a veth pair -- "this machine" (10.213.0.1) and
"another machine" (10.213.0.2) -- runs `replay DRIVE --serve` in the first, and connects from both:
by default only 127.0.0.1 of the first answers (its own 10.213.0.1 and the other machine are refused);
with ``--bind 0.0.0.0`` the other machine gets in. Private namespaces also keep the fixed port 9876
clear of anything else running here. Needs root (``ip netns``); skipped otherwise.
"""

from __future__ import annotations

import contextlib
import errno
import os
import secrets
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from cli_helpers import RECORDINGS, REPO

from replay.run import SERVE_PORT

SERVER_IP, CLIENT_IP = "10.213.0.1", "10.213.0.2"

PROBE = """
import socket, sys
with socket.socket() as s:
    s.settimeout(3)
    print(s.connect_ex((sys.argv[1], int(sys.argv[2]))))
"""


def _ip(*argv: str) -> None:
    subprocess.run(["ip", *argv], check=True, capture_output=True, text=True)


@pytest.fixture
def two_machines() -> Iterator[tuple[str, str]]:
    """Two network namespaces (server, client) joined by a veth pair; removed afterwards."""
    if os.geteuid() != 0 or shutil.which("ip") is None:
        pytest.skip("network namespaces need root and iproute2")
    tag = secrets.token_hex(3)
    server, client = f"replay-srv-{tag}", f"replay-cli-{tag}"
    try:
        _ip("netns", "add", server)
        _ip("netns", "add", client)
        _ip("-n", server, "link", "add", "v0", "type", "veth", "peer", "name", "v1", "netns", client)
        for ns, dev, address in ((server, "v0", SERVER_IP), (client, "v1", CLIENT_IP)):
            _ip("-n", ns, "link", "set", "lo", "up")
            _ip("-n", ns, "addr", "add", f"{address}/24", "dev", dev)
            _ip("-n", ns, "link", "set", dev, "up")
    except subprocess.CalledProcessError as err:
        for ns in (server, client):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)
        pytest.skip(f"cannot make network namespaces here: {err.stderr.strip()}")
    try:
        yield server, client
    finally:
        for ns in (server, client):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)


def _connect(ns: str, address: str) -> int:
    """0 when a TCP connection to *address*:9876 from namespace *ns* succeeds, else the errno."""
    done = subprocess.run(["ip", "netns", "exec", ns, sys.executable, "-c", PROBE, address, str(SERVE_PORT)],
                          capture_output=True, text=True, timeout=30, check=True)
    return int(done.stdout.strip())


@contextlib.contextmanager
def serving(ns: str, out: Path, *options: str) -> Iterator[subprocess.Popen[str]]:
    """`replay short_city.mcap --serve` in namespace *ns*, up and announced; stopped with SIGTERM."""
    env = {**os.environ, "RERUN_ANALYTICS": "0", "PYTHONPATH": str(REPO)}
    process = subprocess.Popen(
        ["ip", "netns", "exec", ns, sys.executable, "-m", "replay.cli", str(RECORDINGS / "short_city.mcap"),
         "-o", str(out), "--serve", "-q", *options],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
    )
    try:
        assert process.stderr is not None
        announced = process.stderr.readline()  # printed once the drive has been replayed
        assert "serving the recording" in announced, announced + process.stderr.read()
        yield process
    finally:
        if process.poll() is None:
            process.terminate()  # `ip netns exec` execs the interpreter: this is replay's SIGTERM
        try:
            process.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            process.kill()
            raise


def test_serve_is_reachable_on_loopback_only_by_default(
    two_machines: tuple[str, str], tmp_path: Path
) -> None:
    server, client = two_machines
    out = tmp_path / "served.rrd"
    with serving(server, out) as process:
        assert _connect(server, "127.0.0.1") == 0
        assert _connect(server, SERVER_IP) == errno.ECONNREFUSED  # this machine's other address
        assert _connect(client, SERVER_IP) == errno.ECONNREFUSED  # another machine
    assert process.returncode == 0
    assert out.is_file()


def test_bind_all_addresses_exposes_it(two_machines: tuple[str, str], tmp_path: Path) -> None:
    server, client = two_machines
    out = tmp_path / "exposed.rrd"
    with serving(server, out, "--bind", "0.0.0.0") as process:
        assert _connect(client, SERVER_IP) == 0
        assert _connect(server, "127.0.0.1") == 0
    assert process.returncode == 0
    assert out.is_file()
