// webgl_ops.mjs DIR: draws every case of DIR/cases.json (written by
// tests/gl/webgl_ops.c) in headless Chromium's WebGL2 into an RGBA32F
// framebuffer and writes what readPixels gives (floats, bottom row first)
// to DIR/NNN.f32, and the renderer to DIR/renderer.txt. Exit 1 on a
// compile or GL error, or when highp is not IEEE single precision.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { launch } from './chromium.mjs';

const dir = process.argv[2];
if (!dir) {
  console.error('usage: node webgl_ops.mjs DIR');
  process.exit(2);
}
const { size, cases } = JSON.parse(readFileSync(join(dir, 'cases.json'), 'utf8'));

// Runs in the page: sets up the context once (window.ta) and draws one
// shader (window.taDraw), handing the floats back as base64.
function pageSetup(size) {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const gl = canvas.getContext('webgl2', { antialias: false });
  if (!gl) throw new Error('no WebGL2 context');
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('no EXT_color_buffer_float');
  const hp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const renderer = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  const compile = (type, src) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS))
      throw new Error('compile: ' + gl.getShaderInfoLog(s));
    return s;
  };
  const vs = compile(gl.VERTEX_SHADER, `#version 300 es
void main() {
    const vec2 corner[6] = vec2[6](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0),
                                   vec2(-1.0, 1.0), vec2(1.0, -1.0), vec2(1.0, 1.0));
    gl_Position = vec4(corner[gl_VertexID], 0.0, 1.0);
}
`);
  const fb = gl.createFramebuffer();
  const rb = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA32F, size, size);
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb);
  if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE)
    throw new Error('the RGBA32F framebuffer is incomplete');
  gl.bindVertexArray(gl.createVertexArray());
  gl.viewport(0, 0, size, size);
  gl.disable(gl.DITHER);
  window.taDraw = (frag, uniforms) => {
    const fs = compile(gl.FRAGMENT_SHADER, frag);
    const p = gl.createProgram();
    gl.attachShader(p, vs);
    gl.attachShader(p, fs);
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error('link: ' + gl.getProgramInfoLog(p));
    gl.useProgram(p);
    for (const [name, value] of uniforms) {
      const loc = gl.getUniformLocation(p, name);
      if (loc !== null) gl.uniform1f(loc, value); // an unused uniform may be gone
    }
    gl.drawArrays(gl.TRIANGLES, 0, 6);
    const px = new Float32Array(4 * size * size);
    gl.readPixels(0, 0, size, size, gl.RGBA, gl.FLOAT, px);
    const err = gl.getError();
    gl.deleteProgram(p);
    gl.deleteShader(fs);
    if (err !== gl.NO_ERROR) throw new Error('GL error 0x' + err.toString(16));
    const bytes = new Uint8Array(px.buffer);
    let bin = '';
    for (let i = 0; i < bytes.length; i += 0x8000)
      bin += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(bin);
  };
  return { renderer, highp: hp.precision };
}

const browser = await launch();
let failed = 0;
try {
  const page = await browser.newPage();
  const { renderer, highp } = await page.evaluate(pageSetup, size);
  console.log(`webgl_ops: ${renderer}, highp float precision ${highp} bits`);
  writeFileSync(join(dir, 'renderer.txt'), renderer + '\n');
  if (highp !== 23) {
    console.error(`FAIL: highp float has ${highp} bits of precision, not 23 (IEEE single)`);
    failed = 1;
  }
  for (let i = 0; i < cases.length && !failed; i++) {
    const c = cases[i];
    try {
      const b64 = await page.evaluate(([f, u]) => window.taDraw(f, u), [c.frag, c.uniforms]);
      writeFileSync(join(dir, String(i).padStart(3, '0') + '.f32'), Buffer.from(b64, 'base64'));
    } catch (e) {
      console.error(`FAIL: ${c.name}: ${e.message}`);
      failed = 1;
    }
  }
  console.log(`webgl_ops: ${cases.length} cases drawn`);
} finally {
  await browser.close();
}
process.exit(failed);
