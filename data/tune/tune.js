// tune.js: the page of mv-tune(1): the panel of coefficients, the valve
// in three.js, the API calls.  No network beyond the server that sent it.
'use strict';

// The paper's names and units, grouped by region ("Values of coefficients").
const GROUPS = [
  ['Load and mesh', [['pressure', 'p, load on the leaflets', 'mmHg'], ['N', 'N, mesh size (power of two)', '']]],
  ['Scales', [['tau_pressure', 'p in tau = p / tau_length', 'mmHg'], ['tau_length', 'tau_length (p/tau = 0.055)', 'cm'],
    ['ell', 'ell, length unit', 'cm']]],
  ['Anterior leaflet', [['alpha_ant', 'alpha, circumferential max tension', 'tau'], ['a_ant', 'a, circumferential length', 'ell'],
    ['beta_ant', 'beta, radial max tension', 'tau'], ['b_ant', 'b, radial length', 'ell']]],
  ['Posterior leaflet', [['alpha_post', 'alpha, circumferential max tension', 'tau'], ['a_post', 'a, circumferential length', 'ell'],
    ['beta_post', 'beta, radial max tension', 'tau'], ['b_post', 'b, radial length', 'ell']]],
  ['Rings (hoops)', [['alpha_hoops', 'alpha, circumferential max tension', 'tau'], ['a_hoops', 'a, circumferential length', 'ell'],
    ['b_hoops', 'b, radial length', 'ell']]],
  ['Edge connectors', [['alpha_edge', 'alpha, circumferential max tension', 'tau'], ['a_edge', 'a, circumferential length', 'ell'],
    ['beta_edge', 'beta, radial max tension', 'tau'], ['b_edge', 'b, radial length', 'ell']]],
  ['Chordae trees', [['tree_scale', 'gamma_0,1 scale of every tree', 'tau'], ['root_ratio', 'gamma_root / gamma_0,1', ''],
    ['mult_ant', 'anterior trees multiplier', ''], ['mult_comm', 'commissural trees multiplier', ''],
    ['mult_post', 'posterior central trees multiplier', ''], ['leaf_length', 'c_0, leaf link length', 'ell/N'],
    ['root_div', 'c_root = ell / root_div', '']]],
  ['Papillary roots (x, y, z)', []],
];

const $ = (id) => document.getElementById(id);
let state = null;            // the server's state
let pending = null;          // the change being sent
let renderer, scene, camera, controls, loadedGroup = null, unloadedGroup = null;
let lastRange = null;
let arrived = 0;             // when the last answer came (ms)

// A solution is not a valve when links end far shorter than their law's
// length (a coefficient far out of scale): said, not only drawn.
function collapseWarning(j) {
  return j.collapsed > 0 ? '\nwarning: ' + j.collapsed + ' links shorter than 0.1 of their law\'s length' +
    ' (shortest ' + fmt(j.shortest, 3) + '): a collapsed valve?' : '';
}

function status(text, error) {
  $('status').textContent = text;
  $('status').className = error ? 'error' : '';
}

// The page's requests go one at a time: the server refuses a change that
// comes while it solves another (409), and this page should not be the
// other client.
let queue = Promise.resolve();
function call(path, body) {
  const run = () => send(path, body);
  const p = queue.then(run, run);
  queue = p.catch(() => {});
  return p;
}

async function send(path, body) {
  const opt = body === undefined ? {} :
    { method: 'POST', body: new URLSearchParams(body), headers: { 'Content-Type': 'application/x-www-form-urlencoded' } };
  const r = await fetch(path, opt);
  arrived = performance.now();
  let j;
  try { j = await r.json(); } catch (e) { j = { ok: false, error: 'HTTP ' + r.status + ': not JSON' }; }
  if (!j.ok) throw new Error(j.error || ('HTTP ' + r.status));
  return j;
}

// ---- the panel --------------------------------------------------------

function knownKeys() {
  const k = new Set();
  GROUPS.forEach((g) => g[1].forEach((e) => k.add(e[0])));
  return k;
}

