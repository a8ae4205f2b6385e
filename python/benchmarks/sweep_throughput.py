"""The Dask sweep's throughput against the serial run (benchmarks/README.md,
"Ecosystem"): a suite through `tenon bench -j 1` and through
`python3 -m tenon.sweep` on a local cluster of two worker processes on the
loopback interface; the wall times, and whether the lines agree.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/sweep_throughput.py benchmarks/suites/ecosystem-100.yaml
"""

import json
import subprocess
import sys
import time


def stable(text):
    out = []
    for line in text.splitlines():
        d = json.loads(line)
        d.pop("time_ms", None)
        d.pop("rss_kb", None)
        out.append(d)
    return out


def main():
    from distributed import LocalCluster

    from tenon.sweep import default_tenon

    suite = sys.argv[1]
    tenon = default_tenon()
    t = time.perf_counter()
    serial = subprocess.run([tenon, "bench", suite], capture_output=True, text=True, check=True).stdout
    serial_s = time.perf_counter() - t
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        t = time.perf_counter()
        swept = subprocess.run([sys.executable, "-m", "tenon.sweep", suite, "--scheduler", cluster.scheduler_address],
                               capture_output=True, text=True, check=True).stdout
        sweep_s = time.perf_counter() - t
    runs = len(serial.splitlines())
    print(f"{runs} runs: serial {serial_s:.1f} s ({runs / serial_s:.1f} runs/s), "
          f"Dask 2 workers {sweep_s:.1f} s ({runs / sweep_s:.1f} runs/s), "
          f"same lines: {stable(serial) == stable(swept)}")


if __name__ == "__main__":
    main()
