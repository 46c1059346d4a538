from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from masc import __version__


def masc(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "masc", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=600)


def test_version() -> None:
    r = masc("--version")
    assert r.returncode == 0 and __version__ in r.stdout


def test_validate_bad_file_exits_2_with_one_line_per_problem(tmp_path: Path) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text("kind: nosuchtoolbox\n")
    r = masc("validate", str(f))
    assert r.returncode == 2
    assert "bad.yaml: kind: unknown kind" in r.stderr.replace("\n", " ")
    assert "Traceback" not in r.stderr


def test_schema_unknown_kind_exits_2() -> None:
    r = masc("schema", "nosuchtoolbox")
    assert r.returncode == 2 and "unknown kind" in r.stderr
