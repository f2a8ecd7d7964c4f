// The page that `tween_cli ... -o anim.html` writes: the animated GLB that
// `-o anim.glb` would write (embedded as base64 in #posetween-glb), played
// with the assignment's t slider. Frame k of an N-frame job is at
// t = k / (N - 1) and at k / fps seconds in the glTF, as everywhere in
// posetween; the job's facts (N, the frame range, the keys' frames) come
// in #posetween-meta. No request leaves the page: three.js is bundled in,
// the GLB is parsed from memory.
//
// window.posetween is the page's test hook (tests/viewer/): setT, setFrame,
// nodeMatrix, worldPositions, pixels, errors, ...

import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/examples/jsm/loaders/DRACOLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { RoomEnvironment } from 'three/examples/jsm/environments/RoomEnvironment.js';

const errors = [];
const hook = { ready: false, errors, firstFrameMs: null, timings: {} };
const mark = (what) => { hook.timings[what] = performance.now(); };
window.posetween = hook;
const fail = (what) => {
  errors.push(String(what));
  const box = document.getElementById('pt-error');
  box.textContent = 'posetween viewer: ' + errors.join('; ');
  box.hidden = false;
};
window.addEventListener('error', (e) => fail(e.message || e.error));
window.addEventListener('unhandledrejection', (e) => fail(e.reason && e.reason.message ? e.reason.message : e.reason));

/// The job's facts; for a page made from a GLB alone (posetween.view of a
/// .glb), derived from the animation's own key times.
function jobFacts(meta, clip) {
  const times = clip ? clip.tracks.reduce((a, tr) => (tr.times.length > a.length ? tr.times : a), []) : [];
  const rate = times.length > 1 ? (times.length - 1) / (times[times.length - 1] - times[0]) : 24;
  const fps = meta.fps || Math.round(rate * 1e3) / 1e3;  // float32 key times: 23.999999
  const first = meta.first !== undefined ? meta.first : Math.round((times[0] || 0) * fps);
  const last = meta.last !== undefined ? meta.last : Math.round((times[times.length - 1] || 0) * fps);
  const frames = meta.frames || last + 1;
  const keys = (meta.keys || [0, frames - 1]).filter((k) => k >= first && k <= last);
  return { fps, first, last, frames, keys, title: meta.title || 'posetween' };
}

function decodeBase64(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text.trim()).buffer;  // Chrome 140+, Firefox 133+
  const s = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) bytes[i] = s.charCodeAt(i);
  return bytes.buffer;
}

/// three.js's Draco decoder from the page itself (#posetween-draco-js and
/// -wasm, which tween_cli puts only in pages whose GLB needs them), never
/// fetched.
class EmbeddedDracoLoader extends DRACOLoader {
  _loadLibrary(url, responseType) {
    const id = /\.wasm$/.test(url) ? 'posetween-draco-wasm' : 'posetween-draco-js';
    const bytes = decodeBase64(document.getElementById(id).textContent);
    return Promise.resolve(responseType === 'text' ? new TextDecoder().decode(bytes) : bytes);
  }
}

/// A GLTFLoader plugin that names every unnamed node ("posetween node 7")
/// before the loader reads the nodes, keeping the document's own names
/// aside. three.js 0.187 binds animation tracks to objects by name, and
/// names the second and later nodes of a shared mesh "_instance_1", ...
/// whatever the mesh, so that unnamed instances of two meshes take each
/// other's tracks (2CylinderEngine: 4 nodes drawn 100 units away).
function namingPlugin(names) {
  return (parser) => ({
    name: 'posetween_node_names',
    beforeRoot() {
      (parser.json.nodes || []).forEach((n, i) => {
        names[i] = n.name !== undefined ? String(n.name) : null;
        if (n.name === undefined || n.name === '') n.name = 'posetween node ' + i;
      });
      return null;
    },
  });
}

/// The glTF node of each object three.js made (the loader's associations),
/// with the document's own names (three.js sanitises Object3D.name; an
/// unnamed node is "node i").
function nodesOf(gltf, documentNames) {
  const objects = [];
  for (const [object, where] of gltf.parser.associations) {
    if (where && where.nodes !== undefined && object.isObject3D) objects[where.nodes] = object;
  }
  const named = (gltf.parser.json.nodes || []).map((_, i) => documentNames[i] !== null && documentNames[i] !== undefined);
  const names = named.map((has, i) => (has ? documentNames[i] : 'node ' + i));
  return { objects, names, named };
}

