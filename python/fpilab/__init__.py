"""FPI Lab in Python: runs and sweeps of J. K. Tar's fixed point iteration-based adaptive
controller, computed by the same core library as the fpisim program.

    import fpilab
    r = fpilab.run("paper-L5-adaptive")      # a preset's name, a scenario dict or JSON text
    r.status, r.steps, r.metrics["rms_error"]
    r.trajectory["q"]                         # numpy arrays, one per column of trajectory.csv
    rows = fpilab.sweep("paper-L5-adaptive", {"buffer_length": [3, 5, 7]})
    t = fpilab.tune("paper-L5-adaptive", {"controller.lambda_a": (0.1, 1)})   # t.best, t.objective

A scenario dict has the keys of the scenario file (docs/method.md §6, §9); fpilab.preset(name)
gives a preset's whole scenario to start from. Refused input raises fpilab.ScenarioError,
a ValueError whose message names the key.
"""

import json
import math
import numbers
from dataclasses import dataclass, field

import numpy as np

from . import _core
from ._core import ScenarioError

__all__ = ["Result", "ScenarioError", "TuneResult", "columns", "preset", "presets", "run", "sweep", "tune", "twin"]

#: The columns of a trajectory, in the order of trajectory.csv.
columns = tuple(_core.columns)


@dataclass(frozen=True)
class Result:
    """The outcome of one run, as fpisim --headless writes it."""

    status: str                   #: "ok" or "diverged"
    steps: int                    #: cycles computed (rows of the trajectory)
    diverged_at_s: float | None   #: t of the cycle that stopped a diverged run, else None
    reason: str | None            #: which rule stopped a diverged run, else None
    metrics: dict                 #: as metrics.json
    trajectory: dict = field(repr=False)  #: column name -> numpy float64 array (empty with trajectory=False)
    scenario: dict = field(repr=False)    #: the effective scenario (every key)


@dataclass(frozen=True)
class TuneResult:
    """The outcome of a tune, as fpisim --tune writes it."""

    best: dict                    #: tuned key -> its value at the best point (int for an integer key)
    objective: float              #: the best point's objective (inf when every point diverged)
    worst_variant: str | None     #: the worst variant at the best point ("plant.m=6"), None without over
    stop_reason: str              #: "budget" or "converged"
    evaluations: dict = field(repr=False)  #: column of tune.csv -> numpy array, one entry per point in order
    scenario: dict = field(repr=False)     #: the scenario at the best point (best.json)
    summary: dict = field(repr=False)      #: tune.json


def _scenario_error(message, key=None, rule=None, got=None):
    error = ScenarioError(message)
    error.key, error.rule, error.got = key, rule, got
    return error


def _plain(value, where):
    """A scenario value as plain JSON data; numbers must be finite (numpy's too)."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise TypeError(f"scenario keys are strings, got {k!r}" + (f" in {where}" if where else ""))
            out[k] = _plain(v, f"{where}.{k}" if where else k)
        return out
    if isinstance(value, (list, tuple)):
        return [_plain(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if value is None or isinstance(value, (str, bool)):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        x = float(value)
        if not math.isfinite(x):
            raise _scenario_error(f"{where} must be a finite number, got {x!r}", where, "a finite number", repr(x))
        return x
    raise TypeError(f"{where}: a scenario holds numbers, strings, true/false, lists and dicts, got {value!r}")


def _scenario_text(scenario):
    if isinstance(scenario, str):
        return scenario  # a preset's name or JSON text
    if isinstance(scenario, dict):
        return json.dumps(_plain(scenario, ""))
    raise TypeError(f"a scenario is a dict, JSON text or a preset's name, got {type(scenario).__name__}")


def _axis_values(key, values):
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise TypeError(f"the values of {key} must be a list, got {values!r}")
    texts = []
    for v in values:
        v = _plain(v, key)
        if isinstance(v, (dict, list)) or v is None:
            raise TypeError(f"a swept value of {key} is a number, a string or True/False, got {v!r}")
        texts.append(v if isinstance(v, str) else json.dumps(v))  # strings bare, as --sweep takes them
    if not texts:
        raise ValueError(f"{key} has no values to sweep")
    return texts


def _axes(axes):
    if not isinstance(axes, dict) or not axes:
        raise TypeError("the swept keys are a dict of dotted key -> list of values, "
                        "e.g. {\"buffer_length\": [3, 5, 7]}")
    return [(key, _axis_values(key, values)) for key, values in axes.items()]


def _jobs(jobs):
    if jobs is None:
        return 0
    if isinstance(jobs, bool) or not isinstance(jobs, numbers.Integral) or not 1 <= jobs <= 256:
        raise ValueError(f"jobs must be None or an integer from 1 to 256, got {jobs!r}")
    return int(jobs)


def presets():
    """The presets' names (fpisim --list-presets)."""
    return list(_core.presets())


def preset(name):
    """A preset's whole scenario as a dict (every key of its kinds), to change and run."""
    if not isinstance(name, str):
        raise TypeError(f"a preset's name is a string, got {name!r}")
    if name not in _core.presets():
        raise _scenario_error(f"unknown preset {name!r} (valid presets: {', '.join(_core.presets())})")
    return _core.scenario(name)


