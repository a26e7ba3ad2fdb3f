"""A `limbic compare` study on a Dask cluster.

    python3 -m limbic.sweep WORLD... --planners bel,rrtconnect --runs 20 --out DIR \
        [--scheduler tcp://HOST:8786] [--shards S] [-- MORE COMPARE FLAGS]

The study is split into S shards; each is one task that runs
``limbic compare ... --shard K/S`` in a temporary folder on a Dask worker and returns the
shard file it wrote. The client saves the shards under DIR/shards/ and runs ``limbic merge``,
which writes the same compare.csv/json, runs.csv, paths.csv and OMPL logs as one
``limbic compare`` of the whole study would (times apart). Without --scheduler a
``distributed.LocalCluster`` on this machine does the work. Progress goes to stderr.

World files are passed to the workers by absolute path, so on a cluster they must be on a
path every worker sees (a shared file system), as must the limbic executable (or each worker
finds its own: LIMBIC_EXECUTABLE or `limbic` on its PATH). This module does not need the
compiled bindings.
"""

import argparse
import contextlib
import fcntl
import os
import shutil
import subprocess
import sys
import tempfile
import time

SHARD_FILE = "shard.json"  # kCompareShardFile in planning/evaluation/compare_shard.h
LOCK_FILE = ".limbic-lock"  # kLockFile in apps/output_folder.cpp: limbic's own runs honour it
EXIT_BAD_INPUT = 2
EXIT_TASK_FAILED = 3


class SweepError(Exception):
    """A failure reported as one line; `code` is the exit status."""

    def __init__(self, message, code=EXIT_BAD_INPUT):
        super().__init__(message)
        self.code = code

    def __reduce__(self):  # keeps `code` when a worker's error travels to the client
        return (SweepError, (str(self), self.code))


def find_limbic(explicit=None):
    """The limbic executable: `explicit`, else $LIMBIC_EXECUTABLE, else `limbic` on PATH, else
    the one of the build or install tree this package sits in (limbic/_paths.py)."""
    for candidate, source in ((explicit, "--limbic"),
                              (os.environ.get("LIMBIC_EXECUTABLE"), "LIMBIC_EXECUTABLE")):
        if candidate:
            if not (os.path.isfile(candidate) and os.access(candidate, os.X_OK)):
                raise SweepError(f"{source}: {candidate} is not an executable file")
            return os.path.abspath(candidate)
    found = shutil.which("limbic")
    if found:
        return found
    try:  # the executable of the build or install tree this package belongs to, if generated
        from . import _paths

        if os.path.isfile(_paths.EXECUTABLE):
            return _paths.EXECUTABLE
    except ImportError:
        pass
    raise SweepError("no limbic executable: give --limbic PATH or set LIMBIC_EXECUTABLE")


def compare_command(limbic, worlds, planners, runs, compare_args, shard, shards, out_dir):
    """The `limbic compare` command line of shard `shard` (1-based) of `shards`."""
    return ([limbic, "compare", *worlds, "--planners", ",".join(planners),
             "--runs", str(runs), *compare_args,
             "--shard", f"{shard}/{shards}", "--no-plots", "--out", out_dir])


def run_shard(command, limbic_fallback=True):
    """Runs one shard's compare in a temporary folder (a Dask task, on a worker).

    Returns (shard file text, seconds, host). The executable named in the command is used
    when it exists on this worker, else the worker's own LIMBIC_EXECUTABLE or PATH.
    """
    import socket

    if limbic_fallback and not os.path.isfile(command[0]):
        command = [find_limbic(), *command[1:]]
    out_index = command.index("--out") + 1
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="limbic_shard_") as tmp:
        command = [*command[:out_index], tmp, *command[out_index + 1:]]
        done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              text=True, check=False)
        if done.returncode != 0:
            lines = done.stderr.strip().splitlines()
            raise SweepError(lines[-1] if lines else f"limbic compare exited {done.returncode}",
                             done.returncode)
        with open(os.path.join(tmp, SHARD_FILE), encoding="utf-8") as shard_file:
            text = shard_file.read()
    return text, time.perf_counter() - started, socket.gethostname()


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="python3 -m limbic.sweep",
        description="Run a limbic compare study as shards on a Dask cluster and merge them.",
        epilog="Flags after `--` go to every `limbic compare` unchanged, e.g. "
               "-- --param rrtstar.iteration_limit=300 --simplify")
    parser.add_argument("worlds", nargs="+", help="world YAML files (on a path every worker sees)")
    parser.add_argument("--planners", required=True, help="comma-separated planner names")
    parser.add_argument("--runs", type=int, required=True, help="runs per planner and query")
    parser.add_argument("--out", required=True, help="output folder of the merged study")
    parser.add_argument("--scheduler", help="Dask scheduler address, e.g. tcp://HOST:8786; "
                                            "default: a LocalCluster on this machine")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster worker processes (one thread each); default: cores")
    parser.add_argument("--shards", type=int,
                        help="tasks to split the study into; default: 2 per worker thread")
    parser.add_argument("--seed", type=int, default=1, help="seed of run 0; run r uses seed + r")
    parser.add_argument("--time-limit", type=float, help="time limit per run, s")
    parser.add_argument("--limbic", help="the limbic executable (else $LIMBIC_EXECUTABLE, "
                                         "else limbic on PATH)")
    parser.add_argument("--no-plots", action="store_true", help="let merge skip the plots")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    args, rest = parser.parse_known_args(argv)
    if rest and rest[0] == "--":
        rest = rest[1:]
    elif rest:
        parser.error("unrecognized arguments: " + " ".join(rest) + " (compare flags go after --)")
    args.compare_args = rest
    args.planners = [name for name in args.planners.split(",") if name]
    if args.runs < 1:
        raise SweepError(f"--runs must be at least 1, got {args.runs}")
    if args.workers < 1:
        raise SweepError(f"--workers must be at least 1, got {args.workers}")
    if args.shards is not None and args.shards < 1:
        raise SweepError(f"--shards must be at least 1, got {args.shards}")
    for world in args.worlds:
        if not os.path.isfile(world):
            raise SweepError(f"{world}: no such world file")
    return args


