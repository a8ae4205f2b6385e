"""`tenon generate`, `tenon bench` and `python3 -m tenon.sweep` on a local
Dask cluster of two worker processes on the loopback interface."""

import json
import re
import subprocess
import sys

import pytest

from conftest import ROOT, cli_path

FAMILIES = ["plates-and-pegs", "staples", "bolts", "mixed", "symmetric", "pigeonholes", "clutter"]


def generate(cli, family, seed, size, out):
    code, stdout, stderr = cli("generate", family, "--seed", seed, "--size", size, "-o", out, check_json=False)
    assert code == 0, stderr
    return out.read_bytes()


def boxes_of(stl_text):
    """Per solid of an ASCII STL: its axis-aligned box."""
    boxes = {}
    for name, body in re.findall(r"^solid (\S+)\n(.*?)^endsolid \1$", stl_text, re.M | re.S):
        points = [tuple(map(float, v)) for v in re.findall(r"vertex (\S+) (\S+) (\S+)", body)]
        boxes[name] = ([min(p[i] for p in points) for i in range(3)], [max(p[i] for p in points) for i in range(3)])
    return boxes


@pytest.mark.parametrize("family", FAMILIES)
def test_generated_workspaces_are_valid_deterministic_and_apart(cli, family, tmp_path):
    a = generate(cli, family, 11, 4, tmp_path / "a.yaml")
    b = generate(cli, family, 11, 4, tmp_path / "b.yaml")
    c = generate(cli, family, 12, 4, tmp_path / "c.yaml")
    assert a == b
    assert a != c or family in ("symmetric", "pigeonholes")  # these two vary only in one diameter
    code, _, stderr = cli("validate", tmp_path / "a.yaml", check_json=False)
    assert code == 0, stderr
    # No part starts inside another: the parts' boxes on the bench overlap
    # by no more than touching (the plate's box holds its own holes only).
    code, _, stderr = cli("export", tmp_path / "a.yaml", "--after", 0, "-o", tmp_path / "a.stl", check_json=False)
    assert code == 0, stderr
    boxes = boxes_of((tmp_path / "a.stl").read_text())
    assert len(boxes) >= 5 if family != "pigeonholes" else len(boxes) == 5
    names = sorted(boxes)
    for i, p in enumerate(names):
        for q in names[i + 1:]:
            (lo1, hi1), (lo2, hi2) = boxes[p], boxes[q]
            overlap = [min(hi1[k], hi2[k]) - max(lo1[k], lo2[k]) for k in range(3)]
            assert min(overlap) <= 1e-6, (family, p, q, overlap)


def test_generated_families_plan_as_designed(cli, tmp_path):
    for family in FAMILIES:
        generate(cli, family, 3, 3, tmp_path / f"{family}.yaml")
        code, out, _ = cli("plan", tmp_path / f"{family}.yaml", "--json", "--answers", "no")
        expected = "infeasible" if family == "pigeonholes" else "planned"
        assert out["status"] == expected, (family, out.get("explanation"))


def test_generate_bad_input(cli, tmp_path):
    code, _, stderr = cli("generate", "teapots", "--seed", 1, check_json=False)
    assert code == 2 and "unknown family `teapots`" in stderr
    code, _, stderr = cli("generate", "staples", "--seed", 1, "--size", -3, check_json=False)
    assert code == 2 and "size -3" in stderr
    code, _, stderr = cli("generate", "staples", "--seed", 1, "-o", tmp_path / "no" / "x.yaml", check_json=False)
    assert code == 2 and "cannot write" in stderr


SUITE = """suite: small
commands: [plan, access, commands]
runs:
  - {family: plates-and-pegs, sizes: [2, 3], seeds: [1, 2]}
  - {family: staples, sizes: 2, seeds: {from: 5, count: 2}}
  - {family: pigeonholes, sizes: [2], seeds: [1, 2]}
  - {family: clutter, sizes: [3], seeds: [4]}
"""

VARYING = ("time_ms", "rss_kb")


def stable(lines):
    out = []
    for line in lines:
        d = json.loads(line)
        for k in VARYING:
            d.pop(k, None)
        out.append(d)
    return out


