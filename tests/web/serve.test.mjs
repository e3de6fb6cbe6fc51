// `shaderbake serve`: loopback only, read-only, correct content types, nothing outside the
// served roots reachable.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';

import {request, requireEnvironment, shaderbake, startServer, WORK_DIR, writePng} from './harness.mjs';

describe('shaderbake serve', () => {
  let server;
  let dir;
  const SECRET = 'top secret, outside the served directory';
  const MANIFEST = '{"format": "shaderbake-manifest", "variants": [], "textures": []}\n';

  before(async () => {
    requireEnvironment({variants: false});
    // A small variant directory of our own (the server does not read what it serves), beside
    // a secret and with symlinks pointing out.
    const base = fs.mkdtempSync(path.join(WORK_DIR, 'serve-'));
    dir = path.join(base, 'variants');
    fs.mkdirSync(path.join(dir, 'textures'), {recursive: true});
    fs.writeFileSync(path.join(dir, 'manifest.json'), MANIFEST);
    fs.writeFileSync(
        path.join(dir, 'lite-glsl100es.frag'), '#version 100\nprecision mediump float;\n');
    fs.writeFileSync(
        path.join(dir, 'lite-glsl100es.vert'), '#version 100\nattribute vec2 a_pos;\n');
    writePng(path.join(dir, 'textures', 'a.png'), {width: 2, height: 2, rgba: Buffer.alloc(16, 9)});
    fs.writeFileSync(path.join(base, 'secret.txt'), SECRET);
    fs.symlinkSync(path.join(base, 'secret.txt'), path.join(dir, 'escape.txt'));
    fs.symlinkSync(base, path.join(dir, 'up'));
    fs.symlinkSync('/etc/passwd', path.join(dir, 'passwd'));
    server = await startServer(dir);
  });

  after(async () => {
    if (server)
      assert.equal(await server.stop(), 0, `serve did not exit cleanly:\n${server.stderr}`);
  });

  test('prints its URL with the port it picked for --port 0', () => {
    assert.match(server.stdout, /serving http:\/\/127\.0\.0\.1:\d+\//);
    assert.ok(server.port > 0 && server.port < 65536);
  });

  test('serves the page, the runtime and the variants with their content types', async () => {
    const cases = [
      ['/', 'text/html; charset=utf-8', /<canvas id="view"/],
      ['/viewer.js', 'text/javascript; charset=utf-8', /TracerRenderer/],
      ['/shaderbake.js', 'text/javascript; charset=utf-8', /export class TracerRenderer/],
      ['/variants/manifest.json', 'application/json', /"shaderbake-manifest"/],
      ['/variants/lite-glsl100es.frag', 'text/plain; charset=utf-8', /^#version 100/],
      ['/variants/lite-glsl100es.vert', 'text/plain; charset=utf-8', /attribute vec2 a_pos/],
      ['/variants/textures/a.png', 'image/png', /^\x89PNG/],
    ];
    for (const [p, type, body] of cases) {
      const r = await request(server.port, p);
      assert.equal(r.status, 200, p);
      assert.equal(r.headers['content-type'], type, p);
      assert.equal(r.headers['x-content-type-options'], 'nosniff', p);
      assert.match(r.body.toString('latin1'), body, p);
    }
    const head = await request(server.port, '/variants/manifest.json', {method: 'HEAD'});
    assert.equal(head.status, 200);
    assert.equal(head.body.length, 0);
    assert.equal(
        Number(head.headers['content-length']), fs.statSync(path.join(dir, 'manifest.json')).size);
    assert.equal((await request(server.port, '/variants/missing.json')).status, 404);
  });

  test('refuses every way out of the served directories', async () => {
    const attempts = [
      '/variants/../secret.txt',
      '/variants/../../../../etc/passwd',
      '/../../etc/passwd',
      '/variants/%2e%2e/secret.txt',
      '/variants/%2E%2E/%2e%2e/etc/passwd',
      '/variants/.%2e/secret.txt',
      '/variants/..%2fsecret.txt',
      '/variants/%2e%2e%2fsecret.txt',
      '/variants/..%5csecret.txt',
      '//etc/passwd',
      '/variants//etc/passwd',
      '/%2fetc%2fpasswd',
      '/variants/escape.txt',
      '/variants/up/secret.txt',
      '/variants/passwd',
      '/variants/%00',
    ];
    for (const p of attempts) {
      const r = await request(server.port, p);
      assert.ok(r.status === 403 || r.status === 400, `${p}: HTTP ${r.status}`);
      const body = r.body.toString();
      assert.ok(!body.includes(SECRET) && !body.includes('root:'), `${p} leaked a file`);
    }
    assert.match(server.stderr, /403 GET \/variants\/escape\.txt \(the path leads outside/);
  });

  test('is read-only: other methods get 405', async () => {
    for (const method of ['POST', 'PUT', 'DELETE', 'PATCH', 'OPTIONS']) {
      const r = await request(server.port, '/variants/manifest.json', {method, body: '{}'});
      assert.equal(r.status, 405, method);
      assert.equal(r.headers.allow, 'GET, HEAD', method);
    }
    assert.equal(fs.readFileSync(path.join(dir, 'manifest.json'), 'utf8'), MANIFEST);
  });

  test('answers only requests that name a loopback host', async () => {
    assert.equal((await request(server.port, '/', {host: 'rebind.example'})).status, 403);
    assert.equal((await request(server.port, '/', {host: 'localhost'})).status, 200);
  });

  test('listens on loopback only', async () => {
    // The kernel's table of listening sockets: ours is bound to 127.0.0.1, not 0.0.0.0.
    const hexPort = server.port.toString(16).toUpperCase().padStart(4, '0');
    const listening =
        fs.readFileSync('/proc/net/tcp', 'utf8')
            .split('\n')
            .slice(1)
            .map((l) => l.trim().split(/\s+/))
            .filter((f) => f.length > 3 && f[1].endsWith(`:${hexPort}`) && f[3] === '0A');
    assert.deepEqual(listening.map((f) => f[1]), [`0100007F:${hexPort}`]);
    const v6 = fs.existsSync('/proc/net/tcp6') ? fs.readFileSync('/proc/net/tcp6', 'utf8') : '';
    assert.ok(!v6.includes(`:${hexPort} 00000000000000000000000000000000:0000 0A`));
    // And a connection to any other address of this machine is refused.
    const others = Object.values(os.networkInterfaces())
                       .flat()
                       .filter((a) => a && a.family === 'IPv4' && !a.internal)
                       .map((a) => a.address);
    for (const address of others) {
      const error = await new Promise((resolve) => {
        const s = net.connect({host: address, port: server.port});
        s.on('connect', () => {
          s.destroy();
          resolve(null);
        });
        s.on('error', (e) => resolve(e));
      });
      assert.ok(error && error.code === 'ECONNREFUSED', `${address}:${server.port} answered`);
    }
  });

  test('refuses a non-loopback --host with a clear error', async () => {
    for (const host of ['0.0.0.0', '192.168.1.10', '::']) {
      await assert.rejects(
          shaderbake(['serve', dir, '--port', '0', '--host', host], {timeout: 15000}), (e) => {
            assert.equal(e.code, 1);
            assert.match(
                e.stderr,
                new RegExp(
                    `error: --host ${host.replace(/\./g, '\\.')} is not ` +
                    'a loopback address'));
            return true;
          });
    }
    await assert.rejects(
        shaderbake(['serve', path.join(dir, 'nope'), '--port', '0'], {timeout: 15000}),
        /not a directory/);
  });
});
