// Shared pieces of the web tests: the shaderbake CLI, `shaderbake serve` on a free port,
// Debian's headless Chromium through playwright-core, and RGBA image comparison.
import {execFile, spawn} from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import {promisify} from 'node:util';
import {chromium} from 'playwright-core';
import {PNG} from 'pngjs';

const run = promisify(execFile);

export const SHADERBAKE = process.env.SB_SHADERBAKE_EXE;
export const SOURCE_DIR = process.env.SB_SOURCE_DIR;
export const WORK_DIR = process.env.SB_WEB_WORK_DIR;
export const VARIANTS_DIR = process.env.SB_WEB_VARIANTS_DIR;
export const CHROMIUM = process.env.SB_CHROMIUM || '/usr/bin/chromium';

export function requireEnvironment({variants = true} = {}) {
  const needed = {
    SB_SHADERBAKE_EXE: SHADERBAKE,
    SB_SOURCE_DIR: SOURCE_DIR,
    SB_WEB_WORK_DIR: WORK_DIR
  };
  if (variants) needed.SB_WEB_VARIANTS_DIR = VARIANTS_DIR;
  for (const [name, value] of Object.entries(needed)) {
    if (!value) throw new Error(`${name} is not set (run the web tests through ctest)`);
  }
  if (variants && !fs.existsSync(path.join(VARIANTS_DIR, 'manifest.json'))) {
    throw new Error(
        `${VARIANTS_DIR}/manifest.json is missing (the web.variants fixture builds it)`);
  }
  // Each run starts from an empty work directory (one per suite: see tests/CMakeLists.txt).
  fs.rmSync(WORK_DIR, {recursive: true, force: true});
  fs.mkdirSync(WORK_DIR, {recursive: true});
}

export async function shaderbake(args, options = {}) {
  return run(SHADERBAKE, args, {maxBuffer: 16 << 20, ...options});
}

// Renders one compiled variant under OSMesa: the reference a browser frame must match.
// A scene's file: the web tests' own (tests/web/scenes) or a shipped one (variants/).
export function sceneFile(scene) {
  const own = path.join(SOURCE_DIR, 'tests', 'web', 'scenes', `${scene}.json`);
  return fs.existsSync(own) ? own : path.join(SOURCE_DIR, 'variants', `${scene}.json`);
}

// `time` (seconds) goes to `shaderbake render --time`, which reduces it to the scene's phase in
// double (sbrt::phase_time) as the JS runtime's phaseTime does.
export async function renderOsmesa(
    variantsDir, variant, scene, size, view, out, sets = [], time = null) {
  const args = [
    'render', path.join(variantsDir, `${variant}.frag`), '--vertex',
    path.join(variantsDir, `${variant}.vert`), '--scene',
    sceneFile(scene), '--size', size, '--view', view, '-o', out
  ];
  for (const s of sets) args.push('--set', s);
  if (time !== null) args.push('--time', String(time));
  await shaderbake(args);
  return out;
}

// Starts `shaderbake serve DIR --port 0`; resolves once it printed its URL.
export async function startServer(dir, extraArgs = []) {
  const child = spawn(
      SHADERBAKE, ['serve', dir, '--port', '0', ...extraArgs], {stdio: ['ignore', 'pipe', 'pipe']});
  const server = {child, stdout: '', stderr: '', url: null, port: 0};
  child.stderr.on('data', (d) => (server.stderr += d));
  await new Promise((resolve, reject) => {
    child.stdout.on('data', (d) => {
      server.stdout += d;
      const m = /(http:\/\/127\.0\.0\.1:(\d+)\/)/.exec(server.stdout);
      if (m && !server.url) {
        server.url = m[1];
        server.port = Number(m[2]);
        resolve();
      }
    });
    child.on('exit', (code) => reject(new Error(`serve exited with ${code}: ${server.stderr}`)));
    child.on('error', reject);
  });
  server.stop = () => new Promise((resolve) => {
    if (child.exitCode !== null) return resolve(child.exitCode);
    child.once('exit', (code, signal) => resolve(code === null ? signal : code));
    child.kill('SIGTERM');
  });
  return server;
}

