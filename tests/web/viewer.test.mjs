// The WebGL runtime and viewer in Debian's headless Chromium (ANGLE on SwiftShader): the
// expected variant per WebGL version, clean compiles in ANGLE's translator, frames that match
// the OSMesa renders of the same variants, context loss, the controls, FPS on the page and
// fallback when the best variant is broken.
//
// Measurements (compile+link, first frame, frame time, image difference) are printed as
// "# measured ..." lines; nothing here asserts a speed.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';

import {compareImages, describeDiff, grabFrame, launchBrowser, openViewer, readPng, renderOsmesa, requireEnvironment, sha256File, shaderbake, startServer, VARIANTS_DIR, WORK_DIR, writePng} from './harness.mjs';
import {phaseTime} from '../../runtime/web/shaderbake.js';

const SIZE = '160x120';
const VIEW = 'front';
// SwiftShader (ANGLE) is another rasteriser and shader compiler than llvmpipe: a bound, not
// identity (the measured share: docs/fidelity.md).
const TOLERANCE = 2;      // per channel, in 1/255
const MIN_SHARE = 0.998;  // of pixels within the tolerance

// SwiftShader is slow: pro-glsl100es takes ~10 s a frame at 160x120, so each case times as
// few frames as it can.
const CASES = [
  {scene: 'lite', webgl: 2, variant: 'lite-glsl300es', timedFrames: 3},
  {scene: 'lite', webgl: 1, variant: 'lite-glsl100es', timedFrames: 3},
  {scene: 'pro', webgl: 2, variant: 'pro-glsl300es', timedFrames: 2},
  {scene: 'pro', webgl: 1, variant: 'pro-glsl100es', timedFrames: 1},
  // 144 spheres and 12 triangles in a data texture, walked through the BVH (WebGL 1 through
  // OES_texture_float).
  {scene: 'grid', webgl: 2, variant: 'grid-glsl300es', timedFrames: 2},
  {scene: 'grid', webgl: 1, variant: 'grid-glsl100es', timedFrames: 2},
];

let server;
let browser;
// OSMesa references, rendered one after another in the background while the browser works.
const references = new Map();
let renderChain = Promise.resolve();

function reference(variant, scene, sets = [], time = null) {
  const key = [variant, ...sets, ...(time === null ? [] : [`t${time}`])].join(' ');
  if (!references.has(key)) {
    const out = path.join(WORK_DIR, `osmesa-${key.replace(/[^a-z0-9-]+/gi, '_')}.png`);
    const p = renderChain.then(
        () => renderOsmesa(VARIANTS_DIR, variant, scene, SIZE, VIEW, out, sets, time));
    renderChain = p.catch(() => {});
    references.set(key, p);
  }
  return references.get(key);
}

function measured(text) { console.log(`# measured ${text}`); }

function viewerUrl(base, params) {
  return `${base}?${new URLSearchParams({deterministic: '1', size: SIZE, view: VIEW, ...params})}`;
}

async function expectMatchesReference(frame, referencePng, label) {
  const web = writePng(path.join(WORK_DIR, `web-${label}.png`), frame);
  const d = compareImages(readPng(referencePng), frame, TOLERANCE);
  // The same check through the project's own compare command, as the report uses it.
  const {stdout} =
      await shaderbake([
        'compare', referencePng, web, '--threshold', String(TOLERANCE), '--max-share',
        String(1 - MIN_SHARE)
      ]).catch((e) => assert.fail(`shaderbake compare ${referencePng} ${web}: ${e.stdout}`));
  measured(`${label} vs OSMesa: ${describeDiff(d)}; shaderbake compare: ${stdout.trim()}`);
  assert.ok(d.shareWithin >= MIN_SHARE, `${label}: ${describeDiff(d)}`);
  return d;
}

async function info(page) { return page.evaluate(() => window.sbApi.info()); }

async function text(page, selector) { return page.locator(selector).textContent(); }

before(async () => {
  requireEnvironment();
  server = await startServer(VARIANTS_DIR, ['--quiet']);
  browser = await launchBrowser();
  for (const c of CASES) reference(c.variant, c.scene);
});

after(async () => {
  if (browser) await browser.close();
  if (server) assert.equal(await server.stop(), 0, `serve did not exit cleanly:\n${server.stderr}`);
  await renderChain;
});