function valueOf(key) {
  if (key === 'pressure') return [state.pressure];
  if (key === 'N') return [state.N];
  const p = state.params.find((q) => q.key === key);
  return p ? p.v : null;
}

function inputRow(parent, key, label, unit) {
  const v = valueOf(key);
  if (!v) return;
  const row = document.createElement('div');
  row.className = 'row';
  const l = document.createElement('label');
  l.textContent = label;
  l.title = key;
  row.appendChild(l);
  v.forEach((x, i) => {
    const inp = document.createElement('input');
    inp.type = 'number';
    inp.step = 'any';
    inp.id = 'in-' + key + (v.length > 1 ? '-' + i : '');
    inp.dataset.key = key;
    if (v.length > 1) inp.className = 'v3';
    inp.addEventListener('change', () => change(key));
    row.appendChild(inp);
  });
  if (v.length === 1 && key !== 'N' && key !== 'edge_rows') {
    [-5, 5].forEach((pc) => {
      const b = document.createElement('button');
      b.textContent = (pc > 0 ? '+' : '\u2212') + Math.abs(pc) + '%';
      b.id = 'step-' + key + (pc > 0 ? '-up' : '-down');
      b.addEventListener('click', () => {
        const inp = $('in-' + key);
        inp.value = +(Number(inp.value) * (1 + pc / 100)).toPrecision(12);
        change(key);
      });
      row.appendChild(b);
    });
  }
  const u = document.createElement('span');
  u.className = 'unit';
  u.textContent = unit;
  row.appendChild(u);
  parent.appendChild(row);
}

function buildPanel() {
  const box = $('coeffs');
  const known = knownKeys();
  box.textContent = '';
  GROUPS.forEach(([title, entries]) => {
    const h = document.createElement('h2');
    h.textContent = title;
    box.appendChild(h);
    entries.forEach((e) => inputRow(box, e[0], e[1], e[2]));
    if (title.startsWith('Papillary'))
      state.params.filter((p) => /^root\d/.test(p.key)).forEach((p) => inputRow(box, p.key, p.key + ' (tree ' + p.key.slice(4) + ')', 'cm'));
  });
  const rest = state.params.filter((p) => !known.has(p.key) && !/^root\d/.test(p.key));
  if (rest.length) {
    const h = document.createElement('h2');
    h.textContent = 'Other coefficients';
    box.appendChild(h);
    rest.forEach((p) => inputRow(box, p.key, p.key, ''));
  }
}

function fillPanel() {
  document.querySelectorAll('#coeffs input').forEach((inp) => {
    const v = valueOf(inp.dataset.key);
    const m = inp.id.match(/-(\d)$/);
    inp.value = v ? v[m && v.length > 1 ? +m[1] : 0] : '';
  });
  $('undo').disabled = !state.undo;
  $('redo').disabled = !state.redo;
}

function fieldValue(key) {
  const v = valueOf(key);
  if (v.length === 1) return $('in-' + key).value.trim();
  return v.map((_, i) => $('in-' + key + '-' + i).value.trim()).join(',');
}

// One change: the key's value from its inputs, solved by the server.
async function change(key) {
  if (pending) { status('busy: the last change is still being solved', true); fillPanel(); return; }
  const body = { rev: String(state.rev) };
  body[key] = fieldValue(key);
  pending = key;
  status('solving: ' + key + ' = ' + body[key]);
  try {
    apply(await call('api/set', body));
  } catch (e) {
    status('refused, the last good valve kept: ' + e.message, true);
    fillPanel();
  }
  pending = null;
}

async function history(what) {
  try { apply(await call('api/' + what, { rev: String(state.rev) })); } catch (e) { status(e.message, true); }
}

async function save() {
  try {
    const j = await call('api/save', {});
    status('saved revision ' + j.rev + ': ' + j.params + ' and ' + j.valve + ' (in mv-tune\'s start directory)');
  } catch (e) { status('save: ' + e.message, true); }
}

function fmt(x, d) { return x === null || x === undefined ? '-' : Number(x).toPrecision(d || 4); }

