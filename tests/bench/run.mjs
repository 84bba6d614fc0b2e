// npm run bench: frame times in Debian's chromium against the production build, with the peer a
// user would pick instead measured in the same run (three.js drawing the same teapot on
// Chromium's SwiftShader WebGL). Prints median, min and max over many frames; with --json, the
// last line is one JSON object holding every figure printed. Nothing is asserted: these are
// measurements, not tests.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { memoryStress } from './memory.mjs';

const FRAMES = Number(process.env.BENCH_FRAMES ?? 120);
const JSON_OUT = process.argv.includes('--json');
const port = 4174;
const mount = '/bench/';
const server = spawn(process.execPath, ['tests/serve.mjs', String(port), mount], { stdio: ['ignore', 'pipe', 'inherit'] });
await new Promise((resolve) => server.stdout.once('data', resolve));
const base = `http://127.0.0.1:${port}${mount}`;
const threeDir = fileURLToPath(new URL('../../node_modules/three/build/', import.meta.url));

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  // SwiftShader for WebGL: the software GPU a machine without one falls back to.
  args: ['--no-sandbox', '--disable-background-networking', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const summary = (xs) => {
  const s = [...xs].filter(Number.isFinite).sort((a, b) => a - b);
  if (!s.length) return null;
  const r = (v) => Math.round(v * 1000) / 1000;
  return { median_ms: r(s[Math.floor(s.length / 2)]), min_ms: r(s[0]), max_ms: r(s[s.length - 1]), n: s.length };
};
const fmt = (o) => (o ? `median ${o.median_ms.toFixed(2)} ms, min ${o.min_ms.toFixed(2)} ms, max ${o.max_ms.toFixed(2)} ms over ${o.n}` : 'not measured');
const figures = {};
const say = (line) => console.log(line);

async function openPage(hash) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  // The peer's module, served beside the site for this run only (not part of the build).
  await page.route(`${base}three/**`, (route) => {
    const file = new URL(route.request().url()).pathname.split('/').pop();
    route.fulfill({ contentType: 'text/javascript', body: readFileSync(threeDir + file) });
  });
  await page.goto(`${base}${hash}`);
  await page.waitForFunction(() => window.illum?.engine);
  return page;
}

