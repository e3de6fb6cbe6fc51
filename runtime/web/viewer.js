// The viewer page: the native viewer's controls over the WebGL runtime, plus touch.
//
// URL parameters:
//   scene=lite|pro      a scene of the manifest (default: its first)
//   view=NAME           a named view (default: "default")
//   size=WxH            drawing-buffer size in pixels (default 800x600)
//   webgl=1|2           only that WebGL version (default: 2, else 1)
//   variant=NAME        only that variant
//   manifest=URL        the manifest (default: variants/manifest.json, as `shaderbake serve`
//                       serves it)
//   set=NAME=VALUE      a live setting at start (repeatable): shadows=off, depth=3,
//                       color_mode=BRB
//   deterministic=1     for tests: fixed time (time=T, default 0), no animation loop; frames
//                       are drawn on demand and through window.sbApi
//   time=T              scene time in seconds (deterministic mode)
//   selftest=1          run the self-test (selftest.js) at once, as the button does: every
//                       variant this WebGL can run, timed and checked against the build's
//                       reference images; the record is offered as a download and posted to
//                       `serve --collect`; window.sbSelftest = {record, posted} when done
//
// window.sbReady is true once the first frame is drawn (window.sbError holds the message if
// loading failed); window.sbApi is the test hook (see makeApi below).

import {runSelftest, shareRecord} from './selftest.js';
import {SETTING_UNIFORMS, SETTINGS, TracerRenderer} from './shaderbake.js';

async function startSelftest() {
  const status = document.getElementById('selftest-status');
  const button = document.getElementById('selftest-button');
  button.disabled = true;
  status.textContent = 'self-test running…';
  try {
    const record = await runSelftest({manifestUrl: params.get('manifest') || undefined,
                                      webgl: Number(params.get('webgl') || 0),
                                      frames: Number(params.get('frames') || 0)});
    const posted = await shareRecord(record, document.getElementById('selftest'));
    const counts = {};
    for (const v of record.variants) counts[v.status] = (counts[v.status] || 0) + 1;
    status.textContent = `self-test: ${JSON.stringify(counts)}; ` +
        (posted.status === 201 ? `stored by the server as ${posted.text}` :
                                 `not collected (${posted.status} ${posted.text})`);
    window.sbSelftest = {record, posted};
  } catch (e) {
    status.textContent = `self-test failed: ${e.message}`;
    window.sbSelftest = {error: e.message};
  }
  button.disabled = false;
}

const params = new URLSearchParams(location.search);
const deterministic = ['1', 'true', 'yes'].includes(params.get('deterministic') || '');
const canvas = document.getElementById('view');
const $ = (id) => document.getElementById(id);

// As the native viewer (runtime/viewer/viewer.cpp).
const MOVE_SPEED = 4.0;          // scene units per second
const SLOW_FACTOR = 0.2;         // with Shift held
const STEP = 0.5;                // one key press in deterministic mode
const LOOK_RAD_PER_PX = 0.005;   // drag to look
const TOUCH_MOVE_PER_PX = 0.02;  // two-finger drag

function parseSize(text) {
  const m = /^(\d+)x(\d+)$/.exec(text || '');
  if (!m) return null;
  const w = Number(m[1]);
  const h = Number(m[2]);
  return w > 0 && h > 0 && w <= 8192 && h <= 8192 ? [w, h] : null;
}

function parseSettings() {
  const out = {};
  for (const item of params.getAll('set')) {
    const eq = item.indexOf('=');
    if (eq < 0) throw new Error(`set=${item}: expected NAME=VALUE`);
    const name = item.slice(0, eq);
    let value = item.slice(eq + 1);
    if (!(name in SETTING_UNIFORMS)) throw new Error(`set=${item}: unknown setting "${name}"`);
    if (value === 'on' || value === 'true') value = 1;
    if (value === 'off' || value === 'false') value = 0;
    out[name] = value;
  }
  return out;
}

const size = parseSize(params.get('size') || '800x600');
const state = {
  paused: deterministic,
  keys: new Set(),
  slow: false,
  frames: 0,
  fpsWindowStart: performance.now(),
  fps: NaN,
  frameMs: NaN,
  lastFrame: 0,
  pointers: new Map(),
};

