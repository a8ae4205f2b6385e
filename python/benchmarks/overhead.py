"""The Python call overhead of tenon.plan on Torras (benchmarks/README.md,
"Ecosystem"): the same plan, in the same process, called from Python
(arguments in, the result converted to dicts and lists) and looped in C++.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/overhead.py [examples/torras.yaml]
"""

import statistics
import sys
import time

import tenon
from tenon import _tenon

path = sys.argv[1] if len(sys.argv) > 1 else "examples/torras.yaml"
ws = tenon.load(path)
count = 300
for _ in range(50):  # warm up
    tenon.plan(ws)
py_times, cpp_times = [], []
for _ in range(7):  # interleaved rounds, the median of each
    start = time.perf_counter()
    for _ in range(count):
        tenon.plan(ws)
    py_times.append((time.perf_counter() - start) / count)
    cpp_times.append(_tenon.time_plan_in_cpp(ws._handle, tenon._plan_args(None, "fast", True, 0, False), count)[0])
py, cpp = statistics.median(py_times), statistics.median(cpp_times)
print(f"{path}: tenon.plan {py * 1e6:.1f} us, the C++ call {cpp * 1e6:.1f} us, overhead {100 * (py / cpp - 1):+.1f}%")
