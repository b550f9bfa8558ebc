"""Issue 27 item 9: --scheduler is probed (10 s) before anything is planned; only a Dask greeting passes."""
from __future__ import annotations

import socket
import threading
import time

import pytest

from suspension.cli import main
from suspension.core.errors import UsageError
from suspension.study.run import executors

#: The greeting a dask scheduler (distributed 2024) sends on connect, as captured from `dask scheduler`.
DASK_GREETING = (b":\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x00\x00\x00\x00*\x00\x00\x00\x00\x00\x00\x00"
                 b"\x83\xabcompression\xc0\xa6python\x93\x03\x0b\x07\xafpickle-protocol\x05")


def serve(reply: bytes | None):
    """A one-port server that sends ``reply`` on each connection (None: says nothing, like an HTTP server)."""
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen(4)
    stop = threading.Event()

    def loop():
        sock.settimeout(0.1)
        held = []
        while not stop.is_set():
            try:
                conn, _ = sock.accept()
            except socket.timeout:
                continue
            held.append(conn)
            if reply is not None:
                conn.sendall(reply)
        for c in held:
            c.close()
        sock.close()

    threading.Thread(target=loop, daemon=True).start()
    return f"tcp://127.0.0.1:{sock.getsockname()[1]}", stop


@pytest.fixture
def short(monkeypatch):
    monkeypatch.setattr(executors, "SCHEDULER_TIMEOUT_S", 0.5, raising=False)


def test_a_silent_server_is_refused_after_the_stated_timeout_before_planning(short, capsys):
    address, stop = serve(None)
    try:
        t0 = time.monotonic()
        assert main(["run", "leyni", "--scheduler", address]) == 2
        assert time.monotonic() - t0 < 30
    finally:
        stop.set()
    err = capsys.readouterr().err.strip()
    assert err == f"--scheduler {address}: no Dask greeting within 0.5 s (something listens there, but not a Dask scheduler)"


@pytest.mark.parametrize("reply", [b"SSH-2.0-OpenSSH_9.6\r\n", b"HTTP/1.1 400 Bad Request\r\n\r\n",
                                   b"\xff" * 64, b""])
def test_something_else_answering_is_refused_with_one_line(short, reply):
    address, stop = serve(reply)
    try:
        with pytest.raises(UsageError, match="is not a Dask scheduler|no Dask greeting"):
            executors.make("dask", 1, address)
    finally:
        stop.set()


def test_a_dask_greeting_passes_and_a_closed_port_is_refused(short):
    address, stop = serve(DASK_GREETING)
    try:
        executors.probe_scheduler(address)
    finally:
        stop.set()
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    with pytest.raises(UsageError, match="cannot connect"):
        executors.probe_scheduler(f"tcp://127.0.0.1:{port}")
