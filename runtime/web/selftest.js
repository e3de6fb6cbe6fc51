// The field self-test in the browser: every variant of the manifest this WebGL context can run,
// compiled, drawn at each view at the reference size, timed and compared with the build's
// reference images (`shaderbake build --references`), as one record of
// schema/field-record.schema.json, the record `shaderbake selftest` writes natively.
import {TARGETS_FOR_WEBGL, TracerRenderer} from './shaderbake.js';

const median = (v) => v.length ? [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)] : 0;
const cut = (s, n = 256) => String(s ?? '').slice(0, n);

async function sha256Hex(buffer) {
  const digest = await crypto.subtle.digest('SHA-256', buffer);
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

// A reference PNG's RGBA pixels, top row first, exactly as stored (no colour conversion).
async function referencePixels(url) {
  const response = await fetch(url, {cache: 'no-cache'});
  if (!response.ok) return null;
  const bitmap = await createImageBitmap(await response.blob(),
                                         {colorSpaceConversion: 'none', premultiplyAlpha: 'none'});
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = canvas.getContext('2d', {colorSpace: 'srgb'});
  ctx.drawImage(bitmap, 0, 0);
  return ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
}

// As tool/core/image.cpp's compare_images: R, G, B; PSNR null when identical.
function imageError(a, b) {
  let sum = 0;
  let over = 0;
  let max = 0;
  const pixels = a.length / 4;
  for (let i = 0; i < a.length; i += 4) {
    let pixelMax = 0;
    for (let c = 0; c < 3; ++c) {
      const d = Math.abs(a[i + c] - b[i + c]);
      sum += d * d;
      pixelMax = Math.max(pixelMax, d);
    }
    if (pixelMax > 2) ++over;
    max = Math.max(max, pixelMax);
  }
  const mse = sum / (pixels * 3);
  return {
    psnr_db: mse === 0 ? null : Math.min(1000, 10 * Math.log10((255 * 255) / mse)),
    over_2_255: over / pixels,
    max_diff: max,
  };
}

function hostOf(gl, version, manifest) {
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  const precision = (p) => {
    const f = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, p);
    return {precision_bits: f ? f.precision : 0, range_log2: f ? f.rangeMax : 0};
  };
  const extensions = {};
  for (const v of manifest.variants) {
    for (const name of (v.host && v.host.extensions) || []) {
      extensions[name] = !!gl.getExtension(name.replace(/^GL_/, ''));
    }
  }
  const host = {
    context: version === 2 ? 'webgl2' : 'webgl1',
    renderer: cut(gl.getParameter(gl.RENDERER)),
    vendor: cut(gl.getParameter(gl.VENDOR)),
    version: cut(gl.getParameter(gl.VERSION)),
    shading_language_version: cut(gl.getParameter(gl.SHADING_LANGUAGE_VERSION)),
    fragment_highp: precision(gl.HIGH_FLOAT),
    fragment_mediump: precision(gl.MEDIUM_FLOAT),
    extensions,
  };
  if (ext) {
    host.unmasked_renderer = cut(gl.getParameter(ext.UNMASKED_RENDERER_WEBGL));
    host.unmasked_vendor = cut(gl.getParameter(ext.UNMASKED_VENDOR_WEBGL));
  }
  return host;
}

// Which stage a rejection came from: a file check, the compile (a shader's log), or the link.
function failureStage(message) {
  if (/sha256|bytes, the manifest says|HTTP \d+|manifest path/.test(message)) return 'files';
  if (/shader info log/.test(message) && !/program info log/.test(message)) return 'compile';
  return /program info log/.test(message) ? 'link' : 'setup';
}

