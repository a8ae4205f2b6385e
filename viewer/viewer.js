// The page of `tenon view` (docs/cli.md): reads the scene written by the
// command (the script element #tenon-data) and draws it with three.js
// (https://threejs.org/docs/): the parts as solids at the slider's step,
// the mating features of that step highlighted (the receiving ones yellow,
// the moving ones cyan), the moving parts' approach along the receiving
// feature's axis animated, the grasp's fingers and the approach path,
// features still to be mated that are blocked in red with their blockers
// salmon, the freedom the step's relations leave the moving part (an arrow
// per free translation, an arc per free rotation, both for a screw; magenta,
// drawn on top, moving with the part), and the name of what is under the
// pointer.
//
// URL options after #, joined by &: step=K opens at step K; still stops the
// approach animation at its start (the moving part drawn back along its
// axis), for pictures and tests. window.tenonView is for tests: ready,
// setStep(k), project(name) (CSS pixels of a feature's centre or a part's
// origin), projectPoint([x, y, z]) (CSS pixels of a world point),
// freedom() (the drawn motions of the step, in world coordinates), colors.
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
    freedom: 0xff30ff,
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
  // The freedom left: solids in the moving part's frame (the page's data
  // gives each motion's direction and point there), added to its group, so
  // that they come in with it. Sizes are fractions of the part's box
  // diagonal. An arrow: a shaft and a cone from the box's centre along the
  // direction. An arc: three quarters of a torus about the axis, centred on
  // the axis where it passes nearest the box's centre, just outside the
  // part, with a cone at its end pointing the way it turns (positive about
  // the direction, right-handed).
  const Z = new THREE.Vector3(0, 0, 1);
  const freedomDrawn = [];  // {kind, at: [points in the part's frame], part}
  function freedomMaterial() {
    return new THREE.MeshBasicMaterial({ color: colors.freedom, depthTest: false, depthWrite: false });
  }
  function addFreedomMesh(part, geometry, name) {
    const mesh = new THREE.Mesh(geometry, freedomMaterial());
    mesh.renderOrder = 8;
    mesh.userData.name = name;
    part.group.add(mesh);
    overlays.push(mesh);
    return mesh;
  }
  function cone(radius, length, at, direction) {
    const g = new THREE.ConeGeometry(radius, length, 24);
    g.applyMatrix4(new THREE.Matrix4().compose(at.clone().addScaledVector(direction, length / 2),
                                               new THREE.Quaternion().setFromUnitVectors(Y, direction),
                                               new THREE.Vector3(1, 1, 1)));
    return g;
  }
  function arrow(part, from, direction, scale, name) {
    const length = scale * 0.7, head = scale * 0.14, shaft = length - head;
    const g = new THREE.CylinderGeometry(scale * 0.022, scale * 0.022, shaft, 16);
    g.applyMatrix4(new THREE.Matrix4().compose(from.clone().addScaledVector(direction, shaft / 2),
                                               new THREE.Quaternion().setFromUnitVectors(Y, direction),
                                               new THREE.Vector3(1, 1, 1)));
    addFreedomMesh(part, g, name);
    addFreedomMesh(part, cone(scale * 0.06, head, from.clone().addScaledVector(direction, shaft), direction), name);
    // Sample points: the middle of the shaft and the head.
    return [from.clone().addScaledVector(direction, shaft / 2), from.clone().addScaledVector(direction, shaft + head * 0.3)];
  }
  function arc(part, point, axis, anchor, box, scale, name) {
    const centre = point.clone().addScaledVector(axis, anchor.clone().sub(point).dot(axis));
    // Just outside the part: the box's corners' farthest distance from the axis.
    let reach = 0;
    for (let c = 0; c < 8; ++c) {
      const corner = new THREE.Vector3(c & 1 ? box[1][0] : box[0][0], c & 2 ? box[1][1] : box[0][1], c & 4 ? box[1][2] : box[0][2]);
      const off = corner.sub(centre);
      reach = Math.max(reach, off.addScaledVector(axis, -off.dot(axis)).length());
    }
    const radius = Math.min(reach * 0.8 + scale * 0.08, scale * 1.2);
    const sweep = Math.PI * 1.5, tube = scale * 0.02;
    const turn = new THREE.Quaternion().setFromUnitVectors(Z, axis);
    const place = new THREE.Matrix4().compose(centre, turn, new THREE.Vector3(1, 1, 1));
    const g = new THREE.TorusGeometry(radius, tube, 8, 64, sweep);
    g.applyMatrix4(place);
    addFreedomMesh(part, g, name);
    const onArc = (t) => new THREE.Vector3(radius * Math.cos(t), radius * Math.sin(t), 0).applyMatrix4(place);
    const end = onArc(sweep);
    const tangent = new THREE.Vector3(-Math.sin(sweep), Math.cos(sweep), 0).applyQuaternion(turn).normalize();
    addFreedomMesh(part, cone(scale * 0.06, scale * 0.14, end, tangent), name);
    return [onArc(sweep * 0.25), onArc(sweep * 0.5), onArc(sweep * 0.75)];
  }
  function drawFreedom(freedom) {
    freedomDrawn.length = 0;
    if (!freedom || !(freedom.part in byName)) return;
    const part = parts[byName[freedom.part]];
    const box = part.data.box;
    const lo = unit(box[0]), hi = unit(box[1]);
    const anchor = lo.clone().add(hi).multiplyScalar(0.5);
    const scale = Math.max(hi.clone().sub(lo).length(), 1e-6);
    freedom.motions.forEach((m, i) => {
      const d = unit(m.direction).normalize();
      const name = "free " + m.kind + " of " + freedom.part + ": " + m.description;
      let at = [];
      if (m.kind === "translation" || m.kind === "screw") at = at.concat(arrow(part, m.kind === "screw" ? unit(m.point).addScaledVector(d, anchor.clone().sub(unit(m.point)).dot(d)) : anchor, d, scale, name));
      if (m.kind === "rotation" || m.kind === "screw") at = at.concat(arc(part, unit(m.point), d, anchor, box, scale, name));
      freedomDrawn.push({ index: i, kind: m.kind, at, part });
    });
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
    if (step.freedom) {
      drawFreedom(step.freedom);
      lines.push("freedom left to " + step.freedom.part + ": " + (step.freedom.motions.length
        ? step.freedom.motions.map((m) => m.description).join("; ") : "none"));
    } else {
      freedomDrawn.length = 0;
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

  function toScreen(point) {
    const v = point.clone().project(camera);
    return { x: (v.x + 1) / 2 * window.innerWidth, y: (1 - v.y) / 2 * window.innerHeight };
  }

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
      return toScreen(point);
    },
    projectPoint: (p) => toScreen(unit(p)),
    // The motions drawn at this step: kind and sample points on the drawn
    // arrow or arc, in world coordinates where the part now is.
    freedom: () => freedomDrawn.map((f) => ({
      index: f.index,
      kind: f.kind,
      part: f.part.data.name,
      at: f.at.map((p) => p.clone().applyMatrix4(f.part.group.matrixWorld).toArray()),
    })),
  };
  requestAnimationFrame(frame);
})();
