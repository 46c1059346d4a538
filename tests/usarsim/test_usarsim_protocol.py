"""Parser, formatter and framing of the USARSim text protocol (examples from the UDK server's own lines)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.bridges.usarsim.protocol import (
    MAX_LINE_BYTES,
    Act,
    Conf,
    Drive,
    GameInfo,
    GetConf,
    GetStartPoses,
    GroundTruth,
    Init,
    LineBuffer,
    Message,
    Sensor,
    StartPose,
    StartPoses,
    Status,
    decode,
    encode,
    format_message,
    parse,
    parse_line,
)
from masc.core.errors import ProtocolError

ISSUE_LINES = [
    "INIT {ClassName USARBot.AirRobot} {Name UAV1} {Location 4.5,1.9,-1.8} {Rotation 0,0,1.5708}",
    "INIT {ClassName USARBot.AirRobot} {Name UAV2} {Start PlayerStart_1}",
    "GETSTARTPOSES",
    "DRIVE {AltitudeVelocity 0.5} {LinearVelocity 1.2} {LateralVelocity -0.3} {RotationalVelocity 20} "
    "{Normalized false}",
    "GETCONF {Type Robot}",
    "GETCONF {Type GroundTruth}",
    "ACT {Name cam} {Link 0} {Value -0.785}",
    "NFO {Gametype BotDeathMatch} {Level DM-Mapname} {TimeLimit 0}",
    "NFO {StartPoses 2} {PlayerStart_0 1.0000,2.0000,-0.5000 0.0000,0.0000,1.5707 "
    "PlayerStart_1 3.0000,4.0000,-0.5000 0.0000,0.0000,0.0000}",
    "STA {Time 12.3400} {Battery 99999}",
    "SEN {Time 12.3400} {Type GroundTruth} {Name GndTruth} {Location 1.0000,2.0000,-3.0000} "
    "{Orientation 0.0000,0.0000,1.5708}",
    "SEN {Type GPS} {Name GPS1} {Latitude 47,40.3323,N} {Longitude 122,18.5977,W} {Fix 1} {Satellites 8}",
    "CONF {Type GroundTruth} {Name GndTruth} {ScanInterval 0.1000}",
]


@pytest.mark.parametrize("line", ISSUE_LINES)
def test_issue_lines_round_trip_through_the_generic_model(line: str) -> None:
    m = parse_line(line + "\r\n")
    assert format_message(m) == line
    assert parse_line(format_message(m)) == m


def test_issue_lines_decode_to_their_typed_messages() -> None:
    kinds = [type(parse(line)) for line in ISSUE_LINES]
    assert kinds == [
        Init,
        Init,
        GetStartPoses,
        Drive,
        GetConf,
        GetConf,
        Act,
        GameInfo,
        StartPoses,
        Status,
        GroundTruth,
        Sensor,
        Conf,
    ]
    init = parse(ISSUE_LINES[0])
    assert isinstance(init, Init)
    assert init.location == (4.5, 1.9, -1.8) and init.rotation == (0.0, 0.0, 1.5708) and init.name == "UAV1"
    assert parse(ISSUE_LINES[1]) == Init("USARBot.AirRobot", "UAV2", start="PlayerStart_1")
    drive = parse(ISSUE_LINES[3])
    assert drive == Drive(0.5, 1.2, -0.3, 20.0, False)
    poses = parse(ISSUE_LINES[8])
    assert isinstance(poses, StartPoses)
    assert poses.poses == (
        StartPose("PlayerStart_0", (1.0, 2.0, -0.5), (0.0, 0.0, 1.5707)),
        StartPose("PlayerStart_1", (3.0, 4.0, -0.5), (0.0, 0.0, 0.0)),
    )
    assert parse(ISSUE_LINES[9]) == Status(12.34, 99999.0)
    gt = parse(ISSUE_LINES[10])
    assert isinstance(gt, GroundTruth) and gt.location == (1.0, 2.0, -3.0) and gt.orientation[2] == 1.5708
    gps = parse(ISSUE_LINES[11])
    assert isinstance(gps, Sensor) and gps.type == "GPS" and gps.message.get("latitude") == "47,40.3323,N"
    conf = parse(ISSUE_LINES[12])
    assert isinstance(conf, Conf) and conf.number("ScanInterval") == pytest.approx(0.1)


def test_typed_messages_round_trip_at_four_decimals() -> None:
    msgs = [
        Init("USARBot.AirRobot", "UAV7", (1.25, -2.5, -3.0), (0.0, 0.0, -1.5708)),
        Drive(linear_velocity=1.5, rotational_velocity=-30.0),
        Drive(altitude_velocity=-1.0, normalized=True),
        GetConf("GroundTruth"),
        Act("CameraTilt", 1, -0.785),
        GameInfo("BotDeathMatch", "MASC-Sim", 0),
        StartPoses((StartPose("PlayerStart_0", (1.0, 2.0, -0.5), (0.0, 0.0, 1.5707)),)),
        StartPoses(()),
        Status(0.1, 99999.0),
        GroundTruth(3.1416, (10.0, -20.0, -5.5), (0.0, 0.0, 3.1416)),
        Conf("AerialVehicle", "UAV1", (("MaxLinearVelocity", "2.0000"),)),
    ]
    for m in msgs:
        wire = encode(m)
        assert wire.endswith(b"\r\n") and wire.count(b"\r\n") == 1
        assert parse(wire.decode()) == m


def test_absent_drive_fields_are_not_sent() -> None:
    assert format_message(Drive(linear_velocity=1.0).to_message()) == "DRIVE {LinearVelocity 1.0000}"


def test_commands_and_keys_are_case_insensitive_and_first_key_wins() -> None:
    m = parse_line("drive {linearvelocity 1} {LINEARVELOCITY 2} {normalized TRUE}")
    assert m.command == "DRIVE"
    d = decode(m)
    assert isinstance(d, Drive) and d.linear_velocity == 1.0
    assert d.normalized is False  # UDK's AerialVehicle compares with "true" case-sensitively
    d2 = decode(parse_line("DRIVE {Normalized true}"))
    assert isinstance(d2, Drive) and d2.normalized is True


def test_values_hold_spaces_and_run_to_the_first_closing_brace() -> None:
    m = parse_line("NFO {Level My Map  Name} {Odd {x} trailing")
    assert m.get("Level") == "My Map  Name"
    assert m.get("Odd") == "{x"  # no nesting: the value runs to the first }


def test_numbers_of_any_digit_count_and_short_vectors() -> None:
    m = parse_line("SEN {Time 1.5} {Type GroundTruth} {Location 1.123456789,2} {Orientation ,,0.5}")
    gt = decode(m)
    assert isinstance(gt, GroundTruth)
    assert gt.location == (1.123456789, 2.0, 0.0) and gt.orientation == (0.0, 0.0, 0.5)


def test_extra_segments_and_text_between_segments_are_tolerated() -> None:
    st_ = parse("STA {Time 3.0000} junk {Battery 10} {LightToggle false} {Extra}")
    assert st_ == Status(3.0, 10.0)


def test_ground_truth_without_time_or_orientation() -> None:
    from masc.bridges.usarsim.controller import UavModel

    gt = parse("SEN {Type GroundTruth} {Name GndTruth} {Location 1,2,3}")
    assert gt == GroundTruth(None, (1.0, 2.0, 3.0), (0.0, 0.0, 0.0))
    model = UavModel("U")
    assert isinstance(gt, GroundTruth) and not model.on_message(gt)  # no clock yet
    model.on_message(Status(5.0))
    assert model.on_message(gt) and model.time_s == 5.0 and model.location == (1.0, 2.0, 3.0)


def test_unknown_commands_decode_to_the_generic_message() -> None:
    m = parse("FOO {Bar 1}")
    assert m == Message("FOO", (("Bar", "1"),))


@pytest.mark.parametrize(
    "line, reason",
    [
        ("", "empty"),
        ("   \r\n", "empty"),
        ("{Time 1}", "command word"),
        ("DRIVE {LinearVelocity 1", "unterminated"),
        ("STA {Time abc}", "not a number"),
        ("STA {Time nan}", "finite"),
        ("SEN {Type GroundTruth} {Location 1,x,3}", "not a number"),
        ("DR-IVE {X 1}", "invalid command"),
        ("STA", "missing"),
        ("X {}", "empty segment"),
        ("NFO {StartPoses 2} {PlayerStart_0 1,2,3 0,0,0}", "1 listed"),
    ],
)
def test_malformed_lines_raise_protocol_error(line: str, reason: str) -> None:
    with pytest.raises(ProtocolError, match=reason):
        parse(line)


def test_oversized_line_is_a_protocol_error() -> None:
    with pytest.raises(ProtocolError, match="exceeds"):
        parse_line("STA {Time 1} " + "x" * MAX_LINE_BYTES)


def test_formatter_refuses_what_the_grammar_cannot_carry() -> None:
    with pytest.raises(ProtocolError):
        format_message(Message("NFO", (("Level", "a}b"),)))
    with pytest.raises(ProtocolError):
        format_message(Message("NFO", (("Le vel", "x"),)))
    with pytest.raises(ProtocolError):
        format_message(Message("N FO"))


def test_line_buffer_any_run_of_cr_lf_ends_a_line_and_partials_wait() -> None:
    buf = LineBuffer()
    assert buf.feed(b"STA {Time 1}\r\n\r\nSTA {Ti") == ["STA {Time 1}"]
    assert buf.feed(b"me 2}\rSTA {Time 3}\n\n\r") == ["STA {Time 2}", "STA {Time 3}"]
    assert buf.feed(b"STA") == []
    assert buf.feed(b"\r\n") == ["STA"]


def test_line_buffer_drops_oversized_lines_and_recovers() -> None:
    buf = LineBuffer(max_line_bytes=64)
    out = buf.feed(b"A" * 100)
    assert out == [None] and buf.oversized == 1
    assert buf.feed(b"B" * 100) == []  # still the same oversized line
    assert buf.feed(b"tail\r\nSTA {Time 1}\r\n") == ["STA {Time 1}"]
    assert buf.feed(b"C" * 70 + b"\n" + b"STA {Time 2}\n") == [None, "STA {Time 2}"]
    assert buf.oversized == 2


# ------------------------------------------------------------------------------------------------ property tests
_keys = st.text(st.characters(min_codepoint=33, max_codepoint=126, blacklist_characters="{}"), min_size=1, max_size=12)
_values = st.text(st.characters(min_codepoint=32, max_codepoint=0x2FF, blacklist_characters="{}\r\n"), max_size=30).map(
    lambda s: s.strip(" \t")
)
_commands = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,10}", fullmatch=True)


@settings(max_examples=300, deadline=None)
@given(_commands, st.lists(st.tuples(_keys, _values), max_size=6))
def test_generic_round_trip(command: str, segments: list[tuple[str, str]]) -> None:
    m = Message(command.upper(), tuple(segments))
    assert parse_line(format_message(m)) == m


@settings(max_examples=600, deadline=None)
@given(st.text(max_size=300))
def test_fuzz_parser_raises_only_protocol_error(line: str) -> None:
    try:
        parse(line)
    except ProtocolError:
        pass


_protocolish = st.lists(
    st.sampled_from(
        [
            "{",
            "}",
            " ",
            "DRIVE",
            "SEN",
            "NFO",
            "STA",
            "INIT",
            "Time",
            "Type",
            "GroundTruth",
            "Location",
            "StartPoses",
            "1,2",
            "-0.5",
            "nan",
            "1e309",
            "true",
            ",",
            "\t",
            "Link",
            "ACT",
            "Value",
            "CONF",
            "GETCONF",
            "Name",
        ]
    ),
    max_size=30,
).map("".join)


@settings(max_examples=600, deadline=None)
@given(_protocolish)
def test_fuzz_protocol_like_lines_raise_only_protocol_error(line: str) -> None:
    try:
        msg = parse(line)
    except ProtocolError:
        return
    assert isinstance(msg, object)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.binary(max_size=200), max_size=8))
def test_fuzz_framing_then_parsing_of_random_bytes(chunks: list[bytes]) -> None:
    buf = LineBuffer(max_line_bytes=128)
    for c in chunks:
        for line in buf.feed(c):
            if line is None:
                continue
            assert "\r" not in line and "\n" not in line
            try:
                parse(line)
            except ProtocolError:
                pass


@given(st.floats(allow_nan=False, allow_infinity=False, min_value=-1e6, max_value=1e6))
def test_numbers_round_trip_to_four_decimals(x: float) -> None:
    gt = parse(encode(Status(x)).decode())
    assert isinstance(gt, Status) and math.isclose(gt.time, round(x, 4), abs_tol=1e-4)