async function runVariant(variant, o, manifest, manifestUrl) {
  const entry = {name: variant.name, scene: variant.scene, target: variant.target};
  if (!TARGETS_FOR_WEBGL[o.webgl].includes(variant.target)) {
    return {...entry, status: 'skipped', why: `not a WebGL ${o.webgl} target`};
  }
  const canvas = document.createElement('canvas');
  [canvas.width, canvas.height] = [o.width, o.height];
  const r = new TracerRenderer(canvas, {manifestUrl: manifestUrl.href, scene: variant.scene,
                                        variant: variant.name, webgl: o.webgl,
                                        view: variant.views.default ? 'default' :
                                                                      Object.keys(variant.views)[0],
                                        contextAttributes: {preserveDrawingBuffer: true}});
  try {
    await r.init();
  } catch (e) {
    const reason = (r.rejected[0] && r.rejected[0].reason) || e.message;
    if (r.gl && r.hostLacks && r.rejected[0] && r.hostLacks(variant)) {
      return {...entry, status: 'skipped', why: cut(reason)};
    }
    return {...entry, status: 'failed', failure: {stage: failureStage(reason), log: cut(reason, 16384)}};
  }
  // Browsers defer compiling to the link status query: one figure for both.
  const out = {...entry, status: 'ran', compile_ms: r.compileLinkMs,
               first_frame_ms: r.compileLinkMs + r.firstFrameMs, views: []};
  const gl = r.gl;
  for (const name of Object.keys(variant.views)) {
    r.setView(name);
    const times = [];
    for (let f = 0; f < o.frames; ++f) {
      const start = performance.now();
      r.draw();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      times.push(performance.now() - start);
    }
    r.draw();
    const pixels = r.readPixels();
    const view = {name, width: o.width, height: o.height, median_frame_ms: median(times)};
    const ref = (manifest.references || []).find((x) => x.scene === variant.scene && x.view === name);
    if (ref && ref.width === o.width && ref.height === o.height) {
      const expected = await referencePixels(new URL(ref.path, manifestUrl));
      if (expected) Object.assign(view, imageError(pixels, expected));
    }
    out.views.push(view);
  }
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();  // one context at a time: browsers cap how many live at once
  return out;
}

// options: manifestUrl, webgl (1 or 2; default: 2 where the browser has it), frames (default 5).
export async function runSelftest(options = {}) {
  const manifestUrl = new URL(options.manifestUrl || 'variants/manifest.json', document.baseURI);
  const bytes = await (await fetch(manifestUrl, {cache: 'no-cache'})).arrayBuffer();
  const manifest = JSON.parse(new TextDecoder().decode(bytes));
  const probe = document.createElement('canvas');
  const webgl = Number(options.webgl) || (probe.getContext('webgl2') ? 2 : 1);
  const gl = webgl === 2 ? document.createElement('canvas').getContext('webgl2') :
                           document.createElement('canvas').getContext('webgl');
  if (!gl) throw new Error(`this browser gives no WebGL ${webgl} context`);
  const ref = (manifest.references || [])[0];
  const o = {webgl, frames: Number(options.frames) || 5, width: ref ? ref.width : 64,
             height: ref ? ref.height : 48};
  const host = hostOf(gl, webgl, manifest);
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
  const variants = [];
  for (const v of manifest.variants) variants.push(await runVariant(v, o, manifest, manifestUrl));
  return {
    format: 'shaderbake-field-record',
    format_version: 1,
    tool: {name: 'shaderbake-web', version: cut((manifest.tool && manifest.tool.version) || '0', 64)},
    client: 'web',
    manifest: {sha256: await sha256Hex(bytes),
               tool_version: cut((manifest.tool && manifest.tool.version) || '', 64)},
    host,
    frames: o.frames,
    variants,
  };
}

// Offers the record as a download and posts it to the server's /collect (405 where the
// server was started without --collect); resolves to what the server said.
export async function shareRecord(record, linkParent) {
  const text = JSON.stringify(record, null, 2) + '\n';
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], {type: 'application/json'}));
  a.download = `shaderbake-selftest-${record.host.context}.json`;
  a.textContent = 'download the self-test record';
  a.id = 'selftest-download';
  linkParent.appendChild(a);
  try {
    const response = await fetch('collect', {method: 'POST', body: text,
                                             headers: {'Content-Type': 'application/json'}});
    return {status: response.status, text: (await response.text()).trim()};
  } catch (e) {
    return {status: 0, text: e.message};
  }
}
