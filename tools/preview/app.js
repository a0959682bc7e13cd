// app.js: the texanim preview page. The server (tools/preview/server.c)
// compiles the scene into a GLSL ES 3.00 fragment shader that draws the
// scene's own view at its size in linear RGB; the page draws it into a
// float framebuffer, shows it sRGB-encoded, and sets the exposed
// parameters' uniforms from the sliders. Every panel edit also goes to
// the server (POST /api/edit), which writes the value into the scene
// text in place (comments kept) and answers with the new shader: when
// only a uniform moved the shader is the same and is not compiled again.
// Plain web platform: WebGL2, fetch, EventSource.
'use strict';

const token = new URL(location.href).searchParams.get('token') || '';
const $ = (id) => document.getElementById(id);

// ---- the server ----------------------------------------------------------

async function api(method, path, body) {
  const opt = { method, headers: { 'X-Texanim-Token': token }, cache: 'no-store' };
  if (body !== undefined) {
    opt.body = body;
    opt.headers['Content-Type'] = 'text/yaml; charset=utf-8';
  }
  const r = await fetch(path, opt);
  let data = null;
  try {
    data = await r.json();
  } catch (e) {
    data = { error: 'the server sent no JSON (' + r.status + ')' };
  }
  return { status: r.status, data };
}

// ---- WebGL2 --------------------------------------------------------------

const VERTEX = `#version 300 es
void main() {
    const vec2 corner[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0),
                                   vec2(-1.0, 1.0), vec2(1.0, 1.0));
    gl_Position = vec4(corner[gl_VertexID], 0.0, 1.0);
}
`;

// The float image to the canvas, sRGB-encoded as texanim render's 8-bit PNGs.
const SHOW = `#version 300 es
precision highp float;
uniform highp sampler2D img;
out highp vec4 color;
highp float enc(highp float v) {
    v = clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}
void main() {
    highp vec3 c = texelFetch(img, ivec2(gl_FragCoord.xy), 0).rgb;
    color = vec4(enc(c.r), enc(c.g), enc(c.b), 1.0);
}
`;

const gl = $('canvas').getContext('webgl2', {
  antialias: false, preserveDrawingBuffer: true, premultipliedAlpha: false,
});

function glFail(msg) {
  $('gl-error').textContent = msg;
  $('gl-error').hidden = false;
  console.error(msg);
}

function compile(type, src) {
  const s = gl.createShader(type);
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
    const log = gl.getShaderInfoLog(s);
    gl.deleteShader(s);
    throw new Error('shader compile: ' + log);
  }
  return s;
}

function link(vs, fsrc) {
  const fs = compile(gl.FRAGMENT_SHADER, fsrc);
  const p = gl.createProgram();
  gl.attachShader(p, vs);
  gl.attachShader(p, fs);
  gl.linkProgram(p);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) {
    const log = gl.getProgramInfoLog(p);
    gl.deleteProgram(p);
    throw new Error('shader link: ' + log);
  }
  return p;
}

const G = {
  vs: null, show: null, scene: null, fb: null, tex: null, w: 0, h: 0, locs: {},
  program: '', links: 0, // the scene shader's program key, and how many were linked
};

function glSetup() {
  if (!gl) throw new Error('this browser has no WebGL2');
  if (!gl.getExtension('EXT_color_buffer_float'))
    throw new Error('WebGL2 without EXT_color_buffer_float: no float framebuffer');
  G.vs = compile(gl.VERTEX_SHADER, VERTEX);
  G.show = link(G.vs, SHOW);
  G.fb = gl.createFramebuffer();
  gl.bindVertexArray(gl.createVertexArray());
  gl.disable(gl.DITHER);
}

function glResize(w, h) {
  if (G.w === w && G.h === h) return;
  const c = $('canvas');
  c.width = w;
  c.height = h;
  if (G.tex) gl.deleteTexture(G.tex);
  G.tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, G.tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, w, h);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.bindFramebuffer(gl.FRAMEBUFFER, G.fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, G.tex, 0);
  if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE)
    throw new Error('the RGBA32F framebuffer is incomplete');
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  G.w = w;
  G.h = h;
  fitCanvas();
}