/// The document's lights, or (where it has none) a default light and,
/// soon after the first frame, a neutral environment (three.js's room,
/// prefiltered: seconds in a software renderer, so never before the
/// first frame). Returns what the page says of its light.
function setUpLights(scene, renderer, gltf, requestRender) {
  const lights = ((gltf.parser.json.extensions || {}).KHR_lights_punctual || {}).lights || [];
  if (lights.length > 0) return 'the document\'s ' + lights.length + ' light' + (lights.length > 1 ? 's' : '');
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 5, 4);
  scene.add(sun, sun.target);
  scene.add(new THREE.HemisphereLight(0xf0f4ff, 0x5a6270, 0.9));
  // A software renderer (a machine without a GPU) takes seconds to
  // prefilter an environment, the page frozen meanwhile: none there unless
  // a material is metallic (a metal reflects its environment and is black
  // without one; glTF's default metalness is 1), or #environment in the
  // page's address asks for it.
  if (softwareRenderer(renderer) && !metallic(scene) && location.hash !== '#environment') {
    hook.environmentReady = true;
    return 'a default light (software renderer: no environment map)';
  }
  hook.environmentReady = false;
  setTimeout(() => {
    const pmrem = new THREE.PMREMGenerator(renderer);
    scene.environment = pmrem.fromScene(new RoomEnvironment(), 0.04, 0.1, 100, { size: 128 }).texture;
    scene.environmentIntensity = 0.5;
    pmrem.dispose();
    hook.environmentReady = true;
    requestRender();
  }, 0);
  return 'a default light';
}

function metallic(scene) {
  let any = false;
  scene.traverse((o) => { if (o.isMesh) any = any || [].concat(o.material).some((m) => (m.metalness || 0) > 0.3); });
  return any;
}

function softwareRenderer(renderer) {
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  return /SwiftShader|llvmpipe|softpipe|Software/i.test(name);
}

/// Meshes that share one geometry and one material (demo 2's 4,096 boxes
/// are 4 glTF meshes) drawn as one InstancedMesh each: one draw call, not
/// thousands. The glTF's own objects stay in the scene, hidden, and keep
/// taking the animation; each pose copies their world matrices into the
/// instances. Not for morphing, skinned or mirrored meshes (an instance
/// cannot turn its faces inside out as a mirrored mesh does), nor for
/// fewer than 8 sharers.
function instanced(root, scene) {
  const groups = new Map();
  root.updateMatrixWorld(true);
  root.traverse((o) => {
    if (!o.isMesh || o.isSkinnedMesh || Object.keys(o.geometry.morphAttributes).length > 0) return;
    if (o.matrixWorld.determinant() <= 0) return;
    const key = o.geometry.uuid + ' ' + [].concat(o.material).map((m) => m.uuid).join(',');
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(o);
  });
  const out = [];
  for (const members of groups.values()) {
    if (members.length < 8) continue;
    const mesh = new THREE.InstancedMesh(members[0].geometry, members[0].material, members.length);
    mesh.name = 'posetween instances';
    mesh.frustumCulled = false;
    members.forEach((m, i) => {
      m.visible = false;
      m.userData.posetweenInstance = { mesh, index: i };
    });
    scene.add(mesh);
    out.push({ mesh, members });
  }
  return out;
}

function syncInstances(groups) {
  for (const g of groups) {
    g.members.forEach((m, i) => g.mesh.setMatrixAt(i, m.matrixWorld));
    g.mesh.instanceMatrix.needsUpdate = true;
  }
}

/// Primitives without a material get a neutral grey, not glTF's default
/// (white metal, which shows no shape without a scene to reflect).
function neutralDefaults(gltf) {
  const grey = new THREE.MeshStandardMaterial({ color: 0xb4bfcc, metalness: 0.0, roughness: 0.55, name: 'posetween default' });
  const meshes = gltf.parser.json.meshes || [];
  for (const [object, where] of gltf.parser.associations) {
    if (!object.isMesh || !where || where.meshes === undefined || where.primitives === undefined) continue;
    const prim = ((meshes[where.meshes] || {}).primitives || [])[where.primitives];
    if (prim && prim.material === undefined) object.material = grey;
  }
}

