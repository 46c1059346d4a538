"""The bridge over real sockets on 127.0.0.1: flights, link loss and rejoin, vehicles that misbehave."""

from __future__ import annotations

import socket
import threading
import time
from dataclasses import replace

import numpy as np
import pytest

from masc.bridges.mavlink import dialect as d
from masc.bridges.mavlink.autopilot import AutopilotConfig
from masc.bridges.mavlink.fly import (
    FlightPlan,
    MavlinkFlightConfig,
    UavPlan,
    compare,
    fleet_params,
    fly_in_process,
    fly_mavlink,
)
from masc.bridges.mavlink.frames import Home
from masc.bridges.mavlink.link import Endpoint, LossModel, VehicleLink, parse_endpoint
from masc.bridges.mavlink.schedule import Task
from masc.bridges.mavlink.server import BackgroundVehicles, ServerConfig, VehicleSpec
from masc.bridges.mavlink.world import BridgeOptions, GuidedTarget, Links, MavlinkWorld

mav = d.mavlink
HOME = Home()


def small_plan() -> FlightPlan:
    p = fleet_params(15.0, 7.1)
    a = Task((800.0, 1500.0, 100.0), 150.0, 60.0, 100.0, 200.0, "A")
    b = Task((2000.0, 600.0, 100.0), 330.0, 30.0, 300.0, 400.0, "B")
    c = Task((1500.0, 1200.0, 120.0), 140.0, 40.0, 100.0, 200.0, "C")
    uavs = (UavPlan(1, (0.0, 0.0, 100.0), 0.0, 15.0, p, (a, b)), UavPlan(2, (500.0, 0.0, 120.0), 0.5, 15.0, p, (c,)))
    return FlightPlan(uavs, 420.0)


def test_flight_over_mavlink_matches_the_in_process_flight() -> None:
    plan = small_plan()
    flown = fly_mavlink(plan, HOME, MavlinkFlightConfig(speedup=50.0))
    ref = fly_in_process(plan, HOME, initial=flown.initial)
    a, b = ref.metrics(1.0), flown.metrics(1.0)
    assert a["tasks_reached"] == a["tasks_total"] == 3
    assert b["tasks_reached"] == 3 and b["uavs_lost"] == 0
    assert max(compare(a, b).values()) < 0.01
    assert not flown.faults and all(not r.unacked and not r.refused for r in flown.links)
    # each service started where the plan said, on both paths
    for ra, rb in zip(ref.reports, flown.reports, strict=True):
        for oa, ob in zip(ra.outcomes, rb.outcomes, strict=True):
            assert ob.service_start_s == pytest.approx(oa.service_start_s, abs=1.0)


def test_endpoints_are_checked() -> None:
    assert parse_endpoint("udp:127.0.0.1:14550") == Endpoint("udp", "127.0.0.1", 14550)
    for bad in ("udp:127.0.0.1", "serial:/dev/tty:1", "tcp:h:port", "udp:h:0", "udp::5"):
        with pytest.raises(ValueError):
            parse_endpoint(bad)


def test_link_loss_fails_the_uav_and_it_rejoins() -> None:
    specs = [VehicleSpec(s, 0, AutopilotConfig(model="quad", start_xyz_m=(10.0 * s, 0, 0))) for s in (1, 2)]
    with BackgroundVehicles(specs, ServerConfig(speedup=5.0)) as bg:
        loss = LossModel(0.0, np.random.default_rng(1))
        links = [VehicleLink(Endpoint("udp", "127.0.0.1", bg.ports[0]), 1),
                 VehicleLink(Endpoint("udp", "127.0.0.1", bg.ports[1]), 2, loss=loss)]  # fmt: skip
        world = MavlinkWorld(links, HOME, BridgeOptions(link_timeout_s=0.5, takeoff_alt_m=10.0))
        try:
            ready = world.prepare()
            assert ready == [0, 1]
            assert world.links.until(lambda: all(lk.tel.armed for lk in links), 3.0)  # the next heartbeats say so
            world.begin_step(0, 0.0)
            assert not world.lost.any() and world.own(1).armed
            loss.p = 0.999999  # the radio goes quiet
            time.sleep(0.7)
            world.links.pump(0.01)
            world.begin_step(1, 1.0)
            assert world.lost.tolist() == [False, True] and world.reports[1].lost_at_s == [1.0]
            world.apply([GuidedTarget((10.0, 20.0, 10.0), 5.0), None], 1.0)  # the loop goes on without it
            loss.p = 0.0
            world.links.until(lambda: time.monotonic() - (links[1].tel.heartbeat_wall_s or 0) < 0.3, 3.0)
            world.begin_step(2, 2.0)
            assert not world.lost.any() and world.reports[1].rejoined_at_s == [2.0]
            assert links[1].faults["link lost"] == 1
        finally:
            world.close()