// A new scene shader; the uniforms take their values from `values`.
function glProgram(src, uniforms, key) {
  const p = link(G.vs, src);
  if (G.scene) gl.deleteProgram(G.scene);
  G.scene = p;
  G.program = key;
  G.links++;
  G.locs = {};
  G.ntime = gl.getUniformLocation(p, 'ntime');
  for (const u of uniforms) G.locs[u.name] = gl.getUniformLocation(p, u.uniform);
}

function draw() {
  if (!G.scene) return;
  gl.bindFramebuffer(gl.FRAMEBUFFER, G.fb);
  gl.viewport(0, 0, G.w, G.h);
  gl.useProgram(G.scene);
  if (G.ntime !== null) gl.uniform1f(G.ntime, ntimeOf(S.frame));
  for (const u of S.uniforms) {
    const loc = G.locs[u.name];
    if (loc) gl.uniform1f(loc, valueOf(u)); // a uniform the compiler dropped has none
  }
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, G.w, G.h);
  gl.useProgram(G.show);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, G.tex);
  gl.uniform1i(gl.getUniformLocation(G.show, 'img'), 0);
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  const err = gl.getError();
  if (err !== gl.NO_ERROR) glFail('WebGL error 0x' + err.toString(16));
}

// ---- the page's state ----------------------------------------------------

const S = {
  frames: 1, loop: false, width: 256, height: 256, frame: 0,
  uniforms: [],       // as the server lists them
  live: new Map(),    // name -> { value, base }: slider values not yet in the scene text
  pending: new Map(), // SECTION.INDEX.KEY -> edits not yet sent to the server
  effects: [],        // the scene's effects, parameters as the file writes them
  registry: null,     // GET /api/registry
  sending: null,      // the promise of the edits in flight
  rows: new Map(),    // name -> the panel row's { err, sync }
  text: '',           // the scene text the server holds
  dirty: false,       // the server's scene differs from the file
  readonly: true,
  playing: false, speed: 1, last: 0, acc: 0,
  version: 0, redraw: true,
};

// The ntime of frame i, as ta_scene_frame_time computes it.
function ntimeOf(i) {
  if (S.loop) return i / S.frames;
  return S.frames > 1 ? i / (S.frames - 1) : 0;
}

function valueOf(u) {
  const l = S.live.get(u.name);
  return l ? l.value : u.value;
}

function showFrame() {
  $('scrub').max = String(S.frames - 1);
  $('scrub').value = String(S.frame);
  $('frame-label').textContent = 'frame ' + S.frame + ' of ' + S.frames;
  $('ntime').textContent = String(ntimeOf(S.frame));
  S.redraw = true;
}

function setFrame(i) {
  S.frame = Math.min(Math.max(i | 0, 0), S.frames - 1);
  showFrame();
}

function fitCanvas() {
  const c = $('canvas');
  if ($('fit').checked) {
    const box = $('canvas-box').getBoundingClientRect();
    const k = Math.max(0.05, Math.min(box.width / G.w, (window.innerHeight * 0.7) / G.h));
    c.style.width = Math.floor(G.w * k) + 'px';
    c.style.height = Math.floor(G.h * k) + 'px';
  } else {
    c.style.width = G.w + 'px';
    c.style.height = G.h + 'px';
  }
}

// ---- the parameter panel -------------------------------------------------

function fmt(v) {
  return String(Math.round(v * 1e6) / 1e6);
}

function paramRow(u) {
  const row = document.createElement('div');
  row.className = 'param';
  const label = document.createElement('label');
  label.textContent = u.key;
  label.title = u.doc;
  const wide = !(u.max - u.min <= 1000); // a slider over [-1e9, 1e9] says nothing
  const range = document.createElement('input');
  range.type = 'range';
  range.min = String(u.min);
  range.max = String(u.max);
  range.step = String((u.max - u.min) / 1000);
  range.hidden = wide;
  if (wide) row.classList.add('wide');
  const num = document.createElement('input');
  num.type = 'number';
  num.step = 'any';
  num.min = String(u.min);
  num.max = String(u.max);
  const reset = document.createElement('button');
  reset.type = 'button';
  const err = document.createElement('span');
  err.className = 'error';
  const doc = document.createElement('div');
  doc.className = 'doc';
  doc.textContent = u.doc + ' [' + fmt(u.min) + ', ' + fmt(u.max) + '], default ' + fmt(u.default);
  const sync = () => {
    const v = valueOf(u);
    range.value = String(v);
    num.value = fmt(v);
    row.classList.toggle('changed', S.live.has(u.name));
  };
  const set = (v, from) => {
    if (!Number.isFinite(v) || v < u.min || v > u.max) {
      err.textContent = u.key + ' takes a number in [' + fmt(u.min) + ', ' + fmt(u.max) + ']';
      return;
    }
    err.textContent = '';
    if (from !== range) range.value = String(v);
    if (from !== num) num.value = fmt(v);
    editParam(u, v);
  };
  range.addEventListener('input', () => set(Number(range.value), range));
  num.addEventListener('change', () => set(num.value === '' ? NaN : Number(num.value), num));
  reset.textContent = 'default';
  reset.title = 'the effect\'s default (' + fmt(u.default) + ')';
  reset.addEventListener('click', () => set(u.default, null));
  row.append(label, range, num, reset, err, doc);
  S.rows.set(u.name, { err, sync });
  sync();
  return row;
}

