"""The Dask sweep's throughput against the serial run (benchmarks/README.md,
"Ecosystem"): a suite through `tenon bench -j 1` and `-j 2`, and through
`tenon.sweep.sweep` on a local cluster of two worker processes (one thread
each) on the loopback interface, once with one run a task (`--chunks` as
many as the runs: the sweep as it was) and once in its default chunks (3 a
worker thread); the wall times (median of the rounds, the configurations
interleaved), and whether the lines agree but for time_ms and rss_kb.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/sweep_throughput.py \
        benchmarks/suites/ecosystem-300.yaml [--rounds 3]

The sweep's times are of the sweep() call with the cluster up (listing the
runs, submitting, gathering), not of starting the cluster.
"""

import argparse
import json
import statistics
import subprocess
import time


def stable(lines):
    out = []
    for line in lines:
        d = json.loads(line)
        d.pop("time_ms", None)
        d.pop("rss_kb", None)
        out.append(d)
    return out


def main():
    from distributed import LocalCluster

    from tenon.sweep import default_tenon, sweep

    parser = argparse.ArgumentParser()
    parser.add_argument("suite")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    tenon = default_tenon()
    runs = len(subprocess.run([tenon, "bench", args.suite, "--list"], capture_output=True, text=True,
                              check=True).stdout.splitlines())
    times = {k: [] for k in ("serial -j 1", "serial -j 2", "Dask, 1 run a task", "Dask, chunked")}
    results = {}
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        for _ in range(args.rounds):
            for jobs in (1, 2):
                t = time.perf_counter()
                out = subprocess.run([tenon, "bench", args.suite, "-j", str(jobs)], capture_output=True, text=True,
                                     check=True).stdout
                times[f"serial -j {jobs}"].append(time.perf_counter() - t)
                results[f"serial -j {jobs}"] = out.splitlines()
                print(f"  serial -j {jobs}: {times[f'serial -j {jobs}'][-1]:.2f} s", flush=True)
            for name, chunks in (("Dask, 1 run a task", runs), ("Dask, chunked", None)):
                t = time.perf_counter()
                lines = sweep(args.suite, cluster.scheduler_address, tenon, progress=False, chunks=chunks)
                times[name].append(time.perf_counter() - t)
                results[name] = lines
                print(f"  {name}: {times[name][-1]:.2f} s", flush=True)
    reference = stable(results["serial -j 1"])
    print(f"{runs} runs, {args.rounds} rounds, median wall time:")
    for name, ts in times.items():
        m = statistics.median(ts)
        print(f"  {name:20s} {m:7.2f} s  {runs / m:6.1f} runs/s  same lines: {stable(results[name]) == reference}"
              f"  (rounds: {', '.join(f'{x:.2f}' for x in ts)})")


if __name__ == "__main__":
    main()
