"""The Python module fpilab against the fpisim program: the same rows bit for bit, the same
metrics and sweep rows, Python's wording of refused input, the presets and the twin."""

import _thread
import csv
import json
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import fpilab

FPISIM = os.environ.get("FPISIM")
needs_fpisim = pytest.mark.skipif(not FPISIM, reason="fpisim is not built (FPI_BUILD_GUI=OFF)")


def fpisim(*args):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    return subprocess.run([FPISIM, *map(str, args)], capture_output=True, text=True, env=env, timeout=240)


def short(preset, duration_s):
    s = fpilab.preset(preset)
    s["duration_s"] = duration_s
    return s


# ---- runs ------------------------------------------------------------------------------

@needs_fpisim
@pytest.mark.parametrize("preset, duration_s", [
    ("paper-L5-noise-adaptive", 2),    # noise
    ("beyond-mass-drop", 6),           # an event; diverges at 5.198 s
    ("beyond-pendulum-step", 1.5),     # another plant kind and nominal
    ("beyond-rfpt-L5-noise-K1e7", 1),  # the RFPT deformation
])
def test_trajectory_equals_fpisim_csv_bit_for_bit(tmp_path, preset, duration_s):
    out = tmp_path / "run"
    done = fpisim("--headless", "--preset", preset, "--set", f"duration_s={duration_s}", "--formats", "csv,json",
                  "--out", out)
    assert done.returncode == 0, done.stderr
    r = fpilab.run(short(preset, duration_s))

    with open(out / "trajectory.csv", newline="") as f:
        table = list(csv.reader(f))
    header, body = table[0], table[1:]
    assert header == list(fpilab.columns) == list(r.trajectory)
    assert len(body) == r.steps
    for k, name in enumerate(header):
        got = r.trajectory[name]
        assert got.dtype == np.float64 and got.shape == (r.steps,)
        want = np.array([float(row[k]) for row in body], dtype=np.float64)  # 17 digits: the doubles themselves
        differ = np.flatnonzero(got.view(np.uint64) != want.view(np.uint64))
        assert differ.size == 0, f"{name}, row {differ[0]}: {got[differ[0]]!r} != {want[differ[0]]!r}"

    metrics = json.loads((out / "metrics.json").read_text())
    assert r.metrics == metrics
    assert (r.status, r.steps, r.diverged_at_s, r.reason) == (
        metrics["status"], metrics["steps"], metrics.get("diverged_at_s"), metrics.get("reason"))
    assert r.scenario == json.loads((out / "scenario.json").read_text())


def test_a_diverged_run_says_when_and_why():
    r = fpilab.run(short("beyond-mass-drop", 6))
    assert (r.status, r.steps, r.diverged_at_s, r.reason) == ("diverged", 5198, 5.198, "buffer norm ≥ R")
    assert r.trajectory["t"][-1] == 5.197
    ok = fpilab.run(short("paper-L5-adaptive", 1))
    assert (ok.status, ok.steps, ok.diverged_at_s, ok.reason) == ("ok", 1000, None, None)


def test_scenario_as_dict_json_text_or_preset_name_runs_the_same():
    by_name = fpilab.run("paper-L5-adaptive", trajectory=False)
    by_dict = fpilab.run(fpilab.preset("paper-L5-adaptive"), trajectory=False)
    by_text = fpilab.run(json.dumps(fpilab.preset("paper-L5-adaptive")), trajectory=False)
    assert by_name.metrics == by_dict.metrics == by_text.metrics
    assert by_name.trajectory == {}
    # numpy numbers are numbers too
    s = fpilab.preset("paper-L5-adaptive")
    s["duration_s"], s["buffer_length"] = np.float64(1.0), np.int64(7)
    assert fpilab.run(s, trajectory=False).scenario["buffer_length"] == 7


# ---- refused input -----------------------------------------------------------------------

def with_change(change):
    s = fpilab.preset("paper-L5-adaptive")
    change(s)
    return s


