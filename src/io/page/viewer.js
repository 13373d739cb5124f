// beamrider's 3-D view of one run. Everything drawn comes from the run's data: the surface mesh,
// the parts and the beam from the library's drawing of the model, the poses of the vehicle's
// frames at every shown time from the library's kinematics. This code only places them.
"use strict";

function beamriderView(container, run, opt) {
  opt = opt || {};
  var g = run.geometry, F = g.frames, M = run.t.length;
  // free flight: the sail in the co-accelerating frame, framed by its own size and followed,
  // with the beam where the sail is (the library's 1/e^2 radius and axis, run.beam)
  var free = run.frame === "free" && !!run.beam;
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(opt.test ? 0x000000 : 0x10141c);
  var width = container.clientWidth || window.innerWidth, height = container.clientHeight || window.innerHeight;
  var camera = new THREE.PerspectiveCamera(opt.fov || 40, width / height, g.span * 1e-3, g.span * 1e3);
  camera.up.set(0, 0, 1);
  var renderer = new THREE.WebGLRenderer({antialias: !opt.test, preserveDrawingBuffer: true});
  renderer.setPixelRatio(opt.test ? 1 : (window.devicePixelRatio || 1));
  renderer.setSize(width, height);
  container.appendChild(renderer.domElement);

  scene.add(new THREE.AmbientLight(0xffffff, 0.45));
  var sun = new THREE.DirectionalLight(0xffffff, 0.8);
  sun.position.set(1, -2, 3);
  scene.add(sun);
  var below = new THREE.DirectionalLight(0xfff2c0, 0.5); // the beam's side
  below.position.set(-1, 1, -3);
  scene.add(below);

  // the vehicle: one group per frame, the parts in their frame's coordinates
  var frames = [];
  for (var f = 0; f < F; f++) {
    var grp = new THREE.Group();
    scene.add(grp);
    frames.push(grp);
  }
  var tubeShown = Math.max(g.span * 0.004, 0); // tubes thinner than this are drawn at it
  function vec(a) { return new THREE.Vector3(a[0], a[1], a[2]); }
  function along(mesh, a, b) { // a mesh built along +Y, put from a to b
    var d = vec(b).sub(vec(a));
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.clone().normalize());
    mesh.position.copy(vec(a).add(vec(b)).multiplyScalar(0.5));
    return mesh;
  }
  var thin = [], surfaceColours = null, surfaceGeo = null, surfaceMat = null;
  // the beam's irradiance on the surface, as the library computed it: one byte per vertex
  // (0 to its largest value) at every irradiance.every-th shown frame
  var irr = null;
  if (run.irradiance && run.irradiance.bytes) {
    var raw = atob(run.irradiance.bytes);
    irr = new Uint8Array(raw.length);
    for (var c = 0; c < raw.length; c++) irr[c] = raw.charCodeAt(c);
  }
  var irrShown = -1, irrOn = !!irr;
  // a sail of optics regions: each region's vertices tinted (g.region, one index a vertex)
  var regionTints = [[1, 1, 1], [0.62, 0.78, 1], [1, 0.78, 0.55], [0.7, 1, 0.7], [1, 0.7, 0.9], [0.85, 0.8, 1]];
  function tint(v, c) { return g.region ? regionTints[g.region[v] % regionTints.length][c] : 1; }
  function paintRegions() {
    if (!g.region || !surfaceColours) return;
    for (var v = 0; v < g.vertices.length / 3; v++)
      for (var c = 0; c < 3; c++) surfaceColours[3 * v + c] = tint(v, c);
    surfaceGeo.attributes.color.needsUpdate = true;
  }
  function paintIrradiance(i) {
    if (!irr || !surfaceColours) return;
    var k = irrOn ? Math.min(Math.round(i / run.irradiance.every), irr.length / (g.vertices.length / 3) - 1) : -1;
    if (k === irrShown) return;
    irrShown = k;
    var nv = g.vertices.length / 3;
    for (var v = 0; v < nv; v++) {
      var e = k < 0 ? 1 : irr[k * nv + v] / 255; // dark where unlit, warm white where most lit
      surfaceColours[3 * v] = (k < 0 ? 1 : 0.25 + 0.85 * e) * tint(v, 0);
      surfaceColours[3 * v + 1] = (k < 0 ? 1 : 0.27 + 0.68 * e) * tint(v, 1);
      surfaceColours[3 * v + 2] = (k < 0 ? 1 : 0.34 + 0.16 * e) * tint(v, 2);
    }
    surfaceGeo.attributes.color.needsUpdate = true;
  }
  g.parts.forEach(function (p) {
    var grp = frames[p.frame], r = Math.max(p.radius, tubeShown), m;
    if (p.kind === "surface") {
      var geo = new THREE.BufferGeometry();
      geo.setAttribute("position", new THREE.Float32BufferAttribute(g.vertices, 3));
      geo.setIndex(g.triangles);
      geo.computeVertexNormals();
      surfaceColours = new Float32Array(g.vertices.length).fill(1);
      geo.setAttribute("color", new THREE.BufferAttribute(surfaceColours, 3));
      surfaceGeo = geo;
      surfaceMat = new THREE.MeshPhongMaterial({color: 0xc8ccd4, specular: 0x666666,
        shininess: 40, side: THREE.DoubleSide, transparent: true, opacity: 0.92,
        vertexColors: run.irradiance || g.region ? THREE.VertexColors : THREE.NoColors});
      m = new THREE.Mesh(geo, surfaceMat);
      grp.add(m);
      paintRegions();
      var rim = [];
      g.rim.forEach(function (i) { rim.push(g.vertices[3 * i], g.vertices[3 * i + 1], g.vertices[3 * i + 2]); });
      var rg = new THREE.BufferGeometry();
      rg.setAttribute("position", new THREE.Float32BufferAttribute(rim, 3));
      grp.add(new THREE.LineLoop(rg, new THREE.LineBasicMaterial({color: 0x8fb8ff})));
    } else if (p.kind === "tube") {
      var len = vec(p.b).sub(vec(p.a)).length();
      m = along(new THREE.Mesh(new THREE.CylinderGeometry(r, r, len, 12),
        new THREE.MeshPhongMaterial({color: 0x9aa4b0})), p.a, p.b);
      if (p.radius < tubeShown) thin.push(p.name);
      grp.add(m);
    } else if (p.kind === "ball") {
      m = new THREE.Mesh(new THREE.SphereGeometry(p.radius, 24, 16),
        new THREE.MeshPhongMaterial({color: 0xd08a3c, shininess: 60}));
      m.position.copy(vec(p.a));
      grp.add(m);
    } else if (p.kind === "hinge" || p.kind === "slider") {
      var colour = p.locked ? 0x6b7280 : (p.kind === "hinge" ? 0xf59e0b : 0x22d3ee), s = (p.locked ? 1.5 : 2.2) * r;
      var shape = p.kind === "hinge" ? new THREE.CylinderGeometry(s, s, 4 * s, 16)
                                     : new THREE.TorusGeometry(1.8 * s, 0.45 * s, 8, 24);
      m = new THREE.Mesh(shape, new THREE.MeshPhongMaterial({color: colour, transparent: !!p.locked, opacity: p.locked ? 0.6 : 1}));
      var ax = vec(p.b).normalize();
      m.quaternion.setFromUnitVectors(new THREE.Vector3(0, p.kind === "hinge" ? 1 : 0, p.kind === "hinge" ? 0 : 1), ax);
      m.position.copy(vec(p.a));
      if (!p.locked || !opt.hideLocked) grp.add(m);
    }
  });

  // the reflector CM: a marker in a colour of its own, drawn over everything (the page's tests
  // find it in screenshots), and its trail
  var marker = new THREE.Mesh(new THREE.SphereGeometry(g.span * (opt.test ? 0.02 : 0.012), 16, 12),
    new THREE.MeshBasicMaterial({color: 0xff00ff, depthTest: false, transparent: true, opacity: 1}));
  marker.renderOrder = 10; // after the (translucent) surface
  scene.add(marker);
  var trailPos = new Float32Array(3 * M);
  for (var i = 0; i < M; i++)
    for (var k = 0; k < 3; k++) trailPos[3 * i + k] = run.pose[i * F * 7 + k];
  var trailGeo = new THREE.BufferGeometry();
  trailGeo.setAttribute("position", new THREE.BufferAttribute(trailPos, 3));
  trailGeo.setDrawRange(0, 1);
  var trail = new THREE.Line(trailGeo, new THREE.LineBasicMaterial({color: 0xff6ad5}));
  scene.add(trail);

  // the beam: the source, its axis, and rays from it to the rim and the apex as they move
  var origin = vec(g.beam_origin), axis = vec(g.beam_axis).normalize();
  var start = new THREE.Vector3(run.pose[0], run.pose[1], run.pose[2]);
  var reach = Math.max(start.clone().sub(origin).length() * 1.3, g.span);
  var src = new THREE.Mesh(new THREE.ConeGeometry(g.span * 0.03, g.span * 0.08, 16),
    new THREE.MeshBasicMaterial({color: 0xfacc15}));
  src.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis);
  src.position.copy(origin);
  scene.add(src);
  var axisGeo = new THREE.BufferGeometry().setFromPoints([origin, origin.clone().addScaledVector(axis, reach)]);
  var axisLine = new THREE.Line(axisGeo, new THREE.LineDashedMaterial({color: 0xfacc15, dashSize: g.span * 0.03, gapSize: g.span * 0.02}));
  axisLine.computeLineDistances();
  scene.add(axisLine);
  var R = run.ray_targets.length;
  var rayPos = new Float32Array(6 * R);
  var rayGeo = new THREE.BufferGeometry();
  rayGeo.setAttribute("position", new THREE.BufferAttribute(rayPos, 3));
  var rays = new THREE.LineSegments(rayGeo, new THREE.LineBasicMaterial({color: 0xfde047, transparent: true, opacity: 0.45}));
  scene.add(rays);

  // free flight: the beam about the sail - a translucent cylinder of its 1/e^2 radius from
  // upstream to just past the sail, that radius's circle in the sail's plane, and the line from
  // the axis to the reflector CM (the offset); each moved and sized per frame
  var beamAt = null, beamTube = null, beamRing = null, offsetGeo = null, offsetLine = null;
  var offsetPos = new Float32Array(6), upstream = 4 * g.span, downstream = 0.5 * g.span;
  if (free) {
    beamAt = new THREE.Group();
    beamAt.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis);
    beamTube = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, upstream + downstream, 48, 1, true),
      new THREE.MeshBasicMaterial({color: 0xfacc15, transparent: true, opacity: 0.16, depthWrite: false}));
    beamTube.position.y = 0.5 * (downstream - upstream);
    var circle = [];
    for (var c = 0; c < 96; c++) circle.push(new THREE.Vector3(Math.cos(c * Math.PI / 48), 0, Math.sin(c * Math.PI / 48)));
    beamRing = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(circle),
      new THREE.LineBasicMaterial({color: 0xfde047}));
    beamAt.add(beamTube);
    beamAt.add(beamRing);
    scene.add(beamAt);
    offsetGeo = new THREE.BufferGeometry();
    offsetGeo.setAttribute("position", new THREE.BufferAttribute(offsetPos, 3));
    offsetLine = new THREE.Line(offsetGeo, new THREE.LineBasicMaterial({color: 0x38bdf8, depthTest: false, transparent: true}));
    offsetLine.renderOrder = 9;
    scene.add(offsetLine);
  }

  // where the run would stop: the cylinder about the beam axis and the height band
  var b = run.bounds, boundsObj = null;
  if (b && b.radius > 0 && b.height > 0) {
    var cyl = new THREE.CylinderGeometry(b.radius, b.radius, 2 * b.height, 48, 1, true);
    boundsObj = new THREE.Mesh(cyl, new THREE.MeshBasicMaterial({color: 0x4b5563, wireframe: true, transparent: true, opacity: 0.25}));
    boundsObj.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1));
    boundsObj.position.set(b.centre[0], b.centre[1], b.z0);
    scene.add(boundsObj);
  }
  var grid = new THREE.GridHelper(Math.max(4 * g.span, 2 * (b ? b.radius : 0)), 10, 0x374151, 0x1f2937);
  grid.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis);
  grid.position.copy(origin);
  scene.add(grid);

  // the camera: beside and a little below the start, looking at the reflector CM; the page's
  // tests set it exactly
  // by default everything the run visits and the source, seen from the side
  var box = new THREE.Box3().setFromPoints([origin, start]);
  for (var i = 0; i < M; i++) box.expandByPoint(new THREE.Vector3(trailPos[3 * i], trailPos[3 * i + 1], trailPos[3 * i + 2]));
  // in free flight the sail alone, from its drawing at the first frame: the look point keeps
  // its place relative to the reflector CM, and the camera stands off by the sail's size
  var sailBox = new THREE.Box3();
  function sailExtent() {
    var p = new THREE.Vector3();
    sailBox.makeEmpty();
    frames.forEach(function (grp) { grp.updateMatrixWorld(true); });
    for (var i = 0; i < g.vertices.length; i += 3)
      sailBox.expandByPoint(p.set(g.vertices[i], g.vertices[i + 1], g.vertices[i + 2]).applyMatrix4(frames[g.surface_frame].matrixWorld));
    g.parts.forEach(function (q) {
      if (q.kind === "surface") return;
      sailBox.expandByPoint(vec(q.a).applyMatrix4(frames[q.frame].matrixWorld));
      if (q.kind === "tube") sailBox.expandByPoint(vec(q.b).applyMatrix4(frames[q.frame].matrixWorld));
    });
    return sailBox;
  }
  function home() {
    if (free) {
      var sb = sailExtent(), at = sb.getCenter(new THREE.Vector3());
      var reach = Math.max(sb.getSize(new THREE.Vector3()).length() / 2, 1e-3 * g.span);
      var stand = 1.15 * reach / Math.sin(camera.fov * Math.PI / 360);
      camera.position.copy(at).add(new THREE.Vector3(0.55, -0.82, 0.12).normalize().multiplyScalar(stand));
      return at;
    }
    var mid = box.getCenter(new THREE.Vector3());
    var dist = Math.max(box.getSize(new THREE.Vector3()).length(), g.span) * 1.7;
    camera.position.copy(mid).add(new THREE.Vector3(0.55, -0.82, 0.12).multiplyScalar(dist));
    return mid;
  }
  var look = new THREE.Vector3(), controls = null;
  function aim() { // the camera at home (or where the URL puts it), after the first frame is placed
    look = home();
    if (opt.camera) camera.position.copy(vec(opt.camera));
    if (opt.look) look = vec(opt.look);
    camera.lookAt(look);
    if (THREE.OrbitControls && !opt.test) {
      controls = new THREE.OrbitControls(camera, renderer.domElement);
      controls.target.copy(look);
      controls.update();
    }
  }

  // a pose between shown frames: positions linear, attitudes along the great circle
  var qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  // free flight follows the sail unless the URL placed the camera
  var state = {time: run.t[0], index: 0, follow: free && !opt.camera, trail: true, rays: true,
    bounds: !free};
  function frameAt(t) { // last shown frame at or before t
    var lo = 0, hi = M - 1;
    if (t >= run.t[hi]) return hi;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (run.t[mid] <= t) lo = mid; else hi = mid; }
    return lo;
  }
  var cm = start.clone(), last = start.clone();
  function place(t) {
    var i = frameAt(t), j = Math.min(i + 1, M - 1);
    var w = j > i && run.t[j] > run.t[i] ? Math.min(1, Math.max(0, (t - run.t[i]) / (run.t[j] - run.t[i]))) : 0;
    for (var f = 0; f < F; f++) {
      var a = (i * F + f) * 7, c = (j * F + f) * 7, p = run.pose;
      frames[f].position.set(p[a] + w * (p[c] - p[a]), p[a + 1] + w * (p[c + 1] - p[a + 1]), p[a + 2] + w * (p[c + 2] - p[a + 2]));
      qa.set(p[a + 3], p[a + 4], p[a + 5], p[a + 6]);
      qb.set(p[c + 3], p[c + 4], p[c + 5], p[c + 6]);
      THREE.Quaternion.slerp(qa, qb, frames[f].quaternion, w);
    }
    last.copy(cm);
    cm.copy(frames[0].position);
    marker.position.copy(cm);
    trailGeo.setDrawRange(0, i + 1);
    // rays to the surface's rim and apex, from where the library says the beam comes from
    var sf = frames[g.surface_frame];
    sf.updateMatrixWorld(true);
    var v = new THREE.Vector3();
    for (var r = 0; r < R; r++) {
      var vi = run.ray_targets[r];
      v.set(g.vertices[3 * vi], g.vertices[3 * vi + 1], g.vertices[3 * vi + 2]).applyMatrix4(sf.matrixWorld);
      var o = run.ray_origins ? run.ray_origins.slice(3 * (i * R + r), 3 * (i * R + r) + 3) : g.beam_origin;
      rayPos.set([o[0], o[1], o[2], v.x, v.y, v.z], 6 * r);
    }
    rayGeo.attributes.position.needsUpdate = true;
    paintIrradiance(i);
    if (free) {
      var b = run.beam, at = new THREE.Vector3(), wi = b.width[i] + w * (b.width[j] - b.width[i]);
      for (var k = 0; k < 3; k++) at.setComponent(k, b.axis_at[3 * i + k] + w * (b.axis_at[3 * j + k] - b.axis_at[3 * i + k]));
      beamAt.position.copy(at);
      beamTube.scale.set(wi, 1, wi);
      beamRing.scale.set(wi, 1, wi);
      beamTube.visible = beamRing.visible = state.rays && wi > 0;
      offsetPos.set([at.x, at.y, at.z, cm.x, cm.y, cm.z]);
      offsetGeo.attributes.position.needsUpdate = true;
      // the axis as a line through the sail's place, not from a source that may lie far away
      var ends = axisGeo.attributes.position;
      ends.setXYZ(0, at.x - 40 * g.span * axis.x, at.y - 40 * g.span * axis.y, at.z - 40 * g.span * axis.z);
      ends.setXYZ(1, at.x + 4 * g.span * axis.x, at.y + 4 * g.span * axis.y, at.z + 4 * g.span * axis.z);
      ends.needsUpdate = true;
      axisLine.computeLineDistances();
      state.width = wi;
      state.offset = b.offset[i] + w * (b.offset[j] - b.offset[i]);
    }
    if (state.follow) {
      var d = cm.clone().sub(last);
      camera.position.add(d);
      look.add(d);
      if (controls) controls.target.add(d);
      else camera.lookAt(look);
    }
    state.time = t;
    state.index = i;
    return i;
  }

  var view = {
    run: run, camera: camera, renderer: renderer, scene: scene, state: state, thin: thin,
    frames: M,
    setTime: function (t) {
      var i = place(t);
      renderer.render(scene, camera);
      return i;
    },
    render: function () { if (controls) controls.update(); renderer.render(scene, camera); },
    setFollow: function (on) { state.follow = on; },
    setTrail: function (on) { trail.visible = on; },
    setRays: function (on) {
      state.rays = on;
      rays.visible = on;
      axisLine.visible = on;
      if (free) {
        beamTube.visible = beamRing.visible = on && state.width > 0;
        offsetLine.visible = on;
      }
    },
    setIrradiance: function (on) { irrOn = on && !!irr; irrShown = -2; paintIrradiance(state.index); },
    setBounds: function (on) { state.bounds = on; if (boundsObj) boundsObj.visible = on; grid.visible = on; },
    // the canvas (px) and where the sail and the beam are on it (x right, y down), for the tests:
    // the projected box of the surface's vertices, and of the beam's circle at the sail when
    // drawn (null when hidden or not in free flight)
    probe: function () {
      var W = renderer.domElement.width, H = renderer.domElement.height, p = new THREE.Vector3();
      function boxOf(points, m) {
        var b = [Infinity, Infinity, -Infinity, -Infinity];
        m.updateMatrixWorld(true);
        points.forEach(function (v) {
          p.copy(v).applyMatrix4(m.matrixWorld).project(camera);
          var x = (p.x + 1) / 2 * W, y = (1 - p.y) / 2 * H;
          b = [Math.min(b[0], x), Math.min(b[1], y), Math.max(b[2], x), Math.max(b[3], y)];
        });
        return b.map(Math.round);
      }
      var surface = [];
      for (var k = 0; k < g.vertices.length; k += 3) surface.push(new THREE.Vector3(g.vertices[k], g.vertices[k + 1], g.vertices[k + 2]));
      var out = {canvas: [W, H], sail: boxOf(surface, frames[g.surface_frame]), beam: null};
      if (free && beamRing.visible) {
        var ring = [], pos = beamRing.geometry.attributes.position;
        for (var k = 0; k < pos.count; k++) ring.push(new THREE.Vector3().fromBufferAttribute(pos, k));
        out.beam = boxOf(ring, beamRing);
      }
      return out;
    },
    resize: function () {
      var w = container.clientWidth || window.innerWidth, h = container.clientHeight || window.innerHeight;
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      renderer.setSize(w, h);
      renderer.render(scene, camera);
    },
    resetCamera: function () {
      var at = home();
      look.copy(at);
      if (controls) { controls.target.copy(at); controls.update(); }
      camera.lookAt(at);
    },
    dispose: function () {
      renderer.dispose();
      if (renderer.domElement.parentNode) renderer.domElement.parentNode.removeChild(renderer.domElement);
    }
  };
  place(run.t[0]);
  aim();
  if (!state.bounds) view.setBounds(false);
  view.setTime(run.t[0]);
  return view;
}

