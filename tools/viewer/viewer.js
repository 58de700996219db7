// cirrt's plan viewer: draws the scene of a plan (or a simulation) with three.js. The scene is the JSON of
// cirrt::viewerScene() (format "cirrt.viewer.v1") in the page's <script id="cirrt-scene">; the page is written by
// cirrt::writeViewerPage(). Obstacles are instanced meshes (one draw call per shape kind, so 10^5 voxel boxes
// stay interactive), the trajectory a tube coloured by speed, the vehicle a sphere moved by the time slider.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const scene = JSON.parse(document.getElementById('cirrt-scene').textContent);
const VEHICLE_COLOR = 0xff00ff;  // unlit: the page test finds the vehicle by this colour
const TREE_LIMIT_SHOWN = 4000;   // trees of more edges start hidden
const OPAQUE_ABOVE = 2000;       // worlds of more obstacles start opaque (sorting see-through voxels costs)

// ---- data ----------------------------------------------------------------------------------------------------

function bytesOf(base64) {
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
  return bytes.buffer;
}
const floatsOf = (base64) => new Float32Array(bytesOf(base64));
const indicesOf = (base64) => new Uint32Array(bytesOf(base64));

// The trajectory's position and velocity at time t: p_i(tau) = sum_k c_ik tau^k, tau = t - t0 (plan JSON).
const segments = scene.trajectory ? scene.trajectory.segments : [];
const startTime = segments.length ? segments[0].t0 : 0;
const endTime = segments.length ? segments[segments.length - 1].t1 : 0;

function segmentAt(t) {
  let k = 0;
  while (k + 1 < segments.length && t >= segments[k].t1) ++k;
  return k;
}

function evaluate(t) {
  const s = segments[segmentAt(t)];
  const tau = Math.min(Math.max(t - s.t0, 0), s.t1 - s.t0);
  const p = [0, 0, 0], v = [0, 0, 0];
  for (let i = 0; i < 3; ++i) {
    const c = s.c[i];
    p[i] = c[0] + tau * (c[1] + tau * (c[2] + tau * (c[3] + tau * (c[4] + tau * c[5]))));
    v[i] = c[1] + tau * (2 * c[2] + tau * (3 * c[3] + tau * (4 * c[4] + tau * 5 * c[5])));
  }
  return { p: new THREE.Vector3(...p), v: new THREE.Vector3(...v) };
}

// A perceptually ordered map from slow (blue) to fast (yellow), sampled from matplotlib's "plasma".
const PLASMA = [[13, 8, 135], [84, 2, 163], [139, 10, 165], [185, 50, 137], [219, 92, 104], [244, 136, 73],
                [254, 188, 43], [240, 249, 33]];
function speedColor(fraction) {
  const x = Math.min(Math.max(fraction, 0), 1) * (PLASMA.length - 1);
  const k = Math.min(Math.floor(x), PLASMA.length - 2), f = x - k;
  const a = PLASMA[k], b = PLASMA[k + 1];
  // sRGB values, as the colour bar shows them (THREE.Color keeps linear values; the renderer writes sRGB)
  return new THREE.Color().setRGB((a[0] + f * (b[0] - a[0])) / 255, (a[1] + f * (b[1] - a[1])) / 255,
                                  (a[2] + f * (b[2] - a[2])) / 255, THREE.SRGBColorSpace);
}

// ---- the extent of everything drawn --------------------------------------------------------------------------

