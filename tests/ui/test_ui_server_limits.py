"""The real server on 127.0.0.1 against hostile requests: oversized uploads are refused while they arrive, a
very long file path is a 404/414 (never a 500), and the server keeps serving everyone afterwards.

A headless chromium opens a page (so that its upload element is live); the requests themselves are raw
HTTP on a socket, as a client that ignores the browser's size check would send them. Bounded: at most
100 MB offered per request, every socket with a timeout.
"""

from __future__ import annotations

import json
import select
import socket
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from ui_helpers import CHROMIUM, CHROMIUM_ARGS, run_ui_server

pytestmark = pytest.mark.browser

LIMIT = 2_000_000  # the server's scenario upload limit (UiConfig.max_upload_bytes)
OFFERED = 100 * 1024 * 1024
BOUNDARY = "masc-limit-test"


@pytest.fixture(scope="module")
def ui_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, Path]]:
    yield from run_ui_server(tmp_path_factory)


@pytest.fixture(scope="module")
def upload_path(ui_server: tuple[str, Path]) -> Iterator[tuple[str, Any]]:
    """The URL path of the YAML upload of a live toy page (the page stays open during the tests)."""
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} is missing (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    base, _ = ui_server
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, timeout=60_000)
        try:
            page = browser.new_page()
            page.set_default_timeout(30_000)
            page.goto(f"{base}/toolbox/toy")
            page.get_by_role("button", name="Run", exact=True).wait_for()
            client_id, element = page.evaluate(
                "() => [window.clientId, document.querySelector('.q-uploader').id.replace(/^\\D+/, '')]"
            )
            yield f"/_nicegui/client/{client_id}/upload/{element}", page
        finally:
            browser.close()


def _port(base: str) -> int:
    return int(base.rsplit(":", 1)[1])


def _part_head(name: str) -> bytes:
    return (
        f'--{BOUNDARY}\r\nContent-Disposition: form-data; name="file"; filename="{name}"\r\n'
        "Content-Type: application/octet-stream\r\n\r\n"
    ).encode()


def _read_response(sock: socket.socket, timeout_s: float = 20.0) -> tuple[int, str]:
    sock.settimeout(timeout_s)
    data = b""
    deadline = time.monotonic() + timeout_s
    while b"\r\n\r\n" not in data and time.monotonic() < deadline:
        chunk = sock.recv(65536)
        if not chunk:
            break
        data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    length = next(
        (int(line.split(b":")[1]) for line in head.split(b"\r\n") if line.lower().startswith(b"content-length")), 0
    )
    while len(body) < length and time.monotonic() < deadline:
        chunk = sock.recv(65536)
        if not chunk:
            break
        body += chunk
    status = int(head.split(b" ")[1]) if head.startswith(b"HTTP/") else 0
    return status, body.decode("utf-8", "replace")


def test_declared_oversized_upload_is_refused_before_its_body(
    ui_server: tuple[str, Path], upload_path: tuple[str, Any]
) -> None:
    base, runs = ui_server
    path, _ = upload_path
    with socket.create_connection(("127.0.0.1", _port(base)), timeout=20) as sock:
        sock.sendall(
            (
                f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                f"Content-Type: multipart/form-data; boundary={BOUNDARY}\r\nContent-Length: {OFFERED}\r\n\r\n"
            ).encode()
            + _part_head("big.yaml")
        )
        status, body = _read_response(sock)
    assert status == 413, body
    assert f"larger than the limit of {LIMIT:,} bytes" in json.loads(body)["detail"]
    assert not list((runs / ".uploads").rglob("big.yaml"))


def test_streamed_oversized_upload_stops_at_the_limit(
    ui_server: tuple[str, Path], upload_path: tuple[str, Any]
) -> None:
    """No length declared (chunked): the server counts the body and answers 413 once it passes the limit;
    the client could send 100 MB but the answer comes after a few MB, and nothing is stored."""
    base, runs = ui_server
    path, _ = upload_path
    block = b"x: 1\n" * 13107  # 64 KiB of YAML-looking text
    sent = 0
    with socket.create_connection(("127.0.0.1", _port(base)), timeout=5) as sock:
        sock.sendall(
            (
                f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                f"Content-Type: multipart/form-data; boundary={BOUNDARY}\r\nTransfer-Encoding: chunked\r\n\r\n"
            ).encode()
        )

        def chunk(data: bytes) -> None:
            sock.sendall(f"{len(data):x}\r\n".encode() + data + b"\r\n")

        chunk(_part_head("streamed.yaml"))
        while sent < OFFERED:
            if select.select([sock], [], [], 0)[0]:
                break  # the server has answered
            try:
                chunk(block)
            except (BrokenPipeError, ConnectionResetError, TimeoutError):
                break  # the server stopped reading
            sent += len(block)
        status, body = _read_response(sock)
    assert status == 413, body
    assert "nothing was stored" in json.loads(body)["detail"]
    assert sent < 24 * 1024 * 1024, f"the server read {sent} bytes before refusing"
    assert not list((runs / ".uploads").rglob("streamed.yaml"))


def test_upload_under_the_limit_still_loads(ui_server: tuple[str, Path], upload_path: tuple[str, Any]) -> None:
    base, _ = ui_server
    path, page = upload_path
    body = _part_head("fine.yaml") + b"kind: toy\nsteps: 5\n" + f"\r\n--{BOUNDARY}--\r\n".encode()
    req = urllib.request.Request(
        base + path, data=body, headers={"Content-Type": f"multipart/form-data; boundary={BOUNDARY}"}
    )
    with urllib.request.urlopen(req, timeout=20) as r:
        assert r.status == 200
    page.get_by_text("fine.yaml").first.wait_for()


def _status(url: str) -> int:
    try:
        with urllib.request.urlopen(url, timeout=20) as r:
            return int(r.status)
    except urllib.error.HTTPError as err:
        return int(err.code)


def test_very_long_paths_are_404_or_414_and_the_server_stays_up(ui_server: tuple[str, Path]) -> None:
    base, runs = ui_server
    runs.mkdir(parents=True, exist_ok=True)
    (runs / "ok.txt").write_text("ok")
    for bad in [
        "/files/runs/" + "a" * 40_000,
        "/files/runs/" + "a" * 300,  # one component over NAME_MAX
        "/files/runs/" + "/".join(["b" * 250] * 16),  # 4 KB of valid-length components
        "/files/data/scenarios/" + "c" * 40_000,
        "/download/runs/" + "d" * 40_000,
    ]:
        assert _status(base + bad) in {404, 414}, bad[:60]
    assert _status(base + "/files/runs/ok.txt") == 200
    assert _status(base + "/runs") == 200
