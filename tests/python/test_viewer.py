"""`tenon view` in headless Chromium: the page loads with no console error,
and a screenshot at the page's fixed camera has the expected colours at the
expected places; `tenon export` writes what CAD tools read."""

import io
import json
import pathlib
import re
import struct
import subprocess

import pytest
from PIL import Image

from browser import Page

ROOT = pathlib.Path(__file__).resolve().parents[2]


def hexrgb(value):
    return ((value >> 16) & 255, (value >> 8) & 255, value & 255)


def near(pixel, rgb, tolerance=40):
    return all(abs(int(a) - int(b)) <= tolerance for a, b in zip(pixel[:3], rgb))


def page_data(path):
    text = pathlib.Path(path).read_text()
    return json.loads(re.search(r'<script type="application/json" id="tenon-data">(.*?)</script>', text, re.S)
                      .group(1).replace("<\\/", "</"))


@pytest.fixture(scope="module")
def browser():
    page = Page(800, 600)
    yield page
    page.close()


def view(cli, tmp_path, example, name):
    out = tmp_path / name
    code, stdout, stderr = cli("view", example, "-o", out, check_json=False)
    assert code == 0, stderr
    assert stdout == ""
    return out


def test_the_page_is_self_contained(cli, examples, tmp_path):
    out = view(cli, tmp_path, examples / "torras.yaml", "t.html")
    text = out.read_text()
    # three.js is inlined: no script, stylesheet or image is fetched.
    assert "REVISION" in text and "WebGLRenderer" in text
    assert not re.search(r'<script[^>]+src=|<link[^>]+href=|https?://[^"\s]*\.js', text.split("</head>")[1])
    data = page_data(out)
    # The plate and its three double-inserts, each mating two pairs.
    assert [p["name"] for p in data["parts"]] == ["part-h", "part-i", "part-j", "part-k"]
    assert len(data["steps"]) == 4
    assert all(len(s["mating"]) == 2 and s["label"].split(". ")[1].startswith("double-insert") for s in data["steps"][1:])


def test_huber_step_1_shows_the_highlighted_hole(cli, examples, tmp_path, browser):
    out = view(cli, tmp_path, examples / "huber.yaml", "h.html")
    browser.open(out.as_uri() + "#step=1&still", ready="window.tenonView && window.tenonView.ready")
    browser.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    colors = browser.evaluate("window.tenonView.colors")
    label = browser.evaluate("document.getElementById('label').textContent")
    assert label == "1. fit part-b into part-a"
    assert "part-b.b1 -> part-a.a3" in browser.evaluate("document.getElementById('info').textContent")
    hole = browser.evaluate("window.tenonView.project('part-a.a3')")
    other = browser.evaluate("window.tenonView.project('part-d')")  # a part this step leaves alone
    image = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    assert image.size == (800, 600)
    x, y = round(hole["x"]), round(hole["y"])
    assert 0 <= x < 800 and 120 <= y < 600, hole
    assert near(image.getpixel((x, y)), hexrgb(colors["receiving"]), 10), image.getpixel((x, y))
    # The part left alone has its own colour, not a highlight, nor the background.
    px = image.getpixel((round(other["x"]), round(other["y"])))
    assert not near(px, hexrgb(colors["receiving"]), 60) and not near(px, hexrgb(colors["background"]), 8), px
    # A corner below the panel is background.
    assert near(image.getpixel((4, 596)), hexrgb(colors["background"]), 4)
    # The receiving colour is somewhere only while the step is shown: at the
    # bench (step 0) no feature is highlighted.
    browser.evaluate("window.tenonView.setStep(0)")
    image0 = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    assert not near(image0.getpixel((x, y)), hexrgb(colors["receiving"]), 10)
    assert browser.errors == []