@pytest.mark.parametrize("change, message, key", [
    (lambda s: s["controller"].update(lambda_a=2), "controller.lambda_a must be a number from 0 to 1, got 2",
     "controller.lambda_a"),
    (lambda s: s["controller"].update(lambda_a=True), "controller.lambda_a must be a number from 0 to 1, got True",
     "controller.lambda_a"),
    (lambda s: s["controller"].update(adaptive="yes"), "controller.adaptive must be True or False, got 'yes'",
     "controller.adaptive"),
    (lambda s: s.update(buffer_length=2), "buffer_length must be an integer >= 3, got 2", "buffer_length"),
    (lambda s: s["plant"].update(m=float("nan")), "plant.m must be a finite number, got nan", "plant.m"),
    (lambda s: s["plant"].update(m=None), "plant.m must be a finite number > 0, got None", "plant.m"),
    (lambda s: s.update(colour="red"), "unknown key 'colour'", "colour"),
    (lambda s: s.update(events=[{"t_s": 1, "set": {"controller.adaptive": 1}}]),
     "events[0].set.controller.adaptive must be True or False, got 1", "events[0].set.controller.adaptive"),
])
def test_bad_scenario_raises_value_error_naming_the_key(change, message, key):
    with pytest.raises(ValueError) as refused:
        fpilab.run(with_change(change))
    assert isinstance(refused.value, fpilab.ScenarioError)
    assert str(refused.value).startswith(message)
    assert refused.value.key == key
    assert "--" not in str(refused.value)  # no command-line flags


def test_refusals_carry_their_parts():
    with pytest.raises(fpilab.ScenarioError) as refused:
        fpilab.run(with_change(lambda s: s["controller"].update(lambda_a=2)))
    assert (refused.value.key, refused.value.rule, refused.value.got) == ("controller.lambda_a", "a number from 0 to 1", "2")


@pytest.mark.parametrize("scenario, message", [
    ("no-such-preset", "unknown preset 'no-such-preset' (valid presets: paper-L5-nonadaptive,"),
    ("{\"duration_s\": 1,", "the scenario is not valid JSON: line 1, column 18"),
    ("{\"duration_s\": -1}", "duration_s must be a finite number > 0, got -1"),
])
def test_bad_text_is_refused(scenario, message):
    with pytest.raises(fpilab.ScenarioError, match="^" + message.replace("(", r"\(").replace(")", r"\)")):
        fpilab.run(scenario)


def test_bad_sweeps_are_refused_before_anything_runs():
    with pytest.raises(fpilab.ScenarioError, match="^unknown key 'nope'"):
        fpilab.sweep("paper-L5-adaptive", {"nope": [1]})
    with pytest.raises(fpilab.ScenarioError, match="^controller.lambda_a must be a number from 0 to 1, got 2$"):
        fpilab.sweep("paper-L5-adaptive", {"controller.lambda_a": [0.5, 2]})
    with pytest.raises(fpilab.ScenarioError, match=r"^cycle_time_s must be <= duration_s \(1\), got 2$"):
        fpilab.sweep("paper-L5-adaptive", {"duration_s": [1], "cycle_time_s": [2]})
    with pytest.raises(ValueError, match="jobs must be None or an integer from 1 to 256, got 0"):
        fpilab.sweep("paper-L5-adaptive", {"buffer_length": [3]}, jobs=0)
    with pytest.raises(ValueError, match="buffer_length has no values"):
        fpilab.sweep("paper-L5-adaptive", {"buffer_length": []})
    with pytest.raises(TypeError):
        fpilab.sweep("paper-L5-adaptive", [("buffer_length", [3])])


# ---- presets and the twin ------------------------------------------------------------------

@needs_fpisim
def test_presets_are_fpisims_and_load_as_whole_scenarios():
    listed = [line.split()[0] for line in fpisim("--list-presets").stdout.splitlines()]
    assert fpilab.presets() == listed and len(listed) == 24
    for name in listed:
        s = fpilab.preset(name)
        assert {"duration_s", "controller", "plant", "model", "nominal", "events"} <= s.keys()
        assert fpilab.run(json.dumps(s), trajectory=False).scenario == s  # loads back as itself
    with pytest.raises(fpilab.ScenarioError, match="unknown preset 'nope'"):
        fpilab.preset("nope")


