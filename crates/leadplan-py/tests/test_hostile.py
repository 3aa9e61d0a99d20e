"""Hostile arguments to every public function, constructor and method (issue 18): wrong
types, None, NaN, infinities, negative and huge numbers (2**64, 2**200), empty and huge
strings, NUL bytes, missing, directory and non-UTF-8 paths, numpy values where numbers
are taken, corrupted plan files and settings files.

The property of every call: it returns, or raises a documented exception (TypeError,
ValueError, OSError, leadplan.SceneError, leadplan.InvalidPlan); never RuntimeError (the
bindings' "this is a bug"), never pyo3's PanicException (a BaseException), never a crash;
and it is back within its timeout (a SIGALRM timer: a solve sees it within 50 ms through
its Ctrl-C polling). A few hundred generated cases from a seeded `random.Random` come on
top of the hand-picked ones; a failure names the call and its arguments.
"""

import json
import math
import operator
import random
import signal
from contextlib import contextmanager

import numpy as np
import pytest

import leadplan
from conftest import REPO

#: The exceptions the bindings document.
DOCUMENTED = (TypeError, ValueError, OSError, leadplan.SceneError, leadplan.InvalidPlan)
#: The stream of generated cases.
SEED = 18
#: How long one call may take (the slowest legitimate call here is a short solve).
TIMEOUT_S = 20.0


class CallTimeout(Exception):
    """A call ran past TIMEOUT_S."""