def test_a_blocked_feature_is_red_with_its_blocker(cli, tmp_path, browser):
    out = view(cli, tmp_path, ROOT / "tests/data/view/blocked.yaml", "b.html")
    data = page_data(out)
    assert data["steps"][0]["blocked"] == [{"feature": "block.h2", "by": ["peg-1"]}]
    assert data["steps"][1]["blocked"] == []
    browser.open(out.as_uri() + "#step=0&still", ready="window.tenonView && window.tenonView.ready")
    browser.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    colors = browser.evaluate("window.tenonView.colors")
    assert "blocked: block.h2 by peg-1" in browser.evaluate("document.getElementById('info').textContent")
    image = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    h1 = browser.evaluate("window.tenonView.project('block.h1')")
    px = image.getpixel((round(h1["x"]), round(h1["y"])))
    assert not near(px, hexrgb(colors["blocked"]), 40), px  # h1 is free
    # The red of h2 shows somewhere (its mouth may be under the blocker).
    reds = sum(1 for p in image.getdata() if near(p, hexrgb(colors["blocked"]), 10))
    assert reds > 50, reds
    # The blocker is tinted: lit, its pixel keeps the tint's proportions
    # (green and blue to red), not those of its own colour.
    peg = browser.evaluate("window.tenonView.project('peg-1')")
    r, g, b = image.getpixel((round(peg["x"]), round(peg["y"])))
    tint, own = hexrgb(colors["blocker"]), hexrgb(colors["parts"][1])
    assert abs(g / r - tint[1] / tint[0]) < 0.06 and abs(b / r - tint[2] / tint[0]) < 0.06, (r, g, b)
    assert abs(g / r - own[1] / own[0]) > 0.1, (r, g, b)
    assert browser.errors == []


def test_every_example_loads_without_error(cli, examples, tmp_path, browser):
    for name in ("torras.yaml", "arbib.yaml", "peg-in-block.yaml"):
        out = view(cli, tmp_path, examples / name, name + ".html")
        browser.open(out.as_uri(), ready="window.tenonView && window.tenonView.ready")
        steps = len(page_data(out)["steps"])
        for k in range(steps):  # the slider's every position
            browser.evaluate(f"window.tenonView.setStep({k})")
            assert browser.evaluate("document.getElementById('stepno').textContent") == f"{k} / {steps - 1}"
    assert browser.errors == []


def test_view_is_deterministic(cli, examples, tmp_path):
    a = view(cli, tmp_path, examples / "huber.yaml", "a.html").read_bytes()
    b = view(cli, tmp_path, examples / "huber.yaml", "b.html").read_bytes()
    assert a == b


# --- export -----------------------------------------------------------------

def read_glb(path):
    data = pathlib.Path(path).read_bytes()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert (magic, version, length) == (0x46546C67, 2, len(data))
    json_length, json_type = struct.unpack_from("<II", data, 12)
    assert json_type == 0x4E4F534A
    gltf = json.loads(data[20:20 + json_length])
    bin_length, bin_type = struct.unpack_from("<II", data, 20 + json_length)
    assert bin_type == 0x004E4942
    return gltf, data[28 + json_length:28 + json_length + bin_length]


def test_export_glb_stl_off_agree(cli, examples, tmp_path):
    for ext in ("glb", "stl", "off"):
        code, _, stderr = cli("export", examples / "huber.yaml", "--after", 1, "-o", tmp_path / f"s.{ext}", check_json=False)
        assert code == 0, stderr
    gltf, binary = read_glb(tmp_path / "s.glb")
    # After step 1 of Huber's plan the subassembly is part-a with part-b in it.
    assert [n["name"] for n in gltf["nodes"][1:]] == ["part-a", "part-b"]
    vertices = sum(gltf["accessors"][m["primitives"][0]["attributes"]["POSITION"]]["count"] for m in gltf["meshes"])
    triangles = sum(gltf["accessors"][m["primitives"][0]["indices"]]["count"] for m in gltf["meshes"]) // 3
    stl = (tmp_path / "s.stl").read_text()
    assert re.findall(r"^solid (\S+)", stl, re.M) == ["part-a", "part-b"]
    assert stl.count("facet normal") == triangles
    off = (tmp_path / "s.off").read_text().split("\n")
    assert off[0] == "OFF" and off[1] == f"{vertices} {triangles} 0"
    # The vertices are at their poses: the OFF's box is the glTF accessors' box.
    points = [tuple(map(float, line.split())) for line in off[2:2 + vertices]]
    lo = [min(p[i] for p in points) for i in range(3)]
    hi = [max(p[i] for p in points) for i in range(3)]
    glo = [min(gltf["accessors"][m["primitives"][0]["attributes"]["POSITION"]]["min"][i] for m in gltf["meshes"]) for i in range(3)]
    ghi = [max(gltf["accessors"][m["primitives"][0]["attributes"]["POSITION"]]["max"][i] for m in gltf["meshes"]) for i in range(3)]
    assert lo == pytest.approx(glo, abs=1e-5) and hi == pytest.approx(ghi, abs=1e-5)
    assert len(binary) >= vertices * 12 + triangles * 12
    # After 0 steps: every part where it starts.
    code, _, _ = cli("export", examples / "huber.yaml", "--after", 0, "-o", tmp_path / "all.stl", check_json=False)
    assert code == 0
    assert len(re.findall(r"^solid ", (tmp_path / "all.stl").read_text(), re.M)) == 4


