// Opens a report's index.html in headless Chromium (Debian's, driven by playwright-core from
// tests/web/node_modules) and checks what a reader sees: no console errors, no failed loads,
// the plots are there with their points, bars and labels, and every thumbnail has loaded.
// Usage: node tests/report/check_html.mjs REPORT_DIR
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../web/package.json'));
const { chromium } = require('playwright-core');

const dir = process.argv[2];
if (!dir) {
  console.error('usage: check_html.mjs REPORT_DIR');
  process.exit(2);
}
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--allow-file-access-from-files'],
});
const problems = [];
try {
  const page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`failed load: ${r.url()}`));
  await page.goto(pathToFileURL(path.resolve(dir, 'index.html')).href, { waitUntil: 'load' });
  const seen = await page.evaluate(() => {
    const plots = [...document.querySelectorAll('svg.plot')];
    return {
      plots: plots.length,
      scatter: plots.filter((p) => p.querySelectorAll('circle').length > 0).length,
      points: document.querySelectorAll('svg.plot circle').length,
      labels: document.querySelectorAll('svg.plot text.ptlabel').length,
      front: document.querySelectorAll('svg.plot circle.front-pt').length,
      bars: document.querySelectorAll('svg.plot rect.bar').length,
      visible: plots.every((p) => p.getBoundingClientRect().width > 100 && p.getBoundingClientRect().height > 100),
      images: [...document.images].map((i) => ({ src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 })),
      headline: [...document.querySelectorAll('h2')].some((h) => h.textContent.includes('Which variant should I ship')),
      gpu: document.body.textContent.includes('GPU'),
    };
  });
  if (seen.scatter < 1) problems.push('no error-against-frame-time plot with points');
  if (seen.points !== seen.labels) problems.push(`${seen.points} points but ${seen.labels} labels`);
  if (seen.front < 1) problems.push('no Pareto front marked');
  if (seen.bars < 2) problems.push('no time-to-first-frame bars');
  if (!seen.visible) problems.push('a plot is not drawn at a visible size');
  if (seen.images.length < 2) problems.push('no thumbnails');
  for (const im of seen.images) if (!im.ok) problems.push(`thumbnail did not load: ${im.src}`);
  if (!seen.headline) problems.push('no headline table');
  if (!seen.gpu) problems.push('the GPU line is missing');
  console.log(JSON.stringify({ ...seen, images: seen.images.length }));
} finally {
  await browser.close();
}
if (problems.length) {
  console.error(problems.join('\n'));
  process.exit(1);
}
console.log('report page ok');
