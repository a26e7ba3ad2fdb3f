"""`python3 -m limbic.sweep` through a real Dask cluster on 127.0.0.1 (a dask-scheduler and two
dask-worker processes, started and always stopped here): the merged study equals one
`limbic compare` process's output apart from times.

Needs LIMBIC_EXECUTABLE (set by ctest) and the limbic package on PYTHONPATH.
"""

import csv
import fcntl
import json
import os
import socket
import subprocess
import sys
import time

import pytest

LIMBIC = os.environ.get("LIMBIC_EXECUTABLE", "")
SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
WORLD = os.path.join(SOURCE_DIR, "worlds", "window.yaml")
# Deterministic planners on one small world; time limits are only a safety net.
STUDY = ["--planners", "bel,rrtconnect", "--runs", "4", "--seed", "3", "--time-limit", "5"]

pytestmark = pytest.mark.skipif(not os.path.isfile(LIMBIC), reason="LIMBIC_EXECUTABLE not set")


def free_port():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def stop(processes):
    for process in processes:
        if process.poll() is None:
            process.terminate()
    for process in processes:
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """The scheduler's address, once two single-thread workers have joined (one cluster for
    the module: starting it is most of the test's time)."""
    from distributed import Client

    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    log = open(tmp_path_factory.mktemp("cluster") / "cluster.log", "w")
    processes = []
    try:
        processes.append(subprocess.Popen(
            ["dask-scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
            stdout=log, stderr=subprocess.STDOUT))
        for _ in range(2):
            processes.append(subprocess.Popen(
                ["dask-worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                 "--no-dashboard", "--no-nanny"],
                stdout=log, stderr=subprocess.STDOUT))
        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=60)
        yield address
    finally:
        stop(processes)
        log.close()


def rows_without(file, dropped):
    with open(file, newline="") as f:
        return [{k: v for k, v in row.items() if k not in dropped} for row in csv.DictReader(f)]


TIME_COLUMNS = {"planning_time_s", "time_to_reference_length_s"} | {
    f"planning_time_s_{q}" for q in ("q1", "median", "q3")}


def json_without_times(file):
    with open(file) as f:
        study = json.load(f)
    study.pop("wall_time_s")
    for case in study["cases"]:
        case.pop("planning_time_s")
    return study


def log_without_times(file):
    """The OMPL log's lines with the start time, total duration and time properties blanked."""
    lines = open(file).read().splitlines()
    kept, properties = [], []
    for line in lines:
        if line.startswith("Starting at") or line.endswith("seconds spent to collect the data"):
            continue
        if line.endswith(" properties for each run"):
            properties = []
        elif line.endswith((" REAL", " INTEGER", " BOOLEAN", " ENUM")) and "; " not in line:
            properties.append(line)
        elif "; " in line:
            values = line.split("; ")
            line = "; ".join(v for p, v in zip(properties, values) if not p.startswith("time"))
        kept.append(line)
    return kept


def run(command, **kwargs):
    done = subprocess.run(command, capture_output=True, text=True, timeout=120, **kwargs)
    assert done.returncode == 0, f"{command}: exit {done.returncode}\n{done.stderr}"
    return done


def test_sweep_on_two_workers_equals_one_process(cluster, tmp_path):
    single, swept = tmp_path / "single", tmp_path / "swept"
    run([LIMBIC, "compare", WORLD, *STUDY, "--jobs", "1", "--no-plots", "--out", str(single)])
    done = run([sys.executable, "-m", "limbic.sweep", WORLD, *STUDY, "--scheduler", cluster,
                "--shards", "3", "--limbic", LIMBIC, "--no-plots", "--out", str(swept)])
    assert "shard 3/3 done" in done.stderr or "(3/3," in done.stderr  # progress on stderr

    assert rows_without(swept / "runs.csv", TIME_COLUMNS) == rows_without(single / "runs.csv",
                                                                       TIME_COLUMNS)
    assert rows_without(swept / "compare.csv", TIME_COLUMNS) == rows_without(
        single / "compare.csv", TIME_COLUMNS)
    assert (swept / "paths.csv").read_text() == (single / "paths.csv").read_text()
    assert json_without_times(swept / "compare.json") == json_without_times(single / "compare.json")
    logs = sorted(p.name for p in single.glob("*.log"))
    assert logs and logs == sorted(p.name for p in swept.glob("*.log"))
    for log in logs:
        assert log_without_times(swept / log) == log_without_times(single / log), log


def test_a_bad_study_fails_with_one_line_and_exit_2(cluster, tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "limbic.sweep", WORLD, "--planners", "bel,nope", "--runs", "2",
         "--scheduler", cluster, "--shards", "2", "--limbic", LIMBIC, "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, done.stderr
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("limbic.sweep: error: shard ") and "nope" in last, done.stderr


def test_an_out_folder_another_limbic_run_holds_is_refused(cluster, tmp_path):
    out = tmp_path / "held"
    out.mkdir()
    with open(out / ".limbic-lock", "w") as lock:
        fcntl.flock(lock.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        done = subprocess.run(
            [sys.executable, "-m", "limbic.sweep", WORLD, *STUDY, "--scheduler", cluster,
             "--shards", "2", "--limbic", LIMBIC, "--no-plots", "--out", str(out)],
            capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, done.stderr
    assert done.stderr.strip().splitlines() == [
        f"limbic.sweep: error: --out: output folder {out} is in use by another limbic run"]
    assert not (out / "shards").exists()