for (const c of CASES) {
  test(
      `${c.scene} on WebGL ${c.webgl}: runs ${c.variant}, compiles cleanly in ANGLE and ` +
          'matches the OSMesa render',
      async () => {
        const {page} = await openViewer(
            browser, viewerUrl(server.url, {scene: c.scene, webgl: String(c.webgl)}));
        const i = await info(page);
        assert.equal(i.webgl, c.webgl);
        assert.equal(i.variant, c.variant);
        assert.deepEqual(i.rejected, []);
        assert.match(i.log[0].message, new RegExp(`^WebGL ${c.webgl}: WebGL ${c.webgl}\\.0`));
        // ANGLE's translator (the WebGL validator, Appendix A for WebGL 1) said nothing at all.
        assert.deepEqual(
            i.log.filter((l) => l.level !== 'info' || /ERROR|WARNING|info log/i.test(l.message)),
            []);
        assert.match(await text(page, '#variant'), new RegExp(`variant ${c.variant} `));
        assert.match(await text(page, '#compile'), /compile\+link \d+\.\d ms/);
        const frame = await grabFrame(page);
        assert.equal(frame.width * frame.height * 4, frame.rgba.length);
        const frameMs = await page.evaluate((n) => window.sbApi.timeFrames(n), c.timedFrames);
        measured(
            `${c.variant} on WebGL ${c.webgl} (${i.renderer}): compile+link ` +
            `${i.compileLinkMs.toFixed(1)} ms, first frame ${i.firstFrameMs.toFixed(1)} ms, ` +
            `frame ${frameMs.toFixed(1)} ms at ${SIZE}`);
        await expectMatchesReference(frame, await reference(c.variant, c.scene), c.variant);
        await page.close();
      });
}