// YAML flow text of a JSON value (numbers, names, lists, mappings).
function yamlOf(v) {
  if (Array.isArray(v)) return '[' + v.map(yamlOf).join(', ') + ']';
  if (v && typeof v === 'object')
    return '{' + Object.entries(v).map(([k, x]) => k + ': ' + yamlOf(x)).join(', ') + '}';
  if (typeof v === 'string')
    return /^[A-Za-z][A-Za-z0-9_-]*$/.test(v) && !/^(true|false|null|yes|no|on|off)$/i.test(v)
      ? v : JSON.stringify(v);
  return String(v);
}

const el = (tag, props, ...kids) => {
  const e = document.createElement(tag);
  Object.assign(e, props || {});
  e.append(...kids);
  return e;
};

// sRGB <-> linear, as texanim render encodes 8-bit PNGs.
const toSrgb = (c) => (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055);
const toLinear = (c) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
function hexOf(rgb) {
  return '#' + rgb.map((c) => {
    const v = Math.round(255 * Math.min(1, Math.max(0, toSrgb(c))));
    return v.toString(16).padStart(2, '0');
  }).join('');
}
function linearOf(hex) {
  return [1, 3, 5].map((i) => {
    const v = toLinear(parseInt(hex.slice(i, i + 2), 16) / 255);
    return Math.round(v * 1e5) / 1e5;
  });
}

// A row of the panel: label, the controls, the doc and an error line.
function row(e, p, controls, extraClass) {
  const id = e.section + '.' + e.index + '.' + p.key;
  const r = el('div', { className: 'param ' + (extraClass || '') });
  const err = el('span', { className: 'error' });
  const range = p.min !== undefined && p.type !== 'colors'
    ? ' [' + fmt(p.min) + ', ' + fmt(p.max) + ']' : '';
  const def = p.default !== undefined ? ', default ' + yamlOf(p.default) : '';
  r.append(el('label', { textContent: p.key, title: p.doc }),
           el('div', { className: 'controls' }, ...controls),
           err, el('div', { className: 'doc', textContent: p.doc + range + def }));
  S.rows.set(id, { err });
  return r;
}

const addrOf = (e, p) => ({ section: e.section, index: e.index, key: p.key });
const numberInput = (v, step, onChange) => {
  const n = el('input', { type: 'number', step: step || 'any', value: v === undefined ? '' : fmt(v) });
  n.addEventListener('change', () => onChange(n.value));
  return n;
};

// A float bound to time: a + b * f(t), f from the registry's list.
function bindingRow(e, p, b) {
  const f = typeof b.f === 'object' && b.f ? b.f : { kind: b.f || 'identity' };
  const cur = { a: b.a !== undefined ? b.a : 0, b: b.b !== undefined ? b.b : 1, f };
  const send = () => {
    const fv = cur.f.kind === 'power' ? { kind: 'power', p: cur.f.p !== undefined ? cur.f.p : 2 }
      : cur.f.kind === 'piecewise' ? { kind: 'piecewise', points: cur.f.points || [[0, 0], [1, 1]] }
      : cur.f.kind;
    sendEdit(addrOf(e, p), yamlOf({ a: cur.a, b: cur.b, f: fv }));
  };
  const a = numberInput(cur.a, 'any', (v) => { cur.a = Number(v); send(); });
  const bb = numberInput(cur.b, 'any', (v) => { cur.b = Number(v); send(); });
  const sel = el('select', { title: 'f(t)' });
  for (const name of S.registry.timefns) sel.append(el('option', { value: name, textContent: name }));
  sel.value = f.kind;
  sel.addEventListener('change', () => { cur.f = { kind: sel.value }; send(); });
  const kids = [el('span', { textContent: 'a' }), a, el('span', { textContent: '+ b' }), bb,
                el('span', { textContent: '\u00b7' }), sel];
  if (f.kind === 'power') {
    kids.push(el('span', { textContent: 'p' }),
              numberInput(f.p !== undefined ? f.p : 2, 'any', (v) => { cur.f.p = Number(v); send(); }));
  }
  const fixed = el('button', { type: 'button', textContent: 'fixed', title: 'a number again (a)' });
  fixed.addEventListener('click', () => sendEdit(addrOf(e, p), String(cur.a)));
  kids.push(fixed);
  return row(e, p, kids, 'binding');
}