const extent = new THREE.Box3();
if (scene.bounds) {
  extent.expandByPoint(new THREE.Vector3(...scene.bounds.min));
  extent.expandByPoint(new THREE.Vector3(...scene.bounds.max));
}
const problem = scene.problem || {};
for (const key of ['start', 'goal']) if (problem[key]) extent.expandByPoint(new THREE.Vector3(...problem[key]));
const samples = [];
if (segments.length) {
  const n = Math.max(400, Math.ceil((endTime - startTime) * 200));
  for (let i = 0; i <= n; ++i) {
    const t = startTime + (endTime - startTime) * i / n;
    const e = evaluate(t);
    samples.push({ t, p: e.p, speed: e.v.length() });
    extent.expandByPoint(e.p);
  }
}
if (extent.isEmpty()) extent.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
const size = extent.getSize(new THREE.Vector3());
const span = Math.max(size.x, size.y, size.z, 1e-3);
const center = extent.getCenter(new THREE.Vector3());
const radius = problem.vehicle_radius > 0 ? problem.vehicle_radius : span / 100;
const tubeRadius = Math.min(radius * 0.35, span / 150);

// ---- renderer, camera, lights --------------------------------------------------------------------------------

const container = document.getElementById('view');
let renderer;
try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
} catch (error) {
  document.getElementById('message').textContent = 'This viewer needs WebGL: ' + error.message;
  throw error;
}
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setSize(container.clientWidth, container.clientHeight);
renderer.setClearColor(0xf4f5f7);
renderer.localClippingEnabled = true;
container.appendChild(renderer.domElement);

const world = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, container.clientWidth / container.clientHeight, span / 1000, span * 50);
camera.up.set(0, 0, 1);
const planar = problem.dimension === 2;
const direction = planar ? new THREE.Vector3(-0.15, -0.6, 1.6) : new THREE.Vector3(-1.1, -1.6, 1.2);
camera.position.copy(center).addScaledVector(direction.normalize(), span * 1.6);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(center);
controls.update();

world.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(0.4, 0.7, 1.0);
world.add(sun);

// Obstacles above this height are cut away (3D problems: by default just above the trajectory, so that a
// ceiling does not hide it).
const cut = new THREE.Plane(new THREE.Vector3(0, 0, -1), extent.max.z + span);
const obstacleMaterial = new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.85, metalness: 0.0,
                                                          flatShading: true, clippingPlanes: [cut] });
const layers = { obstacles: new THREE.Group(), tree: new THREE.Group(), runs: new THREE.Group() };
for (const group of Object.values(layers)) world.add(group);

// ---- the world -----------------------------------------------------------------------------------------------

const obstacleLow = scene.bounds ? scene.bounds.min[2] : extent.min.z;
const obstacleHigh = scene.bounds ? scene.bounds.max[2] : extent.max.z;
function heightColor(z) {  // grey-blue, lighter higher up: depth in a voxel map
  const f = obstacleHigh > obstacleLow ? (z - obstacleLow) / (obstacleHigh - obstacleLow) : 0.5;
  return new THREE.Color().setRGB(0.42 + 0.35 * f, 0.47 + 0.33 * f, 0.55 + 0.3 * f, THREE.SRGBColorSpace);
}

function instanced(geometry, count, place) {
  const mesh = new THREE.InstancedMesh(geometry, obstacleMaterial, count);
  const m = new THREE.Matrix4(), p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
  for (let i = 0; i < count; ++i) {
    place(i, p, q, s);
    mesh.setMatrixAt(i, m.compose(p, q, s));
    mesh.setColorAt(i, heightColor(p.z));
  }
  mesh.instanceMatrix.needsUpdate = true;
  if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
  mesh.computeBoundingSphere();
  return mesh;
}

