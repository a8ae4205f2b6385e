"""A `tenon bench` suite swept over a Dask distributed cluster:

    python3 -m tenon.sweep SUITE.yaml --scheduler tcp://HOST:8786 [-o results.jsonl] [--chunks N]

The suite's runs (`tenon bench SUITE --list`) go out in chunks of
consecutive runs, a few per worker thread (by default 3 chunks a thread of
the cluster, at most 64 runs a chunk), so that a task costs one process
start and one scheduler round trip however many runs it holds: a task runs
`tenon bench SUITE --run I --count N -j T` (T: the worker's threads), which
forks each run as `tenon bench` does. The suite text is sent to the
workers once (scattered, broadcast) and each worker writes it to one file
that all its tasks reuse, as they reuse this module, loaded once per
worker process. The lines are written in the suite's order, the same lines
as `tenon bench SUITE` gives (but for time_ms and rss_kb). No scheduler of
our own: Dask's (https://distributed.dask.org). On the hosts:

    dask-scheduler                      # on one host; prints tcp://HOST:8786
    dask-worker tcp://HOST:8786 --nworkers 2 --nthreads 1   # on each host

(Debian's python3-distributed names them dask-scheduler and dask-worker;
`python3 -m distributed.cli.dask_scheduler` and `..._worker` work too.)
Every worker needs the tenon command: --tenon PATH, or TENON_CLI, or the
build tree's src/tenon beside this package.
"""

import argparse
import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile


def default_tenon():
    if os.environ.get("TENON_CLI"):
        return os.environ["TENON_CLI"]
    beside = pathlib.Path(__file__).resolve().parents[2] / "src" / "tenon"  # build/python/tenon -> build/src/tenon
    if beside.exists():
        return str(beside)
    return shutil.which("tenon") or "tenon"


# Per worker process (this module is imported once per worker and stays
# loaded): the suite files written so far, by the hash of their text.
_suite_files = {}


def _suite_file(suite_text):
    key = hashlib.sha256(suite_text.encode()).hexdigest()
    path = _suite_files.get(key)
    if path is None or not os.path.exists(path):
        d = tempfile.mkdtemp(prefix="tenon-sweep-")
        path = os.path.join(d, "suite.yaml")
        with open(path, "w") as f:
            f.write(suite_text)
        _suite_files[key] = path
    return path


def run_chunk(tenon, suite_text, start, count, jobs=1):
    """On a worker: runs start .. start + count - 1 of the suite; their JSON lines."""
    path = _suite_file(suite_text)
    p = subprocess.run([tenon, "bench", path, "--run", str(start), "--count", str(count), "-j", str(jobs)],
                       capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=3600)
    if p.returncode != 0:
        raise RuntimeError(f"tenon bench --run {start} --count {count} exited {p.returncode}: {p.stderr.strip()}")
    lines = [line for line in p.stdout.splitlines() if line.strip()]
    if len(lines) != count:
        raise RuntimeError(f"tenon bench --run {start} --count {count} printed {len(lines)} lines")
    return lines


def run_one(tenon, suite_text, index):
    """On a worker: one run of the suite; its JSON line."""
    return run_chunk(tenon, suite_text, index, 1)[0]


def chunks_of(runs, threads, chunks=None, largest=64):
    """(start, count) of consecutive runs: `chunks` of them (default 3 a
    worker thread, so that a slow chunk does not leave the others idle at
    the end), none over `largest` runs."""
    if runs <= 0:
        return []
    wanted = chunks or 3 * max(1, threads)
    size = max(1, min(largest, -(-runs // wanted)))
    return [(start, min(size, runs - start)) for start in range(0, runs, size)]


def sweep(suite, scheduler, tenon=None, progress=True, chunks=None):
    """The suite's JSON lines, computed on the cluster at `scheduler`."""
    from distributed import Client, as_completed

    tenon = tenon or default_tenon()
    listed = subprocess.run([tenon, "bench", str(suite), "--list"], capture_output=True, text=True,
                            stdin=subprocess.DEVNULL)
    if listed.returncode != 0:
        raise ValueError(listed.stderr.strip())
    runs = [json.loads(line) for line in listed.stdout.splitlines() if line.strip()]
    text = pathlib.Path(suite).read_text()
    lines = [None] * len(runs)
    with Client(scheduler) as client:
        threads = client.nthreads()  # worker address -> threads
        total = sum(threads.values())
        per_worker = max(1, min(threads.values())) if threads else 1
        shared = client.scatter(text, broadcast=True)
        futures = {}
        for start, count in chunks_of(len(runs), total, chunks):
            future = client.submit(run_chunk, tenon, shared, start, count, per_worker,
                                   pure=False)
            futures[future] = (start, count)
        done = 0
        for future in as_completed(futures):
            start, count = futures[future]
            lines[start:start + count] = future.result()
            done += count
            if progress:
                print(f"\r{done}/{len(runs)} runs", end="", file=sys.stderr, flush=True)
    if progress:
        print(file=sys.stderr)
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m tenon.sweep", description=__doc__.split("\n")[0])
    parser.add_argument("suite")
    parser.add_argument("--scheduler", required=True, help="the Dask scheduler, tcp://HOST:PORT")
    parser.add_argument("-o", "--output", help="the JSON lines to write (default: standard output)")
    parser.add_argument("--tenon", help="the tenon command on the workers")
    parser.add_argument("--chunks", type=int, help="tasks to cut the runs into (default: 3 a worker thread)")
    args = parser.parse_args(argv)
    if args.chunks is not None and args.chunks < 1:
        print(f"error: --chunks {args.chunks}: must be at least 1", file=sys.stderr)
        return 2
    try:
        lines = sweep(args.suite, args.scheduler, args.tenon, chunks=args.chunks)
    except (ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    text = "".join(line + "\n" for line in lines)
    if args.output:
        tmp = args.output + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, args.output)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