// One raw HTTP request with the path sent exactly as given (no normalisation).
export function request(port, rawPath, {method = 'GET', host = '127.0.0.1', body} = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request(
        {host: '127.0.0.1', port, method, path: rawPath, headers: {Host: `${host}:${port}`}},
        (res) => {
          const chunks = [];
          res.on('data', (c) => chunks.push(c));
          res.on(
              'end',
              () => resolve(
                  {status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks)}));
        });
    req.on('error', reject);
    if (body) req.write(body);
    req.end();
  });
}

export async function launchBrowser() {
  const userDataDir = fs.mkdtempSync(path.join(WORK_DIR, 'chromium-profile-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: [
      '--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run'
    ],
  });
  return {
    context,
    async close() {
      await context.close();
      fs.rmSync(userDataDir, {recursive: true, force: true});
    },
  };
}

// Opens the viewer and waits for its first frame (or its error). Collects console messages.
export async function openViewer(browser, url, {timeout = 240000} = {}) {
  const page = await browser.context.newPage();
  const consoleLines = [];
  page.on('console', (m) => consoleLines.push(`${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => consoleLines.push(`pageerror: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.sbReady || window.sbError, null, {timeout});
  const error = await page.evaluate(() => window.sbError);
  if (error) throw new Error(`the viewer failed: ${error}\n${consoleLines.join('\n')}`);
  return {page, consoleLines};
}

// A frame from window.sbApi.frame(): {width, height, rgba: Buffer}, top row first.
export async function grabFrame(page) {
  const f = await page.evaluate(() => window.sbApi.frame());
  if (!f) throw new Error('no frame: the context is lost');
  return {width: f.width, height: f.height, rgba: Buffer.from(f.rgba, 'base64')};
}

export function readPng(file) {
  const png = PNG.sync.read(fs.readFileSync(file));
  return {width: png.width, height: png.height, rgba: png.data};
}

export function writePng(file, image) {
  const png = new PNG({width: image.width, height: image.height});
  image.rgba.copy(png.data);
  fs.writeFileSync(file, PNG.sync.write(png));
  return file;
}

// As `shaderbake compare`: RGB channels, a pixel is "over" when any channel differs by more
// than `threshold`/255.
export function compareImages(a, b, threshold = 2) {
  if (a.width !== b.width || a.height !== b.height) {
    throw new Error(`sizes differ: ${a.width}x${a.height} vs ${b.width}x${b.height}`);
  }
  const pixels = a.width * a.height;
  let over = 0;
  let maxDiff = 0;
  let sumSquares = 0;
  let differing = 0;
  for (let i = 0; i < pixels * 4; i += 4) {
    let pixelMax = 0;
    for (let c = 0; c < 3; ++c) {
      const d = Math.abs(a.rgba[i + c] - b.rgba[i + c]);
      sumSquares += d * d;
      pixelMax = Math.max(pixelMax, d);
    }
    if (pixelMax > threshold) over += 1;
    if (pixelMax > 0) differing += 1;
    maxDiff = Math.max(maxDiff, pixelMax);
  }
  return {
    pixels,
    over,
    differing,
    shareWithin: 1 - over / pixels,
    maxDiff,
    rmse: Math.sqrt(sumSquares / (pixels * 3))
  };
}

export function describeDiff(d) {
  return `${(d.shareWithin * 100).toFixed(3)}% within tolerance (${d.over} of ${d.pixels} px ` +
      `over), max ${d.maxDiff}/255, rmse ${d.rmse.toFixed(3)}`;
}

export function sha256File(file) {
  return import('node:crypto')
      .then((crypto) => crypto.createHash('sha256').update(fs.readFileSync(file)).digest('hex'));
}
