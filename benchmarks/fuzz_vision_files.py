"""Mutated DetUAVConfig.text files and cascade XML files for ``benchmarks/fuzz.py``.

Each mutant is fed to ``masc vision eval`` on a small synthetic test set (``--config`` for a DetUAVConfig, a
path for ``--classifier``): a clean refusal (exit 2) or a clean evaluation (exit 0) is right; any other
outcome is a traceback, and a hang is a timeout. A mutant that evaluates although a number in it is not
finite, or although its XML no longer parses, is a wrong run.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

NUMBER_RE = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
REPLACEMENTS = ["nan", "inf", "-inf", "1e200", "-1", "0", "1e-300", "3.5", "99999999999999999999", "abc", ""]


def mutate_text(rng: np.random.Generator, text: str, extra_lines: list[str]) -> tuple[str | bytes, str]:
    """One mutation of a line-oriented text: a number replaced, a line deleted, duplicated or inserted,
    truncation, an empty file or random bytes."""
    lines = text.splitlines()
    choice = int(rng.integers(9))
    nums = list(NUMBER_RE.finditer(text))
    if choice <= 3 and nums:
        m = nums[int(rng.integers(len(nums)))]
        rep = REPLACEMENTS[int(rng.integers(len(REPLACEMENTS)))]
        line = text[: m.start()].count("\n") + 1
        return text[: m.start()] + rep + text[m.end() :], f"line {line}: {m.group()} -> {rep!r}"
    k = int(rng.integers(max(1, len(lines))))
    if choice == 4:
        return "\n".join(lines[:k] + lines[k + 1 :]), f"line {k + 1} deleted"
    if choice == 5:
        return "\n".join([*lines[: k + 1], *lines[k:]]), f"line {k + 1} duplicated"
    if choice == 6:
        e = extra_lines[int(rng.integers(len(extra_lines)))]
        return "\n".join([*lines[:k], e, *lines[k:]]), f"line {k + 1} inserted: {e[:40]}"
    if choice == 7:
        return text[: int(rng.integers(1, max(2, len(text))))], "truncated"
    if rng.random() < 0.5:
        return "", "empty file"
    return bytes(rng.integers(0, 256, 400, dtype=np.uint8)), "random bytes"


CONFIG_EXTRA = ["M_Bogus 3", "M_TrackSigma", "# a comment", "M_ScaleFactor 1.05 1.1", "=", "M_MinNeighborsS1 -5"]
XML_EXTRA = ["<stageNum>999999</stageNum>", "<maxCount>-3</maxCount>", "<", "<_>1 2 3</_>", "</stages>", "&bogus;"]


def _non_finite(text: str | bytes) -> bool:
    """A number in the mutant that is not finite (a run that accepts it is wrong)."""
    if isinstance(text, bytes):
        return False
    return any(w in text.split() for w in ("nan", "inf", "-inf"))


def _xml_broken(text: str | bytes) -> bool:
    try:
        ET.fromstring(text)
    except ET.ParseError:
        return True
    return False


def vision_file_cases(
    rng: np.random.Generator,
    work: Path,
    n: int,
    invoke: Callable[[list[str], float], tuple[str, str]],
    timeout: float,
    default_config: str,
    cascade_xml: str,
    source: Path,
) -> list[dict[str, Any]]:
    """``n`` mutants, alternately DetUAVConfig.text and cascade XML, each evaluated on ``source``."""
    out: list[dict[str, Any]] = []
    for k in range(n):
        is_config = k % 2 == 0
        text, note = mutate_text(
            rng, default_config if is_config else cascade_xml, CONFIG_EXTRA if is_config else XML_EXTRA
        )
        path = work / (f"cfg{k}.text" if is_config else f"cascade{k}.xml")
        path.write_bytes(text if isinstance(text, bytes) else text.encode())
        args = ["vision", "eval", "--source", str(source), "--out", str(work / f"vis{k}.json")]
        args += ["--config", str(path)] if is_config else ["--classifier", str(path)]
        cls, detail = invoke(args, timeout)
        if cls == "valid" and is_config and _non_finite(text):
            cls, detail = "wrong", "a non-finite number was accepted"
        if cls == "valid" and not is_config and _xml_broken(text):
            cls, detail = "wrong", "a cascade that does not parse was evaluated"
        out.append(
            {
                "file": "DetUAVConfig.text" if is_config else "cascade.xml",
                "mutation": note,
                "class": cls,
                "detail": detail,
            }
        )
    return out