/// A ground grid under the whole animation's bounds (glTF is y-up).
function groundGrid(box) {
  const size = box.getSize(new THREE.Vector3());
  const extent = Math.max(size.x, size.z, size.y * 0.5, 1e-6) * 1.25;
  const step = Math.pow(10, Math.floor(Math.log10(extent / 4)));
  const divisions = Math.min(200, Math.max(4, Math.round(extent / step)));
  const grid = new THREE.GridHelper(divisions * step, divisions, 0x9aa3ae, 0xc9ced6);
  const c = box.getCenter(new THREE.Vector3());
  grid.position.set(c.x, box.min.y - size.y * 0.002, c.z);
  grid.name = 'posetween grid';
  return grid;
}

class Viewer {
  constructor(gltf, meta, documentNames) {
    this.gltf = gltf;
    this.clip = gltf.animations[0] || null;
    this.job = jobFacts(meta, this.clip);
    this.nodes = nodesOf(gltf, documentNames);
    this.canvas = document.getElementById('pt-canvas');
    this.renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    this.renderer.toneMapping = THREE.NeutralToneMapping;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xe8eaed);
    this.root = gltf.scene;
    this.scene.add(this.root);
    neutralDefaults(gltf);
    this.lightNote = setUpLights(this.scene, this.renderer, gltf, () => this.requestRender());
    this.instances = instanced(this.root, this.scene);
    this.mixer = new THREE.AnimationMixer(this.root);
    if (this.clip) {
      // Posed by setting the action's time and updating by 0 (three.js
      // evaluates the clip exactly there); LoopOnce and clamping so that
      // the clip's end shows END, not START.
      this.action = this.mixer.clipAction(this.clip);
      this.action.setLoop(THREE.LoopOnce, 1);
      this.action.clampWhenFinished = true;
      this.action.play();
    }
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.addEventListener('change', () => this.requestRender());
    this.frame = this.job.first;
    this.playing = false;
    this.dirty = true;
    this.frameCount = 0;
  }

  get span() { return Math.max(1, this.job.frames - 1); }
  tOf(frame) { return frame / this.span; }

  /// Poses every node at frame time `frame` (need not be whole).
  poseAt(frame) {
    const j = this.job;
    this.frame = Math.min(j.last, Math.max(j.first, frame));
    if (this.action) {
      this.action.enabled = true;
      this.action.paused = false;
      this.action.time = this.frame / j.fps;
      this.mixer.update(0);
    }
    this.root.updateMatrixWorld(true);
    syncInstances(this.instances);
    this.requestRender();
    this.onPose && this.onPose();
  }

  /// The bounds of the whole animation (START's alone would miss parts
  /// that fly far): the scene sampled at every key and 24 other times.
  frameCamera() {
    const j = this.job;
    const box = new THREE.Box3();
    const samples = new Set(j.keys);
    for (let i = 0; i <= 24; ++i) samples.add(j.first + ((j.last - j.first) * i) / 24);
    for (const f of samples) {
      this.poseAt(f);
      box.expandByObject(this.root);
    }
    this.poseAt(j.first);
    const sphere = box.isEmpty() ? new THREE.Sphere(new THREE.Vector3(), 1) : box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 1e-6);
    // The nearest camera on a fixed direction that sees the box's 8
    // corners: for each, dist >= its depth offset + its sideways offset /
    // tan(half the field of view), across and up.
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const tanUp = Math.tan(fov / 2), tanAcross = tanUp * this.camera.aspect;
    const dir = new THREE.Vector3(0.9, 0.6, 1.2).normalize();
    const across = new THREE.Vector3().crossVectors(dir.clone().negate(), new THREE.Vector3(0, 1, 0)).normalize();
    const up = new THREE.Vector3().crossVectors(across, dir.clone().negate());
    let dist = 0;
    const q = new THREE.Vector3();
    for (let i = 0; i < 8 && !box.isEmpty(); ++i) {
      q.set(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z).sub(sphere.center);
      dist = Math.max(dist, q.dot(dir) + Math.abs(q.dot(across)) / tanAcross, q.dot(dir) + Math.abs(q.dot(up)) / tanUp);
    }
    dist = Math.max(dist * 1.08, r * 0.5);
    this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
    this.camera.near = r * 0.01;
    this.camera.far = dist + r * 60;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(sphere.center);
    this.controls.minDistance = r * 1e-3;
    this.controls.maxDistance = r * 50;
    this.controls.update();
    this.bounds = box;
    if (!box.isEmpty()) this.scene.add((this.grid = groundGrid(box)));
  }

  resize() {
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / Math.max(1, h);
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() { this.dirty = true; }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.dirty = false;
    ++this.frameCount;
    if (hook.firstFrameMs === null) hook.firstFrameMs = performance.now();
  }
}