function judgeText(j) {
  const lines = [];
  lines.push('free-edge coaptation (nearest vertex of the other leaflet):');
  ['anterior', 'posterior'].forEach((n, i) =>
    lines.push('  ' + n.padEnd(10) + j.touching[i] + '/' + j.edge[i] + ' points within ' + fmt(j.touch, 3) +
      ' cm, largest gap ' + fmt(j.gap[i], 3) + ' cm'));
  lines.push('leaflet intersections (mv-info): ' + j.intersections);
  lines.push('links shorter than 0.1 of their law\'s length: ' + j.collapsed + ' (shortest ' + fmt(j.shortest, 3) + ')');
  const byRegion = {};
  j.tension.forEach((t) => { byRegion[t.region] = { t }; });
  j.length.forEach((t) => { (byRegion[t.region] = byRegion[t.region] || {}).l = t; });
  j.strain.forEach((t) => { (byRegion[t.region] = byRegion[t.region] || {}).s = t; });
  lines.push('region          tension min..max dyn    length min..max cm' + (j.strain.length ? '   strain min..max' : ''));
  Object.keys(byRegion).forEach((r) => {
    const e = byRegion[r];
    let s = '  ' + r.padEnd(14) + (e.t ? (fmt(e.t.min, 3) + '..' + fmt(e.t.max, 3)).padEnd(22) : ''.padEnd(22)) +
      (e.l ? (fmt(e.l.min, 3) + '..' + fmt(e.l.max, 3)).padEnd(20) : '');
    if (e.s) s += fmt(e.s.min, 3) + '..' + fmt(e.s.max, 3);
    lines.push(s);
  });
  lines.push('ring: perimeter ' + fmt(j.ring[0]) + ' cm, area ' + fmt(j.ring[1]) + ' cm^2, ' +
    fmt(j.ring[2]) + ' x ' + fmt(j.ring[3]) + ' cm');
  lines.push('papillary roots (x, y, z; depth below the ring), cm:');
  j.roots.forEach((r) => lines.push('  ' + r.slice(0, 3).map((x) => fmt(x, 4).padStart(8)).join(' ') + '   ' + fmt(r[3], 4)));
  return lines.join('\n');
}

// ---- the view ---------------------------------------------------------

// A viridis-like ramp, t in [0, 1].
const RAMP = [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551], [0.369, 0.789, 0.383], [0.993, 0.906, 0.144]];
function ramp(t) {
  t = Math.min(1, Math.max(0, t)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(t)), f = t - i;
  return RAMP[i].map((c, k) => c + f * (RAMP[i + 1][k] - c));
}

function tensionRange(v) {
  let lo = Infinity, hi = -Infinity;
  v.tension.forEach((t) => { if (t > 0) { lo = Math.min(lo, t); hi = Math.max(hi, t); } });
  if (!(hi > lo)) { lo = 1; hi = 10; }
  return [Math.log10(lo), Math.log10(hi)];
}

function legend(range) {
  const c = $('bar'), g = c.getContext('2d');
  for (let x = 0; x < c.width; x++) {
    const col = ramp(x / (c.width - 1));
    g.fillStyle = 'rgb(' + col.map((v) => Math.round(255 * v)).join(',') + ')';
    g.fillRect(x, 0, 1, c.height);
  }
  const ticks = $('ticks');
  ticks.textContent = '';
  for (let p = Math.ceil(range[0]); p <= Math.floor(range[1]); p++) {
    const s = document.createElement('span');
    s.style.position = 'absolute';
    s.style.left = Math.round((p - range[0]) / (range[1] - range[0]) * 200) + 'px';
    s.textContent = '1e' + p;
    ticks.appendChild(s);
  }
}

function initView() {
  const view = $('view');
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    const d = document.createElement('div');
    d.id = 'nogl';
    d.textContent = 'no WebGL in this browser: ' + e.message;
    view.appendChild(d);
    return;
  }
  renderer.setClearColor(0xffffff);
  view.insertBefore(renderer.domElement, view.firstChild);
  scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.7));
  const sun = new THREE.DirectionalLight(0xffffff, 0.5);
  sun.position.set(3, -4, 6);
  scene.add(sun);
  camera = new THREE.PerspectiveCamera(35, 1, 0.01, 200);
  controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.addEventListener('change', draw);
  window.addEventListener('resize', resize);
  resize();
  viewFrom('oblique');
}