let renderer = null;

function logLine(level, message) {
  const el = $('log');
  const line = document.createElement('div');
  line.className = level;
  line.textContent = message;
  el.appendChild(line);
  el.scrollTop = el.scrollHeight;
}

function setStatus(text, error = false) {
  $('status').textContent = text;
  $('status').className = error ? 'error' : '';
}

function updateHud() {
  const r = renderer;
  if (!r || !r.variant) return;
  $('fps').textContent = deterministic ?
      'FPS – (deterministic mode: frames drawn on demand)' :
      Number.isFinite(state.fps) ?
      `FPS ${state.fps.toFixed(1)} (${state.frameMs.toFixed(1)} ms/frame)` :
      'FPS measuring…';
  $('variant').textContent = `variant ${r.variant.name} (${r.variant.target}, WebGL ` +
      `${r.webglVersion}) — ${r.reason}`;
  $('compile').textContent = `compile+link ${r.compileLinkMs.toFixed(1)} ms, first frame ` +
      `${r.firstFrameMs.toFixed(1)} ms`;
  const parts = [];
  for (const {label, uniform} of SETTINGS) parts.push(`${label} ${r.settingLabel(uniform)}`);
  parts.push(state.paused ? 'time paused' : 'time running');
  parts.push(`t=${r.time.toFixed(2)} s`);
  $('settings').textContent = parts.join(' · ');
}

// Redraws now in deterministic mode (the loop does it otherwise).
function changed() {
  if (deterministic && renderer) renderer.draw();
  updateHud();
}

function setting(name) {
  return SETTINGS.find((s) => s.name === name);
}

function toggle(name) {
  const {uniform, label} = setting(name);
  const r = renderer;
  if (!r.hasSetting(uniform)) {
    r.log('info', `${label} is baked into ${r.variant.name}; not a live setting`);
    return;
  }
  r.setSetting(uniform, r.settings[uniform] ? 0 : 1);
  r.log('info', `${label} ${r.settingLabel(uniform)}`);
  changed();
}

function step(name, delta) {
  const {uniform, label} = setting(name);
  const r = renderer;
  if (!r.hasSetting(uniform)) {
    r.log('info', `${label} is baked into ${r.variant.name}; not a live setting`);
    return;
  }
  r.setSetting(uniform, r.settings[uniform] + delta);
  r.log('info', `${label} ${r.settingLabel(uniform)}`);
  changed();
}

function togglePause() {
  state.paused = !state.paused;
  renderer.log('info', state.paused ? 'time paused' : 'time running');
  changed();
}

const ACTIONS = {
  'shadows': () => toggle('shadows'),
  'glow': () => toggle('glow'),
  'normal_maps': () => toggle('normal_maps'),
  'pause': () => togglePause(),
  'depth+': () => step('depth', +1),
  'depth-': () => step('depth', -1),
  'color+': () => step('color_mode', +1),
  'color-': () => step('color_mode', -1),
};

function actionForKey(e) {
  switch (e.code) {
    case 'Digit1':
    case 'Numpad1':
      return 'shadows';
    case 'KeyG':
      return 'glow';
    case 'KeyN':
      return 'normal_maps';
    case 'KeyP':
      return 'pause';
    case 'NumpadAdd':
    case 'PageUp':
      return 'depth+';
    case 'NumpadSubtract':
    case 'PageDown':
      return 'depth-';
    case 'KeyC':
      return 'color+';  // the native viewer's keys; [ and ] work too
    case 'KeyX':
      return 'color-';
    default:
      break;
  }
  switch (e.key) {
    case '+':
    case '=':
      return 'depth+';
    case '-':
    case '_':
      return 'depth-';
    case '[':
    case '{':
      return 'color-';
    case ']':
    case '}':
      return 'color+';
    default:
      return null;
  }
}

const MOVE_KEYS = {
  KeyW: [1, 0],
  KeyS: [-1, 0],
  KeyD: [0, 1],
  KeyA: [0, -1]
};

function move(forwardAmount, rightAmount) {
  const r = renderer;
  const c = r.camera;
  const eye =
      r.cameraState.eye.map((e, i) => e + c.forward[i] * forwardAmount + c.right[i] * rightAmount);
  r.setCamera(eye, r.cameraState.u, r.cameraState.v);
}

