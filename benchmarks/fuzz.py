"""Fuzz the inputs: mutated scenarios of every toolbox, mutated legacy .m / .mat files, mutated
DetUAVConfig.text and cascade XML files (``fuzz_vision_files.py``), bad CLI options.

Every case is classified:

* ``refused``   exit 2 with a message (a clean refusal)
* ``valid``     exit 0 (for scenarios: ``masc validate`` accepted it; a bounded run follows)
* ``traceback`` any other exception or exit code (a bug)
* ``timeout``   still working after ``--timeout`` seconds (validation, import); a run, after the larger of
  ``--timeout`` and twice the time its unmutated base scenario takes on the same machine (a valid scenario is
  allowed the work its base does; a mutation that makes far more work than that should have been refused)

A run of a valid scenario is also checked: ``wrong`` when it exits 0 but its metrics hold a non-finite value
where the toolbox always reports a number, or when its resolved scenario.yaml differs from what validated (a
silent truncation); ``refused`` when the run itself refuses (exit 2). Every run writes beside a user's file, and
one in eight into a user's folder: a file changed or gone counts as ``user_files_lost``.

Validation runs in-process through the CLI app (typer's CliRunner); runs fork a child each (killed at the
timeout). Targets: 0 tracebacks, 0 runs past the timeout that should have been refused, 0 wrong runs,
0 user files lost. Develop on ``--seed 0``; the reported figures use ``--seed 100`` (the default).

    python benchmarks/fuzz.py [--seed 100] [--scenarios 1000] [--legacy 200] [--mat 100] [--max-runs 60]
                              [--vision-files 200]
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import json
import math
import multiprocessing as mp
import re
import signal
import sys
import tempfile
import time
import traceback
from collections import Counter
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "benchmarks"))  # the vision-file mutators beside this script

import typer  # noqa: E402
from click.testing import CliRunner  # noqa: E402

from masc.cli.main import app as typer_app  # noqa: E402
from masc.core.errors import MascError  # noqa: E402
from masc.sim.registry import discover, execute, load_any_scenario, scenario_resource  # noqa: E402

FIXTURES = ROOT / "tests" / "formation" / "fixtures"
SHIPPED = sorted(p.name for p in (ROOT / "src" / "masc" / "scenarios").glob("*.yaml"))
MUST_BE_FINITE = {
    "formation": ("min_separation_m", "connected_fraction", "limit_violations"),
    "search": ("min_separation_m", "found", "t_sim_s", "limit_violations"),
    "coverage": ("final_coverage", "connected_fraction", "min_separation_m", "limit_violations"),
    "tasking": ("total_score", "assigned_tasks"),
    "vision": ("frames",),
}
PAIRWISE = {"min_separation_m"}  # infinite (null) with a single UAV: no pair to measure
NUMBERS: list[Any] = [
    float("nan"),
    float("inf"),
    float("-inf"),
    0,
    -1,
    -0.0,
    1e-300,
    1e-9,
    1e300,
    -1e300,
    1e12,
    10**30,
    2**63,
    3.5,
]
PHASES = ("scenarios", "runs", "legacy_m", "legacy_mat", "vision_files", "cli")
app = typer.main.get_command(typer_app)  # built once: typer's own runner rebuilds it for every call
TYPES: list[Any] = ["abc", "", [], {}, [1, 2], {"x": 1}, None, True, "1e3", [[1]], "nan"]


class Timeout(BaseException):
    pass


@contextlib.contextmanager
def time_limit(seconds: float) -> Iterator[None]:
    def on_alarm(signum: int, frame: object) -> None:
        raise Timeout

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


# ------------------------------------------------------------------------------------------- scenarios
RUN_SLACK = 2.0  # a mutant's run may take this many times its unmutated base before it counts as a timeout
BASE_TIMEOUT_S = 300.0  # bound on an unmutated base's own run


def plain(obj: Any) -> Any:
    """Python dump of a model -> YAML-safe values (tuples to lists, keys to str where YAML needs it)."""
    if isinstance(obj, dict):
        return {k: plain(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [plain(v) for v in obj]
    return obj


def fuzz_short(name: str, sc: Any) -> Any:
    """A variant that runs in seconds (the toolbox's short variant, coverage shorter still)."""
    tb = discover()[name]
    short = tb.shorten(sc) if tb.shorten is not None else sc
    if name == "coverage":
        horizon = 10.0 * short.dt_s if short.mode == "matlab" else 10.0
        cell = short.grid_cell_m * 2
        short = short.model_copy(update={"horizon_s": horizon, "grid_cell_m": cell, "failures": []})
    if name == "formation":
        short = short.model_copy(update={"duration_s": min(short.duration_s, 120.0)})
    if name == "search":
        short = short.model_copy(update={"duration_s": min(short.duration_s, 60.0)})
    return short


def bases() -> list[tuple[str, str, dict[str, Any], dict[str, Any]]]:
    """(toolbox, file, full resolved scenario, short resolved scenario) of every shipped scenario."""
    out = []
    for fname in SHIPPED:
        tb, sc = load_any_scenario(scenario_resource(fname))
        full = plain(sc.model_dump())
        if tb.name == "coverage" and sc.mode != "matlab":
            short = None  # the fixed-wing deployment planning alone takes tens of seconds
        else:
            short = plain(fuzz_short(tb.name, sc).model_dump())
        out.append((tb.name, fname, full, short))
    return out


def nodes(obj: Any, path: tuple[Any, ...] = ()) -> Iterator[tuple[tuple[Any, ...], Any]]:
    yield path, obj
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from nodes(v, (*path, k))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from nodes(v, (*path, i))


def _parent(obj: Any, path: tuple[Any, ...]) -> Any:
    for p in path[:-1]:
        obj = obj[p]
    return obj


def _label(path: tuple[Any, ...]) -> str:
    return ".".join(str(p) for p in path) or "(top)"


def mutate(rng: np.random.Generator, data: dict[str, Any]) -> tuple[dict[str, Any], list[str]]:
    """1-3 random mutations of a scenario mapping; returns (mutant, descriptions)."""
    data = copy.deepcopy(data)
    notes = []
    for _ in range(int(rng.integers(1, 4))):
        all_nodes = [(p, v) for p, v in nodes(data) if p]
        numeric = [(p, v) for p, v in all_nodes if isinstance(v, int | float) and not isinstance(v, bool)]
        lists = [(p, v) for p, v in all_nodes if isinstance(v, list) and v]
        dicts = [(p, v) for p, v in nodes(data) if isinstance(v, dict)]
        kind = rng.choice(["number", "number", "number", "scale", "type", "missing", "unknown", "size"])
        if kind in ("number", "scale") and numeric:
            path, v = numeric[int(rng.integers(len(numeric)))]
            if kind == "number":
                new = NUMBERS[int(rng.integers(len(NUMBERS)))]
            else:
                new = float(v) * float(rng.choice([1e3, 1e6, 1e-3, 1e-6, -1.0, 1e9]))
            _parent(data, path)[path[-1]] = new
            notes.append(f"{_label(path)} = {new!r}")
        elif kind == "type" and all_nodes:
            path, _ = all_nodes[int(rng.integers(len(all_nodes)))]
            new = copy.deepcopy(TYPES[int(rng.integers(len(TYPES)))])
            _parent(data, path)[path[-1]] = new
            notes.append(f"{_label(path)} = {new!r}")
        elif kind == "missing" and all_nodes:
            keyed = [(p, v) for p, v in all_nodes if isinstance(p[-1], str)]
            path, _ = keyed[int(rng.integers(len(keyed)))]
            del _parent(data, path)[path[-1]]
            notes.append(f"{_label(path)} deleted")
        elif kind == "unknown" and dicts:
            path, d = dicts[int(rng.integers(len(dicts)))]
            d["bogus_field"] = 1
            notes.append(f"{_label(path)}.bogus_field added")
        elif kind == "size" and lists:
            path, v = lists[int(rng.integers(len(lists)))]
            factor = int(rng.choice([0, 2, 50, 3000]))
            _parent(data, path)[path[-1]] = [copy.deepcopy(v[0]) for _ in range(factor)] if factor else []
            notes.append(f"{_label(path)} resized to {factor}")
    return data, notes


def yaml_text_mutant(rng: np.random.Generator, text: str, kind_name: str) -> tuple[str | bytes, str]:
    """A structural YAML mutation of a scenario's text."""
    choice = int(rng.integers(12))
    if choice == 0:
        return "kind: " + "[" * 5000 + "]" * 5000 + "\n", "5000-deep nesting"
    if choice == 1:
        return text + "seed: 3\nseed: 4\n", "duplicate key"
    if choice == 2:
        lines = ["a: &a [x, x, x, x, x, x, x, x, x]"]
        for k in range(1, 9):
            lines.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}" if k > 1 else "*a"] * 9) + "]")
        return "\n".join(lines) + f"\nkind: {kind_name}\n", "alias bomb"
    if choice == 3:
        return bytes(rng.integers(0, 256, 2000, dtype=np.uint8)), "random bytes"
    if choice == 4:
        return "- 1\n- 2\n", "a list at the top"
    if choice == 5:
        return text[: int(rng.integers(1, max(2, len(text))))], "truncated"
    if choice == 6:
        return re.sub(r"^kind: .*$", "kind: [a, b]", text, flags=re.M), "kind is a list"
    if choice == 7:
        return re.sub(r"^kind: .*$", "kind: {x: 1}", text, flags=re.M), "kind is a mapping"
    if choice == 8:
        return text.replace("  ", "\t", 1), "a tab in the indentation"
    if choice == 9:
        return text + "name: " + "x" * 100_000 + "\n", "a 100 kB name (and a duplicate key)"
    if choice == 10:
        return text + "---\nkind: other\n", "two documents"
    return "", "empty file"


