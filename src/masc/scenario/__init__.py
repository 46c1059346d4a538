"""Scenarios are data: pydantic models (``extra="forbid"``), YAML loading, and readers of the seed's formats."""

from masc.scenario.base import ScenarioBase, StrictModel, load_yaml_mapping, parse_scenario

__all__ = ["ScenarioBase", "StrictModel", "load_yaml_mapping", "parse_scenario"]
