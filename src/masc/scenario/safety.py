"""The ``safety:`` block every scenario that flies UAVs shares (one spelling for the whole project)."""

from __future__ import annotations

from pydantic import Field

from masc.runtime.safety import SafetyParams
from masc.scenario.base import ScenarioBase, StrictModel
from masc.scenario.runtime import RuntimeBlock


class Safety(StrictModel):
    """Separation assurance and geofences (see ``masc.runtime.safety``). Every run counts losses of
    separation (pairs closer than ``radius_m``) and time outside the geofence, whether or not the layer flies."""

    enabled: bool = Field(True, description="Run the safety layer between every planner and its vehicle")
    radius_m: float = Field(20.0, gt=0, le=1000, description="Safety radius Ra: closer pairs are a loss, m")
    buffer_m: float = Field(15.0, ge=0, le=1000, description="Extra distance the layer keeps beyond Ra, m")
    horizon_s: float = Field(30.0, gt=0, le=120, description="How far ahead the layer predicts, s")
    stale_s: float = Field(6.0, gt=0, le=600, description="A neighbour not heard for this long is lost, s")
    band_spacing_m: float = Field(
        30.0, gt=0, le=500, description="Vertical spacing of the fallback altitude bands (one per UAV), m"
    )
    fence_buffer_m: float = Field(
        500.0, ge=0, le=20000, description="How far the geofence reaches beyond the mission area, m"
    )
    fence_margin_m: float = Field(10.0, ge=0, le=1000, description="Room the layer keeps from the geofence, m")

    def params(self) -> SafetyParams:
        return SafetyParams(
            enabled=self.enabled,
            radius_m=self.radius_m,
            buffer_m=self.buffer_m,
            horizon_s=self.horizon_s,
            stale_s=self.stale_s,
            band_spacing_m=self.band_spacing_m,
            fence_margin_m=self.fence_margin_m,
        )


class FlyingScenario(ScenarioBase):
    """A scenario whose UAVs fly: it has the shared ``safety:`` and ``runtime:`` blocks."""

    safety: Safety = Field(default_factory=Safety, description="Separation assurance and geofences")
    runtime: RuntimeBlock = Field(
        default_factory=RuntimeBlock, description="How the agents are hosted: in process or each in its own process"
    )