def progress(message, quiet):
    if not quiet:
        print(f"sweep: {message}", file=sys.stderr, flush=True)


@contextlib.contextmanager
def owned_folder(out):
    """Holds `out` as limbic's commands do (flock on its lock file) while the shards run, so
    that no other limbic run writes there meanwhile; released before the merge takes it."""
    os.makedirs(out, exist_ok=True)
    lock_file = os.path.join(out, LOCK_FILE)
    fd = os.open(lock_file, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise SweepError(f"--out: output folder {out} is in use by another limbic run") from None
        yield
        with contextlib.suppress(OSError):
            if os.fstat(fd).st_ino == os.stat(lock_file).st_ino:
                os.unlink(lock_file)
    finally:
        os.close(fd)


def write_whole(path, text):
    """`text` to `path` whole or not at all: a temporary beside it, then a rename."""
    folder = os.path.dirname(path)
    try:
        fd, temporary = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".tmp-")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as out:
                out.write(text)
                out.flush()
                os.fsync(out.fileno())
            os.replace(temporary, path)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(temporary)
            raise
    except OSError as error:
        raise SweepError(f"cannot write {path}: {error.strerror}", EXIT_TASK_FAILED) from None


def run_on(client, args, limbic):
    """Sends the shards to `client`'s cluster and saves them; returns the merge command."""
    import cloudpickle
    from distributed import as_completed

    # Tasks travel by value: workers need neither this package nor the compiled bindings.
    if __name__ != "__main__":
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    threads = sum(client.nthreads().values()) or 1
    shards = args.shards or 2 * threads
    worlds = [os.path.abspath(world) for world in args.worlds]
    compare_args = list(args.compare_args)
    compare_args += ["--seed", str(args.seed)]
    if not any(arg == "--jobs" or arg.startswith("--jobs=") for arg in compare_args):
        compare_args += ["--jobs", "1"]  # one thread per Dask worker thread
    if args.time_limit is not None:
        compare_args += ["--time-limit", repr(args.time_limit)]
    shard_root = os.path.join(args.out, "shards")
    os.makedirs(shard_root, exist_ok=True)
    progress(f"{shards} shards on {len(client.nthreads())} workers ({threads} threads)",
             args.quiet)

    started = time.perf_counter()
    futures = {}
    for k in range(1, shards + 1):
        command = compare_command(limbic, worlds, args.planners, args.runs, compare_args, k,
                                  shards, "OUT")
        future = client.submit(run_shard, command, key=f"limbic-shard-{k}-of-{shards}-{os.getpid()}",
                               pure=False)
        futures[future] = k
    shard_dirs = []
    try:
        for done_count, future in enumerate(as_completed(futures), start=1):
            k = futures[future]
            try:
                text, seconds, host = future.result()
            except SweepError as error:
                raise SweepError(f"shard {k}/{shards}: {error}", error.code) from None
            shard_dir = os.path.join(shard_root, str(k))
            os.makedirs(shard_dir, exist_ok=True)
            write_whole(os.path.join(shard_dir, SHARD_FILE), text)
            shard_dirs.append(shard_dir)
            progress(f"shard {k}/{shards} done in {seconds:.2f} s on {host} "
                     f"({done_count}/{shards}, {time.perf_counter() - started:.1f} s)",
                     args.quiet)
    finally:
        for future in futures:
            future.cancel()
    merge = [limbic, "merge", *sorted(shard_dirs), "--out", args.out]
    if args.no_plots:
        merge.append("--no-plots")
    progress("merging: " + " ".join(merge[:2]) + f" <{shards} shards> --out {args.out}",
             args.quiet)
    return merge


def run_shards(args, limbic):
    """The shards on the given scheduler, or on a local cluster; returns the merge command."""
    from distributed import Client, LocalCluster

    if args.scheduler:
        with Client(args.scheduler, timeout="30s") as client:
            return run_on(client, args, limbic)
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        return run_on(client, args, limbic)


def main(argv=None):
    try:
        args = parse_args(sys.argv[1:] if argv is None else argv)
        limbic = find_limbic(args.limbic)
        with owned_folder(args.out):
            merge = run_shards(args, limbic)
        return subprocess.run(merge, check=False).returncode
    except SweepError as error:
        print(f"limbic.sweep: error: {error}", file=sys.stderr)
        return error.code
    except OSError as error:
        print(f"limbic.sweep: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
