"""The Python module against the command, a problem built in Python, errors
with their locations, and no leak over 10,000 calls."""

import gc
import math
import resource
import tracemalloc

import numpy as np
import pytest

import tenon

PAPER = ["torras.yaml", "huber.yaml", "arbib.yaml"]


@pytest.mark.parametrize("name", PAPER)
def test_plan_matches_the_command(cli, examples, name):
    code, expected, _ = cli("plan", examples / name, "--json")
    got = tenon.plan(tenon.load(examples / name))
    assert code == 0
    assert got.status == expected["status"] == "planned"
    assert got.sequence == expected["sequence"]
    assert len(got.goals) == len(expected["goals"])
    for g, e in zip(got.goals, expected["goals"]):
        assert g.task == e["task"]
        assert g.instruction == e["instruction"]
        assert g.operation == e["operation"]
        assert [list(m) for m in g.mating] == e["mating"]
        assert g.confidence == pytest.approx(e["confidence"])
        assert g.alternatives == e["alternatives"]
    assert [(q["text"], q["answer"], q["by"]) for q in got.questions] == \
        [(q["text"], q["answer"], q["by"]) for q in expected["questions"]]
    for key in ("steps", "backtracks", "conflicts", "orders_tried"):
        assert got.search[key] == expected["search"][key]


@pytest.mark.parametrize("name", PAPER)
def test_commands_match_the_command(cli, examples, name):
    code, expected, _ = cli("plan", examples / name, "--json", "--commands")
    ws = tenon.load(examples / name)
    if "steps" in expected:
        assert tenon.commands(ws) == expected["steps"]
    else:
        assert code == 1
        with pytest.raises(RuntimeError, match="."):
            tenon.commands(ws)


@pytest.mark.parametrize("name,after,feature", [
    ("huber.yaml", 1, "part-a.a4"), ("huber.yaml", 0, "part-a.a3"), ("huber.yaml", 2, "part-a.a4"),
    ("torras.yaml", 1, "part-h.h1"), ("torras.yaml", 2, "part-h.h5"), ("arbib.yaml", 1, "part-e.e1"),
    ("arbib.yaml", 2, "part-e.e3")])
def test_access_matches_the_command(cli, examples, name, after, feature):
    ws = tenon.load(examples / name)
    code, expected, _ = cli("access", examples / name, "--after", after, "--feature", feature, "--json")
    got = tenon.access(ws, after=after, feature=feature)
    assert code == 0
    assert got.status == expected["status"]
    assert got.accessible == expected["accessible"]
    assert got.blocked_by == expected["blocked_by"]


def test_solve_matches_the_command(cli, examples):
    code, expected, _ = cli("solve", examples / "peg-in-block.yaml", "--json")
    got = tenon.solve(tenon.load(examples / "peg-in-block.yaml"))
    assert code == 0
    assert got.status == expected["status"] == "solved"
    assert got.dof == expected["dof"]
    assert got.free_motions == expected["free_motions"]
    assert got.redundant == expected["redundant"]
    for name, p in expected["poses"].items():
        pose = got.poses[name]
        assert pose.matrix.shape == (4, 4) and pose.quaternion.shape == (4,)
        np.testing.assert_allclose(pose.matrix, np.array(p["matrix"]), atol=1e-9)
        np.testing.assert_allclose(pose.position, p["position"], atol=1e-9)
        np.testing.assert_allclose(pose.quaternion, p["rotation"], atol=1e-9)
        # The quaternion and the matrix are one rotation.
        np.testing.assert_allclose(tenon.pose(pose.position, pose.quaternion), pose.matrix, atol=1e-9)


def test_a_problem_built_in_python_solves():
    # A block fixed at the origin with a bore on its top face at (5, -3, 10),
    # a peg started away and tilted: the peg's tip axis must end on the
    # bore's axis, pointing into it, and its collar on the top face.
    p = tenon.Problem()
    block = p.add_body("block", fixed=True)
    start = tenon.pose(position=(40, 25, 30), quaternion=(math.cos(0.3), math.sin(0.3), 0, 0))
    peg = p.add_body("peg", pose=start)
    p.add_relation("opposed", p.axis(peg, (0, 0, -15), (0, 0, -1)), p.axis(block, (5, -3, 10), (0, 0, 1)))
    p.add_relation("against", p.plane(peg, (0, 0, 0), (0, 0, -1)), p.plane(block, (0, 0, 10), (0, 0, 1)))
    assert len(p) == 2
    s = tenon.solve(p)
    assert s.status == "solved"
    m = s.poses["peg"].matrix
    np.testing.assert_allclose(m[:3, 3], [5, -3, 10], atol=1e-6)
    np.testing.assert_allclose(m[:3, 2], [0, 0, 1], atol=1e-6)  # the peg's z stays up: its tip points down the bore
    assert s.dof["peg"] == 1  # it can still turn about the bore's axis
    assert s.dof["block"] == 0
    np.testing.assert_allclose(s.poses["block"].matrix, np.eye(4))


