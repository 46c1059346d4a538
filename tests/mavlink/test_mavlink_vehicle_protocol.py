"""The simulated vehicle's answers, message by message (no sockets): acks, modes, missions, faults."""

from __future__ import annotations

import socket
import time

import numpy as np
import pytest

from masc.bridges.mavlink import dialect as d
from masc.bridges.mavlink.autopilot import Autopilot, AutopilotConfig
from masc.bridges.mavlink.server import MAX_PEERS, BackgroundVehicles, VehicleSpec
from masc.bridges.mavlink.vehicle import SimulatedVehicle

mav = d.mavlink


class Gcs:
    """A ground station talking to one vehicle directly: encodes, delivers and decodes the replies."""

    def __init__(self, vehicle: SimulatedVehicle, sysid: int = 255, peer: str = "gcs") -> None:
        self.v = vehicle
        self.enc = d.MAVLink(None, sysid, 190)
        self.peer = peer
        self.inbox: list = []

    def send(self, msg) -> list:
        data = msg.pack(self.enc)
        out: list = []
        for m in d.decode(bytes(data))[0]:
            self.v.handle(m, self.peer, lambda b: out.extend(d.decode(b)[0]))
        self.inbox += out
        return out


def make(model: str = "quad", clock=None) -> tuple[SimulatedVehicle, Gcs]:
    kw = {"clock": clock} if clock is not None else {}
    v = SimulatedVehicle(Autopilot(AutopilotConfig(model=model)), sysid=3, **kw)
    return v, Gcs(v)


def acks(replies: list) -> list[tuple[int, int]]:
    return [(m.command, m.result) for m in replies if m.get_type() == "COMMAND_ACK"]


def test_modes_arming_and_takeoff_are_acknowledged() -> None:
    v, g = make()
    e = g.enc
    assert acks(g.send(e.set_mode_encode(3, mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, 4))) == [(11, d.ACCEPTED)]
    assert v.ap.mode_name == "GUIDED"
    assert acks(g.send(e.command_long_encode(3, 1, 22, 0, 0, 0, 0, 0, 0, 0, 10))) == [(22, d.TEMPORARILY_REJECTED)]
    assert acks(g.send(e.command_long_encode(3, 1, 400, 0, 1, 0, 0, 0, 0, 0, 0))) == [(400, d.ACCEPTED)]
    assert acks(g.send(e.command_long_encode(3, 1, 22, 0, 0, 0, 0, 0, 0, 0, 10))) == [(22, d.ACCEPTED)]
    assert acks(g.send(e.command_long_encode(3, 1, 176, 0, 1, 99, 0, 0, 0, 0, 0))) == [(176, d.UNSUPPORTED)]
    assert acks(g.send(e.command_long_encode(3, 1, 400, 0, 0, 0, 0, 0, 0, 0, 0))) == [(400, d.DENIED)]  # in the air
    for _ in range(100):
        v.step(0.1)
    assert v.ap.position[2] == pytest.approx(10.0, abs=0.5)
    assert acks(g.send(e.command_long_encode(3, 1, 31999, 0, 0, 0, 0, 0, 0, 0, 0))) == [(31999, d.UNSUPPORTED)]


def test_message_interval_streams_in_simulated_time() -> None:
    v, g = make()
    gpi = mav.MAVLINK_MSG_ID_GLOBAL_POSITION_INT
    assert acks(g.send(g.enc.command_long_encode(3, 1, 511, 0, gpi, 100_000, 0, 0, 0, 0, 0))) == [(511, d.ACCEPTED)]
    assert acks(g.send(g.enc.command_long_encode(3, 1, 511, 0, mav.MAVLINK_MSG_ID_ATTITUDE, -1, 0, 0, 0, 0, 0)))
    assert acks(g.send(g.enc.command_long_encode(3, 1, 511, 0, 9999, 1000, 0, 0, 0, 0, 0))) == [(511, d.DENIED)]
    counts: dict[str, int] = {}
    for _ in range(100):  # 2 s of simulated time in 20 ms ticks
        v.step(0.02)
        for b in v.due_telemetry():
            for m in d.decode(b)[0]:
                counts[m.get_type()] = counts.get(m.get_type(), 0) + 1
    assert counts["GLOBAL_POSITION_INT"] in (20, 21) and "ATTITUDE" not in counts
    assert counts["HEARTBEAT"] in (2, 3)


def item(e, seq: int, north_m: float = 0.0):
    lat = round((47.397742 + north_m / 111_200.0) * 1e7)
    return e.mission_item_int_encode(3, 1, seq, 6, 16, 0, 1, 0, 0, 0, 0, lat, 85455940, 10.0)


