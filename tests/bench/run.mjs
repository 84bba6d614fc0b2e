// npm run bench: frame times in Debian's chromium against the production build, with the peers a
// user would pick instead measured in the same run (three.js drawing the same teapot on
// Chromium's SwiftShader WebGL; three-mesh-bvh casting the same rays into the same bunny).
// Prints median, min and max over many frames; with --json, the last line is one JSON object
// holding every figure printed. Nothing is asserted: these are measurements, not tests.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { memoryStress } from './memory.mjs';

const FRAMES = Number(process.env.BENCH_FRAMES ?? 120);
// BENCH_ONLY=raycast,teapot runs only those sections (navigation, lambert, teapot, multilight, arealight, raytrace, compare, raycast, radiosity, memory).
const ONLY = process.env.BENCH_ONLY?.split(',');
const want = (section) => !ONLY || ONLY.includes(section);
const JSON_OUT = process.argv.includes('--json');
const port = Number(process.env.BENCH_PORT ?? 4174);
const mount = '/bench/';
const server = spawn(process.execPath, ['tests/serve.mjs', String(port), mount], { stdio: ['ignore', 'pipe', 'inherit'] });
await new Promise((resolve) => server.stdout.once('data', resolve));
const base = `http://127.0.0.1:${port}${mount}`;
const threeDir = fileURLToPath(new URL('../../node_modules/three/build/', import.meta.url));
const bvhDir = fileURLToPath(new URL('../../node_modules/three-mesh-bvh/build/', import.meta.url));
const data = (f) => JSON.parse(readFileSync(fileURLToPath(new URL(`../../wasm/illum/data/${f}`, import.meta.url)), 'utf8'));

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
  // three-mesh-bvh imports the bare specifier 'three': point it at the module served above.
  await page.route(`${base}three-mesh-bvh/**`, (route) => {
    const body = readFileSync(bvhDir + 'index.module.js', 'utf8').replace(/from 'three'/g, `from '${base}three/three.module.js'`);
    route.fulfill({ contentType: 'text/javascript', body });
  });
  await page.goto(`${base}${hash}`);
  await page.waitForFunction(() => window.illum?.engine);
  return page;
}