def test_export_bad_input_exits_2_and_writes_nothing(cli, examples, tmp_path):
    code, _, stderr = cli("export", examples / "huber.yaml", "--after", 1, "-o", tmp_path / "s.obj", check_json=False)
    assert code == 2 and "unknown export format" in stderr
    assert not (tmp_path / "s.obj").exists()
    code, _, stderr = cli("export", examples / "huber.yaml", "--after", 1, "-o", tmp_path / "no" / "s.stl", check_json=False)
    assert code == 2 and "cannot write" in stderr
    code, _, stderr = cli("export", examples / "huber.yaml", "--after", 9, "-o", tmp_path / "s.stl", check_json=False)
    assert code == 2 and "--after 9" in stderr
    assert not (tmp_path / "s.stl").exists()
    code, _, stderr = cli("view", examples / "huber.yaml", "-o", tmp_path, check_json=False)
    assert code == 2 and "cannot write" in stderr
    assert list(tmp_path.iterdir()) == []


# --- the freedom left (issue 13: an arrow per free translation, an arc per
# free rotation, at the moving part) ----------------------------------------

def commands_freedom(cli, path):
    """Per step of `tenon plan --commands --json`: the moving part, its dof
    and the kinds of its free motions (the command's own words)."""
    code, out, stderr = cli("plan", path, "--commands", "--json")
    assert code == 0, stderr
    return [(s["moving"], s["dof"], [m.split(" ")[0] for m in s["free_motions"]]) for s in out["steps"]]


def world_matrix(column_major):
    return [[column_major[c * 4 + r] for c in range(4)] for r in range(4)]


def apply(m, p, w=1.0):
    return [sum(m[r][c] * (p[c] if c < 3 else w) for c in range(4)) for r in range(3)]


def distance_to_line(p, point, direction):
    d = [p[i] - point[i] for i in range(3)]
    along = sum(d[i] * direction[i] for i in range(3))
    return sum((d[i] - along * direction[i]) ** 2 for i in range(3)) ** 0.5


def count_near(image, rgb, tolerance):
    return sum(1 for p in image.getdata() if near(p, rgb, tolerance))