try {
  // 1. Navigation to first widget ready, on a fresh page each time (cold start: deck, wasm, worker).
  const ready = [];
  for (let i = 0; i < 5; i++) {
    const page = await openPage('#/10');
    await page.waitForFunction(() => document.querySelector('[data-widget=lambert-sphere]')?.getAttribute('data-ready') === 'true');
    ready.push(Number(await page.locator('[data-widget=lambert-sphere]').getAttribute('data-first-ready-ms')));
    await page.close();
  }
  figures.navigation_to_first_widget_ready = summary(ready);
  say(`navigation → first widget ready: ${fmt(figures.navigation_to_first_widget_ready)} page loads`);

  // 2. The lambert sphere while a slider moves: each step waits for its frame at the chosen
  //    quality (with more than one sample the widget shows a 1-sample preview first).
  const page = await openPage('#/1');
  figures.workers = await page.evaluate(() => window.illum.engine.size);
  figures.lambert_sphere_512 = {};
  for (const samples of [1, 2, 4]) {
    const state = encodeURIComponent(JSON.stringify({ samples }));
    await page.goto(`${base}#/10?lambert-sphere=${state}`);
    await page.waitForFunction(() => document.querySelector('[data-widget=lambert-sphere]')?.getAttribute('data-ready') === 'true');
    const times = await page.evaluate(async ({ frames, samples }) => {
      const root = document.querySelector('[data-widget=lambert-sphere]');
      const input = root.querySelector('input[data-param=kd]');
      const frame = () =>
        new Promise((resolve) => {
          const t0 = performance.now();
          const obs = new MutationObserver(() => {
            if (root.getAttribute('data-samples-shown') !== String(samples)) return;
            obs.disconnect();
            resolve(performance.now() - t0);
          });
          obs.observe(root, { attributes: true, attributeFilter: ['data-frame-ms'] });
        });
      const out = [];
      for (let i = 0; i < frames + 10; i++) {
        const done = frame();
        input.value = String(0.3 + 0.5 * ((i % 50) / 50));
        input.dispatchEvent(new Event('input', { bubbles: true }));
        const ms = await done;
        if (i >= 10) out.push(ms);
      }
      return out;
    }, { frames: FRAMES, samples });
    figures.lambert_sphere_512[`${samples}x${samples}`] = summary(times);
    say(`lambert-sphere 512×512, ${samples}×${samples} spp: input → frame at full quality ${fmt(summary(times))} frames`);
  }

  // 3. The teapot Phong-shaded at 512×512 while a light is dragged: our engine (the pool, bands
  //    across its workers; frame = request → pixels on a canvas), then three.js drawing the same
  //    mesh with MeshPhongMaterial on SwiftShader WebGL (frame = render → a pixel read back, which
  //    waits for the GPU to finish).
  await page.goto(`${base}#/1`);
  await page.waitForFunction(() => window.illum?.engine);
  const teapot = await page.evaluate(async ({ frames, base }) => {
    const engine = window.illum.engine;
    const params = (a) => ({
      mesh: 'teapot',
      tessellation: 10,
      shading: 'phong',
      illumination: { ia: 1, material: { ka: 0.1, kd: 0.6, ks: 0.4, ns: 40 }, lights: [{ type: 'directional', direction: [Math.cos(a) - 0.4, -1, 1.2 + 0.3 * Math.sin(a)], intensity: 1 }] },
    });
    const g = Object.assign(document.createElement('canvas'), { width: 512, height: 512 }).getContext('2d');
    const ours = { frame: [], core: [], triangles: 0, bands: 0 };
    for (let i = 0; i < frames + 10; i++) {
      const t0 = performance.now();
      const r = await engine.render('bench', 'polygon-scene', params(i * 0.05), 512, 512);
      g.putImageData(new ImageData(r.pixels, r.width, r.height), 0, 0);
      const ms = performance.now() - t0;
      if (i >= 10) {
        ours.frame.push(ms);
        ours.core.push(r.coreMs);
      }
      ours.triangles = r.stats.triangles;
      ours.bands = r.bands;
    }
    // The peer, on the same mesh.
    const peer = { frame: [], error: null, renderer: null };
    try {
      const THREE = await import(`${base}three/three.module.js`);
      const mesh = await engine.trace('bench', 'tessellation', { scene: { mesh: 'teapot', tessellation: 10 } });
      const canvas = Object.assign(document.createElement('canvas'), { width: 512, height: 512 });
      const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
      renderer.setPixelRatio(1);
      renderer.setSize(512, 512, false);
      const gl = renderer.getContext();
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      peer.renderer = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.Float32BufferAttribute(mesh.positions, 3));
      geometry.setAttribute('normal', new THREE.Float32BufferAttribute(mesh.normals, 3));
      geometry.setIndex(mesh.indices);
      const grey = (v) => new THREE.Color(v, v, v);
      const scene = new THREE.Scene();
      scene.add(new THREE.Mesh(geometry, new THREE.MeshPhongMaterial({ color: grey(0.6), specular: grey(0.4), shininess: 40 })));
      scene.add(new THREE.AmbientLight(0xffffff, 0.1 / 0.6));
      const sun = new THREE.DirectionalLight(0xffffff, 1);
      scene.add(sun);
      const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
      camera.up.set(0, 0, 1);
      camera.position.set(0.5, -9.5, 4.5);
      camera.lookAt(0.2, 0, 1.35);
      const px = new Uint8Array(4);
      for (let i = 0; i < frames + 10; i++) {
        const a = i * 0.05;
        sun.position.set(Math.cos(a) - 0.4, -1, 1.2 + 0.3 * Math.sin(a));
        const t0 = performance.now();
        renderer.render(scene, camera);
        gl.readPixels(256, 256, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        if (i >= 10) peer.frame.push(performance.now() - t0);
      }
      renderer.dispose();
    } catch (e) {
      peer.error = String(e);
    }
    return { ours, peer };
  }, { frames: FRAMES, base });
  const ours = summary(teapot.ours.frame);
  const peer = summary(teapot.peer.frame);
  figures.teapot_phong_512 = {
    median_ms: ours?.median_ms ?? null,
    min_ms: ours?.min_ms ?? null,
    max_ms: ours?.max_ms ?? null,
    core_median_ms: summary(teapot.ours.core)?.median_ms ?? null,
    triangles: teapot.ours.triangles,
    bands: teapot.ours.bands,
    swiftshader_median_ms: peer?.median_ms ?? null,
    swiftshader_renderer: teapot.peer.renderer,
    ratio_to_swiftshader: ours && peer ? Math.round((ours.median_ms / peer.median_ms) * 1000) / 1000 : null,
  };
  say(`teapot Phong 512×512, ${teapot.ours.triangles} triangles, ${figures.workers} workers, ${teapot.ours.bands} bands: frame ${fmt(ours)} frames; core ${fmt(summary(teapot.ours.core))}`);
  say(
    teapot.peer.error
      ? `three.js on SwiftShader: could not run (${teapot.peer.error})`
      : `three.js MeshPhongMaterial, same mesh, on ${teapot.peer.renderer}: frame ${fmt(peer)} frames → ours/peer = ${figures.teapot_phong_512.ratio_to_swiftshader}`,
  );

  // 4. The shading-compare request (reference + flat, Gouraud, Phong with difference images).
  const compare = await page.evaluate(async ({ frames }) => {
    const out = [];
    for (let i = 0; i < frames + 5; i++) {
      const a = i * 0.05;
      const t0 = performance.now();
      await window.illum.engine.render('bench', 'shading-compare', {
        scene: { mesh: 'teapot', tessellation: 10, illumination: { lights: [{ type: 'directional', direction: [Math.cos(a) - 0.4, -1, 1.2], intensity: 1 }] } },
      }, 256, 256);
      if (i >= 5) out.push(performance.now() - t0);
    }
    return out;
  }, { frames: Math.max(20, FRAMES / 4) });
  figures.shading_compare_teapot_256 = summary(compare);
  say(`shading-compare teapot 256×256 (exact + 3 methods, 6 images): ${fmt(figures.shading_compare_teapot_256)} requests`);

  // Memory: 10,000 random parameter changes across the widgets of a slide; the JS heap after a
  // collection and the workers' wasm memory, after a warm-up and at the end.
  figures.memory = {};
  for (const n of (process.env.BENCH_MEMORY_SLIDES ?? '10,28').split(',').map(Number)) {
    const p = await openPage(`#/${n}`);
    const m = await memoryStress(p, { count: Number(process.env.BENCH_MEMORY_CHANGES ?? 10_000) });
    await p.close();
    figures.memory[`slide_${n}`] = m;
    const mb = (b) => (b / 1048576).toFixed(2);
    say(
      `memory, slide #/${n}, ${m.changes} random changes: JS heap ${mb(m.js_heap_bytes_before)} → ${mb(m.js_heap_bytes_after)} MiB ` +
        `(${m.js_heap_growth_pct >= 0 ? '+' : ''}${m.js_heap_growth_pct}%), wasm ${mb(m.wasm_bytes_before)} → ${mb(m.wasm_bytes_after)} MiB (+${m.wasm_growth_pct}%)`,
    );
  }
} finally {
  await browser.close();
  server.kill();
}
if (JSON_OUT) console.log(JSON.stringify(figures));