# --------------------------------------------------------------------------------------------- checks
def invoke(args: list[str], timeout: float) -> tuple[str, str]:
    """(class, detail) of one in-process CLI call."""
    runner = CliRunner()
    try:
        with time_limit(timeout):
            res = runner.invoke(app, args, catch_exceptions=True)
    except Timeout:
        return "timeout", " ".join(args)[:200]
    if res.exception is not None and not isinstance(res.exception, SystemExit):
        tb = "".join(traceback.format_exception(*res.exc_info)) if res.exc_info else repr(res.exception)
        return "traceback", tb[-1500:]
    if res.exit_code == 0:
        return "valid", ""
    if res.exit_code == 2:
        return "refused", res.output.strip()[:300]
    return "traceback", f"exit {res.exit_code}: {res.output[-500:]}"


def _run_child(conn: Any, args: list[str]) -> None:
    runner = CliRunner()
    res = runner.invoke(app, args, catch_exceptions=True)
    detail = ""
    if res.exception is not None and not isinstance(res.exception, SystemExit):
        detail = "".join(traceback.format_exception(*res.exc_info))[-1500:] if res.exc_info else repr(res.exception)
    conn.send((res.exit_code, detail, res.output[-400:]))
    conn.close()


def run_case(toolbox: str, path: Path, out: Path, timeout: float) -> tuple[str, str, float]:
    """Run ``masc TOOLBOX run PATH --out OUT`` in a forked child; (class, detail, seconds)."""
    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_run_child, args=(child, [toolbox, "run", str(path), "--out", str(out)]))
    t0 = time.perf_counter()
    proc.start()
    child.close()
    got = parent.poll(timeout)
    elapsed = time.perf_counter() - t0
    if not got:
        proc.kill()
        proc.join()
        return "timeout", "", elapsed
    try:
        code, detail, output = parent.recv()
    except EOFError:
        code, detail, output = -1, "the child died", ""
    proc.join()
    if detail:
        return "traceback", detail, elapsed
    if code == 0:
        return "ran", "", elapsed
    if code == 2:
        return "refused", output.strip()[:300], elapsed
    return "traceback", f"exit {code}: {output}", elapsed


