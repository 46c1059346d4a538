"""Bridges to the world outside the simulation core (USARSim, MAVLink, legacy files)."""