// A palette: a row of colour pickers (sRGB) per colour (stored linear),
// with reorder, remove and add.
function colorsRow(e, p, colors) {
  const list = colors ? colors.map((c) => c.slice()) : null;
  const send = () => sendEdit(addrOf(e, p), yamlOf(list));
  const box = el('div', { className: 'palette' });
  if (!list) {
    const start = el('button', { type: 'button', textContent: 'set colours',
                                 title: 'the effect\'s own colours until set' });
    start.addEventListener('click', () => sendEdit(addrOf(e, p), '[[0, 0, 0], [1, 1, 1]]'));
    box.append(el('span', { textContent: 'the effect\'s own ' }), start);
    return row(e, p, [box], 'colors');
  }
  list.forEach((c, i) => {
    const pick = el('input', { type: 'color', value: hexOf(c), title: 'linear ' + c.join(', ') });
    pick.addEventListener('change', () => { list[i] = linearOf(pick.value); send(); });
    const up = el('button', { type: 'button', textContent: '\u2191', title: 'move up', disabled: i === 0 });
    up.addEventListener('click', () => { [list[i - 1], list[i]] = [list[i], list[i - 1]]; send(); });
    const down = el('button', { type: 'button', textContent: '\u2193', title: 'move down',
                                disabled: i === list.length - 1 });
    down.addEventListener('click', () => { [list[i + 1], list[i]] = [list[i], list[i + 1]]; send(); });
    const rm = el('button', { type: 'button', textContent: '\u2715', title: 'remove this colour' });
    rm.addEventListener('click', () => { list.splice(i, 1); send(); });
    box.append(el('div', { className: 'swatch' }, pick,
                  el('code', { textContent: c.map((x) => fmt(x)).join(' ') }), up, down, rm));
  });
  const add = el('button', { type: 'button', textContent: '+ colour' });
  add.addEventListener('click', () => { list.push(list[list.length - 1].slice()); send(); });
  box.append(add);
  return row(e, p, [box], 'colors');
}

