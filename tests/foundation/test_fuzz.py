"""A fast subset of benchmarks/fuzz.py: mutated scenarios, legacy files and CLI options never give a traceback,
a wrong exit-0 run, or a lost user file (the full run and its figures: ``python benchmarks/fuzz.py``)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _fuzz_module() -> ModuleType:
    spec = importlib.util.spec_from_file_location("masc_bench_fuzz", ROOT / "benchmarks" / "fuzz.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def fuzz() -> ModuleType:
    return _fuzz_module()


def test_mutants_give_clean_refusals_or_clean_runs(fuzz: ModuleType) -> None:
    res = fuzz.fuzz(
        seed=7,
        n_scenarios=80,
        n_legacy=20,
        n_mat=10,
        max_runs=2,
        timeout=120.0,  # a hang bound on a shared machine, not a speed target (benchmarks/fuzz.py uses 30 s)
        run_toolboxes=("tasking", "search"),
        log=lambda _: None,
        measure_bases=False,
        n_vision=6,
    )
    s = res["summary"]
    bad = [c for key in fuzz.PHASES for c in res[key] if c["class"] in ("traceback", "wrong", "timeout")]
    assert not bad, bad[:3]
    assert s["user_files_lost"] == 0 and s["cli_not_refused"] == 0
    assert s["scenarios"].get("refused", 0) > 40  # the mutations do reach the validators
    assert len(res["legacy_m"]) == 20 and len(res["legacy_mat"]) == 10 and len(res["vision_files"]) == 6


def test_the_mutator_is_seeded(fuzz: ModuleType) -> None:
    import numpy as np

    data = {"kind": "x", "a": [1.0, 2.0], "b": {"c": 3}}
    first = fuzz.mutate(np.random.default_rng(3), data)
    again = fuzz.mutate(np.random.default_rng(3), data)
    assert repr(first) == repr(again)
    assert data == {"kind": "x", "a": [1.0, 2.0], "b": {"c": 3}}  # the base is not changed