@contextmanager
def timeout(seconds):
    def expire(signum, frame):
        raise CallTimeout(f"no answer within {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def call(fn, *args, **kwargs):
    """Calls fn; returns its result, or the documented exception it raised. Anything else
    (an undocumented exception, a panic, a timeout) fails the test with the call."""
    what = f"{getattr(fn, '__qualname__', fn)}(*{short(args)}, **{short(kwargs)})"
    try:
        with timeout(TIMEOUT_S):
            return fn(*args, **kwargs)
    except DOCUMENTED as e:
        assert not isinstance(e, RuntimeError)
        return e
    except BaseException as e:  # PanicException is a BaseException
        pytest.fail(f"{what} raised {type(e).__module__}.{type(e).__name__}: {e}")


def short(value):
    text = repr(value)
    return text if len(text) < 200 else text[:200] + "..."


# ---- hostile values -------------------------------------------------------------------

HUGE_TEXT = "x" * (9 << 20)  # above the 8 MiB scene file limit

NOT_A_STRING = [None, 0, -1, 2**64, 2**200, 1.5, math.nan, math.inf, True, b"bytes",
                ["simple-monkey"], {"scene": 1}, object(), np.array([1.0, 2.0]),
                np.float64(math.nan), np.int64(3)]
BAD_TEXT = ["", " ", "\x00", "a\x00b", "x" * 100_000, "\udcff", "simple-monkey\n",
            "../../etc/passwd", "é" * 1000]
SEEDS = [None, -1, -(2**200), 2**64, 2**64 - 1, 2**200, 0, 1.5, math.nan, math.inf,
         "1", b"1", True, np.int64(5), np.uint64(2**64 - 1), np.int64(-1), np.float64(1.0),
         np.array([1, 2]), np.array(3), [1], object()]
TIME_LIMITS = [0, -1, -0.0, math.nan, math.inf, -math.inf, 1e-300, 5e-324, 1e300,
               1.7e308, 2**64, 2**2000, -(2**2000), "1", b"1", True, np.float64(math.nan),
               np.float64(0.05), np.float32(0.05), np.array([0.1, 0.2]), np.array(0.05),
               np.int64(1), [0.1], object()]
PLANNERS = [None, 1, "", "AUGMENTED", "augmented\x00", "dijkstra ", "x" * 100_000,
            b"uniform", np.str_("uniform"), ["augmented"]]
SIMPLIFY = [None, 0, 1, 2, "yes", "", np.bool_(True), np.array([True, False]), math.nan]


def hostile_paths(tmp_path):
    folder = tmp_path / "a folder"
    folder.mkdir(exist_ok=True)
    return [None, 0, 2**64, math.nan, "", "\x00", "a\x00b", tmp_path / "missing.json",
            tmp_path / "no" / "such" / "dir" / "file", folder, str(folder), "/",
            "/dev/null", "/proc/self/mem", b"\xff\xfe.json", bytes(tmp_path / "b.json"),
            "x" * 5000, tmp_path / ("y" * 300), np.array([1]), ["a"], object()]


# ---- the hand-picked cases ------------------------------------------------------------


def test_scenes_takes_no_arguments():
    assert isinstance(call(leadplan.scenes, 1), TypeError)
    assert "simple-monkey" in call(leadplan.scenes)


@pytest.mark.parametrize("scene", NOT_A_STRING + BAD_TEXT, ids=short)
def test_setup_from_hostile_names(scene):
    result = call(leadplan.Setup, scene)
    assert isinstance(result, Exception), f"{short(scene)} loaded"


def test_setup_from_hostile_paths(tmp_path):
    for path in hostile_paths(tmp_path):
        assert isinstance(call(leadplan.Setup, path), Exception), short(path)


@pytest.mark.parametrize("text", NOT_A_STRING + BAD_TEXT + [HUGE_TEXT, "[[[", "cells = 1e300"],
                         ids=short)
def test_from_toml_of_hostile_text(text):
    assert isinstance(call(leadplan.Setup.from_toml, text), Exception)


@pytest.mark.parametrize("file", NOT_A_STRING + BAD_TEXT, ids=short)
def test_from_toml_with_hostile_file_names(file):
    text = (REPO / "domains" / "simple-monkey.toml").read_text()
    result = call(leadplan.Setup.from_toml, text, file)
    # A string names the scene in messages; it is no path, so any string Rust can hold
    # (not a lone surrogate) loads.
    expected = isinstance(file, str) and file != "\udcff"
    assert isinstance(result, leadplan.Setup) == expected, short(file)


@pytest.mark.parametrize("seed", SEEDS, ids=short)
def test_solve_with_hostile_seeds(seed):
    setup = leadplan.Setup("simple-monkey")
    result = call(setup.solve, seed=seed, time_limit=5)
    try:
        in_range = 0 <= operator.index(seed) < 2**64
    except TypeError:
        in_range = False
    assert isinstance(result, leadplan.Plan) == in_range, short(seed)


@pytest.mark.parametrize("time_limit", TIME_LIMITS, ids=short)
def test_solve_with_hostile_time_limits(time_limit):
    setup = leadplan.Setup("simple-monkey")
    result = call(setup.solve, seed=1, time_limit=time_limit)
    if isinstance(result, leadplan.Plan) and result.solved:
        setup.validate(result)
    # The setup's own settings are untouched by a refused or accepted limit.
    assert setup.solve(seed=1).solved


@pytest.mark.parametrize("planner", PLANNERS, ids=short)
def test_solve_with_hostile_planners(planner):
    setup = leadplan.Setup("simple-monkey")
    result = call(setup.solve, planner=planner, time_limit=5)
    # Names are case-insensitive ("AUGMENTED"); what is no string is a TypeError.
    assert isinstance(result, TypeError) or isinstance(planner, str), short(planner)


@pytest.mark.parametrize("simplify", SIMPLIFY, ids=short)
def test_solve_with_hostile_simplify(simplify):
    setup = leadplan.Setup("simple-monkey")
    call(setup.solve, simplify=simplify, time_limit=5)


def test_solve_with_unknown_and_positional_arguments():
    setup = leadplan.Setup("simple-monkey")
    assert isinstance(call(setup.solve, "augmented", 1, 5, True, 7), TypeError)
    assert isinstance(call(setup.solve, seed=1, budget=3), TypeError)


@pytest.mark.parametrize(
    "settings",
    [
        "time_limit_s = 1e300",
        "time_limit_s = nan",
        "time_limit_s = -inf",
        "time_limit_s = 0",
        "max_iterations = -1",
        "max_iterations = 18446744073709551616",
        "max_iterations = 0",
        "goal_bias = inf",
        "goal_bias = 2.0",
        "transition_attempts = 4294967296",
        "no_such_setting = 1",
        "time_limit_s = \"soon\"",
        "[[[",
        "\x00",
        "",
        "x = " + "[" * 10_000,
    ],
    ids=short,
)
def test_read_config_of_hostile_settings(tmp_path, settings):
    path = tmp_path / "settings.toml"
    path.write_text(settings)
    setup = leadplan.Setup("simple-monkey")
    call(setup.read_config, path)
    # Whatever was accepted, a solve is still bounded and never a bug.
    call(setup.solve, seed=1, time_limit=5)


def test_read_config_from_hostile_paths(tmp_path):
    setup = leadplan.Setup("simple-monkey")
    for path in hostile_paths(tmp_path):
        call(setup.read_config, path)  # /dev/null is an empty, valid settings file


def test_plan_taking_methods_refuse_what_is_no_plan(tmp_path):
    setup = leadplan.Setup("simple-monkey")
    for plan in [None, 1, "plan", setup, {"path": []}, np.zeros((3, 9))]:
        assert isinstance(call(setup.validate, plan), TypeError), short(plan)
        assert isinstance(call(setup.render_html, plan, tmp_path / "p.html"), TypeError)
    for plan in [1, "plan", setup]:
        assert isinstance(call(setup.render_svg, plan, tmp_path / "p.svg"), TypeError)


def test_outputs_to_hostile_paths(tmp_path, monkey, monkey_plan):
    for path in hostile_paths(tmp_path):
        call(monkey.render_svg, None, path)
        call(monkey.render_svg, monkey_plan, path)
        call(monkey.render_html, monkey_plan, path)
        call(monkey_plan.save, path)


def test_load_plan_from_hostile_paths(tmp_path):
    for path in hostile_paths(tmp_path):
        call(leadplan.load_plan, path)


# ---- generated cases ------------------------------------------------------------------

EDGE_NUMBERS = [0, -1, 1, 2**32, 2**64, -(2**63), 10**30, 0.5, -0.0, 1e6 + 1, 1e50, 1e308,
                -1e308, 5e-324, math.nan, math.inf, -math.inf]


def corrupt(value, rng, names):
    """A copy of a JSON value with one structure-aware change somewhere inside it."""
    if isinstance(value, dict) and value and rng.random() < 0.7:
        key = rng.choice(list(value))
        out = dict(value)
        roll = rng.random()
        if roll < 0.15:
            del out[key]
        elif roll < 0.25:
            out["fuzz"] = rng.choice(EDGE_NUMBERS)
        else:
            out[key] = corrupt(value[key], rng, names)
        return out
    if isinstance(value, list) and value and rng.random() < 0.7:
        out = list(value)
        i = rng.randrange(len(out))
        roll = rng.random()
        if roll < 0.15:
            del out[i]
        elif roll < 0.3:
            out.insert(i, out[i])
        elif roll < 0.35:
            out.append(rng.choice(EDGE_NUMBERS))
        else:
            out[i] = corrupt(out[i], rng, names)
        return out
    roll = rng.random()
    if isinstance(value, bool) or roll < 0.1:
        return rng.choice([None, True, False, [], {}, "", rng.choice(names)])
    if isinstance(value, (int, float)):
        return rng.choice(EDGE_NUMBERS) if roll < 0.8 else value * 1e7
    if isinstance(value, str):
        return rng.choice(names + ["", "\x00", "x" * 10_000, "world"])
    return rng.choice(EDGE_NUMBERS)


def strings_of(value):
    if isinstance(value, dict):
        return [s for v in value.values() for s in strings_of(v)]
    if isinstance(value, list):
        return [s for v in value for s in strings_of(v)]
    return [value] if isinstance(value, str) else []


def test_generated_corrupted_plan_files(tmp_path, monkey, monkey_plan):
    rng = random.Random(SEED)
    record = json.loads(monkey_plan.to_json())
    names = sorted(set(strings_of(record)))
    loaded = 0
    for case in range(200):
        mutated = record
        for _ in range(rng.randint(1, 4)):
            mutated = corrupt(mutated, rng, names)
        path = tmp_path / f"plan-{case}.json"
        path.write_text(json.dumps(mutated))  # NaN and Infinity as JSON cannot hold them
        plan = call(leadplan.load_plan, path)
        if isinstance(plan, Exception):
            continue
        loaded += 1
        for getter in ["solved", "failure", "scene", "planner", "seed", "configurations",
                       "segments", "modes", "stats"]:
            call(getattr, plan, getter)
        call(plan.to_json)
        call(repr, plan)
        call(monkey.validate, plan)
        call(monkey.render_svg, plan, tmp_path / "p.svg")
        call(monkey.render_html, plan, tmp_path / "p.html")
        call(plan.save, tmp_path / "again.json")
    assert loaded > 0, "no corrupted plan loaded: the mutations are too blunt"


def test_generated_hostile_calls(tmp_path):
    """A few hundred calls with arguments drawn from the hostile pools and good values."""
    rng = random.Random(SEED + 1)
    setup = leadplan.Setup("simple-monkey")
    paths = hostile_paths(tmp_path)
    good_text = (REPO / "domains" / "simple-monkey.toml").read_text()
    calls = {
        "Setup": lambda: call(leadplan.Setup, rng.choice(NOT_A_STRING + BAD_TEXT + paths)),
        "from_toml": lambda: call(
            leadplan.Setup.from_toml,
            rng.choice(NOT_A_STRING + BAD_TEXT + [good_text, mangle(good_text, rng)]),
            rng.choice(NOT_A_STRING + BAD_TEXT),
        ),
        "solve": lambda: call(
            setup.solve,
            **{
                k: v
                for k, v in [
                    ("planner", rng.choice(PLANNERS + ["augmented", "dijkstra", "uniform"])),
                    ("seed", rng.choice(SEEDS + [0, 7, 2**64 - 1])),
                    ("time_limit", rng.choice(TIME_LIMITS + [0.05, 1])),
                    ("simplify", rng.choice(SIMPLIFY + [True, False])),
                ]
                if rng.random() < 0.6
            },
        ),
        "load_plan": lambda: call(leadplan.load_plan, rng.choice(paths)),
        "read_config": lambda: call(setup.read_config, rng.choice(paths)),
    }
    for _ in range(300):
        calls[rng.choice(sorted(calls))]()
    # The setup survived every refused call.
    assert setup.solve(seed=1, time_limit=5).solved


def mangle(text, rng):
    """Scene text with one number replaced by an edge value (TOML spelling)."""
    words = text.split(" ")
    numeric = [i for i, w in enumerate(words) if w.strip(",[]\n").replace(".", "", 1).lstrip("-").isdigit()]
    if numeric:
        i = rng.choice(numeric)
        edge = rng.choice(["nan", "inf", "-inf", "1e50", "1e308", "-1", "0", "1024", "4294967296"])
        words[i] = words[i].replace(words[i].strip(",[]\n"), edge)
    return " ".join(words)


# ---- the findings, one regression test each -------------------------------------------


def test_a_seed_of_2_to_the_200_is_a_value_error():
    # Was OverflowError ("Python int too large to convert to C long"), undocumented.
    with pytest.raises(ValueError, match="seed must be an integer from 0 to 2\\*\\*64 - 1"):
        leadplan.Setup("simple-monkey").solve(seed=2**200)


def test_a_time_limit_of_2_to_the_2000_is_a_value_error():
    # Was OverflowError ("int too large to convert to float").
    with pytest.raises(ValueError, match="time_limit must be a positive number"):
        leadplan.Setup("simple-monkey").solve(time_limit=2**2000)


def test_a_time_limit_of_1e300_seconds_solves():
    # Was RuntimeError: a panic converting 1e300 s to a Duration.
    assert leadplan.Setup("simple-monkey").solve(seed=1, time_limit=1e300).solved
