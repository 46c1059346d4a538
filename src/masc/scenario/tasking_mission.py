"""Optional sections of the tasking scenario for the seed's full request model (Part III, 3.1.1-3.1.8).

A tasking scenario with a non-empty ``requests`` list is a *mission*: requests for service (k UAVs, a
first-visit window, a minimum visit duration, a maximum interval between visits) replace the plain CBBA
tasks, obstacles block lines of sight, the ground station (CSG) is a node with the constraint "some UAV
linked to the CSG in every window W", and replanning events change the mission while it runs. Without
``requests`` none of these sections is used and plain CBBA runs unchanged.

Fields::

    requests[]        id, x_m, y_m, z_m, uavs_required, earliest_first_visit_s, latest_first_visit_s,
                      min_duration_s, max_interval_s, revisit_until_s, value, lambda_per_s, uav_types, heading_deg
    obstacles[]       name, polygon_m [[x, y], ...], height_m
    csg               x_m, y_m, z_m, range_m, window_s, min_link_s, relay_altitude_m, plan_relay
    links             range_m, line_of_sight, csg_relays, delay_max_rounds, partitions[]
    mission           travel, objective, max_depth, overlap_fraction, first_window_fraction, headings_deg,
                      vehicles, variations, verify_variations, replan_beta, max_outer, retries, horizon_s
    replan_events[]   t_s, lose_uavs, add_uavs[], add_requests[], remove_requests, csg_restored

Packet loss is the CBBA scenario's ``network.loss_prob``; ``network.graph`` is not used by missions (their
links come from ranges and lines of sight).
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from masc.scenario import limits
from masc.scenario.base import StrictModel
from masc.vehicles.limits import FixedWingLimits

_LIM = FixedWingLimits()


class RequestSpec(StrictModel):
    """A request for service (seed 3.1.1)."""

    id: int = Field(description="Request id (unique)")
    x_m: float = Field(description="Location East, m")
    y_m: float = Field(description="Location North, m")
    z_m: float = Field(200.0, description="Altitude of the visit, m")
    uavs_required: int = Field(1, ge=1, description="Number of UAVs that must be there together")
    earliest_first_visit_s: float = Field(0.0, ge=0, description="Earliest start of the first visit, s")
    latest_first_visit_s: float = Field(3600.0, ge=0, description="Latest start of the first visit, s")
    min_duration_s: float = Field(60.0, gt=0, description="Minimum duration of each visit, s")
    max_interval_s: float | None = Field(
        None, gt=0, description="Maximum interval between the starts of consecutive visits, s (none: one visit)"
    )
    revisit_until_s: float | None = Field(
        None, ge=0, description="Keep revisiting until this time, s (with max_interval_s)"
    )
    value: float = Field(100.0, gt=0, description="Reward of servicing the request")
    lambda_per_s: float = Field(0.0, ge=0, description="Discount of the reward with the start delay, 1/s")
    uav_types: list[str] | None = Field(None, description="Agent types allowed to service it (none: any)")
    heading_deg: float | None = Field(
        None, description="Pass heading over the location, deg clockwise from North (none: radial from the centre)"
    )

    @model_validator(mode="after")
    def _times(self) -> RequestSpec:
        if self.latest_first_visit_s < self.earliest_first_visit_s:
            raise ValueError("latest_first_visit_s must be >= earliest_first_visit_s")
        if self.revisit_until_s is not None and self.max_interval_s is None:
            raise ValueError("revisit_until_s needs max_interval_s")
        return self


class ObstacleSpec(StrictModel):
    """A vertical prism that blocks lines of sight below its height."""

    name: str = Field("", description="Label")
    polygon_m: list[tuple[float, float]] = Field(min_length=3, description="Ground polygon [[x, y], ...], m")
    height_m: float = Field(gt=0, description="Height, m")


class CsgSpec(StrictModel):
    """The ground station (CSG) and the constraint "some UAV linked to it in every window W"."""

    x_m: float = Field(0.0, description="Position East, m")
    y_m: float = Field(0.0, description="Position North, m")
    z_m: float = Field(10.0, description="Antenna height, m")
    range_m: float = Field(3000.0, gt=0, description="Air-to-ground link range, m")
    window_s: float | None = Field(
        900.0, gt=0, description="W: every window of this length must see a UAV linked to the CSG (none: no constraint)"
    )
    min_link_s: float = Field(30.0, gt=0, description="Duration of a planned relay visit over the CSG, s")
    relay_altitude_m: float = Field(200.0, gt=0, description="Altitude of the relay visits, m")
    plan_relay: bool = Field(True, description="Plan the relay visits (a revisit chain over the CSG every W)")


class PartitionSpec(StrictModel):
    """Rounds during which only agents of the same group hear each other (then the partition heals)."""

    start_round: int = Field(0, ge=0, description="First round of the partition")
    end_round: int = Field(ge=0, description="Round at which it heals")
    groups: list[list[int]] = Field(description="Groups of agent ids")


class LinkSpec(StrictModel):
    """Air-to-air links for the consensus."""

    range_m: float = Field(
        float("inf"), gt=0, json_schema_extra={"allow_inf": True}, description="UAV-UAV link range, m (.inf: any)"
    )
    line_of_sight: bool = Field(True, description="Links need line of sight over the obstacles")
    csg_relays: bool = Field(True, description="The CSG takes part in the consensus as a relay node")
    delay_max_rounds: int = Field(0, ge=0, description="Each delivery is delayed by 0..this many extra rounds")
    partitions: list[PartitionSpec] = Field(default_factory=list, description="Partitions (rounds of each CBBA run)")


class VehicleSpec(StrictModel):
    """Turn performance of an agent type (for Dubins travel)."""

    yaw_rate_max_deg_s: float = Field(
        _LIM.yaw_rate_max_deg_s, ge=0.1, le=360, description="Maximum turn rate, deg/s (minimum turn radius = v / rate)"
    )


class MissionSpec(StrictModel):
    """Options of the mission planner."""

    travel: Literal["straight", "dubins"] = Field(
        "dubins", description="Travel times along straight lines or Dubins paths"
    )
    objective: Literal["requests_first", "score"] = Field(
        "requests_first", description="requests_first: lexicographic (count, then score); score: sum of values"
    )
    max_depth: int = Field(12, ge=1, description="Maximum sub-tasks per UAV (bundle length)")
    overlap_fraction: float = Field(
        0.5, ge=0, le=1, description="Required overlap of the k visits, fraction of the duration"
    )
    first_window_fraction: float = Field(
        0.5, gt=0, lt=1, description="First-visit window of a revisit chain, fraction of the interval"
    )
    headings_deg: dict[int, float] = Field(
        default_factory=dict, description="Start heading by agent id, deg (default 0)"
    )
    vehicles: dict[str, VehicleSpec] = Field(default_factory=dict, description="Turn performance by agent type")
    variations: bool = Field(True, description="Suggest minimal variations of unserviced requests")
    verify_variations: bool = Field(True, description="Re-plan with each suggested variation to confirm it")
    replan_beta: float = Field(500.0, ge=0, description="Bonus for keeping a previous assignment when replanning")
    max_outer: int = Field(12, ge=1, description="CBBA runs of the coupled outer loop at most")
    retries: int = Field(2, ge=0, description="Repair phases offering released requests again")
    horizon_s: float | None = Field(
        None, gt=0, le=limits.MAX_MISSION_HORIZON_S, description="End of the mission, s (default: last window end)"
    )


class NewUavSpec(StrictModel):
    """A UAV that joins the mission."""

    id: int = Field(description="Agent id (unique)")
    type: str = Field(description="Agent type")
    x_m: float = Field(0.0, description="Position East, m")
    y_m: float = Field(0.0, description="Position North, m")
    z_m: float = Field(200.0, description="Altitude, m")
    heading_deg: float = Field(0.0, description="Heading, deg clockwise from North")


class ReplanEventSpec(StrictModel):
    """A change during the mission; the plan is recomputed from the state at ``t_s``."""

    t_s: float = Field(gt=0, description="Time of the event, s")
    lose_uavs: list[int] = Field(default_factory=list, description="Agent ids lost")
    add_uavs: list[NewUavSpec] = Field(default_factory=list, description="UAVs that join")
    add_requests: list[RequestSpec] = Field(default_factory=list, description="New requests")
    remove_requests: list[int] = Field(default_factory=list, description="Request ids withdrawn")
    csg_restored: bool = Field(False, description="The CSG becomes reachable again (relay visits from t_s)")
