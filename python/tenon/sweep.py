"""A `tenon bench` suite swept over a Dask distributed cluster:

    python3 -m tenon.sweep SUITE.yaml --scheduler tcp://HOST:8786 [-o results.jsonl]

Each run of the suite (`tenon bench SUITE --list`) is one task: a worker
writes the suite to a temporary file and runs `tenon bench SUITE --run I`,
whose JSON line comes back; the lines are written in the suite's order, the
same lines as `tenon bench SUITE` gives (but for time_ms and rss_kb). No
scheduler of our own: Dask's (https://distributed.dask.org). On the hosts:

    dask-scheduler                      # on one host; prints tcp://HOST:8786
    dask-worker tcp://HOST:8786 --nworkers 2 --nthreads 1   # on each host

(Debian's python3-distributed names them dask-scheduler and dask-worker;
`python3 -m distributed.cli.dask_scheduler` and `..._worker` work too.)
Every worker needs the tenon command: --tenon PATH, or TENON_CLI, or the
build tree's src/tenon beside this package.
"""

import argparse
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


def run_one(tenon, suite_text, index):
    """On a worker: one run of the suite; its JSON line."""
    with tempfile.TemporaryDirectory(prefix="tenon-sweep-") as d:
        path = pathlib.Path(d) / "suite.yaml"
        path.write_text(suite_text)
        p = subprocess.run([tenon, "bench", str(path), "--run", str(index)], capture_output=True, text=True,
                           stdin=subprocess.DEVNULL, timeout=3600)
    if p.returncode != 0:
        raise RuntimeError(f"tenon bench --run {index} exited {p.returncode}: {p.stderr.strip()}")
    return p.stdout.strip()


def sweep(suite, scheduler, tenon=None, progress=True):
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
        futures = {client.submit(run_one, tenon, text, r["index"], pure=False): r["index"] for r in runs}
        done = 0
        for future in as_completed(futures):
            lines[futures[future]] = future.result()
            done += 1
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
    args = parser.parse_args(argv)
    try:
        lines = sweep(args.suite, args.scheduler, args.tenon)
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