const shapes = scene.world || {};
// A voxel map's boxes as points: a long box (a merged run of voxels) as up to 8 squares along its longest edge, each
// as wide as the box's shortest edge or an eighth of its longest (1 vertex a square against 24 a box: software
// WebGL draws the hall's 3.7e5 boxes in about 16 s a frame, their points in about 1 s).
function boxPoints(d, count) {
  const positions = [], colors = [], sizes = [];
  for (let i = 0; i < count; ++i) {
    const c = [d[6 * i], d[6 * i + 1], d[6 * i + 2]], h = [d[6 * i + 3], d[6 * i + 4], d[6 * i + 5]];
    const long = h.indexOf(Math.max(...h));
    const pieces = Math.min(8, Math.max(1, Math.round(h[long] / Math.min(...h))));
    const color = heightColor(c[2]);
    for (let k = 0; k < pieces; ++k) {
      const p = c.slice();
      p[long] += h[long] * ((2 * k + 1) / pieces - 1);
      positions.push(...p);
      colors.push(color.r, color.g, color.b);
      sizes.push(2 * Math.max(Math.min(...h), h[long] / pieces));
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(positions), 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(colors), 3));
  geometry.setAttribute('edge', new THREE.BufferAttribute(new Float32Array(sizes), 1));
  geometry.userData.boxes = count;
  const material = new THREE.ShaderMaterial({
    uniforms: { scale: { value: 1 }, opacity: { value: 1 } },
    vertexShader: `attribute float edge; uniform float scale; varying vec3 vColor;
      #include <clipping_planes_pars_vertex>
      void main() {
        vColor = color;
        vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
        #include <clipping_planes_vertex>
        gl_Position = projectionMatrix * mvPosition;
        gl_PointSize = max(1.5, edge * scale / -mvPosition.z);
      }`,
    fragmentShader: `uniform float opacity; varying vec3 vColor;
      #include <clipping_planes_pars_fragment>
      void main() {
        #include <clipping_planes_fragment>
        gl_FragColor = vec4(vColor, opacity);
        #include <colorspace_fragment>
      }`,
    vertexColors: true, clipping: true, clippingPlanes: [cut],
  });
  const points = new THREE.Points(geometry, material);
  points.onBeforeRender = (r) => {  // pixels per metre at unit distance
    material.uniforms.scale.value = r.getSize(new THREE.Vector2()).y * r.getPixelRatio() /
                                    (2 * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2));
  };
  return points;
}

// maps of more boxes start as points (the panel switches to boxes); the page's address may set it: #points-above=N
const POINTS_ABOVE = Number(new URLSearchParams(location.hash.slice(1)).get('points-above') || 50000);
let boxMesh = null, boxCloud = null;
if (shapes.boxes && shapes.boxes.count > 0) {  // axis-aligned: centre, half extents
  const d = floatsOf(shapes.boxes.data);
  const makeBoxes = () => instanced(new THREE.BoxGeometry(2, 2, 2), shapes.boxes.count, (i, p, q, s) => {
    p.set(d[6 * i], d[6 * i + 1], d[6 * i + 2]);
    q.identity();
    s.set(d[6 * i + 3], d[6 * i + 4], d[6 * i + 5]);
  });
  if (shapes.boxes.count > POINTS_ABOVE) {
    boxCloud = boxPoints(d, shapes.boxes.count);
    layers.obstacles.add(boxCloud);
    boxMesh = { make: makeBoxes };  // built on the first switch to boxes
  } else layers.obstacles.add(makeBoxes());
}
if (shapes.rotated_boxes && shapes.rotated_boxes.count > 0) {  // centre, half extents, quaternion (x, y, z, w)
  const d = floatsOf(shapes.rotated_boxes.data);
  layers.obstacles.add(instanced(new THREE.BoxGeometry(2, 2, 2), shapes.rotated_boxes.count, (i, p, q, s) => {
    const o = 10 * i;
    p.set(d[o], d[o + 1], d[o + 2]);
    s.set(d[o + 3], d[o + 4], d[o + 5]);
    q.set(d[o + 6], d[o + 7], d[o + 8], d[o + 9]);
  }));
}
if (shapes.spheres && shapes.spheres.count > 0) {  // centre, radius
  const d = floatsOf(shapes.spheres.data);
  layers.obstacles.add(instanced(new THREE.SphereGeometry(1, 32, 16), shapes.spheres.count, (i, p, q, s) => {
    p.set(d[4 * i], d[4 * i + 1], d[4 * i + 2]);
    q.identity();
    s.setScalar(d[4 * i + 3]);
  }));
}
if (shapes.hulls && shapes.hulls.count > 0) {  // one mesh of every hull's triangles
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(floatsOf(shapes.hulls.vertices), 3));
  geometry.setIndex(new THREE.BufferAttribute(indicesOf(shapes.hulls.triangles), 1));
  geometry.computeVertexNormals();
  const material = obstacleMaterial.clone();
  material.clippingPlanes = [cut];  // (clone() copies the plane: the cut slider moves this one)
  material.color = heightColor((obstacleLow + obstacleHigh) / 2);
  layers.obstacles.add(new THREE.Mesh(geometry, material));
}
if (scene.bounds) {
  const box = new THREE.Box3(new THREE.Vector3(...scene.bounds.min), new THREE.Vector3(...scene.bounds.max));
  world.add(new THREE.Box3Helper(box, 0x555555));
}