@pytest.mark.parametrize("workspace", ["examples/huber.yaml", "generated-bolts"])
def test_the_freedom_left_is_an_arc_about_the_axis_at_the_moving_part(cli, tmp_path, browser, workspace):
    if workspace == "generated-bolts":
        path = tmp_path / "bolts.yaml"
        code, _, stderr = cli("generate", "bolts", "--seed", 3, "--size", 2, "-o", path, check_json=False)
        assert code == 0, stderr
    else:
        path = ROOT / workspace
    out = view(cli, tmp_path, path, "f.html")
    data = page_data(out)
    names = [p["name"] for p in data["parts"]]
    expected = commands_freedom(cli, path)
    # The page's freedom is the commands' for every step: the same part, dof
    # and kinds (each step of a fit or a threading keeps the turn about its
    # axis).
    for step, (moving, dof, kinds) in zip(data["steps"][1:], expected):
        assert step["freedom"]["part"] == moving
        assert step["freedom"]["dof"] == dof == len(step["freedom"]["motions"])
        assert [m["kind"] for m in step["freedom"]["motions"]] == kinds
    assert "freedom" not in data["steps"][0]
    assert expected[0][2] == ["rotation"]

    browser.open(out.as_uri() + "#step=1&still", ready="window.tenonView && window.tenonView.ready")
    browser.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    colors = browser.evaluate("window.tenonView.colors")
    magenta = hexrgb(colors["freedom"])
    assert "freedom left to " + expected[0][0] + ": rotation about" in browser.evaluate(
        "document.getElementById('info').textContent")
    drawn = browser.evaluate("window.tenonView.freedom()")
    assert [d["kind"] for d in drawn] == ["rotation"] and drawn[0]["part"] == expected[0][0]
    # Where it is drawn: on a circle about the motion's axis, which is the
    # step's receiving feature's axis in the world where the part is now
    # drawn (its step pose, moved back along the approach by #still).
    step = data["steps"][1]
    part = names.index(step["freedom"]["part"])
    motion = step["freedom"]["motions"][0]
    m = world_matrix(step["poses"][part])
    if step["freedom"]["part"] in step["moving"]:
        back = [step["approach"]["direction"][i] * step["approach"]["distance"] for i in range(3)]
        for i in range(3):
            m[i][3] += back[i]
    axis_point = apply(m, motion["point"])
    axis = apply(m, motion["direction"], 0.0)
    assert abs(abs(axis[2]) - 1) < 1e-6  # (0, 0, 1) in the world, as the commands say
    radii = [distance_to_line(p, axis_point, axis) for p in drawn[0]["at"]]
    assert max(radii) - min(radii) < 1e-6 * max(radii) and min(radii) > 0, radii
    box = data["parts"][part]["box"]
    half_width = max(box[1][0] - box[0][0], box[1][1] - box[0][1]) / 2
    assert min(radii) >= 0.5 * half_width, (radii, half_width)  # around the part, not inside its axis
    # And it is there in the picture, in the freedom colour (drawn on top),
    # where nothing else is magenta: at step 0 neither those points nor
    # anything else is.
    image = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    points = [browser.evaluate(f"window.tenonView.projectPoint({json.dumps(p)})") for p in drawn[0]["at"]]
    hits = [near(image.getpixel((round(q["x"]), round(q["y"]))), magenta, 60) for q in points]
    assert sum(hits) >= 2, (points, [image.getpixel((round(q["x"]), round(q["y"]))) for q in points])
    assert count_near(image, magenta, 30) > 30
    browser.evaluate("window.tenonView.setStep(0)")
    image0 = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    assert count_near(image0, magenta, 30) == 0
    assert browser.errors == []


def test_a_free_translation_is_an_arrow_along_it(cli, examples, tmp_path, browser):
    # A plan's steps leave at most the turn about the axis (section 4.7's
    # relations), so the arrow is tested on the page's own drawing: a
    # translation added to step 1's freedom before the step is drawn.
    out = view(cli, tmp_path, examples / "torras.yaml", "a.html")
    browser.open(out.as_uri() + "#step=1&still", ready="window.tenonView && window.tenonView.ready")
    colors = browser.evaluate("window.tenonView.colors")
    magenta = hexrgb(colors["freedom"])
    assert browser.evaluate("window.tenonView.freedom()") == []  # a double-insert leaves nothing free
    image0 = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    assert count_near(image0, magenta, 30) == 0
    browser.evaluate("window.tenonView.data.steps[1].freedom.motions.push("
                     "{kind: 'translation', direction: [1, 0, 0], description: 'translation along (1, 0, 0)'});"
                     "window.tenonView.setStep(1)")
    browser.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    drawn = browser.evaluate("window.tenonView.freedom()")
    assert [d["kind"] for d in drawn] == ["translation"]
    shaft, head = drawn[0]["at"]
    # Along the direction (the part's x axis where the part is drawn).
    step = browser.evaluate("window.tenonView.data.steps[1]")
    names = browser.evaluate("window.tenonView.data.parts.map(p => p.name)")
    m = world_matrix(step["poses"][names.index(step["freedom"]["part"])])
    along = [head[i] - shaft[i] for i in range(3)]
    x_axis = apply(m, [1, 0, 0], 0.0)
    norm = sum(a * a for a in along) ** 0.5
    assert norm > 0 and sum(along[i] * x_axis[i] for i in range(3)) / norm > 1 - 1e-6
    image = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    for p in (shaft, head):
        q = browser.evaluate(f"window.tenonView.projectPoint({json.dumps(p)})")
        assert near(image.getpixel((round(q["x"]), round(q["y"]))), magenta, 60), (q, image.getpixel((round(q["x"]), round(q["y"]))))
    assert "translation along (1, 0, 0)" in browser.evaluate("document.getElementById('info').textContent")
    assert browser.errors == []