def test_bench_jobs_agree_and_plots(cli, tmp_path):
    suite = tmp_path / "suite.yaml"
    suite.write_text(SUITE)
    p1 = subprocess.run([str(cli_path()), "bench", str(suite), "-o", str(tmp_path / "one.jsonl")],
                        capture_output=True, text=True, timeout=600)
    p2 = subprocess.run([str(cli_path()), "bench", str(suite), "--jobs", "2", "-o", str(tmp_path / "two.jsonl")],
                        capture_output=True, text=True, timeout=600)
    assert p1.returncode == 0 and p2.returncode == 0, (p1.stderr, p2.stderr)
    one = (tmp_path / "one.jsonl").read_text().splitlines()
    two = (tmp_path / "two.jsonl").read_text().splitlines()
    assert len(one) == 9  # 2 sizes x 2 seeds, 2 seeds, 2 seeds, 1
    assert stable(one) == stable(two)
    runs = stable(one)
    assert [r["index"] for r in runs] == list(range(9))
    assert [r["status"] for r in runs if r["family"] == "pigeonholes"] == ["infeasible", "infeasible"]
    assert all(r["status"] == "planned" and r["access"] == "accessible" and r["commands"] == "refined"
               for r in runs if r["family"] != "pigeonholes")
    assert all(json.loads(l)["rss_kb"] > 0 and json.loads(l)["time_ms"]["plan"] >= 0 for l in one)
    # The progress bar: count, rate and time left, on stderr.
    assert re.search(r"\[#+\] 9/9 +[0-9.]+ runs/s +\d+ s left", p2.stderr), p2.stderr[-300:]
    # The summary on stdout, one row per family and size.
    assert re.search(r"^pigeonholes +2 +2 +0 +2 ", p1.stdout, re.M), p1.stdout
    for name in ("time", "success", "conflicts"):
        assert (tmp_path / f"one.{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert b"<svg" in (tmp_path / f"one.{name}.svg").read_bytes()[:2000]
    # One run alone gives its line of the whole.
    code, line, _ = cli("bench", suite, "--run", 3, check_json=False)
    assert code == 0 and stable([line.strip()]) == [runs[3]]


@pytest.mark.parametrize("text,message", [
    ("runs:\n  - {family: teapots, sizes: [2], seeds: [1]}\n", "2:14: unknown family `teapots`"),
    ("runs:\n  - {family: staples, sizes: [2, -1], seeds: [1]}\n", "2:34: size -1: must be 1 to 200"),
    ("runs:\n  - {family: staples, sizes: [2]}\n", "a run needs seeds"),
    ("runs: [\n", "not valid YAML"),
    ("suite: x\n", "runs: expected a list"),
    ("commands: [plan, fly]\nruns:\n  - {family: staples, seeds: [1]}\n", "1:18: unknown command `fly`"),
])
def test_bench_bad_suites(cli, tmp_path, text, message):
    suite = tmp_path / "bad.yaml"
    suite.write_text(text)
    code, _, stderr = cli("bench", suite, "-o", tmp_path / "r.jsonl", check_json=False)
    assert code == 2, stderr
    assert message in stderr and str(suite) in stderr, stderr
    assert not (tmp_path / "r.jsonl").exists()


def test_bench_unwritable_output(cli, tmp_path):
    suite = tmp_path / "suite.yaml"
    suite.write_text(SUITE)
    code, _, stderr = cli("bench", suite, "-o", tmp_path / "no" / "r.jsonl", check_json=False)
    assert code == 2 and "cannot write" in stderr


def test_sweep_on_a_local_dask_cluster_matches_the_serial_run(cli, tmp_path):
    from distributed import LocalCluster

    suite = tmp_path / "suite.yaml"
    suite.write_text(SUITE)
    code, serial, stderr = cli("bench", suite, check_json=False)
    assert code == 0, stderr
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None, protocol="tcp") as cluster:
        p = subprocess.run([sys.executable, "-m", "tenon.sweep", str(suite), "--scheduler", cluster.scheduler_address,
                            "-o", str(tmp_path / "sweep.jsonl"), "--tenon", str(cli_path())],
                           capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, p.stderr
        workers = len(cluster.scheduler_info["workers"])
    assert workers == 2
    assert stable((tmp_path / "sweep.jsonl").read_text().splitlines()) == stable(serial.splitlines())


def test_a_chunk_of_runs_gives_those_lines_of_the_whole(cli, tmp_path):
    suite = tmp_path / "suite.yaml"
    suite.write_text(SUITE)
    code, serial, stderr = cli("bench", suite, check_json=False)
    assert code == 0, stderr
    whole = stable(serial.splitlines())
    code, out, stderr = cli("bench", suite, "--run", 2, "--count", 4, "-j", 2, check_json=False)
    assert code == 0, stderr
    assert stable(out.splitlines()) == whole[2:6]
    # A chunk past the end stops at the last run.
    code, out, stderr = cli("bench", suite, "--run", 7, "--count", 5, check_json=False)
    assert code == 0 and stable(out.splitlines()) == whole[7:], stderr
    code, _, stderr = cli("bench", suite, "--run", 9, "--count", 2, check_json=False)
    assert code == 2 and "the suite has 9 runs" in stderr
    code, _, stderr = cli("bench", suite, "--run", 0, "--count", 0, check_json=False)
    assert code == 2 and "--count" in stderr


def test_sweep_chunks_cover_the_runs_once_in_order():
    from tenon.sweep import chunks_of

    for runs in (1, 2, 9, 100, 1000):
        for threads in (1, 2, 8):
            for chunks in (None, 1, 5):
                cut = chunks_of(runs, threads, chunks)
                assert [i for start, count in cut for i in range(start, start + count)] == list(range(runs))
                assert all(1 <= count <= 64 for _, count in cut)
                wanted = chunks or 3 * threads
                assert len(cut) <= max(wanted, -(-runs // 64)), (runs, threads, chunks, cut)
    assert chunks_of(100, 2) == [(i, 17) for i in range(0, 85, 17)] + [(85, 15)]
    assert chunks_of(0, 2) == []


def test_sweep_in_chunks_on_a_local_dask_cluster_matches_the_serial_run(cli, tmp_path):
    from distributed import LocalCluster

    suite = tmp_path / "suite.yaml"
    suite.write_text(SUITE)
    code, serial, stderr = cli("bench", suite, check_json=False)
    assert code == 0, stderr
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None, protocol="tcp") as cluster:
        for chunks in ("2", "4"):
            out = tmp_path / f"sweep-{chunks}.jsonl"
            p = subprocess.run([sys.executable, "-m", "tenon.sweep", str(suite), "--scheduler", cluster.scheduler_address,
                                "-o", str(out), "--tenon", str(cli_path()), "--chunks", chunks],
                               capture_output=True, text=True, timeout=600)
            assert p.returncode == 0, p.stderr
            assert stable(out.read_text().splitlines()) == stable(serial.splitlines())
    p = subprocess.run([sys.executable, "-m", "tenon.sweep", str(suite), "--scheduler", "tcp://127.0.0.1:1",
                        "--chunks", "0"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and "--chunks 0" in p.stderr


def test_bench_plots_from_an_install_prefix(tmp_path):
    # `cmake --install` of this build into a fresh prefix: the installed
    # command finds the installed package for its plots (not the build
    # tree's, which -v would name), and draws them.
    build = cli_path().resolve().parents[1]
    prefix = tmp_path / "prefix"
    p = subprocess.run(["cmake", "--install", str(build), "--prefix", str(prefix)], capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stderr
    installed = prefix / "bin" / "tenon"
    package = next(prefix.glob("lib*/python3/dist-packages/tenon/plots.py"))
    suite = tmp_path / "suite.yaml"
    suite.write_text("runs:\n  - {family: plates-and-pegs, sizes: [2], seeds: [1, 2]}\n")
    p = subprocess.run([str(installed), "bench", str(suite), "-o", str(tmp_path / "r.jsonl"), "-v"],
                       capture_output=True, text=True, timeout=600, env={"PATH": "/usr/bin:/bin"})
    assert p.returncode == 0, p.stderr
    assert f"plots by {package}" in p.stderr, p.stderr
    assert "were not drawn" not in p.stderr
    for name in ("time", "success", "conflicts"):
        assert (tmp_path / f"r.{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("seed,size", [(1, 1), (3, 2), (7, 4), (12, 6)])
def test_bolts_come_with_nuts_that_thread_onto_them(cli, tmp_path, seed, size):
    path = tmp_path / "bolts.yaml"
    generate(cli, "bolts", seed, size, path)
    code, _, stderr = cli("validate", path, "--strict", check_json=False)
    assert code == 0, stderr
    code, plan, stderr = cli("plan", path, "--json", "--answers", "no")
    assert code == 0 and plan["status"] == "planned", (stderr, plan.get("explanation"))
    goals = {g["instruction"]: g for g in plan["goals"]}
    assert len(goals) == 2 * size
    for i in range(1, size + 1):
        # Each bolt into a tapped hole by its lower thread, each nut onto its
        # own bolt's upper thread: the widths admit nothing else.
        into = goals[f"thread plate with bolt-{i}"]["mating"]
        assert len(into) == 1 and into[0][0].startswith("plate.t") and into[0][1] == f"bolt-{i}.t1", into
        assert goals[f"thread nut-{i} with bolt-{i}"]["mating"] == [[f"nut-{i}.t1", f"bolt-{i}.t2"]]
    code, commands, stderr = cli("plan", path, "--commands", "--json", "--answers", "no")
    assert code == 0, stderr
    assert [s["task"] for s in commands["steps"]] == plan["sequence"]
    # Where they end: each bolt 8 mm down its tapped hole (the plate's top is
    # z = 10), its nut on its axis, threaded over its top 5 mm, 2 mm clear
    # of the plate.
    code, _, stderr = cli("export", path, "--after", 2 * size, "-o", tmp_path / "end.stl", check_json=False)
    assert code == 0, stderr
    boxes = boxes_of((tmp_path / "end.stl").read_text())
    for i in range(1, size + 1):
        nut, bolt = boxes[f"nut-{i}"], boxes[f"bolt-{i}"]
        assert nut[0][2] == pytest.approx(12, abs=1e-6) and nut[1][2] == pytest.approx(17, abs=1e-6), nut
        assert bolt[0][2] == pytest.approx(2, abs=1e-6) and bolt[1][2] == pytest.approx(17, abs=1e-6), bolt
        for k in (0, 1):
            assert (nut[0][k] + nut[1][k]) / 2 == pytest.approx((bolt[0][k] + bolt[1][k]) / 2, abs=1e-6)
