"""Progress that follows the work: every run reports its stages (simulate, metrics, plots, animation, or its
own) through ``RunOptions.progress(stage, fraction)``; the CLI draws one rich row per stage, the UI's job keeps
them for its panel."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from rich.console import Console
from rich.progress import Progress

from masc.sim.registry import RunOptions, discover, execute


def _run_stages(name: str, tmp_path: Path, animate: bool) -> list[tuple[str, float | None]]:
    tb = discover().get(name)
    if tb is None or tb.shorten is None:
        pytest.skip(f"the {name} toolbox is not installed")
    calls: list[tuple[str, float | None]] = []
    execute(
        tb,
        tb.shorten(tb.load_default()),
        tmp_path / name,
        RunOptions(animate=animate, progress=lambda s, f: calls.append((s, f))),
    )
    return calls


def _order(calls: list[tuple[str, float | None]]) -> list[str]:
    out: list[str] = []
    for stage, _ in calls:
        if not out or out[-1] != stage:
            out.append(stage)
    return out


def _check_fractions(calls: list[tuple[str, float | None]]) -> None:
    last: dict[str, float] = {}
    for stage, f in calls:
        if f is None:
            continue
        assert 0.0 <= f <= 1.0, (stage, f)
        assert f >= last.get(stage, 0.0), f"{stage} went back from {last[stage]} to {f}"
        last[stage] = f


@pytest.mark.parametrize(
    ("name", "animate", "stages"),
    [
        ("formation", False, ["simulate", "metrics", "plots"]),
        ("tasking", False, ["simulate", "metrics", "plots"]),
        ("search", True, ["simulate", "plots", "animation"]),
    ],
)
def test_a_run_reports_each_stage_once_in_order(tmp_path: Path, name: str, animate: bool, stages: list[str]) -> None:
    calls = _run_stages(name, tmp_path, animate)
    assert _order(calls) == stages  # each stage once: none comes back after the next began
    _check_fractions(calls)
    finals = {s: f for s, f in calls}
    assert finals["plots"] == 1.0
    if "animation" in stages:  # the GIF reports its frames
        assert finals["animation"] == 1.0
        assert sum(s == "animation" for s, _ in calls) > 10
    if name == "formation":  # the loop reports its steps up to the end
        assert finals["simulate"] == 1.0 and sum(s == "simulate" for s, _ in calls) > 10


def test_options_without_a_callback_are_silent() -> None:
    opts = RunOptions()
    opts.report("simulate", 0.5)  # nothing to call: no error
    assert opts.stage("plots") is None
    opts.steps("plots", 3)(1)


def test_cli_draws_one_row_per_stage() -> None:
    from masc.cli.common import StageBars

    out = io.StringIO()
    with Progress(console=Console(file=out, force_terminal=True, width=100)) as prog:
        bars = StageBars(prog, "formation run")
        bars("simulate", 0.25)
        bars("simulate", 1.0)
        bars("planning", None)  # unknown share: a busy row
        assert prog.tasks[1].total is None
        bars("plots", 0.5)
        bars.finish()
        rows = {t.description: (t.completed, t.total) for t in prog.tasks}
    assert rows == {
        "formation run: simulate": (1.0, 1.0),
        "formation run: planning": (1.0, 1.0),
        "formation run: plots": (1.0, 1.0),
    }


def test_cli_rows_take_a_plain_fraction_too() -> None:
    from masc.cli.common import StageBars

    with Progress(console=Console(file=io.StringIO(), force_terminal=True)) as prog:
        bars = StageBars(prog, "train outdoor")
        bars(0.4)
        assert [(t.description, t.completed) for t in prog.tasks] == [("train outdoor", 0.4)]


def test_ui_job_keeps_the_stages_with_their_times(tmp_path: Path) -> None:
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from ui_toy_toolbox import TOOLBOX as TOY

    from masc.ui.jobs import RunJob

    job = RunJob(TOY, TOY.load_default(), tmp_path / "toy", animate=True).start()
    assert job.wait(120) and job.state == "done", job.error
    assert [s.name for s in job.stages] == ["simulate", "plots", "animation"]
    assert all(s.done and s.fraction == 1.0 and s.elapsed_s >= 0.0 for s in job.stages)
    assert job.stages[0].finished <= job.stages[1].started