function onKeyDown(e) {
  if (!renderer || !renderer.variant || e.ctrlKey || e.metaKey || e.altKey) return;
  state.slow = e.shiftKey;
  if (e.code in MOVE_KEYS) {
    e.preventDefault();
    if (deterministic) {
      const [fw, rt] = MOVE_KEYS[e.code];
      const s = STEP * (e.shiftKey ? SLOW_FACTOR : 1);
      move(fw * s, rt * s);
      changed();
    } else {
      state.keys.add(e.code);
    }
    return;
  }
  if (e.repeat) return;
  const action = actionForKey(e);
  if (action) {
    e.preventDefault();
    ACTIONS[action]();
  } else if (e.code === 'KeyV') {
    renderer.log('info', 'v-sync: a browser always syncs requestAnimationFrame to the display');
  }
}

function onKeyUp(e) {
  state.slow = e.shiftKey;
  state.keys.delete(e.code);
}

// Pointer events cover mouse, pen and touch: one pointer looks, two move.
function onPointerDown(e) {
  if (e.pointerType === 'mouse' && e.button !== 0) return;
  canvas.setPointerCapture(e.pointerId);
  canvas.focus();
  state.pointers.set(e.pointerId, {x: e.clientX, y: e.clientY});
  e.preventDefault();
}

function onPointerMove(e) {
  const last = state.pointers.get(e.pointerId);
  if (!last || !renderer || !renderer.variant) return;
  const dx = e.clientX - last.x;
  const dy = e.clientY - last.y;
  state.pointers.set(e.pointerId, {x: e.clientX, y: e.clientY});
  const r = renderer;
  if (state.pointers.size >= 2) {
    // Two fingers: each moves the camera by half, so the midpoint's motion counts once.
    const n = state.pointers.size;
    move((-dy * TOUCH_MOVE_PER_PX) / n, (dx * TOUCH_MOVE_PER_PX) / n);
  } else {
    r.setCamera(
        r.cameraState.eye, r.cameraState.u + dx * LOOK_RAD_PER_PX,
        r.cameraState.v + dy * LOOK_RAD_PER_PX);
  }
  changed();
}

function onPointerUp(e) { state.pointers.delete(e.pointerId); }

function frameLoop(now) {
  requestAnimationFrame(frameLoop);
  const r = renderer;
  if (!state.lastFrame) {
    // The FPS counts frames from the loop's first frame, not from the page load.
    state.fpsWindowStart = now;
    state.frames = 0;
  }
  const dt = state.lastFrame ? Math.min((now - state.lastFrame) / 1000, 0.25) : 0;
  state.lastFrame = now;
  if (state.keys.size) {
    const speed = MOVE_SPEED * (state.slow ? SLOW_FACTOR : 1) * dt;
    let fw = 0;
    let rt = 0;
    for (const code of state.keys) {
      fw += MOVE_KEYS[code][0];
      rt += MOVE_KEYS[code][1];
    }
    move(fw * speed, rt * speed);
  }
  if (!state.paused) r.time += dt;
  if (r.draw()) state.frames += 1;
  const elapsed = now - state.fpsWindowStart;
  if (elapsed >= 500) {
    state.fps = (state.frames * 1000) / elapsed;
    state.frameMs = state.frames ? elapsed / state.frames : NaN;
    state.frames = 0;
    state.fpsWindowStart = now;
    updateHud();
  }
}

function toBase64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) {
    s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  }
  return btoa(s);
}

function waitFor(target, type) {
  return new Promise((resolve) => target.addEventListener(type, resolve, {once: true}));
}