describe('the viewer controls (lite, WebGL 2)', () => {
  let page;
  let original;

  before(async () => {
    reference('lite-glsl300es', 'lite', ['shadows=off']);
    reference('lite-glsl300es', 'lite', ['depth=1']);
    ({page} = await openViewer(browser, viewerUrl(server.url, {scene: 'lite', webgl: '2'})));
    original = await grabFrame(page);
  });

  after(async () => page && page.close());

  test('1 toggles shadows: the frame is the OSMesa render with shadows off', async () => {
    await page.keyboard.press('1');
    assert.equal((await info(page)).settings.cfg_shadows, 0);
    assert.match(await text(page, '#settings'), /shadows off/);
    const off = await grabFrame(page);
    assert.ok(compareImages(original, off, 0).differing > 100, 'shadows changed nothing');
    await expectMatchesReference(
        off, await reference('lite-glsl300es', 'lite', ['shadows=off']),
        'lite-glsl300es-shadows-off');
    await page.keyboard.press('1');
    assert.equal((await info(page)).settings.cfg_shadows, 1);
    assert.equal(compareImages(original, await grabFrame(page), 0).differing, 0);
  });

  test('- and + change the ray depth (1..5, lite\'s max): depth 1 is the OSMesa render at depth 1', async () => {
    for (let i = 0; i < 5; ++i) await page.keyboard.press('-');  // 4 -> 1, and stays at 1
    assert.equal((await info(page)).settings.cfg_depth, 1);
    assert.match(await text(page, '#settings'), /depth 1/);
    await expectMatchesReference(
        await grabFrame(page), await reference('lite-glsl300es', 'lite', ['depth=1']),
        'lite-glsl300es-depth-1');
    for (let i = 0; i < 3; ++i) await page.keyboard.press('+');
    assert.equal((await info(page)).settings.cfg_depth, 4);
    assert.equal(compareImages(original, await grabFrame(page), 0).differing, 0);
    // The scene's "max" (the trace stack's size) bounds it: 5, and + stays there.
    for (let i = 0; i < 3; ++i) await page.keyboard.press('+');
    assert.equal((await info(page)).settings.cfg_depth, 5);
    await page.keyboard.press('-');
    assert.equal((await info(page)).settings.cfg_depth, 4);
  });

  test('] and [ cycle the colour mode: BRB swaps the channels exactly', async () => {
    await page.keyboard.press(']');
    assert.equal((await info(page)).settings.cfg_color_mode, 1);
    assert.match(await text(page, '#settings'), /colour mode BRB/);
    const brb = await grabFrame(page);
    let mismatches = 0;
    for (let p = 0; p < brb.rgba.length; p += 4) {
      const [r, g, b] = original.rgba.subarray(p, p + 3);
      if (brb.rgba[p] !== b || brb.rgba[p + 1] !== r || brb.rgba[p + 2] !== b) mismatches += 1;
    }
    assert.equal(mismatches, 0);
    await page.keyboard.press('[');
    assert.equal((await info(page)).settings.cfg_color_mode, 0);
    await page.keyboard.press('[');
    assert.equal((await info(page)).settings.cfg_color_mode, 4);  // wraps to GGR
    await page.keyboard.press(']');
    await page.keyboard.press('c');  // the native viewer's next/previous keys
    assert.equal((await info(page)).settings.cfg_color_mode, 1);
    await page.keyboard.press('x');
    assert.equal((await info(page)).settings.cfg_color_mode, 0);
    assert.equal(compareImages(original, await grabFrame(page), 0).differing, 0);
  });

  test('N and G toggle normal maps and glow, P pauses', async () => {
    await page.keyboard.press('n');
    assert.equal((await info(page)).settings.cfg_normal_maps, 0);
    assert.ok(
        compareImages(original, await grabFrame(page), 0).differing > 20,
        'normal maps changed nothing');
    await page.keyboard.press('n');
    await page.keyboard.press('g');
    assert.equal((await info(page)).settings.cfg_glow, 0);
    assert.match(await text(page, '#settings'), /glow off/);
    await page.keyboard.press('g');
    const paused = (await info(page)).paused;
    await page.keyboard.press('p');
    assert.equal((await info(page)).paused, !paused);
    await page.keyboard.press('p');
    assert.equal(compareImages(original, await grabFrame(page), 0).differing, 0);
  });

  test('W/A/S/D move the camera, Shift slows, a mouse drag looks', async () => {
    const eye0 = (await info(page)).camera.eye;
    const forward = (await info(page)).camera.forward;
    await page.keyboard.press('w');
    const eye1 = (await info(page)).camera.eye;
    for (let k = 0; k < 3; ++k) assert.ok(Math.abs(eye1[k] - (eye0[k] + 0.5 * forward[k])) < 1e-4);
    assert.ok(compareImages(original, await grabFrame(page), 0).differing > 100);
    await page.keyboard.press('Shift+s');  // Shift: a fifth of a step, as the native viewer
    const eyeSlow = (await info(page)).camera.eye;
    for (let k = 0; k < 3; ++k) {
      assert.ok(Math.abs(eyeSlow[k] - (eye0[k] + 0.4 * forward[k])) < 1e-4, `eye ${eyeSlow}`);
    }
    await page.keyboard.press('s');
    await page.keyboard.press('Shift+w');
    await page.keyboard.press('d');
    await page.keyboard.press('a');
    const eye2 = (await info(page)).camera.eye;
    for (let k = 0; k < 3; ++k) assert.ok(Math.abs(eye2[k] - eye0[k]) < 1e-4, `eye ${eye2}`);

    const box = await page.locator('#view').boundingBox();
    const x = box.x + box.width / 2;
    const y = box.y + box.height / 2;
    const before = (await info(page)).camera.forward;
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 40, y, {steps: 4});
    await page.mouse.up();
    const turned = (await info(page)).camera.forward;
    // 40 px at 0.005 rad/px: the view turned right by 0.2 rad around +Y.
    assert.ok(turned[0] > before[0] + 0.1, `forward ${turned}`);
    assert.ok(Math.abs(turned[1] - before[1]) < 1e-5);
  });

  test('touch: one finger drags the view', async () => {
    const box = await page.locator('#view').boundingBox();
    const x = box.x + box.width / 2;
    const y = box.y + box.height / 2;
    const cdp = await page.context().newCDPSession(page);
    const before = (await info(page)).camera.forward;
    await cdp.send('Input.dispatchTouchEvent', {type: 'touchStart', touchPoints: [{x, y}]});
    for (let k = 1; k <= 4; ++k) {
      await cdp.send(
          'Input.dispatchTouchEvent', {type: 'touchMove', touchPoints: [{x, y: y + 10 * k}]});
    }
    await cdp.send('Input.dispatchTouchEvent', {type: 'touchEnd', touchPoints: []});
    const after = (await info(page)).camera.forward;
    // Dragging down looks down: forward.y falls.
    assert.ok(after[1] < before[1] - 0.1, `forward ${before} -> ${after}`);
    await cdp.detach();
  });
});