function effectBox(e) {
  const info = S.registry.effects.find((x) => x.name === e.effect);
  const group = el('fieldset', { className: 'effect' });
  const rm = el('button', { type: 'button', textContent: 'remove', className: 'remove',
                            title: 'remove this effect from the scene' });
  rm.addEventListener('click', () =>
    structural('/api/remove?section=' + e.section + '&index=' + e.index));
  group.append(el('legend', {}, e.section + ' ' + e.index + ': ' + e.effect + ' ', rm));
  if (info && info.doc) group.append(el('p', { className: 'hint', textContent: info.doc }));
  for (const p of info ? info.params : []) {
    const v = e.params[p.key];
    const u = S.uniforms.find((x) => x.section === e.section && x.index === e.index && x.key === p.key);
    const set = (text) => sendEdit(addrOf(e, p), text);
    if (p.type === 'float' && v && typeof v === 'object') {
      group.append(bindingRow(e, p, v));
    } else if (p.type === 'float' && u) {
      const r = paramRow(u);
      const bind = el('button', { type: 'button', textContent: 't', title: 'bind to time: a + b\u00b7f(t)' });
      bind.addEventListener('click', () => set(yamlOf({ a: valueOf(u), b: 0, f: 'identity' })));
      r.insertBefore(bind, r.querySelector('.error'));
      group.append(r);
    } else if (p.type === 'float' || p.type === 'int') {
      group.append(row(e, p, [numberInput(v !== undefined ? v : p.default, p.type === 'int' ? '1' : 'any',
                                          (t) => set(t))]));
    } else if (p.type === 'bool') {
      const c = el('input', { type: 'checkbox', checked: v !== undefined ? !!v : !!p.default });
      c.addEventListener('change', () => set(c.checked ? 'true' : 'false'));
      group.append(row(e, p, [c]));
    } else if (p.type === 'choice') {
      const sel = el('select');
      for (const c of p.choices) sel.append(el('option', { value: c, textContent: c }));
      sel.value = v !== undefined ? v : p.default;
      sel.addEventListener('change', () => set(sel.value));
      group.append(row(e, p, [sel]));
    } else if (p.type === 'vec3') {
      const cur = (Array.isArray(v) ? v : p.default).slice();
      group.append(row(e, p, cur.map((x, i) => numberInput(x, 'any', (t) => {
        cur[i] = Number(t);
        set(yamlOf(cur));
      })), 'vec3'));
    } else if (p.type === 'colors') {
      group.append(colorsRow(e, p, Array.isArray(v) ? v : null));
    } else {
      // lists and time functions: their YAML
      const t = el('input', { type: 'text', value: v !== undefined ? yamlOf(v) : '',
                              placeholder: 'YAML (' + p.type + ')' });
      t.addEventListener('change', () => set(t.value));
      group.append(row(e, p, [t], 'text'));
    }
  }
  return group;
}

function buildPanel() {
  const list = $('param-list');
  list.textContent = '';
  S.rows = new Map();
  if (!S.registry) return;
  for (const e of S.effects) list.append(effectBox(e));
  if (!S.effects.length) list.append(el('p', { textContent: 'This scene has no effects yet.' }));
  // add an effect from the registry
  const sel = el('select', { id: 'add-effect' });
  for (const sec of ['motions', 'base', 'shapes', 'color']) {
    const og = el('optgroup', { label: sec });
    for (const x of S.registry.effects.filter((y) => y.section === sec))
      og.append(el('option', { value: sec + ':' + x.name, textContent: x.name, title: x.doc }));
    sel.append(og);
  }
  const add = el('button', { type: 'button', textContent: 'Add effect' });
  add.addEventListener('click', () => {
    const [sec, name] = sel.value.split(':');
    structural('/api/add?section=' + sec, name);
  });
  list.append(el('div', { className: 'row add' }, sel, add));
}

// A panel edit of a uniform: it moves at once, and the value goes to the
// server's scene like every other edit (sendEdit).
function editParam(u, v) {
  S.live.set(u.name, { value: v, base: u.value });
  S.redraw = true;
  return sendEdit({ section: u.section, index: u.index, key: u.key }, String(v), u.name);
}

// An edit of one parameter, as YAML text: one request at a time, the
// latest text of each parameter wins. `uniform` names the uniform that
// shows it, if any.
function sendEdit(addr, text, uniform) {
  const id = addr.section + '.' + addr.index + '.' + addr.key;
  const row = S.rows.get(uniform || id);
  if (row) row.err.textContent = '';
  S.pending.set(id, { addr, text, uniform });
  if (!S.sending) S.sending = sendEdits().finally(() => { S.sending = null; });
  return S.sending;
}

function errorText(status, data) {
  const e = data.error;
  if (typeof e !== 'object') return e || 'error ' + status;
  return (e.line > 0 && !data.field ? 'line ' + e.line + ', column ' + e.col + ': ' : '') + e.message;
}

async function sendEdits() {
  while (S.pending.size) {
    const [id, { addr, text, uniform }] = S.pending.entries().next().value;
    S.pending.delete(id);
    const q = 'section=' + encodeURIComponent(addr.section) + '&index=' + addr.index +
              '&key=' + encodeURIComponent(addr.key);
    const { status, data } = await api('POST', '/api/edit?' + q, text);
    if (status === 200 && data.ok) {
      takeEdit(data);
      continue;
    }
    // the scene keeps its value (a uniform goes back to it)
    const msg = errorText(status, data);
    if (uniform) {
      S.live.delete(uniform);
      S.redraw = true;
    }
    const row = S.rows.get(uniform || id);
    if (row) {
      if (row.sync) row.sync();
      row.err.textContent = msg;
    } else {
      notice(msg);
    }
  }
}

