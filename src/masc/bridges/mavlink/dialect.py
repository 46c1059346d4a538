"""The subset of ArduPilot's MAVLink dialect that the bridge and the vehicle simulator speak.

Messages are encoded and decoded by pymavlink's generated ``ardupilotmega`` dialect (MAVLink 2 framing). This
module names the enum values we use and ArduPilot's flight-mode numbers (``HEARTBEAT.custom_mode``), which
differ between ArduCopter and ArduPlane (from ArduPilot's ``Copter::Mode::Number`` and ``Plane::Mode::Number``).
"""

from __future__ import annotations

from pymavlink.dialects.v20 import ardupilotmega as mavlink
from pymavlink.dialects.v20.ardupilotmega import MAVLink
from pymavlink.dialects.v20.ardupilotmega import MAVLink_bad_data as BadData
from pymavlink.dialects.v20.ardupilotmega import MAVLink_message as MAVLinkMessage
from pymavlink.dialects.v20.ardupilotmega import MAVLink_unknown as UnknownMessage

GCS_SYSTEM_ID = 255
GCS_COMPONENT_ID = mavlink.MAV_COMP_ID_MISSIONPLANNER
AUTOPILOT_COMPONENT_ID = mavlink.MAV_COMP_ID_AUTOPILOT1

COPTER_MODES: dict[str, int] = {
    "STABILIZE": 0,
    "ALT_HOLD": 2,
    "AUTO": 3,
    "GUIDED": 4,
    "LOITER": 5,
    "RTL": 6,
    "LAND": 9,
    "BRAKE": 17,
}
PLANE_MODES: dict[str, int] = {
    "MANUAL": 0,
    "CIRCLE": 1,
    "STABILIZE": 2,
    "FBWA": 5,
    "AUTO": 10,
    "RTL": 11,
    "LOITER": 12,
    "TAKEOFF": 13,
    "GUIDED": 15,
}

MODEL_KINDS = ("quad", "sbiii")
"""Vehicle models of the simulator: ``quad`` flies as ArduCopter, ``sbiii`` (fixed wing) as ArduPlane."""


def modes_of(model: str) -> dict[str, int]:
    """Flight-mode numbers of the autopilot flying ``model``."""
    return COPTER_MODES if model == "quad" else PLANE_MODES


def mav_type_of(model: str) -> int:
    return mavlink.MAV_TYPE_QUADROTOR if model == "quad" else mavlink.MAV_TYPE_FIXED_WING


def mode_name(model: str, custom_mode: int) -> str:
    for name, number in modes_of(model).items():
        if number == custom_mode:
            return name
    return f"MODE{custom_mode}"


# Command results (COMMAND_ACK.result) and mission results (MISSION_ACK.type), by name.
ACCEPTED = mavlink.MAV_RESULT_ACCEPTED
TEMPORARILY_REJECTED = mavlink.MAV_RESULT_TEMPORARILY_REJECTED
DENIED = mavlink.MAV_RESULT_DENIED
UNSUPPORTED = mavlink.MAV_RESULT_UNSUPPORTED
FAILED = mavlink.MAV_RESULT_FAILED
RESULT_NAMES = {
    ACCEPTED: "accepted",
    TEMPORARILY_REJECTED: "temporarily rejected",
    DENIED: "denied",
    UNSUPPORTED: "unsupported",
    FAILED: "failed",
    mavlink.MAV_RESULT_IN_PROGRESS: "in progress",
}

MISSION_ACCEPTED = mavlink.MAV_MISSION_ACCEPTED
MISSION_ERROR = mavlink.MAV_MISSION_ERROR
MISSION_UNSUPPORTED = mavlink.MAV_MISSION_UNSUPPORTED
MISSION_NO_SPACE = mavlink.MAV_MISSION_NO_SPACE
MISSION_INVALID_SEQUENCE = mavlink.MAV_MISSION_INVALID_SEQUENCE
MISSION_OPERATION_CANCELLED = mavlink.MAV_MISSION_OPERATION_CANCELLED
MISSION_TYPE_MISSION = mavlink.MAV_MISSION_TYPE_MISSION

# Mission item frames with a height above home, and with a height above mean sea level.
RELATIVE_FRAMES = {
    mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT,
    mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
    mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT,
    mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT_INT,
}
MSL_FRAMES = {mavlink.MAV_FRAME_GLOBAL, mavlink.MAV_FRAME_GLOBAL_INT}

# The telemetry streams of SET_MESSAGE_INTERVAL, with their default intervals (us), as ArduPilot's SR0 defaults.
TELEMETRY_DEFAULT_US: dict[int, int] = {
    mavlink.MAVLINK_MSG_ID_HEARTBEAT: 1_000_000,
    mavlink.MAVLINK_MSG_ID_SYS_STATUS: 1_000_000,
    mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT: 250_000,
    mavlink.MAVLINK_MSG_ID_ATTITUDE: 250_000,
    mavlink.MAVLINK_MSG_ID_VFR_HUD: 250_000,
    mavlink.MAVLINK_MSG_ID_GPS_RAW_INT: 1_000_000,
    mavlink.MAVLINK_MSG_ID_EXTENDED_SYS_STATE: 1_000_000,
    mavlink.MAVLINK_MSG_ID_MISSION_CURRENT: 1_000_000,
    mavlink.MAVLINK_MSG_ID_HOME_POSITION: 5_000_000,
    mavlink.MAVLINK_MSG_ID_SYSTEM_TIME: 5_000_000,
}
MIN_INTERVAL_US = 2_000
"""Fastest stream a client may ask for (500 Hz): faster requests are clamped, so one client cannot flood a link."""


def decode(data: bytes, parser: MAVLink | None = None) -> tuple[list[MAVLinkMessage], int]:
    """The messages in ``data`` and the count of bytes runs that were not a valid message.

    A UDP datagram carries whole MAVLink packets, so each datagram gets a fresh parser (``parser`` None): a
    truncated packet cannot eat the start of the next datagram. A stream (TCP) passes its own parser, which
    keeps a packet split across reads. Bad CRCs, unknown message ids, truncated packets and garbage come back
    as the bad count; nothing raises.
    """
    mav = parser if parser is not None else MAVLink(None)
    mav.robust_parsing = True
    good: list[MAVLinkMessage] = []
    bad = 0
    try:
        out = mav.parse_buffer(data)
        while out:
            for m in out:
                if isinstance(m, BadData | UnknownMessage):  # an unknown id cannot have its CRC checked
                    bad += 1
                else:
                    good.append(m)
            out = mav.parse_buffer(b"")
    except Exception:  # pymavlink raises many types on malformed payloads (struct.error, MAVError, ...)
        bad += 1
        mav.buf = bytearray()
        mav.buf_index = 0
    if parser is None and len(mav.buf) - mav.buf_index > 0:
        bad += 1  # a truncated packet at the end of the datagram
    return good, bad