/// The controls under the canvas: play, loop, the t slider with the keys
/// on its track, the readout; and the keyboard.
function wireControls(v) {
  const j = v.job;
  const slider = document.getElementById('pt-t');
  const play = document.getElementById('pt-play');
  const loop = document.getElementById('pt-loop');
  const readout = document.getElementById('pt-readout');
  const marks = document.getElementById('pt-keys');
  slider.min = String(v.tOf(j.first));
  slider.max = String(v.tOf(j.last));
  slider.step = 'any';
  const digits = String(j.last).length;
  v.onPose = () => {
    const t = v.tOf(v.frame);
    slider.value = String(t);
    const whole = Math.abs(v.frame - Math.round(v.frame)) < 1e-9;
    const frame = whole ? String(Math.round(v.frame)) : v.frame.toFixed(2);
    readout.textContent = 't ' + t.toFixed(3) + '   frame ' + frame.padStart(digits) + ' / ' + (j.frames - 1) +
      '   ' + (v.frame / j.fps).toFixed(3) + ' s';
    play.textContent = v.playing ? 'Pause' : 'Play';
  };
  slider.addEventListener('input', () => { v.playing = false; v.poseAt(Number(slider.value) * v.span); });
  const range = Math.max(1, j.last - j.first);
  for (const k of j.keys) {
    const m = document.createElement('button');
    m.className = 'pt-key';
    m.title = 'key pose at frame ' + k + ' (t ' + v.tOf(k).toFixed(3) + ')';
    m.dataset.frame = String(k);
    m.style.left = 'calc(var(--thumb) / 2 + (100% - var(--thumb)) * ' + ((k - j.first) / range) + ')';
    m.addEventListener('click', () => { v.playing = false; v.poseAt(k); });
    marks.appendChild(m);
  }
  const toggle = () => {
    if (!v.playing && v.frame >= j.last) v.poseAt(j.first);
    v.playing = !v.playing;
    v.lastTick = null;
    v.onPose();
  };
  play.addEventListener('click', toggle);
  const step = (d) => {
    v.playing = false;
    const f = d > 0 ? Math.floor(v.frame + 1e-9) + 1 : Math.ceil(v.frame - 1e-9) - 1;
    v.poseAt(f);
  };
  window.addEventListener('keydown', (e) => {
    if (e.key === ' ' || e.code === 'Space') toggle();
    else if (e.key === 'ArrowRight') step(1);
    else if (e.key === 'ArrowLeft') step(-1);
    else if (e.key === 'Home') { v.playing = false; v.poseAt(j.first); }
    else if (e.key === 'End') { v.playing = false; v.poseAt(j.last); }
    else return;
    e.preventDefault();
  }, true);
  // A focused button (Play, a key's mark) would click on Space's keyup:
  // Space is the page's own play key.
  window.addEventListener('keyup', (e) => { if (e.key === ' ' || e.code === 'Space') e.preventDefault(); }, true);
  v.tick = (now) => {
    if (!v.playing) return;
    if (v.lastTick !== null && v.lastTick !== undefined) {
      let f = v.frame + ((now - v.lastTick) / 1000) * j.fps;
      if (f >= j.last) {
        if (loop.checked) f = j.first + ((f - j.first) % range);
        else { f = j.last; v.playing = false; }
      }
      v.poseAt(f);
    }
    v.lastTick = now;
  };
  return { toggle, step };
}