// Adds or removes an effect (POST /api/add, /api/remove).
async function structural(path, body) {
  await flushEdits();
  const { status, data } = await api('POST', path, body);
  if (status === 200 && data.ok) takeEdit(data, true);
  else notice(errorText(status, data));
  return status;
}

// Takes the answer of a good edit: the scene text, and the shader only
// when its program changed (not just the values its comment lists).
function takeEdit(d, rebuild) {
  const wasEdited = edited();
  S.text = d.yaml;
  if (!wasEdited) $('yaml').value = d.yaml;
  else
    notice('The panel\'s edit is in the scene, but the text below has edits not applied: ' +
           'Apply or Save would replace the scene with that text.');
  S.dirty = d.dirty;
  if (d.program !== G.program || rebuild) {
    takeScene(d);
  } else {
    const byName = new Map(d.uniforms.map((x) => [x.name, x]));
    for (const u of S.uniforms) {
      const x = byName.get(u.name);
      if (x) u.value = x.value;
      const l = S.live.get(u.name);
      if (l && l.value === u.value && !S.pending.has(u.name)) S.live.delete(u.name);
    }
    S.effects = d.effects;
    S.redraw = true;
  }
  if (d.dropped_comments > 0)
    notice('That edit replaced a value with ' + d.dropped_comments + ' comment' +
           (d.dropped_comments > 1 ? 's' : '') + ' inside it: they are no longer in the ' +
           'scene text, and Save would write it without them.');
  showDirty();
}

// ---- scenes --------------------------------------------------------------

function showYamlError(e) {
  const box = $('yaml-error');
  if (!e) {
    box.hidden = true;
    box.textContent = '';
    return;
  }
  box.textContent = e.line > 0 ? 'line ' + e.line + ', column ' + e.col + ': ' + e.message
                               : e.message;
  box.hidden = false;
  if (e.line > 0) {
    // put the cursor on the offending spot
    const ta = $('yaml');
    const lines = ta.value.split('\n');
    let pos = 0;
    for (let i = 0; i < e.line - 1 && i < lines.length; i++) pos += lines[i].length + 1;
    pos += Math.max(0, e.col - 1);
    ta.setSelectionRange(pos, pos);
  }
}

// Takes a compile answer (GET/POST /api/scene, POST /api/reload).
function takeScene(d) {
  if (!d.ok) {
    showYamlError(d.error);
    return false;
  }
  showYamlError(null);
  S.frames = d.frames;
  S.loop = d.loop;
  S.width = d.width;
  S.height = d.height;
  // slider values survive a new shader while the scene keeps their parameter's value
  const next = new Map();
  for (const u of d.uniforms) {
    const l = S.live.get(u.name);
    if (l && (S.pending.has(u.name) || (l.base === u.value && l.value !== u.value)))
      next.set(u.name, l);
  }
  S.live = next;
  S.uniforms = d.uniforms;
  S.effects = d.effects || [];
  try {
    glResize(d.width, d.height);
    // the same program (only values differ): no compile
    if (d.program !== G.program || !G.scene) glProgram(d.shader, d.uniforms, d.program);
    $('gl-error').hidden = true;
  } catch (e) {
    glFail(e.message);
  }
  buildPanel();
  setFrame(Math.min(S.frame, S.frames - 1));
  for (const id of ['render-from', 'render-to']) $(id).max = String(S.frames - 1);
  if (Number($('render-to').value) > S.frames - 1 || !S.rangeSet) {
    $('render-from').value = '0';
    $('render-to').value = String(S.frames - 1);
    S.rangeSet = true;
  }
  return true;
}

function takeMeta(d) {
  if (d.name !== undefined) {
    $('scene-name').textContent = d.name;
    $('scene-file').textContent = d.file;
    S.readonly = d.readonly;
    $('readonly').hidden = !d.readonly;
    $('save').disabled = d.readonly;
    $('save').title = d.readonly ? d.readonly_reason : 'write the scene to ' + d.file;
    if (d.readonly) notice('Read-only: ' + d.readonly_reason + '.');
    S.version = d.version;
  }
  if (d.yaml !== undefined) {
    S.text = d.yaml;
    $('yaml').value = d.yaml;
  }
  if (d.dirty !== undefined) S.dirty = d.dirty;
  showDirty();
}

function edited() {
  return $('yaml').value !== S.text;
}

