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
