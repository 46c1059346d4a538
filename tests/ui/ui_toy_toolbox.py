"""A small toolbox used to test the UI independently of the real ones (a point swarm converging on a goal)."""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from pydantic import Field

from masc.scenario.base import ScenarioBase, StrictModel
from masc.sim.registry import RunOptions, Toolbox
from masc.sim.runfolder import RunFolder


class Wind(StrictModel):
    speed_m_s: float = Field(0.0, ge=0, le=30, description="Wind speed")
    heading_deg: float = Field(90.0, description="Wind heading")


class Obstacle(StrictModel):
    x_m: float = Field(0.0, description="East, m")
    y_m: float = Field(0.0, description="North, m")
    radius_m: float = Field(5.0, gt=0, description="Radius, m")
    label: str | None = Field(None, description="Optional label")


class ToyScenario(ScenarioBase):
    """A toy swarm converging on a goal (UI tests only)."""

    kind: Literal["toy"] = "toy"
    n_agents: int = Field(4, ge=1, le=50, description="Number of agents")
    steps: int = Field(40, ge=2, le=10_000, description="Number of time steps")
    gain: float = Field(0.1, gt=0, le=1, description="Fraction of the distance to the goal covered per step")
    mode: Literal["direct", "spiral"] = Field("direct", description="Path shape")
    goal_m: list[float] = Field([100.0, 50.0], min_length=2, max_length=2, description="Goal (x, y) in m")
    wind: Wind = Field(default_factory=Wind)
    mix: list[list[float]] = Field([[1.0, 0.0], [0.0, 1.0]], description="2x2 mixing matrix of the step")
    obstacles: list[Obstacle] = Field(default_factory=lambda: [Obstacle(x_m=10, y_m=10)], description="Obstacles")


def _run(scenario: ToyScenario, folder: RunFolder, options: RunOptions) -> dict[str, Any]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from PIL import Image

    rng = np.random.default_rng(scenario.seed)
    pos = rng.uniform(-50, 50, (scenario.n_agents, 2))
    goal = np.array(scenario.goal_m)
    track = [pos.copy()]
    for k in range(scenario.steps):
        d = goal - pos
        if scenario.mode == "spiral":
            d = d + 0.3 * np.stack([-d[:, 1], d[:, 0]], axis=1)
        pos = pos + scenario.gain * d @ np.array(scenario.mix).T
        track.append(pos.copy())
        options.report("simulate", (k + 1) / scenario.steps)
    arr = np.array(track)
    folder.save_timeseries({"pos_m": arr, "t_s": np.arange(len(arr)) * 0.5})
    options.report("plots", 0.0)
    fig, ax = plt.subplots(figsize=(5, 4))
    for i in range(scenario.n_agents):
        ax.plot(arr[:, i, 0], arr[:, i, 1])
    ax.plot(*goal, "k*", ms=12)
    ax.set_title("toy trajectories")
    fig.savefig(folder.path("trajectories.png"), dpi=80)
    plt.close(fig)
    if options.animate:
        options.report("animation", None)
        frames = []
        for k in range(0, len(arr), max(1, len(arr) // 10)):
            img = np.full((80, 80, 3), 255, np.uint8)
            for p in arr[k]:
                x, y = int(np.clip(40 + p[0] / 4, 0, 79)), int(np.clip(40 - p[1] / 4, 0, 79))
                img[max(0, y - 1) : y + 2, max(0, x - 1) : x + 2] = (200, 0, 0)
            frames.append(Image.fromarray(img))
        frames[0].save(folder.path("animation.gif"), save_all=True, append_images=frames[1:], duration=100, loop=0)
    err = np.linalg.norm(arr[-1] - goal, axis=1)
    return {
        "final_error_m": float(err.max()),
        "steps": scenario.steps,
        "n_agents": scenario.n_agents,
        "obstacles": len(scenario.obstacles),
        "mix_trace": float(np.trace(np.array(scenario.mix))),
    }


class ToyToolbox(Toolbox):
    def load_default(self) -> ScenarioBase:
        return ToyScenario()


def _shorten(s: ToyScenario) -> ToyScenario:
    return s.model_copy(update={"steps": 10})


TOOLBOX = ToyToolbox(
    name="toy",
    title="Toy swarm",
    order=99,
    scenario_model=ToyScenario,
    run=_run,
    default_scenario="toy.yaml",
    summary_keys=("final_error_m", "steps"),
    shorten=_shorten,
)
