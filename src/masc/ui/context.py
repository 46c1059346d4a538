"""Server-wide settings of the web UI (read-only once the server runs)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from masc.sim.registry import Toolbox, discover

MAX_UPLOAD_BYTES = 2_000_000
"""Largest scenario or parameter file accepted by an upload (bytes)."""

MAX_MEDIA_UPLOAD_BYTES = 200_000_000
"""Largest image, video or classifier upload (bytes)."""


@dataclass
class UiConfig:
    """What the server shows and where it writes.

    Attributes
    ----------
    runs_root : folder under which the UI writes run folders (``<runs_root>/<toolbox>/ui-<stamp>``) and from
        which the Runs page lists and serves them
    toolboxes : the toolboxes to show (default: :func:`masc.sim.registry.discover`)
    max_upload_bytes : limit of a scenario/parameter file upload
    max_media_upload_bytes : limit of an image/video/classifier upload
    """

    runs_root: Path = Path("runs")
    toolboxes: dict[str, Toolbox] = field(default_factory=dict)
    max_upload_bytes: int = MAX_UPLOAD_BYTES
    max_media_upload_bytes: int = MAX_MEDIA_UPLOAD_BYTES

    def __post_init__(self) -> None:
        self.runs_root = Path(self.runs_root).resolve()
        if not self.toolboxes:
            self.toolboxes = discover()

    @property
    def uploads_dir(self) -> Path:
        """Where uploaded files are kept (inside the runs root, hidden, so the Runs page ignores them)."""
        return self.runs_root / ".uploads"