def wrong_run(toolbox: str, out: Path, validated: Any) -> str | None:
    """Why an exit-0 run is wrong (None when it looks right)."""
    try:
        metrics = json.loads((out / "metrics.json").read_text())
        meta = json.loads((out / "meta.json").read_text())
        _, resolved = load_any_scenario(out / "scenario.yaml")
    except (OSError, ValueError, MascError) as err:
        return f"run folder unreadable: {err}"
    if "files" not in meta:
        return "meta.json has no file list"
    single = _team_size(validated) < 2
    for key in MUST_BE_FINITE.get(toolbox, ()):
        v = metrics.get(key)
        if key in PAIRWISE and single:
            continue
        if not isinstance(v, int | float) or not math.isfinite(v):
            return f"metric {key} = {v!r}"
    a, b = plain(resolved.model_dump()), plain(validated.model_dump())
    if a != b:
        diff = [k for k in a if a[k] != b.get(k)]
        return f"the run used another scenario than the one validated ({diff[:3]})"
    return None


def _team_size(sc: Any) -> int:
    for attr in ("num_uav", "n_uavs"):
        if hasattr(sc, attr):
            return int(getattr(sc, attr))
    if hasattr(sc, "uavs") and hasattr(sc.uavs, "count"):
        return int(sc.uavs.count)
    return 2


