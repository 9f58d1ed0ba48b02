"""FPI Lab in Python: runs and sweeps of J. K. Tar's fixed point iteration-based adaptive
controller, computed by the same core library as the fpisim program.

    import fpilab
    r = fpilab.run("paper-L5-adaptive")      # a preset's name, a scenario dict or JSON text
    r.status, r.steps, r.metrics["rms_error"]
    r.trajectory["q"]                         # numpy arrays, one per column of trajectory.csv
    rows = fpilab.sweep("paper-L5-adaptive", {"buffer_length": [3, 5, 7]})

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

__all__ = ["Result", "ScenarioError", "columns", "preset", "presets", "run", "sweep", "twin"]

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
