"""``masc ui``: the local web UI (NiceGUI), bound to 127.0.0.1 unless ``--host`` says otherwise."""

from __future__ import annotations

from pathlib import Path

import typer

from masc.cli.common import console, fail


def ui(
    port: int = typer.Option(8080, "--port", "-p", min=1, max=65535, help="TCP port to listen on"),
    host: str = typer.Option("127.0.0.1", "--host", help="Address to bind (0.0.0.0 exposes the UI to the network)"),
    runs: Path = typer.Option(Path("runs"), "--runs", help="Runs root: where runs are written, listed and served"),
    show: bool = typer.Option(False, "--show", help="Open a browser tab"),
) -> None:
    """Start the web UI: a page per toolbox, runs with progress, plots, metrics and animations."""
    try:
        from masc.ui.app import serve
        from masc.ui.context import UiConfig
    except ImportError as err:
        fail(f"the web UI needs NiceGUI ({err.name} is missing): pip install 'masc[ui]'")
        return
    problem = _cannot_bind(host, port)
    if problem:
        fail(f"cannot listen on {host}:{port}: {problem}")
    console.print(f"MASC UI on http://{host}:{port}  (runs root: {runs.resolve()}); Ctrl+C stops it")
    serve(UiConfig(runs_root=runs), host=host, port=port, show=show)


def _cannot_bind(host: str, port: int) -> str | None:
    """Why the server could not listen on ``host:port`` (None when it can)."""
    import socket

    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except OSError as err:
        return f"unknown host ({err})"
    family, _type, _proto, _name, addr = infos[0]
    with socket.socket(family, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as uvicorn does
        try:
            s.bind(addr)
        except OSError as err:
            if err.errno in {98, 48, 10048}:
                return "the port is already in use (choose another with --port)"
            return str(err)
    return None


def register(app: typer.Typer) -> None:
    app.command("ui")(ui)