// ---- the trajectory, contacts, start and goal ----------------------------------------------------------------

// A tube along points, ring i coloured colors[i] (unlit, so that its pixels keep the colour map's colours).
function tube(points, colors, tubeRadiusHere, sides = 8) {
  const n = points.length;
  const positions = new Float32Array(n * sides * 3), vertexColors = new Float32Array(n * sides * 3);
  const tangent = new THREE.Vector3(), normal = new THREE.Vector3(), binormal = new THREE.Vector3();
  const previous = new THREE.Vector3(0, 0, 1), offset = new THREE.Vector3();
  for (let i = 0; i < n; ++i) {
    tangent.subVectors(points[Math.min(i + 1, n - 1)], points[Math.max(i - 1, 0)]);
    if (tangent.lengthSq() < 1e-24) tangent.set(1, 0, 0);
    tangent.normalize();
    // parallel transport of the last normal, so that the tube does not twist
    normal.copy(previous).addScaledVector(tangent, -previous.dot(tangent));
    if (normal.lengthSq() < 1e-12)  // the first ring, or a turn of 90 degrees: any perpendicular
      normal.crossVectors(tangent, Math.abs(tangent.x) < 0.9 ? new THREE.Vector3(1, 0, 0) : new THREE.Vector3(0, 1, 0));
    normal.normalize();
    previous.copy(normal);
    binormal.crossVectors(tangent, normal);
    for (let k = 0; k < sides; ++k) {
      const a = 2 * Math.PI * k / sides;
      offset.copy(normal).multiplyScalar(Math.cos(a)).addScaledVector(binormal, Math.sin(a));
      const o = 3 * (i * sides + k);
      positions[o] = points[i].x + tubeRadiusHere * offset.x;
      positions[o + 1] = points[i].y + tubeRadiusHere * offset.y;
      positions[o + 2] = points[i].z + tubeRadiusHere * offset.z;
      vertexColors[o] = colors[i].r; vertexColors[o + 1] = colors[i].g; vertexColors[o + 2] = colors[i].b;
    }
  }
  const index = [];
  for (let i = 0; i + 1 < n; ++i)
    for (let k = 0; k < sides; ++k) {
      const a = i * sides + k, b = i * sides + (k + 1) % sides, c = a + sides, d = b + sides;
      index.push(a, c, b, b, c, d);
    }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(vertexColors, 3));
  geometry.setIndex(index);
  // drawn after the see-through obstacles, over them: the path stays visible inside a duct
  const mesh = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide,
                                                                      transparent: true, opacity: 1 }));
  mesh.renderOrder = 2;
  return mesh;
}

const maxSpeed = samples.reduce((m, s) => Math.max(m, s.speed), 0);
const minSpeed = samples.reduce((m, s) => Math.min(m, s.speed), samples.length ? Infinity : 0);
if (samples.length > 1)
  world.add(tube(samples.map((s) => s.p),
                 samples.map((s) => speedColor(maxSpeed > minSpeed ? (s.speed - minSpeed) / (maxSpeed - minSpeed) : 0)),
                 tubeRadius));

