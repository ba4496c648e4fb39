"""rpstudy's design (issue 12), without a cluster: the samples a seed names, their order, and
the communication points that make a sample equal to fmpy.simulate_fmu."""

from __future__ import annotations

import pytest

from rpstudy.design import StudyError, parse_grid, parse_vary, samples, workers_of
from rpstudy.runner import communication_points


def test_a_seed_names_its_samples_grid_major():
    grid = [parse_grid("supply.f=30,50")]
    vary = [parse_vary("motor.theta0=uniform:0:1.5"), parse_vary("screw.K=normal:80:5")]
    names, rows = samples(grid, vary, 4, 7)
    assert names == ["supply.f", "motor.theta0", "screw.K"]
    assert [r["supply.f"] for r in rows] == [30.0] * 4 + [50.0] * 4
    # The same draws at both grid points, inside the uniform's range, all different.
    assert [(r["motor.theta0"], r["screw.K"]) for r in rows[:4]] == [(r["motor.theta0"], r["screw.K"]) for r in rows[4:]]
    assert all(0.0 <= r["motor.theta0"] < 1.5 for r in rows)
    assert len({r["motor.theta0"] for r in rows}) == 4
    # The same seed, the same samples; more samples extend them; another seed, others.
    assert samples(grid, vary, 4, 7)[1] == rows
    assert samples(grid, vary, 6, 7)[1][:4] == rows[:4]
    assert samples(grid, vary, 4, 8)[1][0]["motor.theta0"] != rows[0]["motor.theta0"]


def test_specs_that_are_wrong_are_named():
    for bad, says in [
        ("x=gauss:0:1", "unknown distribution"),
        ("x=uniform:1:1", "LO < HI"),
        ("x=normal:0:0", "SD > 0"),
        ("x=uniform:a:1", "not a number"),
        ("x=uniform:0:inf", "finite"),
        ("=uniform:0:1", "no variable name"),
        ("x", "expected NAME="),
    ]:
        with pytest.raises(StudyError, match=says):
            parse_vary(bad)
    with pytest.raises(StudyError, match="given twice"):
        samples([parse_grid("x=1,2")], [parse_vary("x=uniform:0:1")], 3, 1)
    with pytest.raises(StudyError, match="nothing to study"):
        samples([], [], 3, 1)
    with pytest.raises(StudyError, match="local:N"):
        workers_of("local:0")
    assert workers_of("local:3") == 3 and workers_of("tcp://127.0.0.1:8786") is None


def test_communication_points_are_fmpys():
    pts = communication_points(0.0, 1.0, 1e-3)
    assert len(pts) == 1000
    # FMPy's regular points start + (n + 1) * h, not a running sum.
    assert pts[999][0] == 999 * 1e-3 and pts[999][0] + pts[999][1] == 1000 * 1e-3
    pts = communication_points(0.0, 0.25, 0.1)
    assert [round(t, 12) for t, _ in pts] == [0.0, 0.1, 0.2] and abs(pts[-1][1] - 0.05) < 1e-15


def test_default_tasks_are_equal_and_a_multiple_of_the_workers():
    from rpstudy.study import MAX_BATCH, split

    for n in (1, 6, 150, 600, 1000, 3001):
        for workers in (1, 2, 3):
            tasks = split(list(range(n)), workers)
            sizes = [len(t) for t in tasks]
            assert [i for t in tasks for i in t] == list(range(n))  # every sample once, in order
            assert max(sizes) <= MAX_BATCH and max(sizes) - min(sizes) <= 1
            if n >= 4 * workers:
                assert len(tasks) >= 4 * workers and len(tasks) % workers == 0
            else:
                assert sizes == [1] * n
    assert [len(t) for t in split(list(range(600)), 2)] == [60] * 10
    assert [len(t) for t in split(list(range(10)), 2, batch=4)] == [4, 4, 2]