# --------------------------------------------------------------------------------------------- legacy
_NUMBER_RE = re.compile(r"(?<![\w.])\d+\.?\d*(?:[eE][+-]?\d+)?")
M_REPLACEMENTS = [
    "1/0",
    "1e999",
    "3.5",
    "NaN",
    "Inf",
    "-0",
    "1e308*10",
    "(" * 3000 + "1" + ")" * 3000,
    "[1 2",
    "glob.tim",
    "'str'",
    "",
    "-" * 3000 + "1",
    "1e-320",
    "60",
]


def mutate_m(rng: np.random.Generator, text: str) -> tuple[str | bytes, str]:
    choice = int(rng.integers(10))
    lines = text.splitlines()
    if choice <= 3:
        nums = list(_NUMBER_RE.finditer(text))
        m = nums[int(rng.integers(len(nums)))]
        rep = M_REPLACEMENTS[int(rng.integers(len(M_REPLACEMENTS)))]
        line = text[: m.start()].count("\n") + 1
        return text[: m.start()] + rep + text[m.end() :], f"line {line}: {m.group()} -> {rep[:20]!r}"
    if choice == 4:
        k = int(rng.integers(len(lines)))
        return "\n".join(lines[:k] + lines[k + 1 :]), f"line {k + 1} deleted"
    if choice == 5:
        return "", "empty file"
    if choice == 6:
        return text[: int(rng.integers(1, len(text)))], "truncated"
    if choice == 7:
        k = int(rng.integers(len(lines)))
        extra = ["for i=1:3", "state(1,9).x=1;", "glob.NumUAV=60;", "end", "if glob.tim<", "x = = 1;", "glob.tim=1;"]
        e = extra[int(rng.integers(len(extra)))]
        return "\n".join([*lines[:k], e, *lines[k:]]), f"line {k + 1} inserted: {e}"
    if choice == 8:
        return bytes(rng.integers(0, 256, 500, dtype=np.uint8)), "random bytes"
    n = int(rng.integers(0, 80))
    return re.sub(r"glob\.NumUAV\s*=\s*[^;]*;", f"glob.NumUAV={n};", text), f"NumUAV = {n}"


