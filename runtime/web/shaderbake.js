// The shaderbake WebGL runtime (an ES module, no framework).
//
// Reads a variant directory's manifest.json (written by `shaderbake build -o DIR`), ranks the
// variants the context can run (WebGL 2: glsl300es, then glsl100es; WebGL 1: glsl100es),
// compiles and links the best one and falls back to the next when the browser rejects it,
// binds uniforms, samplers and textures by name, and draws the tracer's fullscreen quad.
//
// The camera and the per-frame uniforms are those of runtime/camera.cpp and runtime/frame.cpp,
// computed in float32 (Math.fround after every operation, as the C++ does in `float`), so a
// frame here gets the same uniform values as the native renderer and the images match.

const f32 = Math.fround;

// ---------------------------------------------------------------------------------------------
// Camera (runtime/camera.cpp): forward from spherical angles (u around +Y, v from +Y), v kept
// inside (0.01, 3.14), right = normalize(cross(forward, up)), up = cross(right, forward).

const MIN_V = f32(0.01);
const MAX_V = f32(3.14);
const DEG_TO_RAD = f32(0.01745329251994329576923690768489);  // glm::radians, in float

function clampf(x, lo, hi) { return Math.min(Math.max(x, lo), hi); }

function sub3(a, b) { return [f32(a[0] - b[0]), f32(a[1] - b[1]), f32(a[2] - b[2])]; }

// glm::dot: (x*x' + y*y') + z*z'.
function dot3(a, b) { return f32(f32(f32(a[0] * b[0]) + f32(a[1] * b[1])) + f32(a[2] * b[2])); }

// glm::cross, term by term.
function cross3(x, y) {
  return [
    f32(f32(x[1] * y[2]) - f32(y[1] * x[2])),
    f32(f32(x[2] * y[0]) - f32(y[2] * x[0])),
    f32(f32(x[0] * y[1]) - f32(y[0] * x[1])),
  ];
}

// glm::normalize: v * inversesqrt(dot(v, v)), inversesqrt = 1 / sqrt.
function normalize3(v) {
  const inv = f32(1 / f32(Math.sqrt(dot3(v, v))));
  return [f32(v[0] * inv), f32(v[1] * inv), f32(v[2] * inv)];
}

export function forwardFromAngles(u, v) {
  u = f32(u);
  v = clampf(f32(v), MIN_V, MAX_V);
  const sv = f32(Math.sin(v));
  return [f32(sv * f32(Math.sin(u))), f32(Math.cos(v)), f32(-sv * f32(Math.cos(u)))];
}

export function anglesFromForward(forward) {
  const fw = normalize3(forward.map(f32));
  const v = clampf(f32(Math.acos(clampf(fw[1], -1, 1))), MIN_V, MAX_V);
  const u = f32(Math.atan2(fw[0], -fw[2]));
  return {u, v};
}

export function cameraFromAngles(eye, u, v, fovYDeg) {
  const forward = forwardFromAngles(u, v);
  const right = normalize3(cross3(forward, [0, 1, 0]));
  const up = cross3(right, forward);
  const focal = f32(1 / f32(Math.tan(f32(f32(f32(fovYDeg) * DEG_TO_RAD) * 0.5))));
  return {eye: eye.map(f32), forward, right, up, focal};
}

export function cameraLookAt(eye, target, fovYDeg) {
  const e = eye.map(f32);
  const {u, v} = anglesFromForward(sub3(target.map(f32), e));
  return cameraFromAngles(e, u, v, fovYDeg);
}

// ---------------------------------------------------------------------------------------------
// Manifest

// The live settings: the name the native viewer's and `render`'s --set take (and its other
// spellings), the uniform, and the label messages print. A copy of the table in
// runtime/live_settings.h, which tests/unit/runtime/settings_copies_test.cpp checks it against.
export const SETTINGS = [
  {name: 'depth', aliases: ['max_depth'], uniform: 'cfg_depth', label: 'depth'},
  {name: 'shadows', aliases: [], uniform: 'cfg_shadows', label: 'shadows'},
  {name: 'glow', aliases: [], uniform: 'cfg_glow', label: 'glow'},
  {name: 'normal_maps', aliases: [], uniform: 'cfg_normal_maps', label: 'normal maps'},
  {name: 'color_mode', aliases: ['colour_mode'], uniform: 'cfg_color_mode', label: 'colour mode'},
];