function resize() {
  if (!renderer) return;
  const v = $('view');
  renderer.setSize(v.clientWidth, v.clientHeight);
  camera.aspect = v.clientWidth / Math.max(1, v.clientHeight);
  camera.updateProjectionMatrix();
  draw();
}

function draw() {
  if (!renderer) return;
  renderer.render(scene, camera);
  placeLabels();
}

// The box around what is drawn (both valves when the unloaded one is
// beside the loaded): the view is fitted to it, from any direction.
function drawnBox() {
  const box = new THREE.Box3();
  [loadedGroup, unloadedGroup].forEach((g) => { if (g) box.expandByObject(g); });
  if (box.isEmpty()) box.set(new THREE.Vector3(-3, -3, -4), new THREE.Vector3(2, 3, 1));
  return box;
}

function viewFrom(which) {
  if (!camera) return;
  const box = drawnBox(), c = box.getCenter(new THREE.Vector3());
  const r = box.getSize(new THREE.Vector3()).length() / 2;
  // the narrower of the vertical and horizontal fields of view holds the sphere
  const half = Math.atan(Math.tan(camera.fov * Math.PI / 360) * Math.min(1, camera.aspect));
  const far = 1.05 * r / Math.sin(half);
  const dir = which === 'atrium' ? new THREE.Vector3(0, 0, 1) : which === 'side' ? new THREE.Vector3(0, -1, 0.06)
    : new THREE.Vector3(0.6, -0.7, 0.45);   // three quarters
  camera.up.set(which === 'atrium' ? 1 : 0, 0, which === 'atrium' ? 0 : 1);
  camera.position.copy(c).addScaledVector(dir.normalize(), far);
  controls.target.copy(c);
  controls.update();
  draw();
  document.body.dataset.fit = fits(box) ? 'inside' : 'cut';
}

// Whether every corner of box is on screen from the camera as it is.
function fits(box) {
  camera.updateMatrixWorld();
  for (let i = 0; i < 8; i++) {
    const p = new THREE.Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
    p.project(camera);
    if (Math.abs(p.x) > 1 || Math.abs(p.y) > 1) return false;
  }
  return true;
}

// Names over the two valves when both are drawn, where each one's top is
// on screen.
function placeLabels() {
  const both = loadedGroup && unloadedGroup;
  [['label-loaded', loadedGroup], ['label-unloaded', unloadedGroup]].forEach(([id, g]) => {
    const l = $(id);
    l.style.display = both ? 'block' : 'none';
    if (!both) return;
    const b = new THREE.Box3().setFromObject(g), p = b.getCenter(new THREE.Vector3());
    p.z = b.max.z;
    p.project(camera);
    const v = $('view');
    l.style.left = Math.round((p.x + 1) / 2 * v.clientWidth) + 'px';
    l.style.top = Math.round((1 - p.y) / 2 * v.clientHeight) + 'px';
  });
}

// Triangles of the leaflet quads (j, k) whose corners exist; a quad
// belongs to the leaflet all its non-ring corners are on.
function leafletTriangles(v, region) {
  const at = new Map(), reg = (i) => v.vregions[v.vreg[i]];
  for (let i = 0; i < v.j.length; i++) if (v.j[i] > 0 && v.k[i] > 0 && reg(i) !== 'papillary' && reg(i) !== 'chordae') at.set(v.j[i] + ',' + v.k[i], i);
  const out = [];
  at.forEach((i, key) => {
    const [j, k] = key.split(',').map(Number);
    const q = [i, at.get((j + 1) + ',' + k), at.get((j + 1) + ',' + (k + 1)), at.get(j + ',' + (k + 1))];
    if (q.some((x) => x === undefined)) return;
    const own = q.filter((x) => reg(x) !== 'ring').map(reg);
    if (!own.length || own.some((r) => r !== region)) return;
    out.push(q[0], q[1], q[2], q[0], q[2], q[3]);
  });
  return out;
}

