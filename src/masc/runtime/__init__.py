"""The runtime every multi-agent toolbox stands on: the agent contract, worlds, and the one loop."""

from masc.runtime.contract import AgentNode, ReportingNode, report_methods
from masc.runtime.loop import AgentFault, Hooks, LoopFn, LoopResult, ProgressFn, run_loop
from masc.runtime.world import ArrayWorld, World

__all__ = [
    "AgentFault",
    "AgentNode",
    "ArrayWorld",
    "Hooks",
    "LoopFn",
    "LoopResult",
    "ProgressFn",
    "ReportingNode",
    "World",
    "report_methods",
    "run_loop",
]