// Every name and alias -> its uniform.
export const SETTING_UNIFORMS = Object.fromEntries(
    SETTINGS.flatMap((s) => [s.name, ...s.aliases].map((name) => [name, s.uniform])));

// Targets each WebGL version runs, best first: WebGL 2 accepts GLSL ES 3.00 and 1.00.
export const TARGETS_FOR_WEBGL = {
  2: ['glsl300es', 'glsl100es'],
  1: ['glsl100es']
};

// The time the shader is given (frame.h's sbrt::phase_time): t modulo the scene's time
// period, reduced in double before it becomes float32's u_time, so that frame n of a page
// left open for days is frame n of one just opened.
export function phaseTime(t, period) {
  if (!(period > 0) || !Number.isFinite(t)) return t;
  const r = t - period * Math.floor(t / period);
  return r >= period || r < 0 ? 0 : r;
}

// A manifest path must stay inside the variant directory, as the native runtime requires.
export function checkRelativePath(path) {
  if (typeof path !== 'string' || path === '') return 'an empty path';
  if (path.startsWith('/') || /^[a-zA-Z]:/.test(path) || path.includes('\\')) {
    return `"${path}" is not a relative path`;
  }
  if (path.includes('?') || path.includes('#') || path.includes('%')) {
    return `"${path}" holds URL syntax`;
  }
  for (const segment of path.split('/')) {
    if (segment === '' || segment === '.' || segment === '..') {
      return `"${path}" leaves the variant directory or has an empty segment`;
    }
  }
  return null;
}

export function validateManifest(m) {
  const problems = [];
  if (!m || m.format !== 'shaderbake-manifest') {
    problems.push('not a shaderbake manifest ("format": "shaderbake-manifest")');
    return problems;
  }
  if (!Array.isArray(m.variants)) problems.push('"variants" must be an array');
  if (!Array.isArray(m.textures)) problems.push('"textures" must be an array');
  for (const [i, v] of (m.variants || []).entries()) {
    const at = `/variants/${i}`;
    if (typeof v.name !== 'string') problems.push(`${at}/name: a string is needed`);
    if (typeof v.target !== 'string') problems.push(`${at}/target: a string is needed`);
    for (const stage of ['vertex', 'fragment']) {
      const file = v.files && v.files[stage];
      const bad = file ? checkRelativePath(file.path) : 'missing';
      if (bad) problems.push(`${at}/files/${stage}/path: ${bad}`);
    }
    for (const [j, s] of (v.samplers || []).entries()) {
      const bad = checkRelativePath(s.file);
      if (bad) problems.push(`${at}/samplers/${j}/file: ${bad}`);
    }
  }
  return problems;
}

export async function loadManifest(url) {
  const response = await fetch(url, {cache: 'no-cache'});
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  let manifest;
  try {
    manifest = await response.json();
  } catch (e) {
    throw new Error(`${url}: not JSON (${e.message})`);
  }
  const problems = validateManifest(manifest);
  if (problems.length) throw new Error(`${url}: ${problems.join('; ')}`);
  return manifest;
}

export function manifestScenes(manifest) {
  return [...new Set(manifest.variants.map((v) => v.scene))];
}

// The variants of `scene` this WebGL version can run, best first: by target, then highp
// before mediump-only builds (the other way round when the fragment stage lacks highp), then
// in manifest order.
export function rankVariants(manifest, scene, webglVersion, fragmentHighp = true) {
  const targets = TARGETS_FOR_WEBGL[webglVersion] || [];
  const precisionRank = (v) => {
    const mediump = v.options && v.options.precision === 'mediump';
    return fragmentHighp === mediump ? 1 : 0;
  };
  return manifest.variants.map((v, index) => ({v, index}))
      .filter(({v}) => v.scene === scene && targets.includes(v.target))
      .sort(
          (a, b) => targets.indexOf(a.v.target) - targets.indexOf(b.v.target) ||
              precisionRank(a.v) - precisionRank(b.v) || a.index - b.index)
      .map(({v}) => v);
}

