"""One comms block and one envelope block in every toolbox's scenario: the same fields and meaning; old spellings
name the new one."""

from __future__ import annotations

import math

import numpy as np
import pytest

from masc.comms.network import Message, Network
from masc.core.errors import ScenarioError
from masc.formation.runner import simulate as simulate_formation
from masc.scenario.base import parse_scenario
from masc.scenario.comms import Comms
from masc.scenario.coverage import CoverageScenario
from masc.scenario.envelope import Envelope
from masc.scenario.formation import FormationScenario
from masc.scenario.search import SearchScenario
from masc.sim.registry import discover
from masc.vehicles.limits import FixedWingLimits


@pytest.mark.parametrize(
    ("model", "old", "new"),
    [
        (FormationScenario, {"r_c_m": 800.0}, "comms.range_m"),
        (FormationScenario, {"network": {"loss_prob": 0.2}}, "comms"),
        (CoverageScenario, {"link_range_m": 300.0}, "comms.range_m"),
        (CoverageScenario, {"loss_prob": 0.1}, "comms.loss_prob"),
    ],
)
def test_an_old_field_name_is_one_error_that_names_the_new_field(model: type, old: dict, new: str) -> None:
    kind = model.model_fields["kind"].default
    with pytest.raises(ScenarioError) as err:
        parse_scenario({"kind": kind, **old}, model, "old.yaml")
    assert len(err.value.problems) == 1
    assert f"set {new} " in str(err.value) and repr(next(iter(old))) in str(err.value)


def test_every_flying_toolbox_has_the_same_comms_block_with_its_own_default_range() -> None:
    ranges = {}
    for model in (FormationScenario, SearchScenario, CoverageScenario):
        sc = model()
        assert type(sc.comms) is Comms
        ranges[model.__name__] = sc.comms.range_m
        bad = sc.model_dump() | {"comms": {"silent_uavs": [99]}}
        with pytest.raises(ScenarioError, match="comms.silent_uavs: no UAV 99"):
            parse_scenario(bad, model)
    assert ranges == {"FormationScenario": 1000.0, "SearchScenario": 3000.0, "CoverageScenario": 380.0}
    with pytest.raises(ScenarioError, match=r"comms\.range_m"):  # the planners need a finite range
        parse_scenario({"kind": "coverage", "comms": {"range_m": math.inf}}, CoverageScenario)


def test_a_silent_radio_neither_sends_nor_hears_and_its_uav_still_flies() -> None:
    net = Comms(range_m=100.0, silent_uavs=[1]).silence(Network(3))
    net.send(0, [[Message(0, "a")], [Message(1, "b")], [Message(2, "c")]], np.zeros((3, 2)))
    boxes = net.deliver(1)
    assert [m.payload for m in boxes[0]] == ["c"] and boxes[1] == [] and [m.payload for m in boxes[2]] == ["a"]
    # formation: a follower whose radio is silent never hears the leader, so it keeps its initial command
    tb = discover()["formation"]
    sc = tb.shorten(tb.load_default()).model_copy(update={"duration_s": 200.0})
    heard = simulate_formation(sc)
    deaf = simulate_formation(sc.model_copy(update={"comms": sc.comms.model_copy(update={"silent_uavs": [0]})}))
    assert deaf.arrays["error_m"][-1, 0] > 10 * heard.arrays["error_m"][-1, 0]


@pytest.mark.parametrize(
    ("model", "old", "new"),
    [
        (FormationScenario, {"yaw_rate_max_deg_s": 6.0}, "envelope.turn_rate_max_deg_s"),
        (FormationScenario, {"v_min_m_s": 12.0}, "envelope.v_min_m_s"),
        (SearchScenario, {"uavs": {"turn_rate_max_deg_s": 6.0}}, "envelope.turn_rate_max_deg_s"),
        (SearchScenario, {"uavs": {"bank_max_deg": 20.0}}, "envelope.bank_max_deg"),
    ],
)
def test_an_old_envelope_field_names_the_envelope_block(model: type, old: dict, new: str) -> None:
    kind = model.model_fields["kind"].default
    with pytest.raises(ScenarioError, match=f"set {new} "):
        parse_scenario({"kind": kind, **old}, model, "old.yaml")


def test_the_envelope_is_written_once_and_checked_against_the_cruise_speed() -> None:
    assert Envelope().limits() == FixedWingLimits()  # the SB-III limits, from one place
    for model in (FormationScenario, SearchScenario):
        assert model().envelope.limits() == FixedWingLimits()
    with pytest.raises(ScenarioError, match="uavs.airspeed_m_s: 17.0 m/s is outside the envelope"):
        parse_scenario({"kind": "search", "uavs": {"airspeed_m_s": 17.0}}, SearchScenario)
    with pytest.raises(ScenarioError, match="v_min_m_s: 15.0 must not exceed v_max_m_s"):
        parse_scenario({"kind": "search", "envelope": {"v_min_m_s": 15.0, "v_max_m_s": 14.0}}, SearchScenario)