def test_twin_flips_the_controller_in_the_scenario_and_in_every_event():
    s = short("beyond-mass-jump", 2)
    s["events"] = [{"t_s": 0.5, "set": {"controller.adaptive": False}},
                   {"t_s": 1.0, "set": {"plant.m": 3.0, "controller.adaptive": True}},
                   {"t_s": 1.5, "set": {"noise_amplitude": 0.01}}]
    twin = fpilab.twin(s)
    assert s["controller"]["adaptive"] is True and twin["controller"]["adaptive"] is False
    assert [e["set"] for e in twin["events"]] == [{"controller.adaptive": True},
                                                  {"plant.m": 3.0, "controller.adaptive": False},
                                                  {"noise_amplitude": 0.01}]
    assert fpilab.twin(twin) == fpilab.run(s, trajectory=False).scenario
    # The twin is the other controller all along: it rotates (φ ≠ 0) exactly where s does not.
    t = fpilab.run(twin).trajectory
    phi_s = fpilab.run(s).trajectory["phi"]
    spans = [(0.0, 0.5), (0.5, 1.0), (1.0, 2.0)]
    rotating = [[int(np.count_nonzero(phi[(t["t"] >= a) & (t["t"] < b)])) for a, b in spans] for phi in (phi_s, t["phi"])]
    assert rotating[0][1] == 0 and rotating[0][0] > 400 and rotating[0][2] > 900
    assert rotating[1][0] == 0 and rotating[1][2] == 0 and rotating[1][1] == 500
    assert fpilab.twin("paper-L5-adaptive")["controller"]["adaptive"] is False


# ---- sweeps ----------------------------------------------------------------------------------

SWEEP = {"buffer_length": [3, 5, 7], "controller.lambda_a": [0.5, 0.9], "controller.R": [10000, 0.5]}


def typed(key, cell):
    if cell == "":
        return None
    if key in ("status", "reason"):
        return cell
    if key in ("steps", "buffer_length"):
        return int(cell)
    return float(cell)


@needs_fpisim
def test_sweep_rows_are_fpisims_sweep_csv(tmp_path):
    args = ["--headless", "--preset", "paper-L5-adaptive", "--set", "duration_s=0.5", "--formats", "csv",
            "--out", tmp_path / "sweep"]
    for key, values in SWEEP.items():
        args += ["--sweep", f"{key}={','.join(map(str, values))}"]
    done = fpisim(*args)
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "sweep" / "sweep.csv", newline="") as f:
        table = list(csv.reader(f))
    rows = fpilab.sweep(short("paper-L5-adaptive", 0.5), SWEEP, jobs=2)
    assert len(rows) == len(table) - 1 == 12
    header = table[0]
    for row, cells in zip(rows, table[1:]):
        assert list(row) == header
        assert row == {key: typed(key, cell) for key, cell in zip(header, cells)}
    assert {r["status"] for r in rows} == {"ok", "diverged"}
    diverged = next(r for r in rows if r["status"] == "diverged")
    assert diverged["reason"] == "buffer norm ≥ R" and diverged["diverged_at_s"] > 0
    assert type(rows[0]["buffer_length"]) is int and type(rows[0]["controller.lambda_a"]) is float


def test_sweep_rows_are_the_single_runs():
    rows = fpilab.sweep(short("paper-L5-adaptive", 0.5), {"buffer_length": [3, 9]}, jobs=1)
    for row in rows:
        s = short("paper-L5-adaptive", 0.5)
        s["buffer_length"] = row["buffer_length"]
        single = fpilab.run(s, trajectory=False).metrics
        assert {k: row[k] for k in single} == single


# ---- the GIL and Ctrl+C -------------------------------------------------------------------------

@pytest.mark.parametrize("compute", [
    lambda: fpilab.run(short("paper-L5-adaptive", 300), trajectory=False),
    lambda: fpilab.sweep(short("paper-L5-adaptive", 100), {"buffer_length": [3, 4, 5]}, jobs=1),
])
def test_run_and_sweep_let_other_threads_run(compute):
    # With a switch interval of 1000 s, the GIL passes only when a thread lets it go: the
    # main thread, woken by `started`, runs before the computation ends only if the
    # computation released the GIL.
    started, finished = threading.Event(), threading.Event()

    def worker():
        started.set()
        compute()
        finished.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000)
    try:
        thread = threading.Thread(target=worker)
        thread.start()
        started.wait()
        ran_during_computation = not finished.is_set()
        thread.join()
    finally:
        sys.setswitchinterval(interval)
    assert ran_during_computation