// the controls around a view: time slider, play/pause, speed, toggles, and the read-out
function beamriderPlayer(root, run, opt) {
  opt = opt || {};
  var el = function (sel) { return root.querySelector(sel); };
  var view = beamriderView(el(".br-canvas"), run, opt);
  var t0 = run.t[0], t1 = run.t[run.t.length - 1];
  var slider = el(".br-slider"), readout = el(".br-time"), play = el(".br-play"), speed = el(".br-speed");
  slider.min = 0; slider.max = 10000; slider.step = 1;
  // a speed that plays the whole run in about half a minute
  var speeds = [0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];
  var want = (t1 - t0) / 30, pick = speeds[0];
  speeds.forEach(function (s) {
    var o = document.createElement("option");
    o.value = s; o.textContent = s + "\u00d7";
    speed.appendChild(o);
    if (s <= Math.max(want, 0.1)) pick = s;
  });
  speed.value = pick;
  var playing = false, wall = null;
  function show(t) {
    var i = view.setTime(t);
    slider.value = Math.round(10000 * (t - t0) / Math.max(t1 - t0, 1e-300));
    var tilt = run.tilt ? run.tilt[i].toFixed(3) + "\u00b0" : "";
    var p = run.pose, F = run.geometry.frames;
    var x = p[i * F * 7] * 1e3, y = p[i * F * 7 + 1] * 1e3, z = p[i * F * 7 + 2] * 1e3;
    readout.textContent = "t = " + t.toFixed(3) + " s of " + t1.toFixed(3) + " s   tilt " + tilt +
      "   reflector CM at (" + x.toFixed(2) + ", " + y.toFixed(2) + ", " + z.toFixed(2) + ") mm" +
      (run.flux ? "   flux at CM " + (run.flux[i] / 1e4).toPrecision(4) + " W/cm\u00b2" : "") +
      (run.beam ? "   offset from the beam axis " + (run.beam.offset[i] * 1e3).toPrecision(4) +
        " mm, beam 1/e\u00b2 radius there " + (run.beam.width[i] * 1e3).toPrecision(4) + " mm" : "");
    return i;
  }
  function tick(now) {
    if (playing) {
      if (wall !== null) {
        var t = view.state.time + (now - wall) / 1000 * Number(speed.value);
        if (t >= t1) { t = t1; setPlaying(false); }
        show(t);
      }
      wall = now;
    } else {
      wall = null;
      view.render();
    }
    if (!opt.test) requestAnimationFrame(tick);
  }
  function setPlaying(on) {
    playing = on;
    play.textContent = on ? "\u275a\u275a pause" : "\u25b6 play";
    if (on && view.state.time >= t1) show(t0);
  }
  play.addEventListener("click", function () { setPlaying(!playing); });
  slider.addEventListener("input", function () { setPlaying(false); show(t0 + (t1 - t0) * slider.value / 10000); });
  var toggle = function (sel, fn) { var c = el(sel); if (c) c.addEventListener("change", function () { fn(c.checked); }); };
  var mark = function (sel, on) { var c = el(sel); if (c) c.checked = on; };
  mark(".br-follow", view.state.follow); // free flight starts following the sail
  mark(".br-bounds", view.state.bounds);
  mark(".br-rays", view.state.rays);
  toggle(".br-follow", view.setFollow);
  toggle(".br-trail", view.setTrail);
  toggle(".br-rays", view.setRays);
  toggle(".br-bounds", view.setBounds);
  toggle(".br-irradiance", view.setIrradiance);
  var scale = el(".br-irr-max");
  if (scale && run.irradiance) scale.textContent = (run.irradiance.max / 1e4).toPrecision(3) + " W/cm\u00b2";
  var reset = el(".br-reset");
  if (reset) reset.addEventListener("click", view.resetCamera);
  var step = function (d) {
    setPlaying(false);
    var i = Math.max(0, Math.min(run.t.length - 1, view.state.index + d));
    show(run.t[i]);
  };
  root.addEventListener("keydown", function (e) {
    if (e.key === " ") { setPlaying(!playing); e.preventDefault(); }
    else if (e.key === "ArrowRight") step(1);
    else if (e.key === "ArrowLeft") step(-1);
  });
  window.addEventListener("resize", function () { view.resize(); });
  if (!opt.test) requestAnimationFrame(tick);
  return {view: view, show: show, showFrame: function (i) { return show(run.t[i]); }, play: setPlaying};
}
