"""The runtime every multi-agent toolbox stands on: the agent contract, worlds, and the one loop."""

from masc.runtime.contract import AgentNode, ReportingNode, report_methods
from masc.runtime.loop import Hooks, LoopResult, ProgressFn, run_loop
from masc.runtime.world import ArrayWorld, World

__all__ = [
    "AgentNode",
    "ArrayWorld",
    "Hooks",
    "LoopResult",
    "ProgressFn",
    "ReportingNode",
    "World",
    "report_methods",
    "run_loop",
]