/// Part names under the pointer (the nearest named glTF node).
function wireHover(v) {
  const tip = document.getElementById('pt-tip');
  const owner = new Map();
  v.nodes.objects.forEach((o, i) => { if (o) owner.set(o, i); });
  const nameOf = (object) => {
    for (let o = object; o; o = o.parent) {
      const n = owner.get(o);
      if (n !== undefined && v.nodes.named[n]) return v.nodes.names[n];
    }
    return null;
  };
  const ray = new THREE.Raycaster();
  let pending = null;
  v.canvas.addEventListener('pointermove', (e) => { pending = e; });
  v.canvas.addEventListener('pointerleave', () => { pending = null; tip.hidden = true; });
  v.hover = () => {
    if (!pending) return;
    const e = pending;
    pending = null;
    const r = v.canvas.getBoundingClientRect();
    ray.setFromCamera(new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1), v.camera);
    const hit = ray.intersectObject(v.root, true)[0];
    const name = hit ? nameOf(hit.object) : null;
    tip.hidden = !name;
    if (name) {
      tip.textContent = name;
      tip.style.left = (e.clientX - r.left + 14) + 'px';
      tip.style.top = (e.clientY - r.top + 10) + 'px';
    }
  };
}

/// The test hook's calls (tests/viewer/probe.js): posing, what is drawn,
/// and measures.
function exposeHook(v, controls) {
  Object.assign(hook, {
    job: v.job,
    lights: v.lightNote,
    instanced: () => v.instances.map((g) => g.members.length),
    setT: (t) => { v.playing = false; v.poseAt(t * v.span); v.render(); return v.tOf(v.frame); },
    setFrame: (k) => { v.playing = false; v.poseAt(k); v.render(); return v.frame; },
    t: () => v.tOf(v.frame),
    frame: () => v.frame,
    playing: () => v.playing,
    toggle: controls.toggle,
  }, inspection(v), measures(v, controls));
}

/// The hook's look at what is drawn: nodes, matrices, vertices, bounds.
function inspection(v) {
  const v3 = new THREE.Vector3();
  const rows = (m) => { const e = m.elements; return [0, 1, 2, 3].map((r) => [e[r], e[r + 4], e[r + 8], e[r + 12]]); };
  return {
    nodeNames: () => v.nodes.names.slice(),
    /// Node n's (an index or a name) world matrix, row-major 4x4.
    nodeMatrix: (n) => {
      const i = typeof n === 'number' ? n : v.nodes.names.indexOf(n);
      const o = v.nodes.objects[i];
      return o ? rows(o.matrixWorld) : null;
    },
    /// Every mesh's vertices in world coordinates as drawn (morph targets
    /// applied; a shared mesh's through its instance's matrix), with the
    /// glTF node each belongs to.
    worldPositions: () => {
      const out = [];
      const m4 = new THREE.Matrix4();
      v.root.traverse((o) => {
        if (!o.isMesh) return;
        let node = -1;
        for (let p = o; p && node < 0; p = p.parent) { const i = v.nodes.objects.indexOf(p); if (i >= 0) node = i; }
        const inst = o.userData.posetweenInstance;
        const world = inst ? (inst.mesh.getMatrixAt(inst.index, m4), m4) : o.matrixWorld;
        const count = o.geometry.attributes.position.count;
        const xyz = new Array(count * 3);
        for (let i = 0; i < count; ++i) {
          o.getVertexPosition(i, v3).applyMatrix4(world);
          xyz[3 * i] = v3.x; xyz[3 * i + 1] = v3.y; xyz[3 * i + 2] = v3.z;
        }
        out.push({ node, positions: xyz });
      });
      return out;
    },
  };
}

