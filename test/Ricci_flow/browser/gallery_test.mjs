// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// gallery_test.mjs: the browser test of `ricci_flow gallery` (ctest label `browser`).
//
//   node gallery_test.mjs --program PATH/ricci_flow --source REPOSITORY [--snapshots DIR] [--keep DIR]
//
// Runs `ricci_flow gallery --quick -o <tmp>`, serves <tmp> from a local HTTP server (browsers load
// ES modules and glTF files only over HTTP), opens index.html?still in headless Chromium (the
// system's /usr/bin/chromium, driven by playwright-core from the repository's node_modules, WebGL
// by SwiftShader) and checks: no console error, no failed request, nothing requested from another
// host; every 3D figure loads (its viewer sets data-loaded="true"); every image decodes; a
// screenshot of every panel of every figure is not blank (more than one colour in most of its
// cells); figures 3, 6 and 7 (closed surfaces) are on the page, 1 (genus 2) listed as not yet
// available. With --snapshots DIR the screenshots are written there as DIR/<panel>.png
// (doc/Ricci_flow/fig/: the manual's pictures are the ones this test checks). Exit codes: 0 pass, 1 fail, 77 skipped (no Chromium, no
// node_modules/playwright-core), printed as SKIP.

import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';

const args = process.argv.slice(2);
const option = (name, fallback = '') => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
};
const program = option('--program');
const source = path.resolve(option('--source', '.'));
const snapshots = option('--snapshots');
const keep = option('--keep');
const chromiumPath = process.env.RICCI_FLOW_CHROMIUM || '/usr/bin/chromium';

function skip(why) {
  console.log('SKIP: ' + why);
  process.exit(77);
}
if (!program || !fs.existsSync(program)) {
  console.error('FAIL: --program PATH/ricci_flow is needed (' + program + ')');
  process.exit(1);
}
if (!fs.existsSync(chromiumPath)) skip('no Chromium at ' + chromiumPath + ' (apt-get install chromium, or set RICCI_FLOW_CHROMIUM)');
let chromium;
try {
  const require = createRequire(path.join(source, 'package.json'));
  ({ chromium } = require('playwright-core'));
} catch (e) {
  skip('playwright-core is not installed (run npm ci in ' + source + '): ' + e.message);
}
if (!fs.existsSync(path.join(source, 'node_modules', 'three', 'build', 'three.module.js')))
  skip('three.js is not installed (run npm ci in ' + source + ')');

let failures = 0;
const fail = (m) => { console.log('FAIL: ' + m); ++failures; };
const ok = (m) => console.log('ok: ' + m);

// 1. the gallery
const out = keep ? path.resolve(keep) : fs.mkdtempSync(path.join(os.tmpdir(), 'ricci_flow_gallery_'));
const t0 = Date.now();
const run = spawnSync(program, ['gallery', '--quick', '-o', out], { cwd: source, encoding: 'utf8', timeout: 120000 });
process.stderr.write(run.stderr || '');
process.stdout.write(run.stdout || '');
if (run.status !== 0) { fail('ricci_flow gallery --quick exited with ' + run.status + (run.error ? ' (' + run.error.message + ')' : '')); process.exit(1); }
const lines = (run.stdout || '').trim().split('\n');
const pagePath = path.join(out, 'index.html');
if (path.resolve(lines[lines.length - 1]) !== pagePath) fail('the last line printed is not the page: ' + lines[lines.length - 1]);
ok('gallery --quick in ' + ((Date.now() - t0) / 1000).toFixed(1) + ' s');

// 2. a local HTTP server for the folder
const types = { '.html': 'text/html', '.js': 'text/javascript', '.svg': 'image/svg+xml', '.png': 'image/png',
                '.glb': 'model/gltf-binary', '.json': 'application/json', '.obj': 'text/plain', '.mtl': 'text/plain' };
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://localhost');
  const file = path.join(out, decodeURIComponent(url.pathname));
  if (!file.startsWith(out) || !fs.existsSync(file) || !fs.statSync(file).isFile()) { res.writeHead(404); res.end(); return; }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const origin = 'http://127.0.0.1:' + server.address().port;

// 3. the browser (an empty profile)
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'ricci_flow_chromium_'));
let context;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--no-first-run'],
    viewport: { width: 1200, height: 900 },
  });
} catch (e) {
  server.close();
  skip('Chromium does not start: ' + e.message.split('\n')[0]);
}
const page = context.pages()[0] || await context.newPage();
const errors = [];
page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
page.on('pageerror', (e) => errors.push('page error: ' + e.message));
page.on('requestfailed', (r) => errors.push('request failed: ' + r.url() + ' ' + (r.failure() ? r.failure().errorText : '')));
page.on('response', (r) => { if (r.status() >= 400) errors.push('HTTP ' + r.status() + ': ' + r.url()); });
await page.route('**/*', (route) => {
  const u = route.request().url();
  if (u.startsWith(origin + '/') || u.startsWith('data:') || u.startsWith('blob:')) return route.continue();
  errors.push('request to another host: ' + u);
  return route.abort();
});