// A page left open for days (issue 29): the runtime hands the shader phaseTime(t, period),
// reduced in double, so a time of 1e6 s (11.6 days) or 1.2e8 s draws exactly the frame of its
// phase, and that frame is the OSMesa render at the same time, which the C++ side reduces with
// sbrt::phase_time. lite's moon orbits with the manifest's time_period of 20 s.
test('a page open for days: time 1e6 s draws its phase exactly, and the OSMesa render at 1e6 s',
     async () => {
       const manifest =
           JSON.parse(fs.readFileSync(path.join(VARIANTS_DIR, 'manifest.json'), 'utf8'));
       const period =
           manifest.variants.find((v) => v.name === 'lite-glsl300es').time_period;
       assert.equal(period, 20);
       const late = [1e6 + 7.25, 123456789.25];
       for (const t of late) reference('lite-glsl300es', 'lite', [], t);
       assert.equal(phaseTime(late[0], period), 7.25);
       assert.equal(phaseTime(late[1], period), 9.25);
       const {page} =
           await openViewer(browser, viewerUrl(server.url, {scene: 'lite', webgl: '2'}));
       const start = await grabFrame(page);
       for (const t of late) {
         await page.evaluate((x) => window.sbApi.setTime(x), t);
         const frame = await grabFrame(page);
         assert.ok(compareImages(start, frame, 0).differing > 20, `t = ${t}: the moon did not move`);
         await page.evaluate((x) => window.sbApi.setTime(x), phaseTime(t, period));
         assert.equal(compareImages(frame, await grabFrame(page), 0).differing, 0, `t = ${t}`);
         await expectMatchesReference(
             frame, await reference('lite-glsl300es', 'lite', [], t), `lite-glsl300es-t${t}`);
       }
       await page.close();
     });

test('context loss: lost, restored, the same image again', async () => {
  const {page} = await openViewer(browser, viewerUrl(server.url, {scene: 'lite', webgl: '2'}));
  const before = await grabFrame(page);
  const compiles = (await info(page)).log.filter((l) => /^chose /.test(l.message)).length;
  const lost = await page.evaluate(() => window.sbApi.loseContext());
  assert.deepEqual(lost, {lost: true, drew: false});
  assert.match(await text(page, '#status'), /context lost/);
  const restored = await page.evaluate(() => window.sbApi.restoreContext());
  assert.deepEqual(restored, {lost: false});
  const i = await info(page);
  assert.equal(i.variant, 'lite-glsl300es');
  // Programs, buffers and textures were made again in the new context.
  assert.equal(i.log.filter((l) => /^chose /.test(l.message)).length, compiles + 1);
  assert.ok(i.log.some((l) => /context restored; recreating/.test(l.message)));
  const again = await grabFrame(page);
  assert.equal(compareImages(before, again, 0).differing, 0);
  // The controls still work on the new context.
  await page.keyboard.press('1');
  assert.ok(compareImages(before, await grabFrame(page), 0).differing > 100);
  measured(
      `context restore: compile+link ${i.compileLinkMs.toFixed(1)} ms, first frame ` +
      `${i.firstFrameMs.toFixed(1)} ms`);
  await page.close();
});

test(
    'the animated page shows FPS, the chosen variant and the compile time; time runs and ' +
        'P pauses it',
    async () => {
      const {page} = await openViewer(
          browser,
          `${server.url}?${new URLSearchParams({scene: 'lite', webgl: '2', size: '64x48'})}`);
      await page.waitForFunction(
          () => /^FPS \d+\.\d \(\d+\.\d ms\/frame\)$/.test(
              document.getElementById('fps').textContent),
          null, {timeout: 60000});
      const fps = await text(page, '#fps');
      assert.ok(Number(/FPS (\d+\.\d)/.exec(fps)[1]) > 0, fps);
      measured(`animated lite-glsl300es page at 64x48: ${fps}`);
      assert.match(await text(page, '#variant'), /variant lite-glsl300es \(glsl300es, WebGL 2\)/);
      assert.match(
          await text(page, '#compile'), /compile\+link \d+\.\d ms, first frame \d+\.\d ms/);
      await page.waitForFunction(() => window.sbApi.info().time > 0.05, null, {timeout: 60000});
      await page.keyboard.press('p');
      const t0 = (await info(page)).time;
      await page.waitForTimeout(500);
      assert.equal((await info(page)).time, t0);
      assert.match(await text(page, '#settings'), /time paused/);
      await page.close();
    });

