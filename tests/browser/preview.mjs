// preview.mjs DIR [SCREENSHOT.png]: the texanim preview page in headless
// Chromium. DIR/servers.txt lists "PRESET URL" (one `texanim preview
// PRESET --no-open --port 0` each, started by tests/preview.sh). For every
// preset the page must load with no console error; at frames 0, N/2 and
// N-1 it writes what the page drew: DIR/PRESET-web-NNNN.pfm (the float
// framebuffer, linear) and DIR/PRESET-web8-NNNN.ppm (the 8-bit canvas),
// and DIR/PRESET.frames (the frame numbers and ntimes). For the first
// preset it also checks that a slider moves the canvas, that a bad scene
// shows the loader's message and changes nothing, and that requests
// without the token or with a foreign Host get 403. DIR/file.txt has the
// URL of a server for DIR/edit/scene.yaml: there a slider edit reaches the
// server's scene without a new shader, a bad value shows the loader's
// message at its field, save writes the file (copied to DIR/saved.yaml
// for tests/preview.sh to check), and edits of the file on disk reach
// the page, or make it ask; then the panel's controls: a palette colour
// picked, added, moved and removed, a float bound to time and its
// function chosen, a bad binding, an effect added and removed. The
// screenshot is of the planet preset's page (or the first one's) at
// 1280x900. Exit 1 on a failure.
import { existsSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import http from 'node:http';
import { launch } from './chromium.mjs';

const [dir, shot] = process.argv.slice(2);
if (!dir) {
  console.error('usage: node preview.mjs DIR [SCREENSHOT.png]');
  process.exit(2);
}
const servers = readFileSync(join(dir, 'servers.txt'), 'utf8').trim().split('\n')
  .filter((l) => l).map((l) => l.split(' '));
let failures = 0;
const fail = (msg) => {
  failures++;
  console.log('FAIL: ' + msg);
};
const ok = (msg) => console.log('ok: ' + msg);

// A raw request with any Host header (fetch does not let one set it).
function request(url, { method = 'GET', host, headers = {}, body } = {}) {
  const u = new URL(url);
  return new Promise((resolve, reject) => {
    const req = http.request({
      host: u.hostname, port: u.port, path: u.pathname + u.search, method,
      headers: { Host: host || u.host, ...headers },
    }, (res) => {
      let data = '';
      res.on('data', (c) => { data += c; });
      res.on('end', () => resolve({ status: res.statusCode, body: data }));
    });
    req.on('error', reject);
    if (body) req.write(body);
    req.end();
  });
}

async function security(url) {
  const u = new URL(url);
  const base = u.origin;
  const tok = u.searchParams.get('token');
  const cases = [
    ['GET / without the token', base + '/', {}, 403],
    ['GET /api/scene without the token', base + '/api/scene', {}, 403],
    ['GET /api/scene with a wrong token', base + '/api/scene?token=' + '0'.repeat(32), {}, 403],
    ['GET / with a foreign Host', url, { host: 'evil.example:' + u.port }, 403],
    ['GET / with Host localhost', url, { host: 'localhost:' + u.port }, 200],
    ['POST /api/scene from a foreign Origin', base + '/api/scene?token=' + tok,
      { method: 'POST', headers: { Origin: 'http://evil.example' }, body: 'texanim: 1\n' }, 403],
    ['POST /api/scene without an Origin', base + '/api/scene?token=' + tok,
      { method: 'POST', body: 'texanim: 1\n' }, 403],
    ['POST /api/save of a preset', base + '/api/save?token=' + tok,
      { method: 'POST', headers: { Origin: base } }, 409],
  ];
  for (const [what, target, opt, want] of cases) {
    const r = await request(target, opt);
    if (r.status === want) ok(`${what}: ${r.status}`);
    else fail(`${what}: ${r.status}, expected ${want} (${r.body.slice(0, 200)})`);
  }
}

function writePfm(path, w, h, rgba) {
  // PFM rows go from the bottom up, as readPixels gives them
  const head = Buffer.from(`PF\n${w} ${h}\n-1.0\n`, 'latin1');
  const px = new Float32Array(3 * w * h);
  for (let i = 0; i < w * h; i++) {
    px[3 * i] = rgba[4 * i];
    px[3 * i + 1] = rgba[4 * i + 1];
    px[3 * i + 2] = rgba[4 * i + 2];
  }
  writeFileSync(path, Buffer.concat([head, Buffer.from(px.buffer)]));
}

function writePpm(path, w, h, rgba) {
  // PPM rows go from the top down
  const head = Buffer.from(`P6\n${w} ${h}\n255\n`, 'latin1');
  const px = Buffer.alloc(3 * w * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const s = 4 * ((h - 1 - y) * w + x), d = 3 * (y * w + x);
      px[d] = rgba[s];
      px[d + 1] = rgba[s + 1];
      px[d + 2] = rgba[s + 2];
    }
  }
  writeFileSync(path, Buffer.concat([head, px]));
}

