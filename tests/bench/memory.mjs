// Memory under many parameter changes: random moves of every control of a slide's widgets (range
// sliders, selects, checkboxes and number fields; the tabs switched now and then), with the JS
// heap (after a forced garbage collection) and each worker's wasm memory measured after a warm-up
// and again at the end. Shared by `npm run bench`, which reports the figures, and the Playwright
// suite, which bounds them.

/** The heap in use after a full collection, in bytes (through the DevTools protocol). */
async function heapUsed(page) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  await cdp.detach();
  return usedSize;
}

/** Waits until every widget is ready and then `quietMs` more, for the replies on their way (an
 * animated widget never stops asking, so the engine's quiet is not waited for). */
async function settle(page, quietMs = 800) {
  await page.waitForFunction(() => [...document.querySelectorAll('[data-widget]')].every((r) => r.getAttribute('data-ready') === 'true'), null, {
    polling: 100,
    timeout: 120_000,
  });
  await page.waitForTimeout(quietMs);
}

/** `count` random changes (seeded, so runs are alike) in the page's widgets. */
async function changes(page, count, seed) {
  await page.evaluate(
    async ({ count, seed }) => {
      let s = seed >>> 0;
      const rnd = () => {
        s = (s + 0x6d2b79f5) >>> 0;
        let t = s;
        t = Math.imul(t ^ (t >>> 15), t | 1);
        t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
        return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
      };
      const shown = (el) => el.offsetParent !== null;
      for (let i = 0; i < count; i++) {
        if (i % 500 === 499) {
          const tabs = [...document.querySelectorAll('.widget-tab')];
          if (tabs.length) tabs[Math.floor(rnd() * tabs.length)].click();
        }
        const inputs = [...document.querySelectorAll('[data-widget] input, [data-widget] select')].filter(shown);
        if (!inputs.length) break;
        const el = inputs[Math.floor(rnd() * inputs.length)];
        if (el.tagName === 'SELECT') {
          el.selectedIndex = Math.floor(rnd() * el.options.length);
          el.dispatchEvent(new Event('change', { bubbles: true }));
        } else if (el.type === 'checkbox') {
          el.checked = !el.checked;
          el.dispatchEvent(new Event('change', { bubbles: true }));
        } else {
          const lo = Number(el.min || 0), hi = Number(el.max || 1), step = Number(el.step) || (hi - lo) / 100;
          el.value = String(lo + Math.round((rnd() * (hi - lo)) / step) * step);
          el.dispatchEvent(new Event('input', { bubbles: true }));
        }
        // Now and then a frame, as a user's drag gives the page: requests start, most are replaced.
        if (i % 20 === 19) await new Promise((r) => setTimeout(r, 4));
      }
    },
    { count, seed },
  );
}

/** Runs the stress on the slide open in `page`: figures in bytes and the growth in percent.
 *
 * The session caches keep a bounded number of built meshes whose sizes depend on the parameters,
 * so a worker's wasm memory (which never shrinks) can rise to a new high-water mark when large
 * settings happen to come together. A leak keeps growing, a high-water mark levels off: after
 * the measured run, further runs of `phase` changes follow (at most `maxPhases`) until one of
 * them grows the wasm memory by nothing; `wasm_levelled` says whether that happened and
 * `wasm_ceiling_bytes` is where it stopped. */
export async function memoryStress(page, { count = 10_000, warmup = 1_000, seed = 7, phase = 5_000, maxPhases = 6 } = {}) {
  await settle(page);
  await changes(page, warmup, seed);
  await settle(page);
  const wasm = async () => (await page.evaluate(() => window.illum.engine.wasmMemory())).reduce((a, b) => a + b, 0);
  const heap0 = await heapUsed(page);
  const wasm0 = await wasm();
  await changes(page, count, seed + 1);
  await settle(page);
  const heap1 = await heapUsed(page);
  const wasm1 = await wasm();
  let levelled = wasm1 === wasm0;
  let last = wasm1;
  let extra = 0;
  for (let i = 0; !levelled && i < maxPhases; i++) {
    await changes(page, phase, seed + 2 + i);
    await settle(page);
    extra += phase;
    const w = await wasm();
    levelled = w === last;
    last = w;
  }
  const pct = (a, b) => Math.round(((b - a) / a) * 1000) / 10;
  return {
    changes: count,
    js_heap_bytes_before: heap0,
    js_heap_bytes_after: heap1,
    js_heap_growth_pct: pct(heap0, heap1),
    wasm_bytes_before: wasm0,
    wasm_bytes_after: wasm1,
    wasm_growth_pct: wasm0 > 0 ? pct(wasm0, wasm1) : null,
    wasm_levelled: levelled,
    wasm_extra_changes: extra,
    wasm_ceiling_bytes: last,
    wasm_ceiling_growth_pct: wasm0 > 0 ? pct(wasm0, last) : null,
  };
}
