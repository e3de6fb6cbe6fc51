// Bench, not a test (bench/web_opt_levels.sh runs it): lite and pro at --opt none, size and
// speed in Debian's headless Chromium (ANGLE on SwiftShader), WebGL 1 and 2: first frame and
// frame time, the levels loaded in turn for ROUNDS rounds, medians. Prints a Markdown table.
// Env: SB_SHADERBAKE_EXE, SB_SOURCE_DIR, SB_WEB_WORK_DIR (as the web tests), SB_ROUNDS; and
// SB_DIRS="LABEL=DIR,LABEL=DIR...": measure these built variant directories (each with lite's
// and pro's WebGL variants) instead of building one per level, the last one the baseline.
import fs from 'node:fs';
import path from 'node:path';

import {launchBrowser, openViewer, requireEnvironment, shaderbake, SOURCE_DIR, startServer, WORK_DIR} from './harness.mjs';

const DIRS = process.env.SB_DIRS ? process.env.SB_DIRS.split(',').map((d) => d.split('=')) : null;
const LEVELS = DIRS ? DIRS.map(([label]) => label) : ['none', 'size', 'speed'];
const ROUNDS = Number(process.env.SB_ROUNDS || 2);
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor((v.length - 1) / 2)];

requireEnvironment({variants: false});
const servers = {};
for (const [i, level] of LEVELS.entries()) {
  const dir = DIRS ? DIRS[i][1] : path.join(WORK_DIR, level);
  if (!DIRS) {
    const matrix = path.join(WORK_DIR, `${level}.json`);
    fs.writeFileSync(matrix, JSON.stringify({
      variants: ['lite', 'pro'].map(
          (s) => ({scene: path.join(SOURCE_DIR, 'variants', `${s}.json`),
                   targets: ['glsl100es', 'glsl300es'], opt: level}))
    }));
    await shaderbake(['build', '--matrix', matrix, '-o', dir, '--no-driver-check']);
  }
  servers[level] = await startServer(dir, ['--quiet']);
}
const BASE = LEVELS[LEVELS.length - 1];
const browser = await launchBrowser();
const results = {};
for (let round = 0; round < ROUNDS; ++round) {
  for (const scene of ['lite', 'pro']) {
    for (const webgl of [1, 2]) {
      for (const level of LEVELS) {
        const url = `${servers[level].url}?${new URLSearchParams({
          deterministic: '1', size: '160x120', view: 'front', scene, webgl: String(webgl)})}`;
        const {page} = await openViewer(browser, url);
        const i = await page.evaluate(() => window.sbApi.info());
        const frame = await page.evaluate(() => window.sbApi.timeFrames(2));
        const key = `${scene}|${webgl}|${level}`;
        results[key] ??= {variant: i.variant, first: [], frame: []};
        results[key].first.push(i.firstFrameMs);
        results[key].frame.push(frame);
        await page.close();
      }
    }
  }
}
await browser.close();
for (const s of Object.values(servers)) await s.stop();
console.log(`| scene | WebGL | level | variant | first frame ms | frame ms | first frame × ${BASE} | frame × ${BASE} |`);
console.log('|---|---|---|---|---|---|---|---|');
for (const scene of ['lite', 'pro']) {
  for (const webgl of [1, 2]) {
    const base = results[`${scene}|${webgl}|${BASE}`];
    for (const level of LEVELS) {
      const r = results[`${scene}|${webgl}|${level}`];
      const f = median(r.first), t = median(r.frame);
      console.log(`| ${scene} | ${webgl} | ${level} | ${r.variant} | ${f.toFixed(1)} | ${t.toFixed(1)} | ` +
                  `×${(f / median(base.first)).toFixed(2)} | ×${(t / median(base.frame)).toFixed(2)} |`);
    }
  }
}