class FakeVehicle:
    """A hand-driven vehicle socket: heartbeats and positions with any system id, acks only when told."""

    def __init__(self, sysid: int = 1) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.05)
        self.port = self.sock.getsockname()[1]
        self.enc = d.MAVLink(None, sysid, 1)
        self.peer = None
        self.received: list = []

    def send(self, msg) -> None:
        if self.peer is not None:
            self.sock.sendto(bytes(msg.pack(self.enc)), self.peer)

    def raw(self, data: bytes) -> None:
        if self.peer is not None:
            self.sock.sendto(data, self.peer)

    def poll(self, duration_s: float = 0.05) -> list:
        end = time.monotonic() + duration_s
        got = []
        while time.monotonic() < end:
            try:
                data, addr = self.sock.recvfrom(4096)
            except TimeoutError:
                continue
            self.peer = addr
            got += d.decode(data)[0]
        self.received += got
        return got

    def heartbeat(self, t_ms: int = 1000) -> None:
        self.send(self.enc.heartbeat_encode(mav.MAV_TYPE_QUADROTOR, mav.MAV_AUTOPILOT_ARDUPILOTMEGA, 1, 4, 3))
        self.send(self.enc.global_position_int_encode(t_ms, 473977420, 85455940, 488000, 10000, 0, 0, 0, 0))


def test_a_vehicle_that_never_acks_is_reported_in_bounded_time() -> None:
    fake = FakeVehicle()
    stop = threading.Event()

    def run() -> None:
        while not stop.is_set():
            fake.poll(0.05)
            fake.heartbeat()

    th = threading.Thread(target=run, daemon=True)
    th.start()
    world = MavlinkWorld([VehicleLink(Endpoint("udp", "127.0.0.1", fake.port), 1)], HOME,
                         BridgeOptions(ack_timeout_s=0.1, retries=2, ready_timeout_s=3.0))  # fmt: skip
    try:
        t0 = time.monotonic()
        ready = world.prepare()
        assert time.monotonic() - t0 < 5.0
        assert ready == [] and "mode GUIDED" in world.reports[0].unacked
        assert any(u.startswith("SET_MESSAGE_INTERVAL") for u in world.reports[0].unacked)
        assert world.links.links[0].faults["vehicle never acknowledged"] == 5  # four intervals and the mode
    finally:
        stop.set()
        th.join(2.0)
        world.close()
        fake.sock.close()
    sends = [m for m in fake.received if m.get_type() == "COMMAND_LONG" and m.command == mav.MAV_CMD_DO_SET_MODE]
    assert [m.confirmation for m in sends] == [0, 1, 2]  # retransmissions count up, as MAVLink asks


def test_wrong_system_ids_and_out_of_order_mission_requests() -> None:
    impostor = FakeVehicle(sysid=9)
    fake = FakeVehicle(sysid=1)
    link = VehicleLink(Endpoint("udp", "127.0.0.1", fake.port), 1)
    links = Links([link])
    try:
        links.pump(0.0)  # our heartbeat tells the fake where we are
        fake.poll(0.1)
        impostor.peer = fake.peer
        impostor.heartbeat()  # to the right address, but from another system: the socket is connected to fake
        fake.enc.srcSystem = 9
        fake.heartbeat()  # the right address, the wrong system id
        fake.enc.srcSystem = 1
        links.until(lambda: link.faults["message from another system id"] > 0, 2.0)
        assert link.tel.heartbeat_wall_s is None
        enc = link.enc
        items = [
            enc.mission_item_int_encode(1, 1, k, 6, 16, 0, 1, 0, 0, 0, 0, 473977420 + k, 85455940, 10.0)
            for k in range(3)
        ]
        up = link.start_upload(items)
        assert [m.get_type() for m in fake.poll(0.1)] == ["MISSION_COUNT"]
        got = []
        for seq in (2, 0, 99, 1):  # out of order, and one out of range
            fake.send(fake.enc.mission_request_int_encode(255, 190, seq))
            links.until(lambda: False, 0.05)
            got += [m.seq for m in fake.poll(0.05) if m.get_type() == "MISSION_ITEM_INT"]
        assert got == [2, 0, 1] and link.faults["mission request out of range"] == 1
        fake.send(fake.enc.mission_ack_encode(255, 190, d.MISSION_ACCEPTED))
        links.until(lambda: up.result is not None, 1.0)
        assert up.result == d.MISSION_ACCEPTED
    finally:
        links.close()
        fake.sock.close()
        impostor.sock.close()