// Link ends and colours (tension on the log scale range) into lp, lc.
function fillLines(v, range, lp, lc) {
  for (let l = 0; l < v.a.length; l++) {
    const col = ramp((Math.log10(Math.max(v.tension[l], 1e-30)) - range[0]) / (range[1] - range[0]));
    for (let e = 0; e < 2; e++) {
      const p = e ? v.b[l] : v.a[l];
      for (let d = 0; d < 3; d++) { lp[6 * l + 3 * e + d] = v.x[3 * p + d]; lc[6 * l + 3 * e + d] = col[d]; }
    }
  }
}

// The positions of a region's vertices as text: what must match for a
// drawing to be updated in place (the ring and the roots are fixed).
function regionKey(v, region) {
  const out = [];
  for (let i = 0; i < v.j.length; i++) if (v.vregions[v.vreg[i]] === region) out.push(v.x[3 * i], v.x[3 * i + 1], v.x[3 * i + 2]);
  return out.join(',');
}

function valveGroup(v, range) {
  const g = new THREE.Group();
  const pos = new THREE.BufferAttribute(new Float32Array(v.x), 3);
  // links, coloured by tension
  const lg = new THREE.BufferGeometry();
  lg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6 * v.a.length), 3));
  lg.setAttribute('color', new THREE.BufferAttribute(new Float32Array(6 * v.a.length), 3));
  fillLines(v, range, lg.attributes.position.array, lg.attributes.color.array);
  g.add(new THREE.LineSegments(lg, new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors })));
  // leaflet surfaces: tinted, see-through
  const surfaces = [['anterior', 0x7fa7d6], ['posterior', 0xe0ae7a]].map(([r, colour]) => {
    const sg = new THREE.BufferGeometry();
    sg.setAttribute('position', pos);
    sg.setIndex(leafletTriangles(v, r));
    sg.computeVertexNormals();
    g.add(new THREE.Mesh(sg, new THREE.MeshLambertMaterial({ color: colour, side: THREE.DoubleSide, transparent: true, opacity: 0.55, depthWrite: false })));
    return sg;
  });
  // the ring, a tube through its points in j order
  const ring = [];
  for (let i = 0; i < v.j.length; i++) if (v.vregions[v.vreg[i]] === 'ring') ring[v.j[i] - 1] = new THREE.Vector3(v.x[3 * i], v.x[3 * i + 1], v.x[3 * i + 2]);
  const pts = ring.filter((p) => p);
  if (pts.length > 2) g.add(new THREE.Mesh(new THREE.TubeGeometry(new THREE.CatmullRomCurve3(pts, true), 4 * pts.length, 0.035, 6, true), new THREE.MeshLambertMaterial({ color: 0x333333 })));
  // papillary roots
  const sphere = new THREE.SphereGeometry(0.06, 12, 8), red = new THREE.MeshLambertMaterial({ color: 0xa02020 });
  for (let i = 0; i < v.j.length; i++) if (v.vregions[v.vreg[i]] === 'papillary') {
    const s = new THREE.Mesh(sphere, red);
    s.position.set(v.x[3 * i], v.x[3 * i + 1], v.x[3 * i + 2]);
    g.add(s);
  }
  g.userData = { nv: v.j.length, nl: v.a.length, lines: lg, surfaces, pos,
    fixed: regionKey(v, 'ring') + ';' + regionKey(v, 'papillary') };
  return g;
}

// The same mesh, ring and roots: new positions and colours into the
// drawing as it is (no new geometry, material or shader: a change is on
// screen sooner).  false when it must be built anew.
function refresh(g, v, range) {
  const u = g && g.userData;
  if (!u || u.nv !== v.j.length || u.nl !== v.a.length || u.fixed !== regionKey(v, 'ring') + ';' + regionKey(v, 'papillary')) return false;
  fillLines(v, range, u.lines.attributes.position.array, u.lines.attributes.color.array);
  u.lines.attributes.position.needsUpdate = true;
  u.lines.attributes.color.needsUpdate = true;
  u.pos.array.set(v.x);
  u.pos.needsUpdate = true;
  u.surfaces.forEach((sg) => sg.computeVertexNormals());
  return true;
}

