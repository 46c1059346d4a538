"""The one Dubins module: known lengths, end poses, all six words, broadcasting, sampling."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masc.vehicles.dubins import (
    WORDS,
    dubins_length,
    dubins_path,
    end_pose,
    poses_along,
    sample_path,
    shortest,
    word_table,
    yaw_to_theta,
)


def test_known_lengths_in_the_yaw_frame() -> None:
    # yaw clockwise from North: psi = 0 flies north
    assert np.isclose(dubins_length(0, 0, 0, 0, 500, 0, 100), 500)
    assert np.isclose(dubins_length(0, 0, 0, 200, 0, np.pi, 100), np.pi * 100)  # one half circle to the right
    assert np.isclose(dubins_length(0, 0, 0, 400, 0, np.pi, 100), np.pi * 100 + 200)
    length, word, _ = dubins_path((0, 0, 0), (200, 0, np.pi), 100)
    assert word[0] == "R" and np.isclose(length, np.pi * 100)


def test_shortest_paths_end_at_their_goals_and_are_not_shorter_than_the_chord() -> None:
    rng = np.random.default_rng(3)
    starts = np.column_stack([rng.uniform(-400, 400, (300, 2)), rng.uniform(-np.pi, np.pi, 300)])
    goals = np.column_stack([rng.uniform(-400, 400, (300, 2)), rng.uniform(-np.pi, np.pi, 300)])
    paths = shortest(starts, goals, 95.5)  # many starts to many goals, element by element
    assert np.all(np.isfinite(paths.length))
    for i in range(len(starts)):
        e = end_pose(starts[i], WORDS[int(paths.word[i])], paths.seg[i], 95.5)
        assert np.hypot(*(e[:2] - goals[i, :2])) < 1e-3
        assert np.isclose(np.cos(e[2] - goals[i, 2]), 1.0)
    assert np.all(paths.length >= np.hypot(*(goals[:, :2] - starts[:, :2]).T) - 1e-6)


def test_close_poses_need_the_ccc_words() -> None:
    """Poses closer than 4 r often have a CCC word as the shortest: the module must find it."""
    rng = np.random.default_rng(11)
    r = 100.0
    starts = np.zeros((2000, 3))
    goals = np.column_stack([rng.uniform(-150, 150, (2000, 2)), rng.uniform(-np.pi, np.pi, 2000)])
    lengths, _ = word_table(starts, goals, r)
    best = np.argmin(lengths, axis=0)
    ccc = best >= 4
    assert ccc.sum() > 20
    csc_best = lengths[:4].min(axis=0)
    assert np.all(lengths[best[ccc], np.nonzero(ccc)[0]] < csc_best[ccc])


@settings(max_examples=200, deadline=None)
@given(
    st.floats(-1000, 1000),
    st.floats(-1000, 1000),
    st.floats(-np.pi, np.pi),
    st.floats(-np.pi, np.pi),
    st.floats(5.0, 300.0),
)
def test_a_checked_path_always_exists(x: float, y: float, th0: float, th1: float, r: float) -> None:
    """Dubins' theorem: some word joins any two poses; the end-pose check keeps it."""
    lengths, seg = word_table(np.array([0.0, 0.0, th0]), np.array([x, y, th1]), r)
    k = int(np.argmin(lengths))
    assert np.isfinite(lengths[k])
    e = end_pose(np.array([0.0, 0.0, th0]), WORDS[k], seg[k], r)
    assert np.hypot(e[0] - x, e[1] - y) <= 1e-3 * max(1.0, r) + 1e-9


def test_broadcast_matrix_equals_the_loop() -> None:
    rng = np.random.default_rng(5)
    a = rng.uniform(-500, 500, (7, 3))
    b = rng.uniform(-500, 500, (9, 3))
    mat = dubins_length(a[:, 0:1], a[:, 1:2], a[:, 2:3], b[None, :, 0], b[None, :, 1], b[None, :, 2], 80.0)
    assert mat.shape == (7, 9)
    for i in range(7):
        for j in range(9):
            assert mat[i, j] == dubins_length(*a[i], *b[j], 80.0)


def test_samples_follow_the_path_and_poses_along_agree() -> None:
    start, end = (10.0, -20.0, 0.3), (400.0, 250.0, 2.0)
    length, word, seg = dubins_path(start, end, 90.0)
    pts = sample_path(start, end, 90.0, step_m=2.0)
    assert np.allclose(pts[-1, :2], end[:2], atol=1e-6)
    assert np.isclose(np.cos(pts[-1, 2] - end[2]), 1.0)
    assert np.isclose(np.hypot(*np.diff(pts[:, :2], axis=0).T).sum(), length, rtol=1e-3)
    s0 = np.array([start[0], start[1], float(yaw_to_theta(start[2]))])
    along = poses_along(s0, WORDS.index(word), np.array(seg), 90.0, np.array([0.0, length / 2, length, 2 * length]))
    assert np.allclose(along[0, :2], start[:2])
    assert np.allclose(along[2, :2], end[:2], atol=1e-6) and np.allclose(along[3], along[2])


def test_a_bad_radius_is_refused() -> None:
    try:
        dubins_length(0, 0, 0, 1, 1, 0, 0.0)
    except ValueError as err:
        assert "turn radius" in str(err)
    else:
        raise AssertionError("radius 0 accepted")


def test_the_compiled_table_agrees_with_the_numpy_reference() -> None:
    """The compiled word table (used when numba is installed) gives the numpy formulas' lengths and
    segments, including the words that do not exist or miss their goal, and the broadcast shapes."""
    from masc.vehicles import dubins

    compiled = dubins._compiled()
    if compiled is None:
        return  # numba absent: word_table is the numpy reference itself
    rng = np.random.default_rng(17)
    starts = np.column_stack([rng.uniform(-300, 300, (4000, 2)), rng.uniform(-7, 7, 4000)])
    goals = np.column_stack([rng.uniform(-300, 300, (4000, 2)), rng.uniform(-7, 7, 4000)])
    goals[:50, :2] = starts[:50, :2]  # coincident points, where p^2 cancels
    for r in (1.0, 95.5, 300.0):
        ref_len, ref_seg = dubins.word_table_numpy(starts, goals, r)
        got_len, got_seg = compiled(starts, goals, r, 1e-6)
        assert np.array_equal(np.isfinite(got_len), np.isfinite(ref_len))
        fin = np.isfinite(ref_len)
        assert np.allclose(got_len[fin], ref_len[fin], rtol=1e-12, atol=1e-9)
        assert np.allclose(got_seg, ref_seg, rtol=1e-12, atol=1e-9)
    one_to_many, _ = dubins.word_table(starts[0], goals.reshape(40, 100, 3), 95.5)
    assert one_to_many.shape == (6, 40, 100)


def test_a_script_named_coverage_does_not_break_the_compiled_table(tmp_path: Path) -> None:
    """numba probes for coverage.py on import; a user's ``coverage.py`` on the path (or the coverage
    benchmark run from its folder) must not break it, whether or not it was imported first."""
    pytest.importorskip("numba")
    (tmp_path / "coverage.py").write_text("SHADOW = True\n")
    code = (
        "import sys; sys.path.insert(0, sys.argv[1]); import coverage; assert coverage.SHADOW\n"
        "import numpy as np\n"
        "from masc.vehicles import dubins\n"
        "assert dubins._compiled() is not None\n"
        "print(dubins.word_table(np.zeros(3), np.array([300.0, 0.0, 0.0]), 100.0, compiled=True)[0][0])\n"
    )
    out = subprocess.run([sys.executable, "-c", code, str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert float(out.stdout.split()[-1]) == 300.0