def legacy_case(rng: np.random.Generator, work: Path, k: int, timeout: float) -> dict[str, Any]:
    names = ["UAVinit.m", "parametersetting.m", "flightpath.m"]
    which = int(rng.integers(3))
    folder = work / f"m{k}"
    folder.mkdir()
    paths = []
    note = ""
    text_out: str | bytes = ""
    for i, name in enumerate(names):
        text = (FIXTURES / name).read_text()
        if i == which:
            text_out, note = mutate_m(rng, text)
            (folder / name).write_bytes(text_out if isinstance(text_out, bytes) else text_out.encode())
        else:
            (folder / name).write_text(text)
        paths.append(str(folder / name))
    out = folder / "scenario.yaml"
    cls, detail = invoke(["formation", "import", *paths, "-o", str(out)], timeout)
    if cls == "valid":
        try:
            _, sc = load_any_scenario(out)
            detail = _legacy_wrong(text_out if which == 0 else "", sc) or ""
            cls = "wrong" if detail else "valid"
        except MascError as err:
            cls, detail = "wrong", f"the imported scenario does not validate: {err}"
    return {"file": names[which], "mutation": note, "class": cls, "detail": detail}


def _legacy_wrong(uavinit: str | bytes, sc: Any) -> str | None:
    """An accepted import must carry the literal NumUAV and T it was given (no truncation, no default)."""
    if not isinstance(uavinit, str):
        return None
    for key, attr in (("NumUAV", "num_uav"), ("T", "duration_s")):
        m = re.search(rf"^glob\.{key}\s*=\s*([0-9.eE+-]+)\s*;", uavinit, flags=re.M)
        if m and float(m.group(1)) != float(getattr(sc, attr)):
            return f"glob.{key} = {m.group(1)} became {attr} = {getattr(sc, attr)}"
    return None


def mat_case(rng: np.random.Generator, base: Path, work: Path, k: int) -> dict[str, Any]:
    import scipy.io

    from masc.bridges.usarsim.schedule import load_schedules

    files = sorted(base.glob("uav_*.mat"))
    src = files[int(rng.integers(len(files)))]
    folder = work / f"mat{k}" / "schedules"
    folder.mkdir(parents=True)
    dst = folder / src.name
    raw = src.read_bytes()
    choice = int(rng.integers(6))
    if choice == 0:
        dst.write_bytes(raw[: int(rng.integers(0, len(raw)))])
        note = "truncated"
    elif choice == 1:
        b = bytearray(raw)
        for _ in range(int(rng.integers(1, 20))):
            b[int(rng.integers(len(b)))] = int(rng.integers(256))
        dst.write_bytes(bytes(b))
        note = "bytes flipped"
    else:
        mat = {k2: v for k2, v in scipy.io.loadmat(str(src)).items() if not k2.startswith("__")}
        key = sorted(mat)[int(rng.integers(len(mat)))]
        v = mat[key]
        arr = np.asarray(v)
        numeric = arr.dtype.kind in "fiu"
        options: list[tuple[str, Any]] = [
            ("nan", np.full(arr.shape, np.nan) if numeric and arr.size else np.array([[np.nan]])),
            ("inf", np.full(arr.shape, np.inf) if numeric and arr.size else np.array([[np.inf]])),
            ("empty", np.zeros((0, 0))),
            ("string", "abc"),
            ("huge", np.ones((1, 200_000))),
            ("wrong shape", np.ones((7, 5))),
            ("negative", -np.abs(arr.astype(float)) - 1 if numeric else np.array([[-1.0]])),
            ("deleted", None),
        ]
        note, new = options[int(rng.integers(len(options)))]
        if new is None:
            del mat[key]
        else:
            mat[key] = new
        scipy.io.savemat(str(dst), mat)
        note = f"{key}: {note}"
    try:
        with time_limit(30):
            scheds = load_schedules(folder)
        bad = [s.agent_id for s in scheds if not _finite_schedule(s)]
        cls, detail = ("wrong", f"non-finite values accepted in {bad}") if bad else ("valid", "")
    except MascError as err:
        cls, detail = "refused", str(err)[:300]
    except Timeout:
        cls, detail = "timeout", ""
    except Exception:  # noqa: BLE001  (the finding: a reader bug)
        cls, detail = "traceback", traceback.format_exc()[-1500:]
    return {"file": src.name, "mutation": note, "class": cls, "detail": detail}


