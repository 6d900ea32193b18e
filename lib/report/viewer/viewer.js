// report.html's interactive 3D view (bundled with three.js by esbuild at build
// time, inlined into the page by lib/report/report_viewer_assets; see
// docs/report-html.md). Reads the page's #view-data (decimated boundary faces,
// block edges, singular curves; lib/report/view_data.h) and #report-data
// (report.json), draws them with WebGL and links picking to the table whose id
// view-data names: clicking a face selects its block/patch row, clicking a row
// selects the faces. Nothing is fetched: every input is in the page.
//
// window.hexsweepView is a small hook for tests and tools: select(id),
// selected(), colourMode(name), screenOf(id), clickAt(x, y), canvasStats(),
// legend(), pixelAt(x, y). <body data-view3d="ready|no-webgl|error: ...">.
import {
  AmbientLight,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PerspectiveCamera,
  Raycaster,
  Scene,
  SphereGeometry,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const BACKGROUND = 0xf4f6fa;

function decode(array) {
  // {type: 'u8'|'u16'|'u32'|'i16'|'i32'|'f32', data: base64 little-endian}
  const bin = atob(array.data);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  const T = { u8: Uint8Array, u16: Uint16Array, u32: Uint32Array, i16: Int16Array, i32: Int32Array, f32: Float32Array }[array.type];
  if (!T) throw new Error('view-data: unknown array type ' + array.type);
  return new T(bytes.buffer, 0, bytes.length / T.BYTES_PER_ELEMENT);
}

// Same hues as the SVG pictures (lib/report/svg_mesh_view.cpp block_colour).
function hsl(h, s, l) {
  const f = (n) => {
    const k = (n + h * 12) % 12;
    const a = s * Math.min(l, 1 - l);
    return l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1));
  };
  return [f(0), f(8), f(4)];
}
function blockColour(id) {
  if (id < 0) return [0.7, 0.7, 0.7];
  const h = (0.07 + 0.6180339887498949 * id) % 1;
  return hsl(h, 0.62, 0.58);
}
// Scaled Jacobian in [-1, 1]: <= 0 red (inverted), then orange -> yellow -> green -> blue at 1.
const SJ_STOPS = [
  [0.0, [0.80, 0.10, 0.10]],
  [0.001, [0.95, 0.45, 0.15]],
  [0.3, [0.98, 0.82, 0.25]],
  [0.6, [0.45, 0.78, 0.35]],
  [1.0, [0.20, 0.45, 0.85]],
];
function sjColour(v) {
  if (!(v > 0)) return SJ_STOPS[0][1];
  for (let i = 1; i < SJ_STOPS.length; ++i) {
    const [t1, c1] = SJ_STOPS[i];
    if (v <= t1) {
      const [t0, c0] = SJ_STOPS[i - 1];
      const a = (v - t0) / (t1 - t0);
      return [0, 1, 2].map((k) => c0[k] + a * (c1[k] - c0[k]));
    }
  }
  return SJ_STOPS[SJ_STOPS.length - 1][1];
}
const STATUS_COLOUR = { certified: [0.25, 0.68, 0.38], negative: [0.80, 0.10, 0.10], undecided: [0.93, 0.62, 0.10] };
const toLinear = (c) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
const css = (c) => 'rgb(' + c.map((x) => Math.round(255 * x)).join(',') + ')';