def test_an_inconsistent_problem_names_its_conflict():
    p = tenon.Problem()
    a = p.add_body("a", fixed=True)
    b = p.add_body("b")
    p.add_relation("against", p.plane(b, (0, 0, 0), (0, 0, -1)), p.plane(a, (0, 0, 10), (0, 0, 1)), label="low")
    p.add_relation("against", p.plane(b, (0, 0, 0), (0, 0, -1)), p.plane(a, (0, 0, 20), (0, 0, 1)), label="high")
    s = tenon.solve(p)
    assert s.status == "inconsistent"
    assert s.conflicts == [0, 1]


BAD = """tenon: 1
units: mm
objects:
  block:
    size: [40, 40, -20]
    features:
      top: {type: no-such-type, center: [0, 0, 10], normal: h-axis}
tasks:
  - fit peg into block
"""


def test_errors_carry_every_location():
    with pytest.raises(tenon.InputError) as info:
        tenon.loads(BAD, file="bad.yaml")
    d = info.value.diagnostics
    assert len(d) >= 2, d
    assert all(x.file == "bad.yaml" for x in d)
    lines = BAD.splitlines()
    # Each diagnostic points at a line of the text; the size and the type
    # are among them, at their own lines.
    assert all(1 <= x.line <= len(lines) and x.column >= 1 for x in d), d
    assert 5 in {x.line for x in d} and 7 in {x.line for x in d}, d
    assert isinstance(info.value, ValueError)


def test_errors_match_the_command(cli, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD)
    code, expected, _ = cli("validate", path, "--json")
    assert code == 2
    with pytest.raises(tenon.InputError) as info:
        tenon.load(path)
    assert [(x.file, x.line, x.column, x.message) for x in info.value.diagnostics] == \
        [(e["file"], e["line"], e["column"], e["message"]) for e in expected["errors"]]


def test_bad_calls_raise_input_error_not_a_crash(examples):
    ws = tenon.load(examples / "huber.yaml")
    with pytest.raises(tenon.InputError, match="no object"):
        tenon.access(ws, after=1, feature="nothing.here")
    with pytest.raises(tenon.InputError, match="after"):
        tenon.access(ws, after=99, feature="part-a.a4")
    with pytest.raises(tenon.InputError):
        tenon.plan(ws, search="sideways")
    with pytest.raises(tenon.InputError):
        tenon.plan(ws, answers="maybe")
    with pytest.raises(tenon.InputError):
        tenon.load(examples / "no-such-file.yaml")
    p = tenon.Problem()
    with pytest.raises(tenon.InputError, match="4x4"):
        p.add_body("x", pose=np.eye(3))
    b = p.add_body("b")
    with pytest.raises(tenon.InputError, match="unknown predicate"):
        p.add_relation("glued", p.point(b, (0, 0, 0)), p.point(b, (1, 0, 0)))
    with pytest.raises(tenon.InputError):  # both arguments on one body
        p.add_relation("coincident", p.point(b, (0, 0, 0)), p.point(b, (1, 0, 0)))
    with pytest.raises(tenon.InputError):  # a rotation that is not one
        p.add_body("y", pose=np.diag([2.0, 1, 1, 1]))
    with pytest.raises(TypeError):
        tenon.plan("examples/huber.yaml")


def rss_kb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def test_no_leak_over_10000_calls(examples):
    text = (examples / "torras.yaml").read_text()
    ws = tenon.load(examples / "torras.yaml")

    def one(i):
        k = i % 4
        if k == 0:
            tenon.loads(text)
        elif k == 1:
            assert tenon.plan(ws).status == "planned"
        elif k == 2:
            try:
                tenon.loads(BAD, file="bad.yaml")
            except tenon.InputError:
                pass
        else:
            p = tenon.Problem()
            a = p.add_body("a", fixed=True)
            b = p.add_body("b", pose=tenon.pose((1, 2, 3)))
            p.add_relation("coincident", p.point(b, (0, 0, 0)), p.point(a, (0, 0, 1)))
            assert tenon.solve(p).status == "solved"

    for i in range(1000):  # warm up: caches, allocator pools
        one(i)
    gc.collect()
    tracemalloc.start()
    before_py = tracemalloc.get_traced_memory()[0]
    before_rss = rss_kb()
    for i in range(10000):
        one(i)
    gc.collect()
    after_py = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    after_rss = rss_kb()
    # A leak of one small object per call would be 10,000 objects: more
    # than these bounds (Python heap 256 kB, process 8 MB).
    assert after_py - before_py < 256 * 1024, (before_py, after_py)
    assert after_rss - before_rss < 8 * 1024, (before_rss, after_rss)
