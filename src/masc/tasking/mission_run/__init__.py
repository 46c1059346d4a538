"""Run-folder wiring and figures of tasking missions (scenarios with requests)."""