function dispose(g) {
  if (!g) return;
  scene.remove(g);
  g.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
}

function showValve(v) {
  if (!scene || !v) return;
  lastRange = tensionRange(v);
  legend(lastRange);
  if (!refresh(loadedGroup, v, lastRange)) {
    const fresh = !loadedGroup;
    dispose(loadedGroup);
    loadedGroup = valveGroup(v, lastRange);
    scene.add(loadedGroup);
    if (fresh) viewFrom('oblique');
  }
  draw();
}

async function showUnloaded() {
  if (!scene) return;
  dispose(unloadedGroup);
  unloadedGroup = null;
  if (!$('unloaded').checked) { viewFrom('oblique'); return; }
  try {
    const j = await call('api/unloaded');
    unloadedGroup = valveGroup(j.valve, lastRange || tensionRange(j.valve));
    unloadedGroup.position.set(0, 6, 0);   // beside the loaded valve, toward +y
    scene.add(unloadedGroup);
    $('label-loaded').textContent = 'loaded, ' + Number(state.pressure.toPrecision(4)) + ' mmHg';
    $('label-unloaded').textContent = 'unloaded, p = 0 (collagen law)';
    $('judge').textContent = judgeText(state.judge) + '\n\nthe unloaded valve (p = 0, collagen law):\n' + judgeText(j.judge);
    viewFrom('oblique');
  } catch (e) { status('unloaded valve: ' + e.message, true); }
}

// ---- state ------------------------------------------------------------

function apply(j) {
  const first = !state || state.N !== j.state.N;
  state = j.state;
  if (first) buildPanel();
  fillPanel();
  if (j.valve) showValve(j.valve);
  const s = state.solve;
  // an undo or redo solves nothing (stages 0): the kept solution's residual
  status('revision ' + state.rev + ': ' + s.changed + '\n' + (s.stages === 0 ? 'a kept solution, nothing solved' :
    s.iterations + ' Newton steps' + (s.stages > 1 ? ' in ' + s.stages + ' stages' : '') +
    (s.warm ? ' from the previous solution' : ' from the mesh')) +
    ', |F| ' + fmt(s.residual, 3) + ' dyn' + (s.stages === 0 ? '' : ', solved in ' + fmt(s.seconds, 3) + ' s') +
    collapseWarning(state.judge), state.judge.collapsed > 0);
  $('judge').textContent = judgeText(state.judge);
  if ($('unloaded').checked) showUnloaded();
  document.title = 'mv-tune rev ' + state.rev;
  document.body.dataset.rev = state.rev;
  // on screen at the next frame: the time from the answer's arrival
  const built = performance.now() - arrived;
  requestAnimationFrame(() => {
    const ms = performance.now() - arrived;
    document.body.dataset.drawn = state.rev + ' ' + (ms / 1000).toFixed(4) + ' ' + (built / 1000).toFixed(4);
    $('status').textContent += ', on screen ' + fmt(ms / 1000, 2) + ' s after the answer came';
  });
}

// Test actions in the address: ?test=key:value sets the input and fires
// its change, ?unloaded=1 ticks the box, as a person would.
function testAction() {
  if (/[?&]unloaded=1/.test(location.search)) { $('unloaded').checked = true; $('unloaded').dispatchEvent(new Event('change')); }
  const m = location.search.match(/[?&]test=([a-z_0-9]+):([^&]+)/);
  if (!m) return;
  const inp = $('in-' + m[1]);
  if (!inp) { status('test: no control for ' + m[1], true); return; }
  inp.value = decodeURIComponent(m[2]);
  inp.dispatchEvent(new Event('change'));
}

async function start() {
  initView();
  $('undo').onclick = () => history('undo');
  $('redo').onclick = () => history('redo');
  $('save').onclick = save;
  $('atrium').onclick = () => viewFrom('atrium');
  $('side').onclick = () => viewFrom('side');
  $('unloaded').onchange = showUnloaded;
  try {
    apply(await call('api/valve'));
    testAction();
  } catch (e) { status('cannot reach mv-tune: ' + e.message, true); }
}

start();
