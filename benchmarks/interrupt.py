"""How fast SIGINT / SIGTERM stop a run, and what they leave behind.

For each toolbox and delay, a real ``masc <toolbox> run`` subprocess is started; once its staging folder
exists and the delay has passed, the signal is sent and the time until the process has exited is measured.
Target: every stop under 2 s, exit 130 (SIGINT) / 143 (SIGTERM), the line "interrupted: nothing written to
DIR", and nothing left in the output's parent folder.

    python benchmarks/interrupt.py [--delays 1 8] [--toolboxes coverage formation search]
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 2.0


def one(toolbox: str, sig: int, delay: float) -> dict[str, Any]:
    with tempfile.TemporaryDirectory(prefix="masc-interrupt-") as tmp:
        parent = Path(tmp)
        out = parent / "run"
        env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
        proc = subprocess.Popen(
            [sys.executable, "-m", "masc", toolbox, "run", "--out", str(out)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
            stdin=subprocess.DEVNULL,
        )
        deadline = time.monotonic() + 120
        while not list(parent.glob(".run.staging-*")) and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        time.sleep(delay)
        finished_first = proc.poll() is not None
        t0 = time.perf_counter()
        proc.send_signal(sig)
        try:
            _, err = proc.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
            _, err = proc.communicate()
        stop_s = time.perf_counter() - t0
        left = sorted(p.name for p in parent.iterdir())
    expected = 128 + sig
    line = f"interrupted: nothing written to {out}"
    ok = proc.returncode == expected and line in err and not left and stop_s < TARGET_S and not finished_first
    return {
        "toolbox": toolbox,
        "signal": signal.Signals(sig).name,
        "delay_s": delay,
        "stop_s": round(stop_s, 3),
        "exit": proc.returncode,
        "line": line in err,
        "left_behind": left,
        "finished_before_signal": finished_first,
        "ok": ok,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--delays", type=float, nargs="+", default=[1.0, 8.0])
    ap.add_argument("--toolboxes", nargs="+", default=["coverage", "formation", "search"])
    args = ap.parse_args()
    rows = []
    for tb in args.toolboxes:
        for delay in args.delays:
            for sig in (signal.SIGINT, signal.SIGTERM):
                r = one(tb, sig, delay)
                rows.append(r)
                print(
                    f"{tb:<10} {r['signal']:<8} after {delay:>4.1f} s: stopped in {r['stop_s']:.2f} s, exit "
                    f"{r['exit']}, line {'yes' if r['line'] else 'NO'}, left {r['left_behind'] or 'nothing'}"
                    + (" (the run had already finished)" if r["finished_before_signal"] else "")
                )
    worst = max(r["stop_s"] for r in rows)
    passed = sum(r["ok"] for r in rows)
    print(f"{passed}/{len(rows)} stops clean and under {TARGET_S:g} s; slowest {worst:.2f} s")
    out = ROOT / "benchmarks" / "results" / "interrupt.json"
    out.write_text(json.dumps({"target_s": TARGET_S, "worst_s": worst, "passed": passed, "runs": rows}, indent=1))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