def test_ctrl_c_stops_a_long_run():
    # 10¹¹ cycles, hours of computing: a run that does not look for Ctrl+C holds the test
    # until CTest's timeout.
    timer = threading.Timer(0.3, _thread.interrupt_main)  # as if Ctrl+C were pressed
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            fpilab.run(short("paper-L5-adaptive", 1e8), trajectory=False)
    finally:
        timer.cancel()


# ---- tunes -----------------------------------------------------------------------------

@needs_fpisim
def test_tune_is_fpisims_tune(tmp_path):
    out = tmp_path / "tune"
    done = fpisim("--headless", "--preset", "paper-L5-noise-adaptive", "--set", "duration_s=1",
                  "--tune", "controller.lambda_a=0.1:1", "--tune", "controller.Lambda_per_s=0.5:20",
                  "--over", "plant.m=1.5,3", "--budget", 25, "--formats", "csv,json", "--out", out)
    assert done.returncode == 0, done.stderr
    t = fpilab.tune(short("paper-L5-noise-adaptive", 1),
                    {"controller.lambda_a": (0.1, 1), "controller.Lambda_per_s": (0.5, 20)},
                    over={"plant.m": [1.5, 3]}, budget=25, jobs=2)
    assert t.summary == json.loads((out / "tune.json").read_text())
    assert t.scenario == json.loads((out / "best.json").read_text())
    assert t.best == t.summary["best"]["values"]
    assert t.objective == t.summary["best"]["objective"]
    assert t.worst_variant == t.summary["best"]["worst_variant"]
    assert t.stop_reason == "budget"
    with open(out / "tune.csv", newline="") as f:
        table = list(csv.reader(f))
    header, body = table[0], table[1:]
    assert header == list(t.evaluations)
    for k, name in enumerate(header):
        got = t.evaluations[name]
        assert got.shape == (25,)
        if got.dtype.kind == "U":
            assert list(got) == [row[k] for row in body], name
        else:
            want = np.array([float(row[k]) for row in body], dtype=np.float64)  # 17 digits: the doubles themselves
            assert np.array_equal(got.astype(np.float64), want), name
    assert t.objective == min(t.evaluations["objective"])


def test_tune_searches_integer_keys_on_the_integers():
    t = fpilab.tune(short("paper-L5-adaptive", 0.5), {"buffer_length": (3, 9)}, budget=12)
    assert t.evaluations["buffer_length"].dtype == np.int64
    assert sorted(t.evaluations["buffer_length"]) == [3, 4, 5, 6, 7, 8, 9]  # each integer once
    assert isinstance(t.best["buffer_length"], int)
    # The best point is the single run of its value.
    r = fpilab.run({**short("paper-L5-adaptive", 0.5), "buffer_length": t.best["buffer_length"]}, trajectory=False)
    assert r.metrics["rms_error"] == t.objective


@pytest.mark.parametrize("ranges, kwargs, error, message", [
    ({"controller.nope": (0, 1)}, {}, fpilab.ScenarioError, "unknown key 'controller.nope'"),
    ({"controller.lambda_a": (0.5, 2)}, {}, fpilab.ScenarioError, "controller.lambda_a must be a number from 0 to 1, got 2"),
    ({"controller.lambda_a": (0.5, 0.1)}, {}, fpilab.ScenarioError, "LO must be less than HI, got 0.5:0.1"),
    ({"seed": (1, 5)}, {}, fpilab.ScenarioError, "cannot be tuned"),
    ({"controller.lambda_a": (0.1, 1)}, {"objective": "rms"}, fpilab.ScenarioError, "unknown metric 'rms'"),
    ({"controller.lambda_a": (0.1, 1)}, {"robust": "max"}, fpilab.ScenarioError, "worst or mean"),
    ({"controller.lambda_a": (0.1, 1)}, {"budget": 0}, ValueError, "budget must be an integer"),
    ({"controller.lambda_a": 0.5}, {}, TypeError, "(LO, HI)"),
    ({}, {}, TypeError, "dict of dotted key"),
])
def test_bad_tunes_are_refused_before_anything_runs(ranges, kwargs, error, message):
    with pytest.raises(error) as e:
        fpilab.tune("paper-L5-adaptive", ranges, **kwargs)
    assert message in str(e.value)