describe('fallback: the best variant is broken', () => {
  let fallbackServer;
  let page;

  before(async () => {
    // A variant directory whose glsl300es fragment does not compile, preceded by a copy whose
    // file does not match its sha256: WebGL 2 must end up on glsl100es and say why.
    const dir = fs.mkdtempSync(path.join(WORK_DIR, 'fallback-'));
    const manifest = JSON.parse(fs.readFileSync(path.join(VARIANTS_DIR, 'manifest.json'), 'utf8'));
    const lite = (name) => manifest.variants.find((v) => v.name === name);
    const good = lite('lite-glsl100es');
    const broken = structuredClone(lite('lite-glsl300es'));
    const tampered = structuredClone(broken);
    const source = fs.readFileSync(path.join(VARIANTS_DIR, broken.files.fragment.path), 'utf8');
    assert.match(source, /void main\(\)\n\{\n/);
    fs.writeFileSync(
        path.join(dir, 'broken.frag'),
        source.replace('void main()\n{\n', 'void main()\n{\n    sb_no_such_function();\n'));
    broken.name = 'lite-glsl300es-broken';
    broken.files.fragment = {
      path: 'broken.frag',
      bytes: fs.statSync(path.join(dir, 'broken.frag')).size,
      sha256: await sha256File(path.join(dir, 'broken.frag'))
    };
    fs.writeFileSync(path.join(dir, 'tampered.frag'), source + '\n// tampered\n');
    tampered.name = 'lite-glsl300es-tampered';
    tampered.files.fragment = {
      ...tampered.files.fragment,
      path: 'tampered.frag',
      bytes: fs.statSync(path.join(dir, 'tampered.frag')).size
    };
    const copy = (p) => {
      fs.mkdirSync(path.dirname(path.join(dir, p)), {recursive: true});
      fs.copyFileSync(path.join(VARIANTS_DIR, p), path.join(dir, p));
    };
    for (const v of [good, broken]) copy(v.files.vertex.path);
    copy(good.files.fragment.path);
    for (const s of good.samplers) copy(s.file);
    manifest.variants = [tampered, broken, good];
    fs.writeFileSync(path.join(dir, 'manifest.json'), JSON.stringify(manifest, null, 2));
    fallbackServer = await startServer(dir, ['--quiet']);
    ({page} =
         await openViewer(browser, viewerUrl(fallbackServer.url, {scene: 'lite', webgl: '2'})));
  });

  after(async () => {
    if (page) await page.close();
    if (fallbackServer) assert.equal(await fallbackServer.stop(), 0);
  });

  test('WebGL 2 falls back to lite-glsl100es, logging the browser\'s message', async () => {
    const i = await info(page);
    assert.equal(i.variant, 'lite-glsl100es');
    assert.deepEqual(
        i.rejected.map((r) => r.variant), ['lite-glsl300es-tampered', 'lite-glsl300es-broken']);
    assert.match(i.rejected[0].reason, /tampered\.frag: sha256 [0-9a-f]{64} does not match/);
    // ANGLE's own info log, as the browser gave it.
    assert.match(
        i.rejected[1].reason, /fragment shader info log:\n.*ERROR: 0:\d+: 'sb_no_such_function'/);
    measured(`fallback message from ANGLE: ${i.rejected[1].reason.split('\n')[1]}`);
    assert.match(i.reason, /^fallback: lite-glsl300es-tampered, lite-glsl300es-broken rejected/);
    assert.match(await text(page, '#variant'), /variant lite-glsl100es .*fallback/);
    assert.match(
        await text(page, '#log'),
        /lite-glsl300es-broken rejected, trying the next variant:[\s\S]*sb_no_such_function/);
    await expectMatchesReference(
        await grabFrame(page), await reference('lite-glsl100es', 'lite'),
        'lite-glsl100es-fallback');
  });
});