function showDirty() {
  $('dirty').hidden = !(S.dirty || edited());
  $('yaml-status').textContent = edited() ? 'edited, not applied' : '';
}

function notice(msg) {
  $('notice').textContent = msg;
  $('notice').hidden = !msg;
}

async function apply() {
  const text = $('yaml').value;
  const { status, data } = await api('POST', '/api/scene', text);
  if (status === 200 && takeScene(data)) {
    S.text = text;
    S.dirty = data.dirty;
  } else if (status !== 422) {
    showYamlError({ line: 0, col: 0, message: data.error || 'error ' + status });
  } else {
    takeScene(data);
  }
  showDirty();
}

async function flushEdits() {
  while (S.sending) await S.sending;
}

async function save() {
  await flushEdits();
  const wasEdited = edited();
  const { status, data } = await api('POST', '/api/save', wasEdited ? $('yaml').value : undefined);
  if (status === 200) {
    if (wasEdited) await apply(); // the saved text is the server's scene: draw it
    S.dirty = false;
    notice('Saved ' + data.file + ' (' + data.bytes + ' bytes).');
  } else if (data.error && typeof data.error === 'object') {
    showYamlError(data.error);
  } else {
    notice('Not saved: ' + data.error);
  }
  showDirty();
}

async function reload() {
  const { status, data } = await api('POST', '/api/reload');
  if (status === 200) {
    takeMeta(data);
    takeScene(data);
    notice('The file changed on disk: reloaded.');
  } else if (data.error && typeof data.error === 'object') {
    showYamlError(data.error);
    notice('The file changed on disk and does not load.');
  } else {
    notice(data.error || 'reload failed');
  }
}

async function exportCode() {
  const backend = $('export-backend').value;
  const { status, data } = await api('GET', '/api/export?backend=' + encodeURIComponent(backend));
  const out = $('export-files');
  out.textContent = '';
  if (status !== 200) {
    out.textContent = data.error;
  } else {
    for (const f of data.files) {
      const h = document.createElement('h3');
      const a = document.createElement('a');
      a.textContent = f.file;
      a.download = f.file;
      a.href = URL.createObjectURL(new Blob([f.text], { type: 'text/plain' }));
      h.append(a, ' (' + f.part + ')');
      const pre = document.createElement('pre');
      pre.textContent = f.text;
      out.append(h, pre);
    }
  }
  $('export-out').hidden = false;
}

// ---- render on the server ------------------------------------------------

function showRender(d) {
  S.render = d;
  $('render-out').hidden = false;
  const total = d.total || 1;
  $('render-progress').max = total;
  $('render-progress').value = d.state === 'done' ? total : d.done;
  $('render-status').textContent = d.state === 'running'
    ? d.done + ' of ' + d.total + ' frames' : d.message;
  $('render').disabled = d.state === 'running';
  const ul = $('render-files');
  ul.textContent = '';
  $('render-sheet').hidden = true;
  if (d.state !== 'done') return;
  d.files.forEach((name, i) => {
    const href = '/api/download?id=' + i + '&token=' + encodeURIComponent(token);
    ul.append(el('li', {}, el('a', { href, download: name, textContent: name })));
    if (/-sheet\.png$/.test(name)) {
      $('render-sheet').src = href;
      $('render-sheet').hidden = false;
    }
  });
}

async function render() {
  await flushEdits();
  const a = Number($('render-from').value), b = Number($('render-to').value);
  const { status, data } = await api('POST', '/api/render?range=' + a + ':' + b);
  if (status === 202) showRender(data);
  else notice('Not rendered: ' + data.error);
}

// ---- time ----------------------------------------------------------------

const FPS = 12; // texanim render's GIF rate

function tick(now) {
  if (S.playing) {
    const dt = S.last ? now - S.last : 0;
    S.acc += dt * FPS * S.speed / 1000;
    while (S.acc >= 1) {
      S.acc -= 1;
      if (S.frame + 1 < S.frames) {
        S.frame++;
      } else if ($('loop').checked) {
        S.frame = 0;
      } else {
        S.playing = false;
        $('play').textContent = 'Play';
        break;
      }
    }
    showFrame();
  }
  S.last = now;
  if (S.redraw) {
    S.redraw = false;
    draw();
  }
  requestAnimationFrame(tick);
}