def run(scenario, trajectory=True):
    """Runs a scenario (a dict, JSON text or a preset's name) to its end; returns a Result.

    With trajectory=False no rows are kept (the metrics only). Computes without the GIL;
    Ctrl+C stops it with KeyboardInterrupt.
    """
    return Result(**_core.run(_scenario_text(scenario), bool(trajectory)))


def twin(scenario):
    """The scenario with the other controller (controller.adaptive flipped, also in every
    event that sets it; the same seed, so the same noise), as a dict."""
    return _core.twin(_scenario_text(scenario))


def _sweep_part(index, scenario, axes, count, jobs):
    """One shard of a sweep, as a task of a Dask cluster runs it: the part's text."""
    return _core.sweep_part(scenario, axes, index, count, jobs)


def sweep(scenario, axes, jobs=None, client=None):
    """Every combination of the swept values, as fpisim --sweep runs them.

    axes: a dict of dotted key -> list of values, e.g. {"buffer_length": [3, 5, 7],
    "controller.lambda_a": [0.5, 0.9]}; the last key varies fastest. Returns one dict per
    combination, as the rows of sweep.csv: the swept keys, status, diverged_at_s, steps,
    the metrics of metrics.json and reason (numbers as int or float, missing as None).

    jobs: threads (None: one per core). client: a dask.distributed Client; the sweep is
    then cut into interleaved shards that the cluster's workers run (each on `jobs`
    threads, default 1; fpilab must be importable there), and joined as --merge-sweep
    joins them: the rows are the same.
    """
    text = _scenario_text(scenario)
    plan_axes = _axes(axes)
    if client is None:
        return _core.sweep(text, plan_axes, _jobs(jobs))
    threads = _jobs(jobs) or 1
    count = _core.check_sweep(text, plan_axes)  # refuses bad input before any task starts
    workers = sum(client.nthreads().values()) or 1
    shards = max(1, min(count, 4 * workers))  # a few shards a worker: a slow one holds no one up
    futures = client.map(_sweep_part, range(shards), scenario=text, axes=plan_axes, count=shards, jobs=threads,
                         pure=False)
    return _core.merge_parts(client.gather(futures))


def _ranges(ranges):
    if not isinstance(ranges, dict) or not ranges:
        raise TypeError("the tuned keys are a dict of dotted key -> (LO, HI), e.g. {\"controller.lambda_a\": (0.1, 1)}")
    out = []
    for key, box in ranges.items():
        if isinstance(box, (str, bytes)) or not hasattr(box, "__len__") or len(box) != 2:
            raise TypeError(f"the box of {key} is (LO, HI), got {box!r}")
        lo, hi = (_plain(v, key) for v in box)
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (lo, hi)):
            raise TypeError(f"the box of {key} is two numbers (LO, HI), got {box!r}")
        out.append((key, json.dumps(lo), json.dumps(hi)))
    return out


def tune(scenario, ranges, over=None, objective="rms_error", budget=300, robust="worst", jobs=None):
    """The values within a box that minimise a metric, as fpisim --tune finds them.

    ranges: a dict of dotted key -> (LO, HI), e.g. {"controller.lambda_a": (0.1, 1),
    "buffer_length": (3, 12)} (an integer key is searched on the integers). over: None, or a
    dict of dotted key -> list of values as for sweep(): every combination is a variant run
    at each point, and a point's objective is the worst variant's (robust="worst") or their
    mean (robust="mean"). objective: a metric of metrics.json. budget: at most this many
    points, each one run per variant. jobs: threads for a point's variants (None: one per
    core). The points and the result are those of fpisim --tune with the same settings.
    Computes without the GIL; Ctrl+C stops it with KeyboardInterrupt.
    """
    text = _scenario_text(scenario)
    if isinstance(budget, bool) or not isinstance(budget, numbers.Integral) or not 1 <= budget <= 1_000_000:
        raise ValueError(f"budget must be an integer from 1 to 1000000, got {budget!r}")
    if not isinstance(objective, str) or not isinstance(robust, str):
        raise TypeError("objective and robust are names, e.g. objective=\"rms_error\", robust=\"worst\"")
    over_axes = [] if over is None else _axes(over)
    r = _core.tune(text, _ranges(ranges), over_axes, objective, int(budget), robust, _jobs(jobs))
    summary = r["summary"]
    integer = {key: box["integer"] for key, box in summary["keys"].items()}
    evaluations = {}
    for name, values in r["columns"].items():
        if name in ("phase", "worst") or name.startswith("status"):
            evaluations[name] = np.array(values, dtype=str)
        elif name == "evaluation" or integer.get(name, False):
            evaluations[name] = np.array(values, dtype=np.int64)
        else:
            evaluations[name] = np.array(values, dtype=np.float64)
    best = summary["best"]
    return TuneResult(best=dict(best["values"]), objective=math.inf if best["objective"] is None else best["objective"],
                      worst_variant=best.get("worst_variant"), stop_reason=summary["stop_reason"],
                      evaluations=evaluations, scenario=r["scenario"], summary=summary)
