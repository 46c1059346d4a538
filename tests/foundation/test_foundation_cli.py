from __future__ import annotations

from pathlib import Path

from conftest import MascCli
from masc import __version__


def test_version(masc_cli: MascCli) -> None:
    r = masc_cli("--version")
    assert r.returncode == 0 and __version__ in r.stdout


def test_validate_bad_file_exits_2_with_one_line_per_problem(masc_cli: MascCli, tmp_path: Path) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text("kind: nosuchtoolbox\n")
    r = masc_cli("validate", str(f))
    assert r.returncode == 2
    assert "bad.yaml: kind: unknown kind" in r.stderr.replace("\n", " ")
    assert "Traceback" not in r.stderr


def test_schema_unknown_kind_exits_2(masc_cli: MascCli) -> None:
    r = masc_cli("schema", "nosuchtoolbox")
    assert r.returncode == 2 and "unknown kind" in r.stderr