def _finite_schedule(s: Any) -> bool:
    """Finite values, times from the mission start, windows in order, a named type."""
    arrays = [s.start_xyz_m, s.task_xyz_m, s.start_times_s, s.durations_s, s.window_start_s, s.path_xyz_m]
    finite = all(np.all(np.isfinite(np.asarray(a, dtype=float))) for a in arrays) and math.isfinite(s.nom_vel_m_s)
    times = [s.start_times_s, s.durations_s, s.window_start_s, np.array([s.avail_s])]
    ordered = all(np.all(t >= 0) for t in times) and bool(np.all(s.window_end_s >= s.window_start_s))
    return finite and ordered and bool(s.agent_type.strip())


CLI_CASES: list[list[str]] = [
    ["formation", "run", "--seed", "-1"],
    ["search", "run", "--seed", str(2**70)],
    ["tasking", "run", "--seed", "abc"],
    ["usarsim", "serve", "--time-scale", "inf"],
    ["usarsim", "serve", "--time-scale", "nan"],
    ["usarsim", "serve", "--tick-hz", "1e-300"],
    ["usarsim", "serve", "--tick-hz", "inf"],
    ["usarsim", "serve", "--speed-limit", "inf"],
    ["usarsim", "serve", "--port", "70000"],
    ["usarsim", "serve", "--log-level", "loud"],
    ["tasking", "random", "--agents", "100000000", "--out", "{work}/r.yaml"],
    ["tasking", "random", "--tasks", "0", "--out", "{work}/r.yaml"],
    ["tasking", "random", "--max-depth", "-3", "--out", "{work}/r.yaml"],
    ["coverage", "run", "--out", "{work}/userdir"],
    ["formation", "run", "{work}/missing.yaml"],
    ["validate", "{work}/missing.yaml"],
    ["schema", "nosuchkind"],
    ["vision", "run", "--seed", "-5"],
    ["ui", "--port", "0"],
]


# ------------------------------------------------------------------------------------------------ main
def fuzz(
    seed: int,
    n_scenarios: int,
    n_legacy: int,
    n_mat: int,
    max_runs: int,
    timeout: float = 30.0,
    run_toolboxes: tuple[str, ...] | None = None,
    log: Callable[[str], None] = print,
    measure_bases: bool = True,
    n_vision: int = 200,
) -> dict[str, Any]:
    """Fuzz every input; ``measure_bases`` False bounds each run by ``timeout`` alone (no base runs)."""
    rng = np.random.default_rng(seed)
    base_list = bases()
    results: dict[str, Any] = {"seed": seed, "timeout_s": timeout}
    with tempfile.TemporaryDirectory(prefix="masc-fuzz-") as tmp:
        work = Path(tmp)
        scen, runs, lost = _scenario_phase(
            rng, base_list, work, n_scenarios, max_runs, timeout, run_toolboxes, log, measure_bases
        )
        results["scenarios"], results["runs"] = scen, runs
        log(f"legacy .m: {n_legacy} mutants")
        results["legacy_m"] = [legacy_case(rng, work, k, timeout) for k in range(n_legacy)]
        base_run = work / "tasking-base"
        tb = discover()["tasking"]
        execute(tb, tb.load_default(), base_run)
        log(f"legacy .mat: {n_mat} mutants")
        results["legacy_mat"] = [mat_case(rng, base_run / "schedules", work, k) for k in range(n_mat)]
        log(f"DetUAVConfig.text and cascade XML: {n_vision} mutants")
        results["vision_files"] = _vision_phase(rng, work, n_vision, timeout)
        (work / "userdir").mkdir()
        (work / "userdir" / "thesis.txt").write_text("mine")
        results["cli"] = []
        for case in CLI_CASES:
            args = [a.replace("{work}", str(work)) for a in case]
            cls, detail = invoke(args, timeout)
            results["cli"].append({"args": case, "class": cls, "detail": detail})
        lost += 0 if (work / "userdir" / "thesis.txt").read_text() == "mine" else 1
        results["user_files_lost"] = lost
    results["summary"] = summarise(results)
    return results


