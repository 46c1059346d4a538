"""CBBA distributed tasking (Choi, Brunet & How 2009; the MIT CBBA release): scoring, bundles, consensus, nodes."""

from masc.tasking.engine import CbbaOptions, CbbaResult, adjacency_for, graph_components, run_cbba
from masc.tasking.problem import Problem, make_problem
from masc.tasking.scoring import MitScore, PathFuelScore, ScoreFunction, get_score, real_score

__all__ = [
    "CbbaOptions",
    "CbbaResult",
    "MitScore",
    "PathFuelScore",
    "Problem",
    "ScoreFunction",
    "adjacency_for",
    "get_score",
    "graph_components",
    "make_problem",
    "real_score",
    "run_cbba",
]