function play(on) {
  S.playing = on;
  S.acc = 0;
  $('play').textContent = on ? 'Pause' : 'Play';
}

// ---- start ---------------------------------------------------------------

function wire() {
  $('play').addEventListener('click', () => play(!S.playing));
  $('prev').addEventListener('click', () => { play(false); setFrame(S.frame - 1); });
  $('next').addEventListener('click', () => { play(false); setFrame(S.frame + 1); });
  $('scrub').addEventListener('input', () => { play(false); setFrame(Number($('scrub').value)); });
  $('speed').addEventListener('change', () => { S.speed = Number($('speed').value); });
  $('fit').addEventListener('change', fitCanvas);
  window.addEventListener('resize', fitCanvas);
  $('apply').addEventListener('click', apply);
  $('save').addEventListener('click', save);
  $('export').addEventListener('click', exportCode);
  $('render').addEventListener('click', render);
  $('render-close').addEventListener('click', () => { $('render-out').hidden = true; });
  $('export-close').addEventListener('click', () => { $('export-out').hidden = true; });
  $('yaml').addEventListener('input', showDirty);
  $('yaml').addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) {
      e.preventDefault();
      apply();
    }
  });
  document.addEventListener('keydown', (e) => {
    if (e.target === $('yaml') || e.target.tagName === 'INPUT') return;
    if (e.key === ' ') { e.preventDefault(); play(!S.playing); }
    else if (e.key === 'ArrowLeft') setFrame(S.frame - 1);
    else if (e.key === 'ArrowRight') setFrame(S.frame + 1);
  });
  const ev = new EventSource('/api/events?token=' + encodeURIComponent(token));
  ev.addEventListener('render', (e) => showRender(JSON.parse(e.data)));
  ev.addEventListener('file', (e) => {
    const v = JSON.parse(e.data).version;
    if (v === S.version) return;
    S.version = v;
    if (!S.dirty && !edited()) reload();
    else if (window.confirm('The scene file changed on disk. Reload it and drop your changes?'))
      reload();
    else notice('The scene file changed on disk; your changes are kept here.');
  });
}

async function start() {
  wire();
  glSetup();
  const reg = await api('GET', '/api/registry');
  S.registry = reg.data;
  for (const b of reg.data.backends || []) {
    if (b === 'ir') continue;
    const o = document.createElement('option');
    o.value = o.textContent = b;
    $('export-backend').append(o);
  }
  const { status, data } = await api('GET', '/api/scene');
  if (status !== 200) throw new Error(data.error || 'no scene (' + status + ')');
  const rs = await api('GET', '/api/render');
  if (!rs.data.available) {
    $('render').disabled = true;
    $('render').title = 'this server does not render';
  }
  takeMeta(data);
  takeScene(data);
  requestAnimationFrame(tick);
}

// For tests and tools: draw frame i now and read the float image back
// (RGBA, bottom row first) or the canvas's 8-bit pixels.
window.taPreview = {
  ready: null,
  state: S,
  frame(i) {
    play(false);
    setFrame(i);
    S.redraw = false;
    draw();
    return { frame: S.frame, frames: S.frames, ntime: ntimeOf(S.frame) };
  },
  // waits for the GPU to finish what it was given (one pixel read back)
  finish() {
    const px = new Uint8Array(4);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px[0];
  },
  readLinear() {
    const px = new Float32Array(4 * G.w * G.h);
    gl.bindFramebuffer(gl.FRAMEBUFFER, G.fb);
    gl.readPixels(0, 0, G.w, G.h, gl.RGBA, gl.FLOAT, px);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return px;
  },
  readCanvas() {
    const px = new Uint8Array(4 * G.w * G.h);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(0, 0, G.w, G.h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  },
  // a panel edit, as the slider makes it; resolves when the server has it
  async setParam(name, v) {
    const u = S.uniforms.find((x) => x.name === name);
    if (!u) return false;
    const row = S.rows.get(name);
    await editParam(u, v);
    if (row) row.sync();
    return true;
  },
  links: () => G.links,
  edit: (section, index, key, text) => sendEdit({ section, index, key }, text),
  structural,
  errorOf: (name) => (S.rows.get(name) ? S.rows.get(name).err.textContent : null),
  flushEdits,
  save,
  render,
  apply,
};

window.taPreview.ready = start().catch((e) => {
  glFail(e.message);
  throw e;
});