def _scenario_phase(
    rng: np.random.Generator,
    base_list: list[tuple[str, str, dict[str, Any], dict[str, Any] | None]],
    work: Path,
    n: int,
    max_runs: int,
    timeout: float,
    run_toolboxes: tuple[str, ...] | None,
    log: Callable[[str], None],
    measure_bases: bool = True,
) -> tuple[list[dict[str, Any]], list[dict[str, Any]], int]:
    import yaml

    cases: list[dict[str, Any]] = []
    runnable: list[tuple[int, str, Path]] = []
    log(f"scenarios: {n} mutants of {len(base_list)} shipped scenarios")
    for k in range(n):
        name, fname, full, short = base_list[int(rng.integers(len(base_list)))]
        use_short = short is not None and rng.random() < 0.6
        data = short if use_short and short is not None else full
        path = work / f"s{k}.yaml"
        if rng.random() < 0.12:
            text, note = yaml_text_mutant(rng, yaml.safe_dump(data, sort_keys=False), name)
            notes = [note]
            path.write_bytes(text if isinstance(text, bytes) else text.encode())
        else:
            mutant, notes = mutate(rng, data)
            path.write_text(yaml.safe_dump(mutant, sort_keys=False))
        cls, detail = invoke(["validate", str(path)], timeout)
        cases.append({"base": fname, "short": use_short, "mutations": notes, "class": cls, "detail": detail})
        if cls == "valid" and use_short and (run_toolboxes is None or name in run_toolboxes):
            runnable.append((k, name, path))
    order = rng.permutation(len(runnable))[:max_runs]
    runs: list[dict[str, Any]] = []
    lost = 0
    log(f"runs: {len(order)} of {len(runnable)} valid short mutants")
    picked = {runnable[int(j)][1:] for j in order}
    base_seconds = _base_run_seconds(base_list, picked, cases, work, timeout, log) if measure_bases else {}
    for j in order:
        k, name, path = runnable[int(j)]
        base_s = base_seconds.get(cases[k]["base"], 0.0)
        # a mutant may take as long as its unmutated base on this machine (a valid scenario is allowed its
        # work); one that runs far past it is work that validation should have refused
        limit = max(timeout, RUN_SLACK * base_s)
        case_dir = work / f"run{k}"
        case_dir.mkdir()
        (case_dir / "keep.txt").write_text(f"user file {k}")
        into_user = rng.random() < 0.125
        out = case_dir / ("userdir" if into_user else "out")
        if into_user:
            out.mkdir()
            (out / "thesis.txt").write_text("mine")
        cls, detail, secs = run_case(name, path, out, limit)
        if cls == "ran" and into_user:
            cls, detail = "wrong", "wrote into a user's folder"
        elif cls == "ran":
            _, validated = load_any_scenario(path)
            why = wrong_run(name, out, validated)
            cls, detail = ("wrong", why) if why else ("ran", "")
        if into_user and cls == "refused":
            cls = "refused (user folder)"
        lost += int((case_dir / "keep.txt").read_text() != f"user file {k}")
        if into_user:
            lost += int(not (out / "thesis.txt").is_file() or sorted(p.name for p in out.iterdir()) != ["thesis.txt"])
        runs.append({"case": k, "toolbox": name, "class": cls, "seconds": round(secs, 2), "detail": detail})
        runs[-1].update(limit_s=round(limit, 1), base_s=round(base_s, 2), mutations=cases[k]["mutations"])
    return cases, runs, lost


