// Opens a page that tween_cli -o anim.html wrote in headless Chromium
// (Debian's, through npm's playwright-core: no browser download) from
// file://, runs a list of steps through the page's test hook
// (window.posetween) and its controls, and prints what it saw as JSON.
//   node probe.js PAGE.html STEPS.json [HASH]   (STEPS: [{"do": "setT", "t": 0.5}, ...];
//   HASH: the page's #fragment, e.g. environment)
// Steps: setT {t, positions?, matrices?}, setFrame {frame, ...}, state,
// clickKey {index}, clickPlay, slider {x}, hover {node}, press {key},
// wait {ms}, pixels {w, h}, environment, frames {index?, call?, arg?} (first: a page of iframes),
// screenshot {path} (the canvas alone), fps {ms}.
// PROBE_INIT (environment): script run in the page before its own.
// Every request beyond the page itself (requests; blob: and data: URLs,
// which stay in the page's memory, apart as memoryRequests), every console
// error and page error is reported (the page must make none).
'use strict';
const fs = require('fs');
const path = require('path');
const { chromium } = require(path.join(__dirname, '../../viewer/node_modules/playwright-core'));

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const ARGS = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  '--no-sandbox', '--disable-dev-shm-usage'];

async function snapshot(page, step) {
  const out = {};
  if (step.positions) out.positions = await page.evaluate(() => window.posetween.worldPositions());
  if (step.matrices) {
    out.matrices = await page.evaluate(() => window.posetween.nodeNames().map((_, i) => window.posetween.nodeMatrix(i)));
  }
  Object.assign(out, await page.evaluate(() => ({ t: window.posetween.t(), frame: window.posetween.frame(),
    playing: window.posetween.playing() })));
  return out;
}

async function run(step, page) {
  switch (step.do) {
    case 'setT': await page.evaluate((t) => window.posetween.setT(t), step.t); return snapshot(page, step);
    case 'setFrame': await page.evaluate((k) => window.posetween.setFrame(k), step.frame); return snapshot(page, step);
    case 'state': return snapshot(page, step);
    case 'clickKey': await page.locator('.pt-key').nth(step.index).click(); return snapshot(page, step);
    case 'clickPlay': await page.locator('#pt-play').click(); return snapshot(page, step);
    case 'slider': {  // a click on the slider's track at fraction x of its width
      const box = await page.locator('#pt-t').boundingBox();
      await page.mouse.click(box.x + 7 + (box.width - 14) * step.x, box.y + box.height / 2);
      return snapshot(page, step);
    }
    case 'hover': {  // the pointer over node `node`; what the tip then says
      const [x, y] = await page.evaluate((n) => window.posetween.screenOf(n), step.node);
      await page.mouse.move(x, y);
      await page.waitForTimeout(200);
      return { tip: await page.evaluate(() => { const t = document.getElementById('pt-tip'); return t.hidden ? null : t.textContent; }) };
    }
    case 'frames': {  // a page of iframes (a notebook of posetween.view outputs): each one's state,
      // after calling window.posetween[step.call](step.arg) in frame step.index (if given)
      const frames = page.frames().filter((f) => f !== page.mainFrame());
      const states = [];
      for (const f of frames) await f.waitForFunction(() => window.posetween && window.posetween.ready, null, { timeout: 120000 });
      if (step.call) await frames[step.index].evaluate(([c, a]) => window.posetween[c](a), [step.call, step.arg]);
      for (const f of frames) {
        states.push(await f.evaluate(() => ({ t: window.posetween.t(), job: window.posetween.job,
          errors: window.posetween.errors, title: document.title })));
      }
      return { frames: states };
    }
    case 'press': await page.keyboard.press(step.key); return snapshot(page, step);
    case 'wait': await page.waitForTimeout(step.ms); return snapshot(page, step);
    case 'pixels': return { pixels: await page.evaluate(([w, h]) => window.posetween.pixels(w, h), [step.w, step.h]) };
    case 'environment':  // the deferred neutral environment in place (pages without lights of their own)
      await page.waitForFunction(() => window.posetween.environmentReady !== false, null, { timeout: 120000 });
      return snapshot(page, step);
    case 'screenshot':
      await page.evaluate(() => window.posetween.pixels(1, 1, true));  // rendered now
      await page.screenshot({ path: step.path, fullPage: false });
      return { path: step.path };
    case 'fps': return { fps: await page.evaluate((ms) => window.posetween.measureFps(ms), step.ms) };
    case 'timeFrames': return await page.evaluate((n) => window.posetween.timeFrames(n), step.count);
    case 'info': return await page.evaluate(() => ({ job: window.posetween.job, names: window.posetween.nodeNames(),
      bounds: window.posetween.bounds(), lights: window.posetween.lights, instanced: window.posetween.instanced(), keyMarks: document.querySelectorAll('.pt-key').length,
      readout: document.getElementById('pt-readout').textContent }));
    default: throw new Error('probe.js: unknown step ' + JSON.stringify(step));
  }
}

async function main() {
  const [pagePath, stepsPath, hash] = process.argv.slice(2);
  const steps = JSON.parse(fs.readFileSync(stepsPath, 'utf8'));
  const url = 'file://' + path.resolve(pagePath) + (hash ? '#' + hash : '');
  const report = { requests: [], memoryRequests: [], consoleErrors: [], pageErrors: [], results: [] };
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS, headless: true });
  try {
    const page = await browser.newPage({ viewport: { width: 960, height: 640 } });
    if (process.env.PROBE_INIT) await page.addInitScript(process.env.PROBE_INIT);  // before the page's own scripts
    page.on('request', (r) => {
      if (/^(blob|data):/.test(r.url())) report.memoryRequests.push(r.url().slice(0, 64));
      else if (r.url() !== url && r.url() !== url.split('#')[0]) report.requests.push(r.url());
    });
    page.on('console', (m) => { if (m.type() === 'error') report.consoleErrors.push(m.text()); });
    page.on('pageerror', (e) => report.pageErrors.push(String(e)));
    const t0 = Date.now();
    await page.goto(url, { waitUntil: 'domcontentloaded', timeout: 120000 });
    if (steps.length > 0 && steps[0].do === 'frames') {  // a host page: the hooks are in its iframes
      report.hookErrors = [];
    } else {
      await page.waitForFunction(() => window.posetween && (window.posetween.ready || window.posetween.errors.length > 0),
        null, { timeout: 120000, polling: 50 });
      report.readyMs = Date.now() - t0;
      report.firstFrameMs = await page.evaluate(() => window.posetween.firstFrameMs);
      report.hookErrors = await page.evaluate(() => window.posetween.errors);
    }
    if (report.hookErrors.length === 0) for (const s of steps) report.results.push(await run(s, page));
  } finally {
    await browser.close();
  }
  process.stdout.write(JSON.stringify(report));
}

main().catch((e) => { process.stderr.write('probe.js: ' + (e && e.stack ? e.stack : e) + '\n'); process.exit(1); });