const contacts = scene.trajectory ? scene.trajectory.contacts : [];
const arrowLength = Math.max(5 * radius, span / 12);
for (const c of contacts) {  // over the see-through obstacles, as the trajectory
  const marker = new THREE.Mesh(new THREE.SphereGeometry(tubeRadius * 2.2, 16, 12),
                                new THREE.MeshBasicMaterial({ color: 0x111111, transparent: true, opacity: 1 }));
  marker.position.set(...c.position);
  marker.renderOrder = 2;
  world.add(marker);
  const arrow = new THREE.ArrowHelper(new THREE.Vector3(...c.normal).normalize(), new THREE.Vector3(...c.point),
                                      arrowLength, 0xd62728, arrowLength * 0.3, arrowLength * 0.15);
  arrow.traverse((part) => {
    if (part.material) Object.assign(part.material, { transparent: true, opacity: 1 });
    part.renderOrder = 2;
  });
  world.add(arrow);
}

function ball(position, r, color, wire = false) {
  const mesh = new THREE.Mesh(new THREE.SphereGeometry(r, 24, 16),
                              wire ? new THREE.MeshBasicMaterial({ color, wireframe: true, transparent: true, opacity: 0.5 })
                                   : new THREE.MeshStandardMaterial({ color, roughness: 0.5 }));
  mesh.position.set(...position);
  world.add(mesh);
  return mesh;
}
if (problem.start) ball(problem.start, radius * 1.2, 0xffffff);
if (problem.goal) {
  ball(problem.goal, radius * 1.2, 0xf2c12e);
  if (problem.goal_tolerance > 0) ball(problem.goal, problem.goal_tolerance, 0xc99a06, true);
}

const vehicle = new THREE.Mesh(new THREE.SphereGeometry(Math.max(radius, tubeRadius * 2.5), 32, 16),
                               new THREE.MeshBasicMaterial({ color: VEHICLE_COLOR, transparent: true, opacity: 1,
                                                             depthTest: false }));
vehicle.renderOrder = 3;  // on top of everything: never hidden
vehicle.visible = segments.length > 0;
world.add(vehicle);

// ---- the tree and the runs -----------------------------------------------------------------------------------

const tree = scene.tree;
if (tree && tree.vertex_count > 0) {
  const positions = floatsOf(tree.positions);
  if (tree.shown_edges > 0) {
    const edges = indicesOf(tree.edges);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(edges, 1));
    layers.tree.add(new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x7f8c8d, transparent: true,
                                                                                   opacity: 0.45 })));
  }
  const tags = new Uint8Array(bytesOf(tree.tags));
  for (const [tag, color] of [[0, 0x2ca02c], [1, 0xd62728]]) {
    const chosen = [];
    for (let i = 0; i < tags.length; ++i)
      if (tags[i] === tag) chosen.push(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    if (!chosen.length) continue;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(chosen), 3));
    layers.tree.add(new THREE.Points(geometry, new THREE.PointsMaterial({ color, size: 4, sizeAttenuation: false })));
  }
  layers.tree.visible = tree.shown_edges <= TREE_LIMIT_SHOWN;
}

const runs = scene.runs || [];
runs.forEach((run, k) => {
  const p = floatsOf(run.positions);
  const points = [];
  for (let i = 0; i + 2 < p.length; i += 3) points.push(new THREE.Vector3(p[i], p[i + 1], p[i + 2]));
  if (points.length < 2) return;
  const color = new THREE.Color(run.success ? (k % 2 ? 0x1f9e89 : 0x17becf) : 0xe8590c);
  layers.runs.add(tube(points, points.map(() => color), tubeRadius * 0.6, 6));
});

// ---- the panel ---------------------------------------------------------------------------------------------------