def _base_run_seconds(
    base_list: list[tuple[str, str, dict[str, Any], dict[str, Any] | None]],
    wanted: set[tuple[str, Path]],
    cases: list[dict[str, Any]],
    work: Path,
    timeout: float,
    log: Callable[[str], None],
) -> dict[str, float]:
    """Wall time of each unmutated short base that a mutant run uses, run the same way as the mutants."""
    import yaml

    names = {path.name for _, path in wanted}
    used = {c["base"] for k, c in enumerate(cases) if f"s{k}.yaml" in names}
    out: dict[str, float] = {}
    for name, fname, _, short in base_list:
        if fname not in used or short is None:
            continue
        path = work / f"base-{fname}"
        path.write_text(yaml.safe_dump(short, sort_keys=False))
        cls, _, secs = run_case(name, path, work / f"base-run-{fname}", BASE_TIMEOUT_S)
        out[fname] = secs if cls == "ran" else timeout
        log(f"  base {fname}: {cls} in {secs:.1f} s")
    return out


def _vision_phase(rng: np.random.Generator, work: Path, n: int, timeout: float) -> list[dict[str, Any]]:
    """Mutated DetUAVConfig.text and cascade XML files, each evaluated on a small synthetic test set."""
    from fuzz_vision_files import vision_file_cases
    from masc.scenario.detuav_config import DetUAVConfig, format_config

    test_set = work / "vision-set"
    cls, detail = invoke(["vision", "synth", "--out", str(test_set), "--images", "3", "--empty", "1"], timeout)
    if cls != "valid":
        raise RuntimeError(f"the synthetic test set could not be written: {cls} {detail}")
    cascade = (ROOT / "src" / "masc" / "data" / "classifiers" / "masc_quadrotor_outdoor_1600_6000.xml").read_text()
    return vision_file_cases(rng, work, n, invoke, timeout, format_config(DetUAVConfig()), cascade, test_set / "images")


def summarise(r: dict[str, Any]) -> dict[str, Any]:
    s: dict[str, Any] = {}
    for key in PHASES:
        s[key] = dict(Counter(c["class"] for c in r[key]))
    every = [c for key in PHASES for c in r[key]]
    s["tracebacks"] = sum(c["class"] == "traceback" for c in every)
    s["timeouts"] = sum(c["class"] == "timeout" for c in every)
    s["wrong_exit_0"] = sum(c["class"] == "wrong" for c in every)
    s["cli_not_refused"] = sum(c["class"] != "refused" for c in r["cli"])
    s["user_files_lost"] = r["user_files_lost"]
    return s


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=100)
    ap.add_argument("--scenarios", type=int, default=1000)
    ap.add_argument("--legacy", type=int, default=200)
    ap.add_argument("--mat", type=int, default=100)
    ap.add_argument("--max-runs", type=int, default=60)
    ap.add_argument("--vision-files", type=int, default=200, help="mutated DetUAVConfig.text and cascade XML files")
    ap.add_argument("--timeout", type=float, default=30.0)
    args = ap.parse_args()
    t0 = time.perf_counter()
    res = fuzz(
        args.seed, args.scenarios, args.legacy, args.mat, args.max_runs, args.timeout, n_vision=args.vision_files
    )
    res["wall_time_s"] = round(time.perf_counter() - t0, 1)
    s = res["summary"]
    for key in PHASES:
        print(f"{key:<12} {len(res[key]):>5} cases: {s[key]}")
    print(
        f"tracebacks {s['tracebacks']} (target 0), timeouts {s['timeouts']}, wrong exit-0 {s['wrong_exit_0']} "
        f"(target 0), CLI cases not refused {s['cli_not_refused']} (target 0), user files lost "
        f"{s['user_files_lost']} (target 0); {res['wall_time_s']} s"
    )
    for key in PHASES:
        for c in res[key]:
            if c["class"] in ("traceback", "wrong", "timeout"):
                what = c.get("mutations") or c.get("mutation") or c.get("args")
                print(f"  {key} {c['class']}: {what}: {str(c['detail']).strip().splitlines()[-1:]}")
    out = ROOT / "benchmarks" / "results" / "fuzz.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(res, indent=1, default=str) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
