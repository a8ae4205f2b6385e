// The page of `tenon view` (docs/cli.md): reads the scene written by the
// command (the script element #tenon-data) and draws it with three.js
// (https://threejs.org/docs/): the parts as solids at the slider's step,
// the mating features of that step highlighted (the receiving ones yellow,
// the moving ones cyan), the moving parts' approach along the receiving
// feature's axis animated, the grasp's fingers and the approach path,
// features still to be mated that are blocked in red with their blockers
// salmon, and the name of what is under the pointer.
//
// URL options after #, joined by &: step=K opens at step K; still stops the
// approach animation at its start (the moving part drawn back along its
// axis), for pictures and tests. window.tenonView is for tests: ready,
// setStep(k), project(name) (CSS pixels of a feature's centre or a part's
// origin), colors.
(function () {
  "use strict";
  const data = JSON.parse(document.getElementById("tenon-data").textContent);
  const colors = {
    background: 0x20242b,
    fixed: 0x8a8f98,
    parts: [0x4f7fbf, 0xb9854f, 0x6aa56a, 0xa0628e, 0x5fa8a8, 0xc0b050, 0x7a6ac8, 0xc86a6a],
    receiving: 0xffd400,
    moving: 0x00d0ff,
    blocked: 0xff2020,
    blocker: 0xff8c69,
    finger: 0xf0f0f0,
    path: 0xffffff,
  };
  const options = {};
  for (const item of window.location.hash.replace(/^#/, "").split("&")) {
    if (!item) continue;
    const [k, v] = item.split("=");
    options[k] = v === undefined ? true : v;
  }

  const container = document.getElementById("view");
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(colors.background, 1);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.9);
  sun.position.set(0.4, -0.6, 1.0);
  scene.add(sun);

  const Y = new THREE.Vector3(0, 1, 0);
  const unit = (a) => new THREE.Vector3(a[0], a[1], a[2]);
  const byName = {};  // part name -> index

  // --- the parts, each a group moved by its pose ---------------------------
  const parts = data.parts.map((p, i) => {
    byName[p.name] = i;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.Float32BufferAttribute(p.positions, 3));
    geometry.setIndex(p.indices);
    geometry.computeVertexNormals();
    const base = p.fixed ? colors.fixed : colors.parts[i % colors.parts.length];
    const material = new THREE.MeshLambertMaterial({ color: base });
    const mesh = new THREE.Mesh(geometry, material);
    mesh.userData.name = p.name;
    const group = new THREE.Group();
    group.matrixAutoUpdate = false;
    group.add(mesh);
    scene.add(group);
    const features = {};
    for (const f of p.features) features[f.name] = f;
    return { data: p, group, mesh, base, features, markers: [] };
  });

  // A feature as a solid in its part's frame: a hole or internal thread as
  // the cylinder (or box) of its cavity, a shaft as its cylinder, a face as
  // a thin slab, anything else as a small ball.
  function featureGeometry(f, scale) {
    const n = unit(f.normal).normalize();
    let geometry, along;
    const round = !f.rectangular;
    if (f.hollow) {
      const depth = Math.max(f.depth || f.width || 0, scale * 0.02);
      along = -depth / 2;
      geometry = round ? new THREE.CylinderGeometry(f.diameter / 2 * 1.04, f.diameter / 2 * 1.04, depth, 32)
                       : new THREE.BoxGeometry(f.length * 1.04, depth, f.width * 1.04);
    } else if (f.type.indexOf("shaft") >= 0 || f.type === "thread") {
      const h = Math.max(f.height || f.width || 0, scale * 0.02);
      along = -h / 2;
      geometry = new THREE.CylinderGeometry(f.diameter / 2 * 1.04, f.diameter / 2 * 1.04, h, 32);
    } else if (f.type.indexOf("face") >= 0) {
      const t = scale * 0.01;
      along = t / 2;
      geometry = f.diameter > 0 ? new THREE.CylinderGeometry(f.diameter / 2, f.diameter / 2, t, 32)
                                : new THREE.BoxGeometry(f.length || scale * 0.1, t, f.width || scale * 0.1);
    } else {
      along = 0;
      geometry = new THREE.SphereGeometry(Math.max(f.diameter / 2, scale * 0.02), 16, 8);
    }
    const q = new THREE.Quaternion().setFromUnitVectors(Y, n);
    const m = new THREE.Matrix4().compose(unit(f.center).addScaledVector(n, along), q, new THREE.Vector3(1, 1, 1));
    geometry.applyMatrix4(m);
    return geometry;
  }

  // --- the camera: fixed for every step, fitted to all the steps ----------
  const box = new THREE.Box3();
  for (const step of data.steps)
    step.poses.forEach((pose, i) => {
      const b = new THREE.Box3(unit(data.parts[i].box[0]), unit(data.parts[i].box[1]));
      box.union(b.applyMatrix4(new THREE.Matrix4().fromArray(pose)));
    });
  const center = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-6);
  const camera = new THREE.PerspectiveCamera(35, window.innerWidth / window.innerHeight, radius / 100, radius * 100);
  camera.up.set(0, 0, 1);
  let azimuth = -0.6, elevation = 0.75, distance = radius / Math.sin((35 / 2) * Math.PI / 180) * 1.05;
  function placeCamera() {
    camera.position.set(center.x + distance * Math.cos(elevation) * Math.sin(azimuth),
                        center.y - distance * Math.cos(elevation) * Math.cos(azimuth),
                        center.z + distance * Math.sin(elevation));
    camera.lookAt(center);
    camera.updateMatrixWorld();
  }
  placeCamera();

  // --- one step ------------------------------------------------------------
  let current = 0, started = performance.now();
  const overlays = [];  // markers, fingers and paths of the current step
  function clearOverlays() {
    for (const o of overlays) {
      o.parent.remove(o);
      o.geometry.dispose();
      o.material.dispose();
    }
    overlays.length = 0;
  }
  function marker(partIndex, featureName, color, order) {
    const part = parts[partIndex];
    const f = part.features[featureName];
    if (!f) return;
    const scale = new THREE.Vector3().subVectors(unit(part.data.box[1]), unit(part.data.box[0])).length();
    const material = new THREE.MeshBasicMaterial({ color, depthTest: false, depthWrite: false });
    const mesh = new THREE.Mesh(featureGeometry(f, scale), material);
    mesh.renderOrder = order;
    mesh.userData.name = part.data.name + "." + featureName;
    part.group.add(mesh);
    overlays.push(mesh);
  }
  function split(name) {
    const dot = name.indexOf(".");
    return [byName[name.slice(0, dot)], name.slice(dot + 1)];
  }
  function setStep(k) {
    current = Math.max(0, Math.min(data.steps.length - 1, k));
    started = performance.now();
    clearOverlays();
    const step = data.steps[current];
    for (const p of parts) p.mesh.material.color.setHex(p.base);
    const lines = [];
    if (step.mating) {
      lines.push("mating: " + step.mating.map((m) => m[0] + " -> " + m[1]).join("; "));
      for (const [moving, receiving] of step.mating) {
        marker(...split(moving), colors.moving, 5);
        marker(...split(receiving), colors.receiving, 6);
      }
    }
    if (step.moving && step.moving.length) lines.push("moving: " + step.moving.join(", "));
    for (const b of step.blocked) {
      marker(...split(b.feature), colors.blocked, 7);
      for (const name of b.by) if (name in byName) parts[byName[name]].mesh.material.color.setHex(colors.blocker);
      lines.push("blocked: " + b.feature + " by " + b.by.join(", "));
    }
    if (step.grasp && step.grasp.part in byName) {
      const part = parts[byName[step.grasp.part]];
      const size = new THREE.Vector3().subVectors(unit(part.data.box[1]), unit(part.data.box[0])).length() * 0.06;
      for (const finger of step.grasp.fingers) {
        const mesh = new THREE.Mesh(new THREE.BoxGeometry(size, size, size * 2),
                                    new THREE.MeshLambertMaterial({ color: colors.finger }));
        mesh.position.copy(unit(finger.at));
        mesh.userData.name = "finger on " + finger.feature;
        part.group.add(mesh);
        overlays.push(mesh);
      }
      lines.push("grasp: " + step.grasp.fingers.map((f) => f.feature).join(", "));
    }
    if (step.approach && step.moving.length) {
      // The path: from the start of the approach to where the part ends.
      const end = new THREE.Vector3().setFromMatrixPosition(new THREE.Matrix4().fromArray(step.poses[byName[step.moving[0]]]));
      const start = end.clone().addScaledVector(unit(step.approach.direction), step.approach.distance);
      const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([start, end]),
                                  new THREE.LineBasicMaterial({ color: colors.path }));
      line.userData.name = "approach of " + step.moving[0];
      scene.add(line);
      overlays.push(line);
    }
    document.getElementById("step").value = String(current);
    document.getElementById("stepno").textContent = current + " / " + (data.steps.length - 1);
    document.getElementById("label").textContent = step.label;
    document.getElementById("info").textContent = lines.join("\n");
    pose(0);
  }

  // Every part at the step's pose; the moving ones back along the approach
  // axis by (1 - s) of its distance.
  function pose(s) {
    const step = data.steps[current];
    parts.forEach((p, i) => {
      p.group.matrix.fromArray(step.poses[i]);
      if (step.approach && step.moving.indexOf(p.data.name) >= 0) {
        const d = unit(step.approach.direction).multiplyScalar(step.approach.distance * (1 - s));
        p.group.matrix.premultiply(new THREE.Matrix4().makeTranslation(d.x, d.y, d.z));
      }
      p.group.matrixWorldNeedsUpdate = true;
    });
    scene.updateMatrixWorld(true);
  }

  function frame(now) {
    if (!options.still) {
      const t = ((now - started) / 2500) % 1.4;  // 2.5 s of approach, a pause at the end
      pose(Math.min(1, t) * Math.min(1, t) * (3 - 2 * Math.min(1, t)));
    }
    renderer.render(scene, camera);
    requestAnimationFrame(frame);
  }

  // --- the page's controls -------------------------------------------------
  const slider = document.getElementById("step");
  slider.max = String(data.steps.length - 1);
  slider.addEventListener("input", () => setStep(Number(slider.value)));
  let drag = null;
  renderer.domElement.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("pointerup", () => { drag = null; });
  const tip = document.getElementById("tip");
  const raycaster = new THREE.Raycaster();
  renderer.domElement.addEventListener("pointermove", (e) => {
    if (drag) {
      azimuth -= (e.clientX - drag[0]) * 0.01;
      elevation = Math.max(-1.5, Math.min(1.5, elevation + (e.clientY - drag[1]) * 0.01));
      drag = [e.clientX, e.clientY];
      placeCamera();
    }
    const pointer = new THREE.Vector2((e.clientX / window.innerWidth) * 2 - 1, -(e.clientY / window.innerHeight) * 2 + 1);
    raycaster.setFromCamera(pointer, camera);
    const hits = raycaster.intersectObjects(scene.children, true).filter((h) => h.object.userData.name);
    // An overlay drawn on top wins over the solid it sits in.
    hits.sort((a, b) => (b.object.renderOrder - a.object.renderOrder) || (a.distance - b.distance));
    if (hits.length) {
      tip.textContent = hits[0].object.userData.name;
      tip.style.left = e.clientX + 12 + "px";
      tip.style.top = e.clientY + 12 + "px";
      tip.style.display = "block";
    } else {
      tip.style.display = "none";
    }
  });
  renderer.domElement.addEventListener("wheel", (e) => {
    distance *= Math.exp(e.deltaY * 0.001);
    placeCamera();
    e.preventDefault();
  }, { passive: false });
  window.addEventListener("resize", () => {
    renderer.setSize(window.innerWidth, window.innerHeight);
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
  });

  setStep(options.step !== undefined ? Number(options.step) : (data.steps.length > 1 ? 1 : 0));
  renderer.render(scene, camera);
  window.tenonView = {
    ready: true,
    colors,
    data,
    setStep: (k) => { setStep(k); renderer.render(scene, camera); },
    // CSS pixels of a feature's centre (`part.feature`) or a part's origin.
    project(name) {
      let point;
      if (name in byName) {
        point = new THREE.Vector3().setFromMatrixPosition(parts[byName[name]].group.matrixWorld);
      } else {
        const [i, f] = split(name);
        point = unit(parts[i].features[f].center).applyMatrix4(parts[i].group.matrixWorld);
      }
      const v = point.project(camera);
      return { x: (v.x + 1) / 2 * window.innerWidth, y: (1 - v.y) / 2 * window.innerHeight };
    },
  };
  requestAnimationFrame(frame);
})();