const escape = (text) => String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
const fmt = (x, digits = 3) => (Number.isFinite(x) ? Number(x.toPrecision(digits)).toString() : 'n/a');
const trajectory = scene.trajectory || {};
const panel = document.getElementById('panel');
let html = `<h1>${escape(scene.title || problem.name || 'cirrt plan')}</h1><div class="summary">`;
html += segments.length ? `${escape(trajectory.planner)}: ${fmt(endTime - startTime, 4)} s, ${contacts.length} contact${contacts.length === 1 ? '' : 's'}`
                        : `${escape(trajectory.planner || 'planner')}: no solution`;
if (runs.length) html += `<br>${runs.length} simulated run${runs.length === 1 ? '' : 's'}, ${runs.filter((r) => r.success).length} successful`;
html += '</div>';
html += `<div>speed (m/s)</div><div id="colorbar" style="background: linear-gradient(to right, ${PLASMA.map((c) => `rgb(${c})`).join(', ')})"></div>`;
html += `<div class="ticks"><span>${fmt(minSpeed)}</span><span>${fmt((minSpeed + maxSpeed) / 2)}</span><span>${fmt(maxSpeed)}</span></div>`;
html += '<div class="legend"><span class="dot" style="background:#ff00ff"></span>vehicle' +
        '<span class="dot" style="background:#111"></span>contact<span class="swatch" style="background:#d62728"></span>normal</div>';
if (runs.length) html += '<div class="legend"><span class="swatch" style="background:#17becf"></span>executed (success)' +
                         '<span class="swatch" style="background:#e8590c"></span>(failure)</div>';
html += '<label><input type="checkbox" id="show-obstacles" checked> obstacles';
const obstacleCount = ['boxes', 'rotated_boxes', 'spheres', 'hulls'].reduce((n, k) => n + (shapes[k] ? shapes[k].count : 0), 0);
html += ` (${obstacleCount})</label>`;
if (boxCloud) html += '<label><input type="checkbox" id="as-boxes"> the map\'s boxes as boxes, not points (slow without a GPU)</label>';
if (tree) html += `<label><input type="checkbox" id="show-tree"${layers.tree.visible ? ' checked' : ''}> tree (${tree.vertex_count} nodes, ${tree.shown_edges === tree.total_edges ? tree.total_edges : `${tree.shown_edges} of ${tree.total_edges}`} edges)</label>`;
if (runs.length) html += '<label><input type="checkbox" id="show-runs" checked> executed paths</label>';
html += '<label>obstacle opacity <input type="range" id="opacity" min="5" max="100" style="width: 120px"></label>';
if (!planar) html += '<label>cut obstacles above z = <span id="cut-value"></span> m<br><input type="range" id="cut" min="0" max="1000" value="1000" style="width: 100%"></label>';
if (contacts.length) {
  html += '<table><tr><th>t (s)</th><th>|v| before</th><th>after</th><th class="name">obstacle</th></tr>';
  for (const c of contacts)
    html += `<tr><td>${fmt(c.t, 4)}</td><td>${fmt(c.speed_before)}</td><td>${fmt(c.speed_after)}</td><td class="name" title="${escape(c.obstacle)}">${escape(c.obstacle)}</td></tr>`;
  html += '</table>';
}
panel.innerHTML = html;

let dirty = true;
const redraw = () => { dirty = true; };
controls.addEventListener('change', redraw);
for (const [id, layer] of [['show-obstacles', layers.obstacles], ['show-tree', layers.tree], ['show-runs', layers.runs]]) {
  const box = document.getElementById(id);
  if (box) box.addEventListener('change', () => { layer.visible = box.checked; redraw(); });
}
const asBoxes = document.getElementById('as-boxes');
if (asBoxes)
  asBoxes.addEventListener('change', () => {
    if (!boxMesh.mesh) boxMesh.mesh = boxMesh.make();
    layers.obstacles.remove(asBoxes.checked ? boxCloud : boxMesh.mesh);
    layers.obstacles.add(asBoxes.checked ? boxMesh.mesh : boxCloud);
    setOpacity(Number(opacitySlider.value));
  });
