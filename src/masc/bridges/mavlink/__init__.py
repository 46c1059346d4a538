"""MAVLink bridge: fly MASC's plans on ArduPilot-dialect vehicles, and simulated vehicles to fly them on."""
