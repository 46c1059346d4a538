"""``masc ui``: the command a user types starts the server on 127.0.0.1 and serves only allowed paths."""

from __future__ import annotations

import urllib.error
import urllib.request
from pathlib import Path

from ui_helpers import free_port, server_process


def _get(url: str) -> tuple[int, str]:
    try:
        with urllib.request.urlopen(url, timeout=10) as r:
            return int(r.status), r.read().decode("utf-8", "replace")
    except urllib.error.HTTPError as err:
        return int(err.code), ""


def test_masc_ui_help(masc_cli) -> None:  # type: ignore[no-untyped-def]
    r = masc_cli("ui", "--help")
    assert r.returncode == 0
    assert "--port" in r.stdout and "--host" in r.stdout and "127.0.0.1" in r.stdout


def test_masc_ui_serves_pages_and_refuses_outside_paths(tmp_path: Path) -> None:
    port = free_port()
    runs = tmp_path / "myruns"
    (runs / "a").mkdir(parents=True)
    (runs / "a" / "x.txt").write_text("inside")
    (tmp_path / "outside.txt").write_text("outside")
    args = ["-m", "masc", "ui", "--port", str(port), "--runs", str(runs)]
    with server_process(args, port, tmp_path, tmp_path / "ui.log") as base:
        assert base.startswith("http://127.0.0.1:")
        status, body = _get(base + "/runs")
        assert status == 200
        assert _get(base + "/files/runs/a/x.txt") == (200, "inside")
        assert _get(base + "/files/runs/%2e%2e/outside.txt")[0] == 404
        assert _get(base + "/files/runs/a/%2e%2e/%2e%2e/outside.txt")[0] == 404
        assert _get(base + "/files/data/%2e%2e/cli/main.py")[0] == 404
    assert "MASC UI on http://127.0.0.1:" in (tmp_path / "ui.log").read_text()


def test_masc_ui_on_a_busy_port_exits_2_with_one_line(masc_cli, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen(1)
        port = s.getsockname()[1]
        r = masc_cli("ui", "--port", str(port), "--runs", str(tmp_path / "runs"), timeout=60)
    assert r.returncode == 2
    assert f"cannot listen on 127.0.0.1:{port}: the port is already in use" in r.stderr
    assert "Traceback" not in r.stderr