try {
  await page.goto(origin + '/index.html?still', { waitUntil: 'load', timeout: 30000 });
  await page.waitForFunction(() => document.body.dataset.viewersLoaded === 'true' ||
                                   [...document.querySelectorAll('.viewer')].some((v) => v.dataset.error), null, { timeout: 60000 })
    .catch(() => fail('the 3D figures did not load within 60 s'));
  // (one more frame, so that every canvas shows its first picture)
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

  const figures = await page.$$eval('section.figure[data-status]', (s) => s.map((e) => ({ id: e.id, status: e.dataset.status })));
  if (figures.length < 7) fail('only ' + figures.length + ' figures on the page');
  for (const id of ['fig3', 'fig7'])
    if (!figures.some((f) => f.id === id)) fail('figure ' + id + ' (a closed surface) is not on the page');
  for (const f of figures) if (f.status !== 'ok') fail('figure ' + f.id + ' was not made');
  const notYet = await page.$eval('#not-yet', (e) => e.textContent).catch(() => '');
  for (const n of ['Figure 1:'])
    if (!notYet.includes(n)) fail(n + ' is not listed as not yet available');
  for (const n of ['Figure 3', 'Figure 6', 'Figure 7'])
    if (notYet.includes(n)) fail(n + ' is made but still listed as not yet available');

  const viewers = await page.$$eval('.viewer', (vs) => vs.map((v) => ({ glb: v.dataset.glb, loaded: v.dataset.loaded, error: v.dataset.error })));
  if (viewers.length < 9) fail('only ' + viewers.length + ' 3D viewers');
  for (const v of viewers) {
    if (v.loaded === 'true') ok('3D figure ' + v.glb + ' loaded');
    else fail('3D figure ' + v.glb + ' did not load' + (v.error ? ': ' + v.error : ''));
  }
  const images = await page.$$eval('.panel img', (is) => is.map((i) => ({ src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 })));
  for (const i of images) (i.ok ? ok : fail)('image ' + i.src + (i.ok ? ' decoded' : ' did not decode'));

  // 4. a screenshot of every panel, not blank
  if (snapshots) fs.mkdirSync(snapshots, { recursive: true });
  const panels = await page.$$('.panel');
  for (const p of panels) {
    const id = await p.getAttribute('id');
    const target = (await p.$('.viewer canvas')) || (await p.$('img'));
    if (!target) { fail('panel ' + id + ' shows nothing'); continue; }
    await target.scrollIntoViewIfNeeded();
    const png = await target.screenshot({ type: 'png' });
    const stats = await page.evaluate(async (b64) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const g = canvas.getContext('2d');
      g.drawImage(bitmap, 0, 0);
      const d = g.getImageData(0, 0, bitmap.width, bitmap.height).data;
      const W = bitmap.width, H = bitmap.height, N = 6;
      let varied = 0;
      const colours = new Set();
      for (let cy = 0; cy < N; ++cy)
        for (let cx = 0; cx < N; ++cx) {
          let first = null, two = false;
          for (let y = Math.floor(cy * H / N); y < Math.floor((cy + 1) * H / N) && !two; ++y)
            for (let x = Math.floor(cx * W / N); x < Math.floor((cx + 1) * W / N); ++x) {
              const i = 4 * (y * W + x);
              if (first === null) first = i;
              else if (Math.abs(d[i] - d[first]) > 24 || Math.abs(d[i + 1] - d[first + 1]) > 24 || Math.abs(d[i + 2] - d[first + 2]) > 24) { two = true; break; }
            }
          if (two) ++varied;
        }
      for (let i = 0; i < d.length; i += 4 * 7) colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
      return { width: W, height: H, varied: varied / (N * N), colours: colours.size };
    }, png.toString('base64'));
    const good = stats.varied > 0.5 && stats.colours > 1;
    (good ? ok : fail)('panel ' + id + ': ' + stats.width + 'x' + stats.height + ', ' + Math.round(100 * stats.varied) +
                       '% of its cells hold more than one colour, ' + stats.colours + ' colours sampled');
    if (snapshots) {
      const file = path.join(snapshots, id + '.png');
      fs.writeFileSync(file, png);
      if (png.length > 200 * 1024) fail('snapshot ' + file + ' is ' + Math.round(png.length / 1024) + ' KB (more than 200 KB)');
      else console.log('wrote ' + file + ' (' + Math.round(png.length / 1024) + ' KB)');
    }
  }
  for (const e of errors) fail(e);
  if (errors.length === 0) ok('no console error, no failed request, nothing from another host');
} finally {
  await context.close();
  server.close();
  fs.rmSync(profile, { recursive: true, force: true });
  if (!keep) fs.rmSync(out, { recursive: true, force: true });
}
console.log(failures === 0 ? 'PASS (' + ((Date.now() - t0) / 1000).toFixed(1) + ' s)' : failures + ' FAILURES');
process.exit(failures === 0 ? 0 : 1);