const opacitySlider = document.getElementById('opacity');
function setOpacity(percent) {
  for (const m of [obstacleMaterial, ...layers.obstacles.children.map((o) => o.material)]) {
    if (m.uniforms && m.uniforms.opacity) m.uniforms.opacity.value = percent / 100;
    m.opacity = percent / 100;
    m.transparent = percent < 100;
    m.depthWrite = percent >= 100;
    m.needsUpdate = true;
  }
  redraw();
}
opacitySlider.value = obstacleCount > OPAQUE_ABOVE ? '100' : '30';
opacitySlider.addEventListener('input', () => setOpacity(Number(opacitySlider.value)));
setOpacity(Number(opacitySlider.value));
const cutSlider = document.getElementById('cut');
const cutLow = extent.min.z, cutHigh = Math.max(obstacleHigh, extent.max.z) + 1e-3;
function setCut(z) {
  cut.constant = z;
  document.getElementById('cut-value').textContent = fmt(z);
  redraw();
}
if (cutSlider) {
  cutSlider.addEventListener('input', () => setCut(cutLow + (cutHigh - cutLow) * cutSlider.value / 1000));
  // by default just above the trajectory (its top plus the vehicle), when something lies above that
  const top = samples.length ? samples.reduce((m, s) => Math.max(m, s.p.z), -Infinity) + 2 * radius : cutHigh;
  const start = Math.min(top, cutHigh);
  cutSlider.value = String(Math.round(1000 * (start - cutLow) / (cutHigh - cutLow)));
  setCut(start);
}

// ---- time ----------------------------------------------------------------------------------------------------

const slider = document.getElementById('time');
const readout = document.getElementById('readout');
let time = startTime;
function setTime(t) {
  time = Math.min(Math.max(t, startTime), endTime);
  if (segments.length) {
    const e = evaluate(time);
    vehicle.position.copy(e.p);
    readout.textContent = `t = ${time.toFixed(3)} s  |v| = ${e.v.length().toFixed(2)} m/s  z = ${e.p.z.toFixed(2)} m`;
  } else readout.textContent = 'no trajectory';
  redraw();
}
slider.addEventListener('input', () => setTime(startTime + (endTime - startTime) * slider.value / 1000));
let playing = false, last = 0;
const play = document.getElementById('play');
play.addEventListener('click', () => {
  playing = !playing && segments.length > 0;
  if (playing && time >= endTime) setTime(startTime);
  play.innerHTML = playing ? '&#10074;&#10074;' : '&#9654;';
  last = performance.now();
});

window.addEventListener('resize', () => {
  camera.aspect = container.clientWidth / container.clientHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(container.clientWidth, container.clientHeight);
  redraw();
});

let frames = 0;
renderer.setAnimationLoop((now) => {
  if (playing) {
    setTime(time + (now - last) / 1000);
    slider.value = String(Math.round(1000 * (time - startTime) / Math.max(endTime - startTime, 1e-9)));
    if (time >= endTime) play.click();
  }
  last = now;
  if (dirty) {
    renderer.render(world, camera);
    dirty = false;
    ++frames;
  }
});
setTime(startTime);

// For scripts and the page test: the state of the view, read without touching the page.
window.cirrtViewer = {
  ready: true,
  startTime, endTime,
  frames: () => frames,
  time: () => time,
  vehicle: () => vehicle.position.toArray(),
  // the obstacles drawn: an instanced mesh's instances, the boxes of a point cloud, one for a hull mesh
  obstacleInstances: () => layers.obstacles.children.reduce(
    (n, m) => n + (m.isInstancedMesh ? m.count : m.isPoints ? m.geometry.userData.boxes : 1), 0),
  // one frame drawn now and waited for (ms): how interactive the view is on this machine
  renderMilliseconds: () => {
    const start = performance.now();
    renderer.render(world, camera);
    const gl = renderer.getContext();  // reading a pixel waits for the frame (finish() need not)
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    return performance.now() - start;
  },
  setTime,
};