const b64 = (buf) => Buffer.from(buf, 'base64');
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// The scene the server holds (GET /api/scene from the page).
const serverYaml = (page) => page.evaluate(async () => {
  const tok = new URL(location.href).searchParams.get('token');
  const r = await fetch('/api/scene', { headers: { 'X-Texanim-Token': tok } });
  return (await r.json()).yaml;
});

// Writes the scene file as an editor does: a new file renamed over it.
function writeScene(file, text) {
  writeFileSync(file + '.new', text);
  renameSync(file + '.new', file);
}

async function fileTests(browser, url) {
  const file = join(dir, 'edit', 'scene.yaml');
  const page = await browser.newPage();
  const errors = [];
  // (the browser logs the 422 that answers the bad value below)
  page.on('console', (m) => {
    if (m.type() === 'error' && !/status of 422/.test(m.text())) errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.evaluate(() => window.taPreview.ready);
  // a slider edit: the canvas moves, no shader is compiled, the server's
  // scene has the value in place
  const edit = await page.evaluate(async () => {
    const T = window.taPreview;
    const sum = (a) => a.reduce((s, v) => s + v, 0);
    T.frame(0);
    const before = sum(T.readCanvas()), links = T.links();
    await T.setParam('base1_gain', 0.625);
    T.frame(0);
    return { before, after: sum(T.readCanvas()), links, linksAfter: T.links(),
             text: document.getElementById('yaml').value };
  });
  let yaml = await serverYaml(page);
  if (edit.after !== edit.before && edit.links === edit.linksAfter &&
      yaml.includes('gain: 0.625}  # gain moves') && edit.text === yaml)
    ok('file: a slider edit moves the canvas, reaches the server\'s scene in place ' +
       `and compiles no shader (${edit.links} link${edit.links > 1 ? 's' : ''})`);
  else fail(`file: slider edit: ${JSON.stringify({ ...edit, yaml })}`);
  // a bad value: the loader's message at the field, nothing changes
  const bad = await page.evaluate(async () => {
    const T = window.taPreview;
    const sum = (a) => a.reduce((s, v) => s + v, 0);
    T.frame(0);
    const before = sum(T.readCanvas());
    await T.setParam('base1_scale', -5);
    T.frame(0);
    return { msg: T.errorOf('base1_scale'), same: sum(T.readCanvas()) === before };
  });
  const yaml2 = await serverYaml(page);
  if (/scale/.test(bad.msg) && bad.same && yaml2 === yaml)
    ok(`file: a bad value shows '${bad.msg}' at its field and changes nothing`);
  else fail(`file: bad value: ${JSON.stringify(bad)}; scene changed: ${yaml2 !== yaml}`);
  // save
  const saved = await page.evaluate(async () => {
    await window.taPreview.save();
    return { notice: document.getElementById('notice').textContent,
             dirty: !document.getElementById('dirty').hidden };
  });
  writeFileSync(join(dir, 'saved.yaml'), readFileSync(file));
  if (/^Saved scene\.yaml/.test(saved.notice) && !saved.dirty) ok(`file: ${saved.notice}`);
  else fail(`file: save: ${JSON.stringify(saved)}`);
  // the file edited on disk with no unsaved changes: the page reloads it
  let text = readFileSync(file, 'utf8').replace('scale: 3,', 'scale: 2.5,');
  const t0 = Date.now();
  writeScene(file, text);
  let took = -1;
  while (Date.now() - t0 < 3000) {
    const t = await page.evaluate(() => window.taPreview.state.text);
    if (t === text) {
      took = Date.now() - t0;
      break;
    }
    await sleep(20);
  }
  if (took >= 0 && took < 1000) ok(`file: an edit on disk reached the page in ${took} ms`);
  else fail(`file: an edit on disk reached the page in ${took} ms (limit 1000)`);
  // with unsaved changes the page asks (and keeps them when told no)
  await page.evaluate(() => window.taPreview.setParam('base1_gain', 0.75));
  let asked = null;
  page.once('dialog', async (d) => { asked = d.message(); await d.dismiss(); });
  text = text.replace('scale: 2.5,', 'scale: 2,');
  writeScene(file, text);
  const t1 = Date.now();
  while (asked === null && Date.now() - t1 < 3000) await sleep(20);
  const kept = await page.evaluate(() => window.taPreview.state.text);
  if (asked && kept.includes('gain: 0.75}') && !kept.includes('scale: 2,'))
    ok(`file: with unsaved changes an edit on disk asks ('${asked}'), and no keeps them`);
  else fail(`file: unsaved changes and an edit on disk: asked ${asked}`);
  await panelTests(page);
  await renderTests(page);
  if (errors.length) fail(`file: console errors: ${errors.join(' | ')}`);
  await page.close();
}

// Render on the server: progress over server-sent events, then the
// frames, the GIF and the contact sheet to download.
async function renderTests(page) {
  const t0 = Date.now();
  const r = await page.evaluate(async () => {
    const T = window.taPreview, S = T.state;
    const seen = [];
    const ev = new EventSource('/api/events?token=' + new URL(location.href).searchParams.get('token'));
    ev.addEventListener('render', (e) => seen.push(JSON.parse(e.data)));
    await new Promise((res) => setTimeout(res, 200));
    document.getElementById('render-from').value = '0';
    document.getElementById('render-to').value = '3';
    document.getElementById('render').click();
    for (let k = 0; k < 1200 && !(S.render && /done|failed/.test(S.render.state)); k++)
      await new Promise((res) => setTimeout(res, 50));
    ev.close();
    const links = [...document.querySelectorAll('#render-files a')];
    const got = [];
    for (const a of links) {
      const resp = await fetch(a.href);
      const b = new Uint8Array(await resp.arrayBuffer());
      got.push({ name: a.textContent, status: resp.status, type: resp.headers.get('Content-Type'),
                 disp: resp.headers.get('Content-Disposition'), magic: String.fromCharCode(...b.slice(1, 4)) });
    }
    return { state: S.render && S.render.state, message: S.render && S.render.message,
             events: seen.map((x) => x.state + ':' + x.done), got,
             sheet: !document.getElementById('render-sheet').hidden };
  });
  const names = r.got.map((x) => x.name).join(' ');
  const good = r.state === 'done' && r.got.length === 6 &&
    r.got.every((x) => x.status === 200 && /^attachment/.test(x.disp)) &&
    r.got.filter((x) => x.magic === 'PNG').length === 5 && r.got.filter((x) => x.magic === 'IF8').length === 1;
  if (good && r.sheet && r.events.length >= 2)
    ok(`render: frames 0-3 on the server in ${Date.now() - t0} ms, events ${r.events.join(' ')}; ` +
       `downloads ${names}`);
  else fail(`render: ${JSON.stringify(r)}`);
}

// The rest of the panel, through its controls: a palette colour, its
// add, reorder and remove; a time binding and its function; an effect
// added from the registry's list and removed.
async function panelTests(page) {
  const r = await page.evaluate(async () => {
    const T = window.taPreview;
    const sum = (a) => a.reduce((s, v) => s + v, 0);
    const canvas = (i) => { T.frame(i); return sum(T.readCanvas()); };
    const box = (title) => [...document.querySelectorAll('#param-list fieldset')]
      .find((f) => f.querySelector('legend').textContent.startsWith(title));
    const rowOf = (title, key) => [...box(title).querySelectorAll('.param')]
      .find((x) => x.querySelector('label').textContent === key);
    const fire = (elm, type) => elm.dispatchEvent(new Event(type, { bubbles: true }));
    const settle = async () => { await T.flushEdits(); };
    const text = () => T.state.text;
    const out = {};
    // a palette colour: shown sRGB, stored linear
    let before = canvas(3);
    const pick = rowOf('color 1', 'colors').querySelector('input[type=color]');
    pick.value = '#ff0000';
    fire(pick, 'change');
    await settle();
    out.colour = { changed: canvas(3) !== before, text: /colors: \[\[1, 0, 0\], \[1, 0.8, 0.3\]\]/.test(text()) };
    [...rowOf('color 1', 'colors').querySelectorAll('button')].find((b) => b.textContent === '+ colour').click();
    await settle();
    out.add = /colors: \[\[1, 0, 0\], \[1, 0.8, 0.3\], \[1, 0.8, 0.3\]\]/.test(text());
    rowOf('color 1', 'colors').querySelector('button[title="move down"]').click();
    await settle();
    out.reorder = /colors: \[\[1, 0.8, 0.3\], \[1, 0, 0\], \[1, 0.8, 0.3\]\]/.test(text());
    rowOf('color 1', 'colors').querySelector('button[title="remove this colour"]').click();
    await settle();
    out.remove = /colors: \[\[1, 0, 0\], \[1, 0.8, 0.3\]\]/.test(text());
    out.comments = text().includes('# gain moves') && text().includes('# the end');
    // a time binding: gain bound, then b and f changed
    rowOf('base 1', 'gain').querySelector('button[title^="bind"]').click();
    await settle();
    out.bound = /gain: \{a: 0.75, b: 0, f: identity\}/.test(text());
    before = canvas(1); // ntime 1/3: identity and smoothstep differ there
    const inputs = rowOf('base 1', 'gain').querySelectorAll('input[type=number]');
    inputs[1].value = '-0.5';
    fire(inputs[1], 'change');
    await settle();
    const afterB = canvas(1);
    const sel = rowOf('base 1', 'gain').querySelector('select');
    sel.value = 'smoothstep';
    fire(sel, 'change');
    await settle();
    out.binding = { b: afterB !== before, f: canvas(1) !== afterB,
                    text: /gain: \{a: 0.75, b: -0.5, f: smoothstep\}/.test(text()) };
    // a bad binding: the loader's message at the row, nothing changes
    const t0 = text();
    const b2 = rowOf('base 1', 'gain').querySelectorAll('input[type=number]')[1];
    b2.value = '100';
    fire(b2, 'change');
    await settle();
    out.badBinding = { msg: rowOf('base 1', 'gain').querySelector('.error').textContent,
                       same: text() === t0 };
    // an effect added from the registry's list, then removed
    const add = document.getElementById('add-effect');
    add.value = 'shapes:power';
    [...document.querySelectorAll('#param-list button')].find((b) => b.textContent === 'Add effect').click();
    await new Promise((res) => setTimeout(res, 50));
    await settle();
    for (let k = 0; k < 100 && !box('shapes 1'); k++) await new Promise((res) => setTimeout(res, 20));
    out.added = !!box('shapes 1') && /shapes:\n {2}- power\n/.test(text());
    box('shapes 1').querySelector('legend button').click();
    for (let k = 0; k < 100 && box('shapes 1'); k++) await new Promise((res) => setTimeout(res, 20));
    out.removed = !box('shapes 1');
    return out;
  });
  const check = (cond, what) => (cond ? ok('panel: ' + what) : fail('panel: ' + what + ': ' + JSON.stringify(r)));
  check(r.colour.changed && r.colour.text, 'a colour picked (sRGB #ff0000) is stored linear [1, 0, 0] and changes the canvas');
  check(r.add && r.reorder && r.remove, 'a palette colour added, moved down and removed');
  check(r.comments, 'the comments stay through the panel edits');
  check(r.bound, 'a float bound to time from its row');
  check(r.binding.b && r.binding.f && r.binding.text, 'the binding\'s b and its function f (from the list) change the canvas');
  check(/gain/.test(r.badBinding.msg) && r.badBinding.same, `a bad binding shows '${r.badBinding.msg}' at its row and changes nothing`);
  check(r.added && r.removed, 'an effect added from the registry\'s list and removed');
}

const browser = await launch();
try {
  for (let n = 0; n < servers.length; n++) {
    const [preset, url] = servers[n];
    const page = await browser.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(url);
    try {
      await page.evaluate(() => window.taPreview.ready);
    } catch (e) {
      errors.push('the page did not start: ' + e.message);
    }
    if (errors.length) {
      fail(`${preset}: console errors: ${errors.join(' | ')}`);
      await page.close();
      continue;
    }
    const info = await page.evaluate(() => ({
      frames: window.taPreview.state.frames, w: window.taPreview.state.width,
      h: window.taPreview.state.height, uniforms: window.taPreview.state.uniforms.length,
    }));
    const frames = [...new Set([0, Math.floor(info.frames / 2), info.frames - 1])];
    const lines = [];
    for (const i of frames) {
      const r = await page.evaluate(async (k) => {
        const f = window.taPreview.frame(k);
        const enc = (a) => {
          const bytes = new Uint8Array(a.buffer);
          let s = '';
          for (let j = 0; j < bytes.length; j += 0x8000)
            s += String.fromCharCode.apply(null, bytes.subarray(j, j + 0x8000));
          return btoa(s);
        };
        return { ...f, lin: enc(window.taPreview.readLinear()), c8: enc(window.taPreview.readCanvas()) };
      }, i);
      const tag = String(i).padStart(4, '0');
      writePfm(join(dir, `${preset}-web-${tag}.pfm`), info.w, info.h, new Float32Array(new Uint8Array(b64(r.lin)).buffer));
      writePpm(join(dir, `${preset}-web8-${tag}.ppm`), info.w, info.h, new Uint8Array(b64(r.c8)));
      lines.push(`${i} ${r.ntime}`);
    }
    writeFileSync(join(dir, `${preset}.frames`), lines.join('\n') + '\n');
    ok(`${preset}: loaded with no console error, ${info.w}x${info.h}, ${info.frames} frames, ` +
       `${info.uniforms} uniforms; drew frames ${frames.join(', ')}`);

    if (shot && (preset === 'planet' || (n === 0 && !servers.some(([p]) => p === 'planet')))) {
      await page.setViewportSize({ width: 1280, height: 900 });
      await page.evaluate(() => window.taPreview.frame(Math.floor(window.taPreview.state.frames / 2)));
      await page.screenshot({ path: shot, fullPage: false });
      ok(`screenshot ${shot} (${preset})`);
    }
    if (n === 0) {
      // a slider: the canvas changes; back to the scene's value: it is as before
      const moved = await page.evaluate(async () => {
        const T = window.taPreview, S = T.state;
        const sum = (a) => a.reduce((s, v) => s + v, 0);
        T.frame(0);
        const before = sum(T.readCanvas());
        const u = S.uniforms.find((x) => x.max - x.min <= 1000 && x.key !== 'weight') || S.uniforms[0];
        const v = u.value + 0.25 * (u.max - u.min) <= u.max ? u.value + 0.25 * (u.max - u.min)
                                                           : u.value - 0.25 * (u.max - u.min);
        const value = u.value;
        await T.setParam(u.name, v);
        T.frame(0);
        const after = sum(T.readCanvas());
        await T.setParam(u.name, value);
        T.frame(0);
        const back = sum(T.readCanvas());
        return { name: u.name, before, after, back };
      });
      if (moved.after !== moved.before && moved.back === moved.before)
        ok(`${preset}: moving ${moved.name} changes the canvas, and moving it back restores it`);
      else fail(`${preset}: slider ${moved.name}: canvas sums ${moved.before}, ${moved.after}, ${moved.back}`);
      // a bad scene: the loader's message with its line, nothing else changes
      const bad = await page.evaluate(async () => {
        const T = window.taPreview;
        const ta = document.getElementById('yaml');
        const sum = (a) => a.reduce((s, v) => s + v, 0);
        const good = ta.value, shaderBefore = T.state.uniforms.length;
        T.frame(0);
        const canvasBefore = sum(T.readCanvas());
        ta.value = good.replace(/^frames: *\d+/m, 'frames: many');
        await T.apply();
        const msg = document.getElementById('yaml-error').textContent;
        const shown = !document.getElementById('yaml-error').hidden;
        T.frame(0);
        const canvasSame = sum(T.readCanvas()) === canvasBefore;
        ta.value = good;
        await T.apply();
        return { msg, shown, same: canvasSame && T.state.uniforms.length === shaderBefore,
                 cleared: document.getElementById('yaml-error').hidden };
      });
      if (bad.shown && /^line \d+, column \d+: frames/.test(bad.msg) && bad.same && bad.cleared)
        ok(`${preset}: a bad value shows '${bad.msg}' and changes nothing`);
      else fail(`${preset}: bad scene: ${JSON.stringify(bad)}`);
      await security(url);
    }
    await page.close();
  }
  if (existsSync(join(dir, 'file.txt')))
    await fileTests(browser, readFileSync(join(dir, 'file.txt'), 'utf8').trim());
} finally {
  await browser.close();
}
process.exit(failures ? 1 : 0);