try {
  // 1. Navigation to first widget ready, on a fresh page each time (cold start: deck, wasm, worker).
  const ready = [];
  for (let i = 0; i < (want('navigation') ? 5 : 0); i++) {
    const page = await openPage('#/10');
    await page.waitForFunction(() => document.querySelector('[data-widget=lambert-sphere]')?.getAttribute('data-ready') === 'true');
    ready.push(Number(await page.locator('[data-widget=lambert-sphere]').getAttribute('data-first-ready-ms')));
    await page.close();
  }
  if (want('navigation')) {
    figures.navigation_to_first_widget_ready = summary(ready);
    say(`navigation → first widget ready: ${fmt(figures.navigation_to_first_widget_ready)} page loads`);
  }

  // 2. The lambert sphere while a slider moves: each step waits for its frame at the chosen
  //    quality (with more than one sample the widget shows a 1-sample preview first).
  const page = await openPage('#/1');
  figures.workers = await page.evaluate(() => window.illum.engine.size);
  figures.lambert_sphere_512 = {};
  for (const samples of want('lambert') ? [1, 2, 4] : []) {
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
  if (want('teapot')) {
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

  }

  if (want('multilight')) {
  // 3b. The multi-light Blinn-Phong teapot of the illumination slides (illumination-teapot: three
  //     directional lights, Blinn's (N·H)^n, Phong shading) at 512×512 while the key light moves;
  //     the goal is 16 ms a frame (60 frames per second).
  const multi = await page.evaluate(async ({ frames }) => {
    const engine = window.illum.engine;
    const base = await engine.sanitize('illumination-teapot', {});
    const g = Object.assign(document.createElement('canvas'), { width: 512, height: 512 }).getContext('2d');
    const out = { frame: [], core: [], lights: 0, triangles: 0, bands: 0 };
    for (let i = 0; i < frames + 10; i++) {
      const p = structuredClone(base.value);
      const a = i * 0.05;
      p.scene.illumination.lights[0].direction = [Math.cos(a) - 0.4, -1, 1.2 + 0.3 * Math.sin(a)];
      const t0 = performance.now();
      const r = await engine.render('bench', 'illumination-teapot', p, 512, 512);
      g.putImageData(new ImageData(r.pixels, r.width, r.height), 0, 0);
      if (i >= 10) {
        out.frame.push(performance.now() - t0);
        out.core.push(r.coreMs);
      }
      out.lights = r.stats.lights;
      out.triangles = r.stats.triangles;
      out.bands = r.bands;
    }
    return out;
  }, { frames: FRAMES });
  const multiSummary = summary(multi.frame);
  figures.teapot_multilight_blinn_512 = {
    median_ms: multiSummary?.median_ms ?? null,
    min_ms: multiSummary?.min_ms ?? null,
    max_ms: multiSummary?.max_ms ?? null,
    core_median_ms: summary(multi.core)?.median_ms ?? null,
    lights: multi.lights,
    triangles: multi.triangles,
    bands: multi.bands,
    goal_ms: 16,
  };
  say(`multi-light Blinn-Phong teapot 512×512, ${multi.lights} lights, ${multi.triangles} triangles: frame ${fmt(multiSummary)} frames (goal ≤ 16 ms median); core ${fmt(summary(multi.core))}`);
  }

  if (want('arealight')) {
  // 3c. The area light of "Light Sources" (the raytrace widget on slide 2, light 2: a window of
  //     n × n stratified samples) at the widget's 384×288: for each n the widget's own request
  //     pair (a coarse frame of one ray per 8 × 8 pixels, then the full frame) is timed, and the
  //     full frame's RMSE is taken against 32 × 32 samples. The converged frame is the first whose
  //     RMSE is under one grey level (1/255); its time from the request to the full frame is the
  //     figure.
  const area = await page.evaluate(async ({ runs }) => {
    const engine = window.illum.engine;
    const base = (await engine.sanitize('raytrace-light-sources', {})).value;
    const W = 384;
    const H = 288;
    const at = (n, block) => {
      const scene = structuredClone(base.scene);
      scene.lights = [{ ...scene.lights[2], samples: n }];
      return { scene, options: { ...base.options, block } };
    };
    const reference = (await engine.render('bench', 'raytrace', at(32, 1), W, H)).pixels;
    const rmse = (a) => {
      let sum = 0;
      for (let i = 0; i < a.length; i += 4)
        for (let c = 0; c < 3; c++) {
          const d = (a[i + c] - reference[i + c]) / 255;
          sum += d * d;
        }
      return Math.sqrt(sum / ((a.length / 4) * 3));
    };
    const median = (v) => [...v].sort((x, y) => x - y)[Math.floor(v.length / 2)];
    const rows = [];
    for (const n of [1, 2, 3, 4, 6, 8, 12, 16]) {
      const first = [];
      const full = [];
      let error = 0;
      let shadow = 0;
      for (let k = 0; k < runs; k++) {
        const t0 = performance.now();
        await engine.render('bench', 'raytrace', at(n, 8), W, H);
        const t1 = performance.now();
        const r = await engine.render('bench', 'raytrace', at(n, 1), W, H);
        const t2 = performance.now();
        first.push(t1 - t0);
        full.push(t2 - t0);
        error = rmse(r.pixels);
        shadow = r.stats.work.shadow;
      }
      rows.push({ n, samples: n * n, first_frame_ms: median(first), converged_frame_ms: median(full), rmse: error, shadow_rays: shadow });
    }
    return rows;
  }, { runs: Math.max(3, Math.round(FRAMES / 24)) });
  const converged = area.find((r) => r.rmse < 1 / 255) ?? null;
  figures.area_light_light_sources_384x288 = { rows: area, threshold_rmse: 1 / 255, converged };
  for (const r of area) say(`area light ${r.n}×${r.n}: first frame ${r.first_frame_ms.toFixed(1)} ms, full frame ${r.converged_frame_ms.toFixed(1)} ms, RMSE ${r.rmse.toExponential(2)} against 32×32`);
  say(
    converged
      ? `area light, "Light Sources" 384×288: time to a converged frame (RMSE < 1/255 against 32×32 samples) ${converged.converged_frame_ms.toFixed(1)} ms at ${converged.n}×${converged.n} samples (first coarse frame ${converged.first_frame_ms.toFixed(1)} ms)`
      : 'area light, "Light Sources": no setting up to 16×16 came under 1/255',
  );
  }

  // 4. The shading-compare request (reference + flat, Gouraud, Phong with difference images).
  if (want('compare')) {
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
  }

  // 5. Ray casting: the Stanford bunny under the exact 512×512 primary rays of raydef.json, by
  //    the raycast scene (BVH) with one worker and with the pool's bands on every worker
  //    (frame = request → pixels back), in turns with three-mesh-bvh's raycastFirst on the same mesh
  //    (float32 positions) and the same rays (the definition's float64 formula), both faces.
  if (want('raycast')) {
  const raydef = data('raydef.json');
  const bunny = data('bunny.json');
  const cast = await page.evaluate(async ({ frames, base, raydef, bunny }) => {
    const engine = window.illum.engine;
    const [w, h] = [raydef.width, raydef.height];
    // The three are measured in turns, so that a change in the machine's load during the run
    // falls on all three alike instead of on whichever ran at that time. A turn is four rounds
    // of: a frame of ours with one worker, one with every worker, and a quarter of the peer's
    // frame (a quarter of the rays); the peer's frame of the turn is the sum of its quarters.
    // (With the peer's whole frame after four of ours each way, a turn took half a second, and
    // the machine's slow stretches often began or ended within one: ours could be measured
    // slow and the peer fast in the same turn, by up to 1.5×.) 15 turns by default (60 frames
    // of ours each way, 15 of the peer's): with 8, a slow stretch could move the peer's median
    // by a quarter.
    const one = { frame: [], core: [], bands_ms: [], band_ends: [] }, all = { frame: [], core: [], bands_ms: [], band_ends: [] };
    async function ours(into, bands, keep) {
      const t0 = performance.now();
      const last = await engine.render('bench-raycast', 'raycast', {}, w, h, { bands });
      if (keep) (into.frame.push(performance.now() - t0), into.core.push(last.coreMs), into.bands_ms.push(last.bandMs), into.band_ends.push(last.bandRows.map((b) => b[1])));
      Object.assign(into, { hits: last.stats.work.hits, tests: last.stats.work.tests, structure: last.stats.structure, bands: last.bands });
    }
    const peer = { frame: [], hits: 0, build_ms: null, error: null };
    let peerQuarter = null;
    try {
      const THREE = await import(`${base}three/three.module.js`);
      const { MeshBVH } = await import(`${base}three-mesh-bvh/index.module.js`);
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(bunny.positions), 3));
      geometry.setIndex(bunny.indices);
      const t0 = performance.now();
      const bvh = new MeshBVH(geometry);
      peer.build_ms = performance.now() - t0;
      // The directions by the definition's float64 formula, computed once (not timed).
      const c = raydef.camera;
      const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
      const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
      const norm = (a) => { const l = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); return [a[0] / l, a[1] / l, a[2] / l]; };
      const f = norm(sub(c.target, c.position)), r = norm(cross(f, c.up)), u = cross(r, f);
      const t = Math.tan((c.vfov_deg * Math.PI) / 180 / 2);
      const dirs = new Float64Array(w * h * 3);
      for (let row = 0; row < h; row++) {
        for (let col = 0; col < w; col++) {
          const sx = (2 * (col + 0.5) / w - 1) * t * (w / h), sy = (1 - 2 * (row + 0.5) / h) * t;
          const d = norm([0, 1, 2].map((i) => f[i] + sx * r[i] + sy * u[i]));
          dirs.set(d, 3 * (row * w + col));
        }
      }
      const ray = new THREE.Ray(new THREE.Vector3(...c.position), new THREE.Vector3());
      // Quarter `q` of the peer's frame (rays q·n/4 to (q+1)·n/4 in the definition's order):
      // its milliseconds and hits.
      peerQuarter = (q) => {
        let hits = 0;
        const [from, to] = [(q * w * h) / 4, ((q + 1) * w * h) / 4];
        const t1 = performance.now();
        for (let k = from; k < to; k++) {
          ray.origin.set(c.position[0], c.position[1], c.position[2]);
          ray.direction.set(dirs[3 * k], dirs[3 * k + 1], dirs[3 * k + 2]);
          if (bvh.raycastFirst(ray, THREE.DoubleSide)) hits++;
        }
        return [performance.now() - t1, hits];
      };
    } catch (e) {
      peer.error = String(e);
    }
    // The peer's quarter `q`: its milliseconds and hits, or `null` once the peer has failed.
    const quarter = (q) => {
      if (!peerQuarter) return null;
      try {
        return peerQuarter(q);
      } catch (e) {
        peer.error = String(e);
        peerQuarter = null;
        return null;
      }
    };
    async function turn(keep) {
      const [a, b] = [one.frame.length, all.frame.length];
      let [ms, hits] = [0, 0];
      for (let q = 0; q < 4; q++) {
        await ours(one, 1, keep);
        await ours(all, 'auto', keep);
        const r = quarter(q);
        if (r) (ms += r[0], hits += r[1]);
      }
      const peerMs = peerQuarter ? ms : null;
      if (peerQuarter) peer.hits = hits;
      if (keep && peerMs !== null) peer.frame.push(peerMs);
      return { one: one.frame.slice(a), all: all.frame.slice(b), oneCore: one.core.slice(a), allCore: all.core.slice(b), allBands: all.bands_ms.slice(b), allEnds: all.band_ends.slice(b), peer: keep ? peerMs : null };
    }
    // Warm-up: one turn, not kept.
    await turn(false);
    const turns = Math.max(3, Math.round(frames / 4));
    // Each turn's frames, for the ratio of ours to the peer's within a turn.
    const byTurn = [];
    for (let t = 0; t < turns; t++) byTurn.push(await turn(true));
    return { one, all, peer, byTurn, workers: engine.size };
  }, { frames: Math.max(10, Math.round(FRAMES / 2)), base, raydef, bunny });
  const rays = raydef.width * raydef.height;
  const rate = (o) => (o ? Math.round(rays / (o.median_ms / 1000)) : null);
  const best = (...o) => {
    const [a, b, p] = o.map((x) => (x ? Math.round(rays / (x.min_ms / 1000)) : null));
    const ratio = (x) => (x && p ? Math.round((x / p) * 100) / 100 : null);
    return { best_one_worker_rays_per_second: a, best_all_workers_rays_per_second: b, best_three_mesh_bvh_rays_per_second: p, best_ratio_one_worker: ratio(a), best_ratio_all_workers: ratio(b) };
  };
  // Ours against the peer turn by turn (the peer's frame over the median of ours in the same
  // turn, about half a second apart at most), then the median over the turns: a load that comes
  // and goes over seconds falls on both sides of each ratio.
  const paired = (turns) => {
    const med = (v) => [...v].sort((x, y) => x - y)[Math.floor(v.length / 2)];
    const ratios = (k) => turns.filter((t) => t.peer && t[k].length).map((t) => t.peer / med(t[k]));
    const r = (k) => (ratios(k).length ? Math.round(med(ratios(k)) * 100) / 100 : null);
    return { paired_ratio_one_worker: r('one'), paired_ratio_all_workers: r('all'), turns: turns.map((t) => ({ one_ms: t.one.map((x) => Math.round(x * 100) / 100), all_ms: t.all.map((x) => Math.round(x * 100) / 100), one_core_ms: t.oneCore.map((x) => Math.round(x * 100) / 100), all_core_ms: t.allCore.map((x) => Math.round(x * 100) / 100), all_band_ms: t.allBands.map((f) => f.map((x) => Math.round(x * 10) / 10)), all_band_ends: t.allEnds, peer_ms: t.peer && Math.round(t.peer * 10) / 10 })) };
  };
  const [one, all, peerCast] = [summary(cast.one.frame), summary(cast.all.frame), summary(cast.peer.frame)];
  figures.raycast = {
    rays,
    hits: cast.one.hits,
    one_worker_rays_per_second: rate(one),
    all_workers_rays_per_second: rate(all),
    workers: cast.workers,
    three_mesh_bvh_rays_per_second: rate(peerCast),
    structure: cast.one.structure,
    tests_per_ray: Math.round((cast.one.tests / rays) * 1000) / 1000,
    one_worker_frame: one,
    one_worker_core_rays_per_second: rate(summary(cast.one.core)),
    all_workers_frame: all,
    all_workers_bands: cast.all.bands,
    three_mesh_bvh_frame: peerCast,
    three_mesh_bvh_hits: cast.peer.hits,
    three_mesh_bvh_build_ms: cast.peer.build_ms,
    ratio_one_worker: rate(one) && rate(peerCast) ? Math.round((rate(one) / rate(peerCast)) * 100) / 100 : null,
    ratio_all_workers: rate(all) && rate(peerCast) ? Math.round((rate(all) / rate(peerCast)) * 100) / 100 : null,
    // On a shared machine the median carries other processes' load: the best frames too.
    ...best(one, all, peerCast),
    ...paired(cast.byTurn),
  };
  const m = (v) => (v ? (v / 1e6).toFixed(2) : '—');
  say(`ray casting the bunny, ${rays} rays of raydef.json (${cast.one.hits} hits, ${cast.one.structure}): one worker ${m(rate(one))} Mrays/s (${fmt(one)} frames), ` +
    `${cast.workers} workers in ${cast.all.bands} bands ${m(rate(all))} Mrays/s (${fmt(all)} frames)`);
  say(
    cast.peer.error
      ? `three-mesh-bvh: could not run (${cast.peer.error})`
      : `three-mesh-bvh raycastFirst, same mesh and rays (${cast.peer.hits} hits): ${m(rate(peerCast))} Mrays/s (${fmt(peerCast)} frames) → ours/peer = ` +
          `${figures.raycast.ratio_one_worker}× with one worker, ${figures.raycast.ratio_all_workers}× with ${cast.workers}` +
          ` (best frames: ${figures.raycast.best_ratio_one_worker}× and ${figures.raycast.best_ratio_all_workers}×)`,
  );
  }

  // 5b. Ray tracing: the raytrace widget's scene (mirror and glass spheres over a checkered
  //     plane, three lights, depth limit 5) at 512×512, as the widget renders it: the coarse
  //     frame (one ray per 8×8 pixels), then the full frame in bands over the pool. Time from the
  //     request to the full frame; rays per second count every kind the stats list (primary,
  //     shadow feelers, reflected, refracted) over the full frame's own time.
  if (want('raytrace')) {
  const rt = await openPage('#/36');
  await rt.waitForFunction(() => document.querySelector('[data-widget=raytrace]')?.getAttribute('data-ready') === 'true');
  const traced = await rt.evaluate(async ({ runs }) => {
    const engine = window.illum.engine;
    const base = (await engine.sanitize('raytrace', {})).value;
    const g = Object.assign(document.createElement('canvas'), { width: 512, height: 512 }).getContext('2d');
    const out = { first_full: [], coarse: [], full: [], rate: [], rays: null, bands: 0 };
    for (let i = 0; i < runs + 1; i++) {
      const t0 = performance.now();
      const coarse = await engine.render('bench-raytrace', 'raytrace', { ...base, options: { ...base.options, block: 8 } }, 512, 512);
      g.putImageData(new ImageData(coarse.images[0].pixels, 512, 512), 0, 0);
      const t1 = performance.now();
      const full = await engine.render('bench-raytrace', 'raytrace', { ...base, options: { ...base.options, block: 1 } }, 512, 512);
      g.putImageData(new ImageData(full.images[0].pixels, 512, 512), 0, 0);
      const t2 = performance.now();
      const w = full.stats.work;
      const rays = w.primary + w.shadow + w.reflection + w.refraction;
      // The first run warms the session's geometry cache in every worker: not counted.
      if (i === 0) continue;
      out.first_full.push(t2 - t0);
      out.coarse.push(t1 - t0);
      out.full.push(t2 - t1);
      out.rate.push(rays / ((t2 - t1) / 1000));
      out.rays = { primary: w.primary, shadow: w.shadow, reflection: w.reflection, refraction: w.refraction, total: rays };
      out.bands = full.bands;
    }
    return { ...out, workers: engine.size };
  }, { runs: Number(process.env.BENCH_RAYTRACE_RUNS ?? 7) });
  await rt.close();
  const med = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  figures.raytrace = {
    width: 512,
    height: 512,
    time_to_first_full_frame: summary(traced.first_full),
    coarse_frame: summary(traced.coarse),
    full_frame: summary(traced.full),
    rays_per_second_median: Math.round(med(traced.rate)),
    rays_per_second_best: Math.round(Math.max(...traced.rate)),
    rays: traced.rays,
    workers: traced.workers,
    bands: traced.bands,
  };
  const r = traced.rays;
  say(
    `ray tracing (raytrace, spheres scene) 512×512, ${traced.workers} workers in ${traced.bands} bands: first full frame ${fmt(figures.raytrace.time_to_first_full_frame)} runs ` +
      `(coarse 8×8 ${figures.raytrace.coarse_frame?.median_ms.toFixed(1)} ms, full ${figures.raytrace.full_frame?.median_ms.toFixed(1)} ms median); ` +
      `${r.total.toLocaleString('en')} rays (${r.primary} primary, ${r.shadow} shadow, ${r.reflection} reflected, ${r.refraction} refracted): ` +
      `${(figures.raytrace.rays_per_second_median / 1e6).toFixed(2)} Mrays/s median, ${(figures.raytrace.rays_per_second_best / 1e6).toFixed(2)} best`,
  );
  }

  // 5. Radiosity: the Cornell box at 1,029 and 4,116 elements (subdivisions 7 and 14 of its 21
  //    patches), solved in one worker as the radiosity widgets solve it (the stepped solve, the
  //    matrix kept for every solver of one geometry): form-factor and solve times per solver,
  //    and progressive refinement to 1 % relative error against the direct solution.
  if (want('radiosity')) {
  await page.goto(`${base}#/1`);
  await page.waitForFunction(() => window.illum?.engine);
  figures.radiosity_cornell = await page.evaluate(async () => {
    const engine = window.illum.engine;
    const affinity = 'bench-radiosity';
    const solve = async (problem) => {
      const t0 = performance.now();
      const p = await engine.stepped('bench-radiosity', 'radiosity-solve', { solve: problem, budget_ms: 500 }, affinity);
      return { ...p.summary, wall_s: (performance.now() - t0) / 1e3 };
    };
    const r3 = (v) => Math.round(v * 1000) / 1000;
    const out = {};
    for (const subdivide of [7, 14]) {
      const level = { elements: 0, form_factors_s: {}, solve_s: {}, iterations: {} };
      const solvers = ['gauss-seidel', 'jacobi', 'progressive', ...(subdivide <= 7 ? ['direct'] : [])];
      for (const solver of solvers) {
        const s = await solve({ subdivide, solver });
        level.elements = s.elements;
        if (!s.form_factors_reused) level.form_factors_s.analytic = r3(s.form_factor_seconds);
        level.solve_s[solver] = r3(s.solve_seconds);
        level.iterations[solver] = s.iterations;
      }
      if (subdivide <= 7) {
        const h = await solve({ subdivide, solver: 'gauss-seidel', form_factors: 'hemicube', resolution: 32 });
        level.form_factors_s.hemicube_32 = r3(h.form_factor_seconds);
      }
      // Shooting with hemicube rows on demand: no matrix, every row computed when its patch shoots.
      const p = await solve({ subdivide, solver: 'progressive', form_factors: 'hemicube', resolution: 32 });
      level.solve_s['progressive-hemicube-on-demand'] = r3(p.solve_seconds);
      level.iterations['progressive-hemicube-on-demand'] = p.iterations;
      level.rows_computed = p.rows_used;
      const st = await solve({ subdivide, solver: 'stochastic' });
      level.solve_s.stochastic = r3(st.solve_seconds);
      level.iterations.stochastic = st.iterations;
      out[String(level.elements)] = level;
    }
    const hier = await solve({ solver: 'hierarchical' });
    out.hierarchical = { leaves: hier.elements, links: hier.links, solve_s: r3(hier.solve_seconds), iterations: hier.iterations };
    // Progressive refinement to 1 % at 1,029 elements: from the precomputed matrix (the solve
    // alone) and with hemicube rows on demand (everything from the scene).
    const toOnePercent = async (problem) => {
      const t = await engine.trace('bench-radiosity', 'radiosity-steps', problem, affinity);
      const hit = t.curve.find((p) => p.iterations > 0 && p.error <= 0.01);
      return hit ? { seconds: r3(hit.seconds - t.offset_seconds), shots: hit.iterations, error: hit.error } : { seconds: null, shots: null, plateau: t.curve[t.curve.length - 1].error };
    };
    out.progressive_to_1_percent_1029 = {
      from_matrix: await toOnePercent({ subdivide: 7, solver: 'progressive' }),
      hemicube_rows_on_demand: await toOnePercent({ subdivide: 7, solver: 'progressive', form_factors: 'hemicube', resolution: 32 }),
      goal_s: 1,
    };
    return out;
  });
  for (const [k, v] of Object.entries(figures.radiosity_cornell)) {
    if (!('solve_s' in v) || !('form_factors_s' in v)) continue;
    const solves = Object.entries(v.solve_s).map(([s, t]) => `${s} ${t} s (${v.iterations[s]} it.)`).join(', ');
    const ff = Object.entries(v.form_factors_s).map(([m, t]) => `${m} ${t} s`).join(', ');
    say(`radiosity, Cornell box ${k} elements: form factors ${ff}; solves ${solves}`);
  }
  const h = figures.radiosity_cornell.hierarchical;
  say(`radiosity, hierarchical (ε = 0.02): ${h.leaves} leaves, ${h.links} links, ${h.solve_s} s`);
  const pr = figures.radiosity_cornell.progressive_to_1_percent_1029;
  const fmt1 = (x) => (x.seconds === null ? `not reached (plateau ${x.plateau})` : `${x.seconds} s, ${x.shots} shots`);
  say(`radiosity, progressive refinement to 1 % at 1,029 elements: from the matrix ${fmt1(pr.from_matrix)}; with hemicube rows on demand ${fmt1(pr.hemicube_rows_on_demand)} (goal ≤ 1 s)`);
  }

  // Memory: 10,000 random parameter changes across the widgets of a slide; the JS heap after a
  // collection and the workers' wasm memory, after a warm-up and at the end, and where the wasm
  // memory levels off.
  figures.memory = {};
  for (const n of !want('memory') ? [] : (process.env.BENCH_MEMORY_SLIDES ?? '10,28').split(',').map(Number)) {
    const p = await openPage(`#/${n}`);
    const m = await memoryStress(p, { count: Number(process.env.BENCH_MEMORY_CHANGES ?? 10_000) });
    await p.close();
    figures.memory[`slide_${n}`] = m;
    const mb = (b) => (b / 1048576).toFixed(2);
    say(
      `memory, slide #/${n}, ${m.changes} random changes: JS heap ${mb(m.js_heap_bytes_before)} → ${mb(m.js_heap_bytes_after)} MiB ` +
        `(${m.js_heap_growth_pct >= 0 ? '+' : ''}${m.js_heap_growth_pct}%), wasm ${mb(m.wasm_bytes_before)} → ${mb(m.wasm_bytes_after)} MiB (+${m.wasm_growth_pct}%), ` +
        (m.wasm_levelled ? `levelled at ${mb(m.wasm_ceiling_bytes)} MiB after ${m.wasm_extra_changes} more` : `still growing after ${m.wasm_extra_changes} more (${mb(m.wasm_ceiling_bytes)} MiB)`),
    );
  }
} finally {
  await browser.close();
  server.kill();
}
if (JSON_OUT) console.log(JSON.stringify(figures));