// The test hook.
function makeApi() {
  const r = renderer;
  let loseExt = null;
  return {
    info() {
      return {
        variant: r.variant && r.variant.name,
        target: r.variant && r.variant.target,
        webgl: r.webglVersion,
        renderer: r.rendererName(),
        reason: r.reason,
        rejected: r.rejected,
        compileLinkMs: r.compileLinkMs,
        firstFrameMs: r.firstFrameMs,
        settings: {...r.settings},
        camera: r.camera,
        time: r.time,
        paused: state.paused,
        lost: r.lost || r.gl.isContextLost(),
        fps: state.fps,
        width: canvas.width,
        height: canvas.height,
        log: r.logLines.map((l) => ({level: l.level, message: l.message})),
      };
    },
    // Draws one frame and reads it back: RGBA8, top row first, base64.
    frame() {
      if (!r.draw()) return null;
      return {width: canvas.width, height: canvas.height, rgba: toBase64(r.readPixels())};
    },
    setSetting(name, value) {
      const ok = r.setSetting(name, value);
      changed();
      return ok;
    },
    setView(name) {
      r.setView(name);
      changed();
    },
    setTime(t) {
      r.time = Number(t);
      changed();
    },
    // Median of n frames, each waited for with a 1-pixel read.
    timeFrames(n) {
      const gl = r.gl;
      const px = new Uint8Array(4);
      const times = [];
      for (let i = 0; i < n; ++i) {
        const start = performance.now();
        r.draw();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        times.push(performance.now() - start);
      }
      times.sort((a, b) => a - b);
      return times[Math.floor(times.length / 2)];
    },
    async loseContext() {
      loseExt = loseExt || r.gl.getExtension('WEBGL_lose_context');
      if (!loseExt) throw new Error('no WEBGL_lose_context');
      const lost = waitFor(r, 'contextlost');
      loseExt.loseContext();
      await lost;
      return {lost: r.gl.isContextLost(), drew: r.draw()};
    },
    async restoreContext() {
      const restored = waitFor(r, 'contextrestored');
      loseExt.restoreContext();
      await restored;
      changed();
      return {lost: r.gl.isContextLost()};
    },
  };
}

async function main() {
  if (!size) throw new Error(`size=${params.get('size')}: expected WxH, e.g. 800x600`);
  [canvas.width, canvas.height] = size;
  canvas.style.width = `${size[0]}px`;
  const settings = parseSettings();
  renderer = new TracerRenderer(canvas, {
    manifestUrl: params.get('manifest') || 'variants/manifest.json',
    scene: params.get('scene') || undefined,
    view: params.get('view') || 'default',
    webgl: Number(params.get('webgl') || 0),
    variant: params.get('variant') || undefined,
    settings: {},
  });
  renderer.addEventListener('log', (e) => logLine(e.detail.level, e.detail.message));
  renderer.addEventListener('contextlost', () => setStatus('WebGL context lost; waiting…'));
  renderer.addEventListener('contextrestored', () => {
    setStatus('running (context restored)');
    updateHud();
  });
  renderer.addEventListener('error', (e) => setStatus(e.detail.message, true));
  await renderer.init();
  // Settings given by name, after the variant is known (colour modes by name need it).
  for (const [name, value] of Object.entries(settings)) {
    const uniform = SETTING_UNIFORMS[name];
    const spec = renderer.variant.live_settings.find((s) => s.name === uniform);
    const v = spec && Array.isArray(spec.values) && spec.values.includes(value) ?
        spec.values.indexOf(value) :
        value;
    if (!renderer.setSetting(uniform, v)) {
      renderer.log('warn', `set=${name}: baked into ${renderer.variant.name}, ignored`);
    }
  }
  renderer.time = Number(params.get('time') || 0);
  window.addEventListener('keydown', onKeyDown);
  window.addEventListener('keyup', onKeyUp);
  window.addEventListener('blur', () => state.keys.clear());
  canvas.addEventListener('pointerdown', onPointerDown);
  canvas.addEventListener('pointermove', onPointerMove);
  canvas.addEventListener('pointerup', onPointerUp);
  canvas.addEventListener('pointercancel', onPointerUp);
  for (const button of document.querySelectorAll('#controls button')) {
    button.addEventListener('click', () => ACTIONS[button.dataset.action]());
  }
  window.sbApi = makeApi();
  document.getElementById('selftest-button').addEventListener('click', startSelftest);
  if (params.get('selftest') === '1') startSelftest();
  setStatus(deterministic ? 'ready (deterministic mode)' : 'running');
  renderer.draw();
  updateHud();
  if (!deterministic) requestAnimationFrame(frameLoop);
  window.sbReady = true;
}

main().catch((e) => {
  window.sbError = e.message;
  setStatus(`error: ${e.message}`, true);
  logLine('error', e.message);
  console.error(e);
});