/// The hook's measures: pixels, frame timings, the frame rate.
function measures(v, controls) {
  return {
    /// The canvas as rendered now (without the ground grid unless `grid`),
    /// scaled to w x h, RGBA.
    pixels: (w, h, grid = false) => {
      if (v.grid) v.grid.visible = grid;
      v.render();
      if (v.grid) v.grid.visible = true;
      const c = document.createElement('canvas');
      c.width = w; c.height = h;
      const g = c.getContext('2d');
      g.drawImage(v.canvas, 0, 0, w, h);
      return Array.from(g.getImageData(0, 0, w, h).data);
    },
    bounds: () => ({ min: v.bounds.min.toArray(), max: v.bounds.max.toArray() }),
    /// Where node n's first vertex is drawn, in page pixels (for a hover test).
    screenOf: (n) => {
      const o = v.nodes.objects[n];
      let mesh = null;
      if (o) o.traverse((c) => { if (!mesh && c.isMesh) mesh = c; });
      if (!mesh) return null;
      const box = new THREE.Box3().setFromObject(mesh, false);
      const c = box.getCenter(new THREE.Vector3()).project(v.camera);
      const r = v.canvas.getBoundingClientRect();
      return [r.left + ((c.x + 1) / 2) * r.width, r.top + ((1 - c.y) / 2) * r.height];
    },
    /// Milliseconds per frame spent posing (the animation, the world
    /// matrices, the instances) and drawing (to the end of the GPU's work),
    /// over `count` frames.
    timeFrames: (count) => {
      const gl = v.renderer.getContext();
      let pose = 0, draw = 0;
      for (let i = 0; i < count; ++i) {
        const t0 = performance.now();
        v.poseAt(v.job.first + ((v.job.last - v.job.first) * (i + 0.5)) / count);
        const t1 = performance.now();
        v.render();
        gl.finish();
        const t2 = performance.now();
        pose += t1 - t0;
        draw += t2 - t1;
      }
      return { pose: pose / count, draw: draw / count };
    },
    /// Frames rendered per second while playing for `ms` milliseconds.
    measureFps: (ms) => new Promise((resolve) => {
      const n0 = v.frameCount, t0 = performance.now();
      loopBox().checked = true;
      if (!v.playing) controls.toggle();
      setTimeout(() => { controls.toggle(); resolve(((v.frameCount - n0) * 1000) / (performance.now() - t0)); }, ms);
    }),
  };
}
const loopBox = () => document.getElementById('pt-loop');

/// The viewer of a parsed glTF, its controls and the render loop.
function show(gltf, meta, documentNames) {
  const v = new Viewer(gltf, meta, documentNames);
  mark('viewer');
  const controls = wireControls(v);
  wireHover(v);
  exposeHook(v, controls);
  const parts = (gltf.parser.json.nodes || []).filter((n) => n.mesh !== undefined).length;
  document.getElementById('pt-info').textContent = parts + ' part' + (parts === 1 ? '' : 's') + ', frames ' + v.job.first +
    ' to ' + v.job.last + ' at ' + v.job.fps + ' fps, ' + v.lightNote + (v.clip ? '' : ', no animation');
  v.resize();
  mark('resized');
  v.frameCamera();
  mark('framed');
  window.addEventListener('resize', () => v.resize());
  const loop = (now) => {
    v.tick(now);
    v.hover();
    if (v.dirty) v.render();
    requestAnimationFrame(loop);
  };
  v.render();
  mark('rendered');
  hook.ready = true;
  requestAnimationFrame(loop);
}

function start() {
  const metaText = document.getElementById('posetween-meta').textContent;
  const meta = metaText.trim() ? JSON.parse(metaText) : {};
  mark('script');
  const glb = decodeBase64(document.getElementById('posetween-glb').textContent);
  mark('decoded');
  document.title = (meta.title || 'posetween') + ' - posetween';
  document.getElementById('pt-title').textContent = meta.title || '';
  const documentNames = [];
  const loader = new GLTFLoader().register(namingPlugin(documentNames));
  if (document.getElementById('posetween-draco-wasm')) loader.setDRACOLoader(new EmbeddedDracoLoader().setWorkerLimit(1));
  loader.parse(glb, '', (gltf) => {
    mark('parsed');
    try {
      show(gltf, meta, documentNames);
    } catch (e) {
      const why = e && e.message ? e.message : String(e);
      fail(/WebGL/i.test(why) ? 'this browser cannot draw WebGL 2 here (' + why + ')' : why);
    }
  }, (e) => fail('the embedded glTF: ' + (e && e.message ? e.message : e)));
}

try {
  start();
} catch (e) {
  fail(e && e.message ? e.message : e);
}
