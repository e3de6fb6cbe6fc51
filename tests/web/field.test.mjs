// The field self-test in Chromium (WebGL 1 and 2 on SwiftShader) and `serve --collect`: the
// page's record is valid, computed from the browser's own pixels, posted and stored whole;
// hostile posts are refused; `report --field` merges the browser's records with the native
// hosts' into >= 4 renderer rows.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';

import {launchBrowser, requireEnvironment, shaderbake, startServer, WORK_DIR} from './harness.mjs';

function post(port, body, {type = 'application/json', origin, pathName = '/collect'} = {}) {
  return new Promise((resolve, reject) => {
    const headers = {'Host': `127.0.0.1:${port}`, 'Content-Type': type,
                     'Content-Length': Buffer.byteLength(body)};
    if (origin) headers.Origin = origin;
    const req = http.request({host: '127.0.0.1', port, method: 'POST', path: pathName, headers,
                              agent: false},
                             (res) => {
                               let text = '';
                               res.on('data', (c) => (text += c));
                               res.on('end', () => resolve({status: res.statusCode, text}));
                             });
    // A body over serve's limit is answered 413 before it is read, and the connection closed:
    // the client may see the reset first.
    req.on('error', (e) => (['ECONNRESET', 'EPIPE'].includes(e.code) ? resolve({status: 'reset'}) :
                                                                         reject(e)));
    req.end(body);
  });
}

const stored = (dir) => fs.readdirSync(dir).filter((f) => !f.startsWith('.'));

describe('field self-test in the browser', () => {
  let variants, collect, server, browser;
  const records = {};

  before(async () => {
    requireEnvironment({variants: false});
    variants = path.join(WORK_DIR, 'variants');
    collect = path.join(WORK_DIR, 'collect');
    fs.mkdirSync(collect);
    await shaderbake(['build', 'lite', '-o', variants, '-j', '2', '--references']);
    server = await startServer(variants, ['--collect', collect, '--quiet']);
    browser = await launchBrowser();
  });

  after(async () => {
    if (browser) await browser.close();
    if (server) await server.stop();
  });

  for (const webgl of [1, 2]) {
    test(`WebGL ${webgl}: ?selftest=1 records every variant and posts the record`, async () => {
      const page = await browser.context.newPage();
      await page.goto(`${server.url}?selftest=1&webgl=${webgl}&size=64x48&frames=2&deterministic=1`);
      await page.waitForFunction(() => window.sbSelftest, null, {timeout: 240000});
      const result = await page.evaluate(() => window.sbSelftest);
      assert.ok(!result.error, result.error);
      const {record, posted} = result;
      assert.equal(posted.status, 201, posted.text);
      assert.match(posted.text, /^record-\d+-\d+-[0-9a-f]{8}\.json$/);
      const file = path.join(collect, posted.text);
      assert.deepEqual(JSON.parse(fs.readFileSync(file, 'utf8')), record, 'stored whole');
      assert.equal(fs.statSync(file).mode & 0o111, 0, 'nothing stored is executable');
      assert.equal(record.host.context, `webgl${webgl}`);
      assert.match(record.host.unmasked_renderer, /SwiftShader/);
      const ran = record.variants.filter((v) => v.status === 'ran');
      const want = webgl === 2 ? ['lite-glsl100es', 'lite-glsl300es'] : ['lite-glsl100es'];
      assert.deepEqual(ran.map((v) => v.name).sort(), want);
      for (const v of ran) {
        assert.equal(v.views.length, 6);
        for (const view of v.views) {
          assert.ok('psnr_db' in view && view.max_diff <= 16,
                    `${v.name} ${view.name}: its own pixels against the reference`);
        }
      }
      assert.ok(await page.$('#selftest-download'), 'offered as a download');
      records[webgl] = file;
      await page.close();
    });
  }

  test('hostile posts are refused and nothing of theirs is stored', async () => {
    const good = fs.readFileSync(records[2] || records[1], 'utf8');
    const before = stored(collect).length;
    const bad = JSON.parse(good);
    bad.variants[0].name = '../../../tmp/evil';
    const cases = [
      [await post(server.port, 'x'.repeat(70 << 10)), [413, 'reset']],
      [await post(server.port, '{"format": '), [400]],
      [await post(server.port, '{"format": "shaderbake-field-record"}'), [422]],
      [await post(server.port, JSON.stringify(bad)), [422]],
      [await post(server.port, good, {type: 'text/plain'}), [415]],
      [await post(server.port, good, {origin: 'http://evil.example'}), [403]],
      [await post(server.port, good, {pathName: '/collect/../x'}), [403, 404, 405, 400]],
    ];
    for (const [reply, allowed] of cases) assert.ok(allowed.includes(reply.status), JSON.stringify(reply));
    assert.equal(stored(collect).length, before);
    // A flood: at most 30 records a minute are stored, the rest get 429.
    const replies = [];
    for (let i = 0; i < 40; ++i) replies.push((await post(server.port, good)).status);
    assert.ok(replies.includes(429), replies.join(' '));
    assert.ok(stored(collect).length <= 30);
    // Stored records are never served back.
    const name = stored(collect)[0];
    for (const p of [`/${name}`, `/variants/${name}`, `/collect/${name}`]) {
      const r = await fetch(server.url.replace(/\/$/, '') + p);
      assert.notEqual(r.status, 200, p);
    }
  });

  test('report --field merges the browsers and the native hosts into >= 4 renderer rows',
       async () => {
         const dir = path.join(WORK_DIR, 'records');
         fs.mkdirSync(dir);
         for (const f of Object.values(records)) fs.copyFileSync(f, path.join(dir, path.basename(f)));
         await shaderbake(['selftest', variants, '--frames', '2', '-o', path.join(dir, 'llvmpipe.json')]);
         await shaderbake(['selftest', variants, '--host', 'egl', '--frames', '2', '-o',
                           path.join(dir, 'gles.json')]);
         await shaderbake(['selftest', variants, '--frames', '1', '-o', path.join(dir, 'softpipe.json')],
                          {env: {...process.env, GALLIUM_DRIVER: 'softpipe'}});
         const out = path.join(WORK_DIR, 'report');
         await shaderbake(['report', '--field', dir, '--field-only', '-o', out]);
         const md = fs.readFileSync(path.join(out, 'report.md'), 'utf8');
         console.log(md);
         const table = md.split('### lite on each renderer')[1];
         const rows = table.split('\n').filter((l) => l.startsWith('| ') && !l.startsWith('| renderer'));
         assert.ok(rows.length >= 4, rows.join('\n'));
         assert.ok(rows.some((r) => /SwiftShader/.test(r)) && rows.some((r) => /softpipe/.test(r)));
       });

  test('--collect inside a served folder is refused', async () => {
    await assert.rejects(shaderbake(['serve', variants, '--port', '0', '--collect', variants]),
                         /outside the served folders/);
  });
});