function start() {
  const body = document.body;
  const canvas = document.getElementById('view3d');
  const dataNode = document.getElementById('view-data');
  if (!canvas || !dataNode) return;
  const view = JSON.parse(dataNode.textContent);
  const report = JSON.parse(document.getElementById('report-data').textContent);
  const status = document.getElementById('view3d-status');

  let renderer;
  try {
    renderer = new WebGLRenderer({ canvas, antialias: true });
  } catch (e) {
    body.setAttribute('data-view3d', 'no-webgl');
    if (status) status.textContent = '3D view needs WebGL, which this browser does not offer; the pictures below show the same geometry.';
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);

  // --- geometry: polygons (4 indices, a triangle repeats its last) -> flat triangles
  const q = decode(view.positions);
  const o = view.origin, s = view.scale;
  const nv = q.length / 3;
  const P = new Float32Array(3 * nv);
  for (let i = 0; i < nv; ++i) for (let k = 0; k < 3; ++k) P[3 * i + k] = o[k] + q[3 * i + k] * s[k];
  const polys = view.polygons ? decode(view.polygons) : new Uint32Array(0);
  const polyBlock = view.block ? decode(view.block) : new Int32Array(0);
  const polyValue = view.value ? decode(view.value) : null;
  const valueScale = view.value ? view.value.scale || 1 : 1;
  const np = polys.length / 4;
  const triPoly = [];
  const pos = [];
  for (let p = 0; p < np; ++p) {
    const a = polys[4 * p], b = polys[4 * p + 1], c = polys[4 * p + 2], d = polys[4 * p + 3];
    const tris = d === c ? [[a, b, c]] : [[a, b, c], [a, c, d]];
    for (const t of tris) {
      for (const v of t) pos.push(P[3 * v], P[3 * v + 1], P[3 * v + 2]);
      triPoly.push(p);
    }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(new Float32Array(pos), 3));
  const colours = new Float32Array(pos.length);
  geometry.setAttribute('color', new BufferAttribute(colours, 3));
  geometry.computeVertexNormals();
  geometry.computeBoundingSphere();

  const scene = new Scene();
  scene.background = new Color(BACKGROUND);
  const material = new MeshLambertMaterial({ vertexColors: true, side: DoubleSide, flatShading: true,
                                             polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
  const surface = new Mesh(geometry, material);
  scene.add(surface);

  function polylines(set, colour, width) {
    if (!set) return null;
    const pts = decode(set.points), offs = decode(set.offsets);
    const seg = [];
    for (let l = 0; l + 1 < offs.length; ++l)
      for (let i = offs[l]; i + 1 < offs[l + 1]; ++i)
        for (const j of [i, i + 1]) for (let k = 0; k < 3; ++k) seg.push(o[k] + pts[3 * j + k] * s[k]);
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(new Float32Array(seg), 3));
    const line = new LineSegments(g, new LineBasicMaterial({ color: colour, linewidth: width }));
    scene.add(line);
    return line;
  }
  const blockEdges = polylines(view.block_edges, 0x111111, 1);
  const singular = polylines(view.singular_edges, 0xd4202a, 2);

  // --- camera: bounding sphere, longest axis to the right, like the SVG views
  const sphere = geometry.boundingSphere && geometry.boundingSphere.radius > 0 ? geometry.boundingSphere
      : { center: new Vector3(o[0], o[1], o[2]), radius: 1 };
  const radius = sphere.radius || 1;
  const ext = view.extent || [1, 1, 1];
  const axes = [0, 1, 2].sort((a, b) => ext[b] - ext[a]);
  const ex = new Vector3().setComponent(axes[0], 1), ey = new Vector3().setComponent(axes[1], 1);
  const ez = new Vector3().crossVectors(ex, ey);
  const camera = new PerspectiveCamera(30, 1, radius / 100, radius * 100);
  camera.up.copy(ey);
  const az = (35 * Math.PI) / 180, el = (25 * Math.PI) / 180;
  const toward = ez.clone().multiplyScalar(Math.cos(az)).addScaledVector(ex, Math.sin(az)).multiplyScalar(Math.cos(el))
      .addScaledVector(ey, Math.sin(el)).normalize();
  const distance = radius / Math.sin((15 * Math.PI) / 180) * 1.05;
  camera.position.copy(sphere.center).addScaledVector(toward, distance);
  camera.lookAt(sphere.center);
  // Faces towards the camera get 0.7 + 0.5 = 1.2 of their colour, grazing ones 0.7.
  scene.add(new AmbientLight(0xffffff, 0.7));
  const headlight = new DirectionalLight(0xffffff, 0.5);
  camera.add(headlight);
  headlight.position.set(0.3, 0.6, 1);
  scene.add(camera);

  // --- worst points of the patches that are not certified (report.json per_patch[].worst_point)
  const markers = new Group();
  const perPatch = report.patches && report.patches.per_patch ? report.patches.per_patch : [];
  const markerGeometry = new SphereGeometry(radius / 45, 16, 12);
  const markerMaterial = new MeshBasicMaterial({ color: 0xd4202a, depthTest: false, transparent: true, opacity: 0.9 });
  for (const p of perPatch) {
    if (p.status === 'certified' || !p.worst_point || !p.worst_point.position) continue;
    const m = new Mesh(markerGeometry, markerMaterial);
    m.position.set(p.worst_point.position[0], p.worst_point.position[1], p.worst_point.position[2]);
    m.userData.patch = p.id;
    m.renderOrder = 10;
    markers.add(m);
  }
  scene.add(markers);

  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(sphere.center);
  controls.enableDamping = false;
  controls.update();

  function resize() {
    const w = canvas.clientWidth || 640, h = canvas.clientHeight || 420;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);
  window.addEventListener('resize', () => { resize(); render(); });

  // --- colouring
  const patchById = new Map(perPatch.map((p) => [p.id, p]));
  let maxBound = 0;
  for (const p of perPatch) if (p.min_det_bound > maxBound) maxBound = p.min_det_bound;
  let mode = 'block';
  let selectedId = null;
  function faceColour(p) {
    const b = polyBlock.length ? polyBlock[p] : -1;
    if (mode === 'value' && polyValue) return sjColour(polyValue[p] * valueScale);
    if (mode === 'bound') {
      const e = patchById.get(b);
      if (!e) return [0.7, 0.7, 0.7];
      if (e.status !== 'certified') return STATUS_COLOUR[e.status] || STATUS_COLOUR.undecided;
      // Certified: lighter green for bounds near zero (relative to the largest bound).
      const t = maxBound > 0 ? Math.max(0, Math.min(1, e.min_det_bound / maxBound)) : 1;
      return [0.62 - 0.4 * t, 0.85 - 0.2 * t, 0.62 - 0.3 * t];
    }
    return blockColour(b);
  }
  function paint() {
    for (let t = 0; t < triPoly.length; ++t) {
      const p = triPoly[t];
      let c = faceColour(p);
      if (selectedId !== null) {
        const b = polyBlock.length ? polyBlock[p] : -1;
        c = b === selectedId ? c.map((x) => Math.min(1, x * 0.6 + 0.4)) : c.map((x) => x * 0.35 + 0.45);
      }
      // The palette is sRGB; three.js works in linear light and converts back on output.
      const lin = c.map(toLinear);
      for (let k = 0; k < 3; ++k) colours.set(lin, 9 * t + 3 * k);
    }
    geometry.attributes.color.needsUpdate = true;
    legend();
  }
  const legendNode = document.getElementById('view3d-legend');
  let legendState = {};
  function legend() {
    if (!legendNode) return;
    legendNode.textContent = '';
    const add = (colour, text) => {
      const row = document.createElement('div');
      const sw = document.createElement('span');
      sw.className = 'swatch';
      sw.style.background = css(colour);
      row.appendChild(sw);
      row.appendChild(document.createTextNode(' ' + text));
      legendNode.appendChild(row);
    };
    legendState = { mode, entries: [] };
    if (mode === 'value' && polyValue) {
      let lo = Infinity, hi = -Infinity, bad = 0;
      for (let p = 0; p < np; ++p) {
        const v = polyValue[p] * valueScale;
        lo = Math.min(lo, v), hi = Math.max(hi, v), bad += v <= 0;
      }
      add(sjColour(0), '\u2264 0 (inverted): ' + bad + ' faces shown');
      for (const v of [0.3, 0.6, 1.0]) add(sjColour(v), v.toFixed(1));
      const note = document.createElement('div');
      note.className = 'muted';
      note.id = 'view3d-legend-range';
      note.textContent = (view.value_name || 'value') + ': ' + lo.toFixed(3) + ' \u2026 ' + hi.toFixed(3) + ' over the faces shown';
      legendNode.appendChild(note);
      legendState = { mode, min: lo, max: hi, inverted_faces: bad };
    } else if (mode === 'bound') {
      const counts = {};
      for (const p of perPatch) counts[p.status] = (counts[p.status] || 0) + 1;
      for (const k of ['certified', 'negative', 'undecided'])
        if (counts[k]) add(STATUS_COLOUR[k], k + ': ' + counts[k] + ' patch(es)' + (k === 'certified' ? ' (paler: bound nearer 0)' : ''));
      legendState = { mode, counts };
    } else {
      const ids = Array.from(new Set(polyBlock)).sort((a, b) => a - b);
      const shown = ids.slice(0, 12);
      for (const id of shown) add(blockColour(id), (view.block_label || 'block') + ' ' + id);
      if (ids.length > shown.length) add([0.8, 0.8, 0.8], '\u2026 ' + (ids.length - shown.length) + ' more');
      legendState = { mode, ids };
    }
  }

  // --- picking, linked to the table
  const table = view.table ? document.getElementById(view.table) : null;
  const picked = document.getElementById('view3d-picked');
  function rowOf(id) {
    return table ? table.querySelector('tr[data-pick="' + id + '"]') : null;
  }
  function select(id, fromTable) {
    selectedId = id;
    if (table) for (const r of table.querySelectorAll('tr.picked')) r.classList.remove('picked');
    const row = id === null ? null : rowOf(id);
    if (row) {
      row.classList.add('picked');
      if (!fromTable) row.scrollIntoView({ block: 'nearest' });
    }
    if (picked) {
      if (id === null) picked.textContent = 'Click a face to select its ' + (view.block_label || 'block') + '.';
      else {
        const e = patchById.get(id);
        picked.textContent = (view.block_label || 'block') + ' ' + id + (e ? ': ' + e.status + ', min det J bound ' +
            Number(e.min_det_bound).toPrecision(4) + ', min scaled Jacobian ' + Number(e.scaled_min).toFixed(3) : '');
      }
    }
    paint();
    render();
  }
  const raycaster = new Raycaster();
  function pick(clientX, clientY) {
    const r = canvas.getBoundingClientRect();
    const ndc = new Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObject(surface, false)[0];
    if (!hit || hit.faceIndex === undefined) return null;
    return polyBlock.length ? polyBlock[triPoly[hit.faceIndex]] : null;
  }
  let down = null;
  canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
  canvas.addEventListener('click', (e) => {
    // A drag (orbit) is not a pick.
    if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
    select(pick(e.clientX, e.clientY), false);
  });
  if (table && table.tBodies[0]) {
    table.tBodies[0].addEventListener('click', (e) => {
      const row = e.target.closest('tr[data-pick]');
      if (row) select(Number(row.getAttribute('data-pick')), true);
    });
  }

  for (const input of document.querySelectorAll('input[name="view3d-colour"]'))
    input.addEventListener('change', () => { if (input.checked) { mode = input.value; paint(); render(); } });
  const toggle = (id, obj) => {
    const box = document.getElementById(id);
    if (box && obj) box.addEventListener('change', () => { obj.visible = box.checked; render(); });
  };
  toggle('view3d-block-edges', blockEdges);
  toggle('view3d-singular', singular);
  toggle('view3d-markers', markers);

  resize();
  paint();
  render();

  // --- the hook
  function screenOf(id) {
    // Centre of a face of `id` that a click there would hit (null if none is visible).
    const r = canvas.getBoundingClientRect();
    const v = new Vector3();
    let tries = 0;
    for (let t = 0; t < triPoly.length && tries < 400; ++t) {
      if ((polyBlock.length ? polyBlock[triPoly[t]] : -1) !== id) continue;
      const at = geometry.attributes.position.array;
      v.set((at[9 * t] + at[9 * t + 3] + at[9 * t + 6]) / 3, (at[9 * t + 1] + at[9 * t + 4] + at[9 * t + 7]) / 3,
            (at[9 * t + 2] + at[9 * t + 5] + at[9 * t + 8]) / 3);
      v.project(camera);
      if (Math.abs(v.x) > 0.98 || Math.abs(v.y) > 0.98) continue;
      ++tries;
      // Whole pixels: mouse events carry integer client coordinates.
      const x = Math.round(r.left + ((v.x + 1) / 2) * r.width), y = Math.round(r.top + ((1 - v.y) / 2) * r.height);
      if (pick(x, y) === id) return [x, y];
    }
    return null;
  }
  function readCanvas() {
    render();
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return { w, h, px };
  }
  window.hexsweepView = {
    select: (id) => select(id, false),
    selected: () => selectedId,
    colourMode: (m) => {
      for (const input of document.querySelectorAll('input[name="view3d-colour"]')) input.checked = input.value === m;
      mode = m;
      paint();
      render();
      return mode;
    },
    screenOf,
    clickAt: (x, y) => {
      // A click without a drag before it (synthetic pointer events would start an orbit).
      down = null;
      canvas.dispatchEvent(new MouseEvent('click', { clientX: x, clientY: y, bubbles: true }));
      const row = table ? table.querySelector('tr.picked') : null;
      return { selected: selectedId, row: row ? Number(row.getAttribute('data-pick')) : null };
    },
    clickRow: (id) => {
      const row = rowOf(id);
      if (!row) return null;
      row.cells[0].dispatchEvent(new MouseEvent('click', { bubbles: true }));
      return selectedId;
    },
    canvasStats: () => {
      const { w, h, px } = readCanvas();
      const bg = new Color(BACKGROUND);
      const br = Math.round(bg.r * 255), bgg = Math.round(bg.g * 255), bb = Math.round(bg.b * 255);
      let other = 0;
      const colours = new Set();
      for (let i = 0; i < px.length; i += 4) {
        if (Math.abs(px[i] - br) + Math.abs(px[i + 1] - bgg) + Math.abs(px[i + 2] - bb) > 12) ++other;
        colours.add((px[i] >> 3) * 1024 + (px[i + 1] >> 3) * 32 + (px[i + 2] >> 3));
      }
      return { width: w, height: h, non_background: other / (w * h), colours: colours.size };
    },
    pixelAt: (x, y) => {
      // CSS client coordinates -> the drawn colour there [r, g, b] (0..255).
      const { w, h, px } = readCanvas();
      const r = canvas.getBoundingClientRect();
      const X = Math.floor(((x - r.left) / r.width) * w), Y = h - 1 - Math.floor(((y - r.top) / r.height) * h);
      const i = 4 * (Y * w + X);
      return [px[i], px[i + 1], px[i + 2]];
    },
    legend: () => legendState,
    showMarkers: (on) => { markers.visible = !!on; render(); },
    faces: np,
    markers: markers.children.length,
  };
  body.setAttribute('data-view3d', 'ready');
  if (status) status.textContent = '';
}

try {
  start();
} catch (e) {
  document.body.setAttribute('data-view3d', 'error: ' + e.message);
  const status = document.getElementById('view3d-status');
  if (status) status.textContent = '3D view failed: ' + e.message;
  console.error('report.html 3D view: ' + e.message);
}