def test_mission_upload_in_order_out_of_order_and_repeated() -> None:
    v, g = make()
    e = g.enc
    first = g.send(e.mission_count_encode(3, 1, 3))
    assert [(m.get_type(), m.seq) for m in first] == [("MISSION_REQUEST_INT", 0)]
    # out of order: not stored, the expected item asked again
    assert [(m.get_type(), m.seq) for m in g.send(item(e, 2))] == [("MISSION_REQUEST_INT", 0)]
    assert [m.seq for m in g.send(item(e, 0))] == [1]
    assert [m.seq for m in g.send(item(e, 0))] == [1]  # a duplicate: ask for 1 again
    assert [m.seq for m in g.send(item(e, 1, 10.0))] == [2]
    done = g.send(item(e, 2, 20.0))
    assert [(m.get_type(), m.type) for m in done] == [("MISSION_ACK", d.MISSION_ACCEPTED)]
    assert [it.seq for it in v.ap.mission] == [0, 1, 2]
    # our ACK was lost, the GCS sends the last item again: the ACK again, the mission unchanged
    assert [(m.get_type(), m.type) for m in g.send(item(e, 2, 20.0))] == [("MISSION_ACK", d.MISSION_ACCEPTED)]
    assert v.faults["mission item out of order"] == 1
    # download gives the same items
    assert [m.count for m in g.send(e.mission_request_list_encode(3, 1))] == [3]
    got = [g.send(e.mission_request_int_encode(3, 1, k))[0] for k in range(3)]
    assert [m.x for m in got] == [it.x for it in v.ap.mission]


def test_one_upload_at_a_time_and_an_upload_that_stalls() -> None:
    now = [0.0]
    v, g = make(clock=lambda: now[0])
    other = Gcs(v, sysid=254, peer="other")
    g.send(g.enc.mission_count_encode(3, 1, 2))
    denied = other.send(other.enc.mission_count_encode(3, 1, 1))
    assert [(m.get_type(), m.type) for m in denied] == [("MISSION_ACK", mav.MAV_MISSION_DENIED)]
    sent: list = []
    v._upload_reply = lambda b: sent.extend(d.decode(b)[0])
    for _ in range(v.request_retries + 1):
        now[0] += v.request_timeout_s + 0.01
        v.check_upload()
    kinds = [m.get_type() for m in sent]
    assert kinds == ["MISSION_REQUEST_INT"] * v.request_retries + ["MISSION_ACK"]
    assert sent[-1].type == d.MISSION_OPERATION_CANCELLED and v.upload is None


def test_other_systems_and_bad_values_are_counted_not_obeyed() -> None:
    v, g = make()
    assert g.send(g.enc.command_long_encode(7, 1, 400, 0, 1, 0, 0, 0, 0, 0, 0)) == []
    assert not v.ap.armed and v.faults["message for another system"] == 1
    own = Gcs(v, sysid=3)
    own.send(own.enc.command_long_encode(3, 1, 400, 0, 1, 0, 0, 0, 0, 0, 0))
    assert not v.ap.armed and v.faults["message from our own system id"] == 1
    # a guided target outside GUIDED is refused; NaN altitudes and far-off latitudes never reach the model
    g.send(
        g.enc.set_position_target_global_int_encode(0, 3, 1, 6, 0b110111111000, 10**9, 0, 5.0, 0, 0, 0, 0, 0, 0, 0, 0)
    )
    g.send(g.enc.set_position_target_global_int_encode(0, 3, 1, 6, 0b110111111000, 0, 0, float("nan"), *[0.0] * 8))
    assert v.faults["position out of range"] == 2
    assert np.all(np.isfinite(v.ap.state))


def test_decode_never_raises_on_bad_bytes() -> None:
    enc = d.MAVLink(None, 1, 1)
    good = bytes(enc.heartbeat_encode(6, 8, 0, 0, 4).pack(enc))
    assert len(d.decode(good)[0]) == 1
    bad_crc = good[:-1] + bytes([good[-1] ^ 0xFF])
    assert d.decode(bad_crc) == ([], 1)
    msgs, bad = d.decode(good[:7])
    assert msgs == [] and bad >= 1
    msgs, bad = d.decode(b"\xfd" + bytes(range(40)) + good)
    assert len(msgs) == 1 and bad >= 1  # garbage before a good packet: the packet still comes through


def test_the_simulator_serves_its_clients_fairly() -> None:
    with BackgroundVehicles([VehicleSpec(1, 0, AutopilotConfig())]) as bg:
        socks = []
        enc = d.MAVLink(None, 255, 190)
        hb = bytes(enc.heartbeat_encode(6, 8, 0, 0, 4).pack(enc))
        for _ in range(MAX_PEERS + 1):  # one more client than the limit, each saying hello in turn
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            s.settimeout(0.05)
            s.sendto(hb, ("127.0.0.1", bg.ports[0]))
            socks.append(s)
            time.sleep(0.01)
        time.sleep(0.2)
        for s in socks:  # drop what was sent before the last client arrived
            s.settimeout(0.0)
            while True:
                try:
                    s.recv(4096)
                except BlockingIOError:
                    break
        time.sleep(1.2)
        heard = []
        for s in socks:
            try:
                heard.append(len(s.recv(4096)) > 0)
            except BlockingIOError:
                heard.append(False)
            s.close()
        # the longest-silent client made room for the newest; every other one is served
        assert heard == [False] + [True] * MAX_PEERS