// Why a context cannot run `variant` ("" when it can): an extension its manifest entry names
// (WebGL spells them without "GL_"; WebGL 2 has float textures built in) or highp, which a
// variant whose geometry is a data texture needs. context: {webglVersion, fragmentHighp,
// hasExtension(name)}.
export function variantHostLacks(variant, context) {
  const host = variant.host || {};
  for (const ext of host.extensions || []) {
    const name = ext.replace(/^GL_/, '');
    const builtIn = context.webglVersion === 2 && name === 'OES_texture_float';
    if (!builtIn && !context.hasExtension(name)) return `needs ${name}`;
  }
  if (host.fragment_precision === 'highp' && !context.fragmentHighp) {
    return 'needs highp in fragment shaders (its geometry is a data texture)';
  }
  return '';
}

async function sha256Hex(buffer) {
  if (!globalThis.crypto || !crypto.subtle) return null;  // not a secure context
  const digest = await crypto.subtle.digest('SHA-256', buffer);
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

// ---------------------------------------------------------------------------------------------
// The renderer

const QUAD_CORNERS = new Float32Array([-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1]);

class ContextLostError extends Error {
  constructor() { super('the WebGL context was lost'); }
}

function settingDefaults(variant) {
  const settings = {};
  for (const s of variant.live_settings || []) {
    settings[s.name] = s.type === 'bool' ? (s.default ? 1 : 0) : Number(s.default);
  }
  return settings;
}

// Draws one scene's variants into a canvas. Events: "log" (detail {level, message}),
// "ready", "contextlost", "contextrestored", "error" (detail {message}).
export class TracerRenderer extends EventTarget {
  // options: manifestUrl, scene, view, webgl (0 = best available, 1 or 2 = only that
  // version), variant (a name, to force one), verifyHashes (default true),
  // contextAttributes.
  constructor(canvas, options = {}) {
    super();
    this.canvas = canvas;
    this.options = options;
    this.logLines = [];
    this.sources = new Map();  // variant name -> {vertex, fragment}
    this.images = new Map();   // texture path -> ImageBitmap (kept to survive context loss)
    this.rejected = [];        // {variant, reason}
    this.variant = null;
    this.gpu = null;  // GL objects; null while lost
    this.lost = false;
    this.compileLinkMs = NaN;
    this.firstFrameMs = NaN;
    this.camera = null;
    this.cameraState = {eye: [0, 0, 0], u: 0, v: Math.PI / 2, fov: 36.87};
    this.time = 0;
    this.settings = {};
  }

  log(level, message) {
    const line = {level, message, at: performance.now()};
    this.logLines.push(line);
    (level === 'error'    ? console.error :
         level === 'warn' ? console.warn :
                            console.log)(`[shaderbake] ${message}`);
    this.dispatchEvent(new CustomEvent('log', {detail: line}));
  }

  async init() {
    const o = this.options;
    this.manifestUrl = new URL(o.manifestUrl || 'variants/manifest.json', document.baseURI);
    this.manifest = await loadManifest(this.manifestUrl);
    const scenes = manifestScenes(this.manifest);
    this.scene = o.scene || scenes[0];
    if (!scenes.includes(this.scene)) {
      throw new Error(`the manifest has no scene "${this.scene}" (it has ${scenes.join(', ')})`);
    }
    this.createContext();
    const gl = this.gl;
    const highp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
    this.fragmentHighp = !!highp && highp.precision > 0;
    this.ranked = rankVariants(this.manifest, this.scene, this.webglVersion, this.fragmentHighp);
    if (o.variant) this.ranked = this.ranked.filter((v) => v.name === o.variant);
    if (!this.ranked.length) {
      const wanted = TARGETS_FOR_WEBGL[this.webglVersion].join(' or ');
      throw new Error(
          `no variant of scene "${this.scene}" for WebGL ${this.webglVersion} ` +
          `(needs ${wanted}${o.variant ? `, named ${o.variant}` : ''})`);
    }
    this.log(
        'info',
        `WebGL ${this.webglVersion}: ${gl.getParameter(gl.VERSION)}; ` +
            `${this.rendererName()}; fragment highp ` +
            `${this.fragmentHighp ? 'yes' : 'no'}; KHR_parallel_shader_compile ` +
            `${gl.getExtension('KHR_parallel_shader_compile') ? 'yes' : 'no'}; candidates ` +
            this.ranked.map((v) => v.name).join(', '));
    this.canvas.addEventListener('webglcontextlost', (e) => this.onContextLost(e));
    this.canvas.addEventListener('webglcontextrestored', () => this.onContextRestored());
    await this.buildGpu(0);
    this.dispatchEvent(new CustomEvent('ready'));
  }

  createContext() {
    const attributes = {
      alpha: false,
      antialias: false,
      depth: false,
      stencil: false,
      premultipliedAlpha: false,
      preserveDrawingBuffer: false,
      powerPreference: 'high-performance',
      ...(this.options.contextAttributes || {}),
    };
    const want = Number(this.options.webgl || 0);
    const kinds = want === 1 ? ['webgl'] : want === 2 ? ['webgl2'] : ['webgl2', 'webgl'];
    for (const kind of kinds) {
      const gl = this.canvas.getContext(kind, attributes);
      if (gl) {
        this.gl = gl;
        this.webglVersion = kind === 'webgl2' ? 2 : 1;
        return;
      }
    }
    throw new Error(`this browser gives no ${kinds.join(' or ')} context`);
  }

  rendererName() {
    const gl = this.gl;
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  }

  fileUrl(path) { return new URL(path, this.manifestUrl); }

  // Fetches a file the manifest lists and checks its size and sha256.
  async fetchChecked(path, expected) {
    const bad = checkRelativePath(path);
    if (bad) throw new Error(`manifest path ${bad}`);
    const response = await fetch(this.fileUrl(path), {cache: 'no-cache'});
    if (!response.ok) throw new Error(`${path}: HTTP ${response.status}`);
    const bytes = await response.arrayBuffer();
    if (expected && Number.isFinite(expected.bytes) && bytes.byteLength !== expected.bytes) {
      throw new Error(`${path}: ${bytes.byteLength} bytes, the manifest says ${expected.bytes}`);
    }
    if (expected && expected.sha256 && this.options.verifyHashes !== false) {
      const hex = await sha256Hex(bytes);
      if (hex !== null && hex !== expected.sha256) {
        throw new Error(`${path}: sha256 ${hex} does not match the manifest's ${expected.sha256}`);
      }
    }
    return bytes;
  }

  async variantSources(variant) {
    let s = this.sources.get(variant.name);
    if (!s) {
      const decoder = new TextDecoder();
      const [vertex, fragment] = await Promise.all(['vertex', 'fragment'].map(
          async (stage) => decoder.decode(
              await this.fetchChecked(variant.files[stage].path, variant.files[stage]))));
      s = {vertex, fragment};
      this.sources.set(variant.name, s);
    }
    return s;
  }

  async textureImage(path) {
    let image = this.images.get(path);
    if (!image) {
      const entry = (this.manifest.textures || []).find((t) => t.path === path);
      const bytes = await this.fetchChecked(path, entry);
      if (entry && entry.format === 'rgba32f') {
        // A data texture: the scene's tables as little-endian float32 texels, row 0 first.
        const expected = entry.width * entry.height * 16;
        if (bytes.byteLength !== expected) {
          throw new Error(`${path}: ${bytes.byteLength} bytes, a ${entry.width}x${entry.height} ` +
                          `rgba32f texture is ${expected}`);
        }
        image = {data: new Float32Array(bytes), width: entry.width, height: entry.height};
        this.images.set(path, image);
        return image;
      }
      // Pixels exactly as stored: no colour-space conversion, no premultiplication, no flip
      // (row 0 is the image's top row, as the native upload_textures() uploads it).
      image = await createImageBitmap(new Blob([bytes], {type: 'image/png'}), {
        colorSpaceConversion: 'none',
        premultiplyAlpha: 'none',
        imageOrientation: 'from-image',
      });
      this.images.set(path, image);
    }
    return image;
  }

  // Compiles and links one variant; resolves to {program, ms, log} or throws with the
  // browser's info logs.
  async compileVariant(variant, sources) {
    const gl = this.gl;
    const start = performance.now();
    const shader = (type, source) => {
      const s = gl.createShader(type);
      gl.shaderSource(s, source);
      gl.compileShader(s);
      return s;
    };
    const vs = shader(gl.VERTEX_SHADER, sources.vertex);
    const fs = shader(gl.FRAGMENT_SHADER, sources.fragment);
    const program = gl.createProgram();
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    for (const a of variant.attributes || [{name: 'a_pos', location: 0}]) {
      gl.bindAttribLocation(program, a.location, a.name);
    }
    gl.linkProgram(program);
    // KHR_parallel_shader_compile: wait without blocking the page (a long synchronous
    // compile is what made browsers drop the context).
    const parallel = gl.getExtension('KHR_parallel_shader_compile');
    if (parallel) {
      while (!gl.isContextLost() &&
             !gl.getProgramParameter(program, parallel.COMPLETION_STATUS_KHR)) {
        await new Promise((resolve) => setTimeout(resolve, 2));
      }
    }
    if (gl.isContextLost()) throw new ContextLostError();
    const linked = gl.getProgramParameter(program, gl.LINK_STATUS);
    const ms = performance.now() - start;
    const logs = [];
    for (const [name, s] of [['vertex', vs], ['fragment', fs]]) {
      const text = (gl.getShaderInfoLog(s) || '').trim();
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS) || text) {
        logs.push(`${name} shader info log:\n${text || '(empty)'}`);
      }
    }
    const programLog = (gl.getProgramInfoLog(program) || '').trim();
    if (!linked || programLog) logs.push(`program info log:\n${programLog || '(empty)'}`);
    gl.detachShader(program, vs);
    gl.detachShader(program, fs);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (!linked) {
      gl.deleteProgram(program);
      const error = new Error(logs.join('\n'));
      error.browserLog = logs.join('\n');
      throw error;
    }
    return {program, ms, log: logs.join('\n')};
  }

  hostLacks(variant) {
    return variantHostLacks(variant, {
      webglVersion: this.webglVersion,
      fragmentHighp: this.fragmentHighp,
      hasExtension: (name) => !!this.gl.getExtension(name),
    });
  }

  // Creates every GL object: the first variant of the ranking (from `first`) that the browser
  // accepts, its textures and the quad. Returns false if the context was lost meanwhile.
  async buildGpu(first) {
    const gl = this.gl;
    let chosen = null;
    let compiled = null;
    for (let i = first; i < this.ranked.length && !chosen; ++i) {
      const variant = this.ranked[i];
      const lacks = this.hostLacks(variant);
      if (lacks) {
        if (!this.rejected.some((r) => r.variant === variant.name)) {
          this.rejected.push({variant: variant.name, reason: lacks});
        }
        this.log('warn', `${variant.name} passed over: ${lacks}`);
        continue;
      }
      try {
        const sources = await this.variantSources(variant);
        compiled = await this.compileVariant(variant, sources);
        chosen = variant;
        this.chosenIndex = i;
      } catch (e) {
        if (e instanceof ContextLostError || gl.isContextLost()) return false;
        if (!this.rejected.some((r) => r.variant === variant.name)) {
          this.rejected.push({variant: variant.name, reason: e.message});
        }
        this.log('warn', `${variant.name} rejected, trying the next variant:\n${e.message}`);
      }
    }
    if (!chosen) {
      throw new Error(
          `the browser rejected every variant of "${this.scene}" for WebGL ` +
          `${this.webglVersion}: ${this.rejected.map((r) => r.variant).join(', ')}`);
    }
    const program = compiled.program;
    const textures = [];
    gl.useProgram(program);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    for (const sampler of chosen.samplers || []) {
      const image = await this.textureImage(sampler.file);
      if (gl.isContextLost()) return false;
      const texture = gl.createTexture();
      gl.activeTexture(gl.TEXTURE0 + sampler.unit);
      gl.bindTexture(gl.TEXTURE_2D, texture);
      if (image.data) {
        // Read texel by texel: nearest, clamped, no mipmaps (float textures need no
        // OES_texture_float_linear then).
        const internal = this.webglVersion === 2 ? gl.RGBA32F : gl.RGBA;
        gl.texImage2D(gl.TEXTURE_2D, 0, internal, image.width, image.height, 0, gl.RGBA, gl.FLOAT,
                      image.data);
        for (const [p, v] of [[gl.TEXTURE_MIN_FILTER, gl.NEAREST], [gl.TEXTURE_MAG_FILTER, gl.NEAREST],
                              [gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE],
                              [gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE]]) {
          gl.texParameteri(gl.TEXTURE_2D, p, v);
        }
        const loc = gl.getUniformLocation(program, sampler.name);
        if (loc !== null) gl.uniform1i(loc, sampler.unit);
        textures.push(texture);
        continue;
      }
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, image);
      const pot = (n) => (n & (n - 1)) === 0;
      // WebGL 1 repeats only power-of-two textures; clamp others rather than sample black.
      const wrap = this.webglVersion === 1 && !(pot(image.width) && pot(image.height)) ?
          gl.CLAMP_TO_EDGE :
          gl.REPEAT;
      if (wrap !== gl.REPEAT) this.log('warn', `${sampler.file}: not a power of two, clamped`);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrap);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrap);
      const loc = gl.getUniformLocation(program, sampler.name);
      if (loc !== null) gl.uniform1i(loc, sampler.unit);
      textures.push(texture);
    }
    gl.activeTexture(gl.TEXTURE0);
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, QUAD_CORNERS, gl.STATIC_DRAW);
    const locations = new Map();
    const names = [
      'u_eye', 'u_forward', 'u_right', 'u_up', 'u_focal', 'u_aspect', 'u_time',
      ...(chosen.live_settings || []).map((s) => s.name)
    ];
    for (const name of names) locations.set(name, gl.getUniformLocation(program, name));
    this.gpu = {program, textures, buffer, locations};
    if (this.variant !== chosen) {
      // Keep what the user set across a restore; the options' settings apply at the start.
      const kept = this.variant ? this.settings : this.settingOverrides(chosen);
      this.settings = settingDefaults(chosen);
      for (const [name, value] of Object.entries(kept)) {
        if (name in this.settings) this.settings[name] = value;
      }
      this.variant = chosen;
    }
    this.compileLinkMs = compiled.ms;
    if (compiled.log) this.log('info', `${chosen.name} compiled with messages:\n${compiled.log}`);
    this.reason = this.rejected.length ?
        `fallback: ${this.rejected.map((r) => r.variant).join(', ')} rejected by the browser` :
        `best for WebGL ${this.webglVersion} (${TARGETS_FOR_WEBGL[this.webglVersion][0]})`;
    this.log(
        'info',
        `chose ${chosen.name}: ${this.reason}; compile+link ` +
            `${compiled.ms.toFixed(1)} ms`);
    // The first frame finishes the driver's work (ANGLE and SwiftShader build the pipeline
    // at the first draw): time it to a 1-pixel read, which waits for the frame.
    if (!this.camera) this.setView(this.options.view || 'default');
    const start = performance.now();
    this.draw();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    this.firstFrameMs = performance.now() - start;
    return true;
  }

  // options.settings ({shadows: 0, depth: 3, ...}) by uniform name.
  settingOverrides() {
    const out = {};
    for (const [name, value] of Object.entries(this.options.settings || {})) {
      out[SETTING_UNIFORMS[name] || name] = Number(value);
    }
    return out;
  }

  onContextLost(event) {
    event.preventDefault();  // without this the browser never restores the context
    this.lost = true;
    this.gpu = null;  // every GL object died with the context
    this.log('warn', 'WebGL context lost; waiting for it to be restored');
    this.dispatchEvent(new CustomEvent('contextlost'));
  }

  async onContextRestored() {
    this.lost = false;
    this.log('info', 'WebGL context restored; recreating programs, buffers and textures');
    try {
      if (await this.buildGpu(this.chosenIndex || 0)) {
        this.dispatchEvent(new CustomEvent('contextrestored'));
      }
    } catch (e) {
      this.log('error', e.message);
      this.dispatchEvent(new CustomEvent('error', {detail: {message: e.message}}));
    }
  }

  // --- state ---

  views() { return (this.variant && this.variant.views) || {}; }

  setView(name) {
    const view = this.views()[name];
    if (!view) throw new Error(`the scene has no view "${name}"`);
    this.viewName = name;
    const eye = view.position.map(f32);
    const {u, v} = anglesFromForward(sub3(view.target.map(f32), eye));
    this.cameraState = {eye, u, v, fov: view.fov_y};
    // Exactly camera_look_at(), as `shaderbake render --view` does.
    this.camera = cameraLookAt(view.position, view.target, view.fov_y);
  }

  setCamera(eye, u, v) {
    this.cameraState =
        {...this.cameraState, eye: eye.map(f32), u: f32(u), v: clampf(f32(v), MIN_V, MAX_V)};
    const c = this.cameraState;
    this.camera = cameraFromAngles(c.eye, c.u, c.v, c.fov);
  }

  hasSetting(uniform) {
    return !!this.variant && this.variant.live_settings.some((s) => s.name === uniform);
  }

  // Sets a live setting by uniform or short name, clamped to the manifest's range; false when
  // the variant baked it in.
  setSetting(name, value) {
    const uniform = SETTING_UNIFORMS[name] || name;
    const spec = this.variant && this.variant.live_settings.find((s) => s.name === uniform);
    if (!spec) return false;
    let v = Math.trunc(Number(value));
    if (spec.type === 'bool') v = v ? 1 : 0;
    if (Array.isArray(spec.values))
      v = ((v % spec.values.length) + spec.values.length) % spec.values.length;
    if (Number.isFinite(spec.min)) v = Math.max(spec.min, v);
    if (Number.isFinite(spec.max)) v = Math.min(spec.max, v);
    this.settings[uniform] = v;
    return true;
  }

  settingLabel(uniform) {
    const spec = this.variant.live_settings.find((s) => s.name === uniform);
    const v = this.settings[uniform];
    if (!spec) return 'baked';
    if (spec.type === 'bool') return v ? 'on' : 'off';
    if (Array.isArray(spec.values)) return spec.values[v];
    return String(v);
  }

  // --- drawing ---

  // Draws one frame into the canvas's drawing buffer; false while the context is lost.
  draw() {
    const gl = this.gl;
    if (!this.gpu || this.lost || gl.isContextLost()) return false;
    const {program, buffer, locations, textures} = this.gpu;
    const width = this.canvas.width;
    const height = this.canvas.height;
    gl.viewport(0, 0, width, height);
    gl.useProgram(program);
    const c = this.camera;
    const set3 = (name, v) => {
      const loc = locations.get(name);
      if (loc) gl.uniform3f(loc, v[0], v[1], v[2]);
    };
    const set1 = (name, v) => {
      const loc = locations.get(name);
      if (loc) gl.uniform1f(loc, v);
    };
    set3('u_eye', c.eye);
    set3('u_forward', c.forward);
    set3('u_right', c.right);
    set3('u_up', c.up);
    set1('u_focal', c.focal);
    set1('u_aspect', f32(f32(width) / f32(height)));
    set1('u_time', f32(phaseTime(this.time, this.variant.time_period || 0)));
    for (const [name, value] of Object.entries(this.settings)) {
      const loc = locations.get(name);
      if (loc) gl.uniform1i(loc, value);
    }
    for (const [i, sampler] of (this.variant.samplers || []).entries()) {
      gl.activeTexture(gl.TEXTURE0 + sampler.unit);
      gl.bindTexture(gl.TEXTURE_2D, textures[i]);
    }
    gl.activeTexture(gl.TEXTURE0);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
    gl.drawArrays(gl.TRIANGLES, 0, 6);
    return true;
  }

  // The drawing buffer as RGBA8, top row first (readPixels returns the bottom row first).
  // Call right after draw(), in the same task, unless preserveDrawingBuffer is set.
  readPixels() {
    const gl = this.gl;
    const w = this.canvas.width;
    const h = this.canvas.height;
    const bottomUp = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
    const topDown = new Uint8Array(w * h * 4);
    const row = w * 4;
    for (let y = 0; y < h; ++y) {
      topDown.set(bottomUp.subarray((h - 1 - y) * row, (h - y) * row), y * row);
    }
    return topDown;
  }
}
