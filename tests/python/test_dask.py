"""fpilab.sweep on a Dask cluster of two worker processes gives the rows of a local sweep."""

import sys

import distributed
import pytest

import fpilab

# Debian's distributed 2022.12 with tornado 6.2 warns of its own use of tornado.
pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")

def scenario():
    s = fpilab.preset("paper-L5-noise-adaptive")
    s["duration_s"] = 0.5
    return s


AXES = {"buffer_length": [3, 4, 5, 6, 7], "controller.lambda_a": [0.3, 0.9], "controller.R": [10000, 0.5]}


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as c:
        yield c


def test_a_local_cluster_of_two_processes_gives_the_rows_of_jobs_2(client):
    rows = fpilab.sweep(scenario(), AXES, client=client)
    assert rows == fpilab.sweep(scenario(), AXES, jobs=2)
    assert len(rows) == 20 and {r["status"] for r in rows} == {"ok", "diverged"}
    # The workers computed them: each imported fpilab to run its shards.
    assert list(client.run(lambda: "fpilab" in sys.modules).values()) == [True, True]


def test_bad_input_is_refused_before_any_task_starts(client):
    with pytest.raises(fpilab.ScenarioError, match="^controller.lambda_a must be a number from 0 to 1, got 2$"):
        fpilab.sweep(scenario(), {"controller.lambda_a": [0.5, 2]}, client=client)


def test_the_readme_snippet_runs_as_a_script(tmp_path):
    """The README's Dask example, saved as a script and run as one: it finishes (a LocalCluster
    in a script without the __main__ guard starts its worker processes, which import the
    script again, and never returns)."""
    import pathlib
    import re
    import subprocess

    readme = (pathlib.Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    blocks = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "LocalCluster" in b]
    assert len(blocks) == 1, "the README has one Dask example"
    script = tmp_path / "dask_sweep.py"
    script.write_text(blocks[0], encoding="utf-8")
    done = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=240)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip().endswith("200 rows"), done.stdout