def test_tcp_and_udpin_links() -> None:
    with BackgroundVehicles(
        [VehicleSpec(4, 0, AutopilotConfig(model="sbiii", airborne=True, start_xyz_m=(0, 0, 80)))]
    ) as bg:
        world = MavlinkWorld([VehicleLink(Endpoint("tcp", "127.0.0.1", bg.ports[0]), 4)], HOME, BridgeOptions())
        try:
            assert world.prepare() == [0]
            world.begin_step(0, 0.0)
            own = world.own(0)
            assert own.mode == "GUIDED" and own.airspeed_m_s > 10 and own.xyz_m[2] == pytest.approx(80.0, abs=3.0)
        finally:
            world.close()
    # udpin: we listen, the vehicle sends first (SITL's --out); replies go to where it sent from
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    link = VehicleLink(Endpoint("udpin", "127.0.0.1", port), 1)
    links = Links([link])
    fake = FakeVehicle()
    try:
        fake.peer = ("127.0.0.1", port)
        fake.heartbeat()
        assert links.until(lambda: link.tel.heartbeat_wall_s is not None, 2.0)
        links.pump(0.0)
        link.heartbeat()
        assert any(m.get_type() == "HEARTBEAT" for m in fake.poll(0.3))
    finally:
        links.close()
        fake.sock.close()


def test_a_lost_link_is_a_uav_failure_and_the_uav_rejoins() -> None:
    plan = small_plan()
    failed_agents: list[bool] = []

    def cut(k: int, t: float, world: MavlinkWorld) -> None:
        link = world.links.links[1]
        assert link.loss is not None
        if k == 30:
            link.loss.p = 0.999999  # UAV 2's radio goes quiet for a while
            world.opts = replace(world.opts, link_timeout_s=0.3)
        if k == 120:
            link.loss.p = 0.0
        failed_agents.append(bool(world.lost[1]))

    flown = fly_mavlink(plan, HOME, MavlinkFlightConfig(speedup=50.0), on_step=cut)
    rep = flown.links[1]
    assert len(rep.lost_at_s) == 1 and len(rep.rejoined_at_s) == 1 and rep.lost_at_s[0] < rep.rejoined_at_s[0]
    assert any(failed_agents) and not failed_agents[-1]
    assert flown.links[0].lost_at_s == []  # the other UAV flew on
    m = flown.metrics(1.0)
    assert m["uavs_lost"] == 1
    # UAV 1 reached both its tasks; UAV 2 went on with its schedule once back
    assert all(o.reached(1.0) for o in flown.reports[0].outcomes)
    assert flown.reports[1].outcomes[0].service_start_s is not None


def test_a_vehicle_that_refuses_to_arm_is_not_flown() -> None:
    fake = FakeVehicle()
    stop = threading.Event()

    def run() -> None:
        while not stop.is_set():
            for m in fake.poll(0.02):
                if m.get_type() == "COMMAND_LONG":
                    result = d.DENIED if m.command == mav.MAV_CMD_COMPONENT_ARM_DISARM else d.ACCEPTED
                    fake.send(fake.enc.command_ack_encode(m.command, result, 0, 0, 255, 190))
            fake.heartbeat()

    th = threading.Thread(target=run, daemon=True)
    th.start()
    world = MavlinkWorld([VehicleLink(Endpoint("udp", "127.0.0.1", fake.port), 1)], HOME, BridgeOptions())
    try:
        assert world.prepare() == []
        assert world.reports[0].refused == ["arm: denied"] and world.reports[0].unacked == []
    finally:
        stop.set()
        th.join(2.0)
        world.close()
        fake.sock.close()
