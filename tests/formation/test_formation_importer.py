"""The Matlab importer reads the seed's three files into the default scenario; anything else is a clear error."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from conftest import MascCli
from masc.core.errors import ScenarioError
from masc.formation.toolbox import TOOLBOX
from masc.scenario.formation import FormationScenario
from masc.scenario.legacy_matlab import import_matlab

FIX = Path(__file__).parent / "fixtures"
SEED = (FIX / "UAVinit.m", FIX / "parametersetting.m", FIX / "flightpath.m")


def test_seed_files_give_the_default_scenario() -> None:
    imported = import_matlab(*SEED)
    default = TOOLBOX.load_default().model_copy(update={"name": ""})
    assert imported == default
    assert imported == FormationScenario()


def test_seed_wind_segment_is_read() -> None:
    s = import_matlab(SEED[0], FIX / "parametersetting_wind.m", SEED[2])
    (seg,) = s.wind.segments
    assert (seg.start_s, seg.end_s, seg.velocity_m_s, seg.acceleration_m_s2) == (1200, 1600, (3, 0), (0, 0))
    assert len(s.shapes) == 3


def test_manual_typo_is_an_error_naming_file_and_line() -> None:
    with pytest.raises(ScenarioError) as e:
        import_matlab(SEED[0], FIX / "parametersetting_manual_typo.m", SEED[2])
    msg = str(e.value)
    assert "parametersetting_manual_typo.m: line 11" in msg and "'Disturbance'" in msg


@pytest.mark.parametrize(
    ("text", "line", "reason"),
    [
        ("glob.NumUAV=3;\nfor i=1:3\n  x=1;\nend\n", 2, "'for' is not supported"),
        ("glob.NumUAVS=3;\n", 1, "unknown parameter glob.NumUAVS"),
        ("epsa=0.1;\nrhoa=foo+1;\n", 2, "'foo' is not defined"),
        ("state(1,1).mass=3;\n", 1, "unknown field"),
        ("Kv=-1*[1 0 0; 0 1 0\n", 1, "unterminated '['"),
        ("x = sin(3);\n", 1, "function calls or indexing ('sin(...)')"),
    ],
)
def test_unsupported_constructs_name_file_and_line(tmp_path: Path, text: str, line: int, reason: str) -> None:
    f = tmp_path / "UAVinit.m"
    f.write_text(text)
    with pytest.raises(ScenarioError) as e:
        import_matlab(f, SEED[1], SEED[2])
    assert f"UAVinit.m: line {line}" in str(e.value) and reason in str(e.value)


def test_schedule_conditions_other_than_time_are_rejected(tmp_path: Path) -> None:
    f = tmp_path / "flightpath.m"
    f.write_text("if glob.T>100\n  cmd(i,glob.LeaderID).yaw=1;\nend\n")
    with pytest.raises(ScenarioError, match=r"flightpath.m: line 1: unsupported condition"):
        import_matlab(SEED[0], SEED[1], f)


def test_cli_import_writes_a_valid_default_scenario(masc_cli: MascCli, tmp_path: Path) -> None:
    out = tmp_path / "scenario.yaml"
    r = masc_cli("formation", "import", *map(str, SEED), "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert FormationScenario.model_validate(yaml.safe_load(out.read_text())) == FormationScenario()
    assert masc_cli("validate", str(out)).returncode == 0


def test_cli_import_error_exits_2(masc_cli: MascCli, tmp_path: Path) -> None:
    bad = tmp_path / "UAVinit.m"
    bad.write_text("glob.NumUAV=3;\nwhile 1\nend\n")
    r = masc_cli("formation", "import", str(bad), str(SEED[1]), str(SEED[2]), "-o", str(tmp_path / "s.yaml"))
    assert r.returncode == 2
    assert "UAVinit.m: line 2" in " ".join(r.stderr.split()) and "Traceback" not in r.stderr
    assert not (tmp_path / "s.yaml").exists()
