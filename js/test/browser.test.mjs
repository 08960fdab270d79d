// The demo page in a real headless browser (Debian's chromium, driven by puppeteer-core): it
// loads without console errors, its controls work, and its pixels match the native render of
// the same picture (`cargo run --release --bin cases`) within rounding. Writes a screenshot to
// target/js-cases/demo.png.
//
// Without /usr/bin/chromium (or $CHROMIUM) the test is skipped, unless PHONG_REQUIRE_BROWSER=1
// (set by CI), where it fails.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { serve } from '../demo/server.mjs';
import { casesDir, loadJson } from './support.mjs';

const chromium = process.env.CHROMIUM ?? '/usr/bin/chromium';
const present = existsSync(chromium);
const required = process.env.PHONG_REQUIRE_BROWSER === '1';

/** The largest difference of any channel, and how many channels differ at all. */
function compare(rgba, rgb) {
  let max = 0, differ = 0;
  for (let p = 0; p < rgb.length / 3; p++) {
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(rgba[4 * p + c] - rgb[3 * p + c]);
      if (d > 0) differ++;
      if (d > max) max = d;
    }
  }
  return { max, differ };
}

test('the demo page renders the native picture in chromium', { skip: !present && !required && `no ${chromium}` }, async () => {
  assert.ok(present, `${chromium} is missing`);
  const { default: puppeteer } = await import('puppeteer-core');
  const { server, url } = await serve(0);
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    // Running as root (CI) needs --no-sandbox; the page is our own, from 127.0.0.1.
    args: ['--no-sandbox', '--disable-gpu', '--force-color-profile=srgb'],
  });
  try {
    const page = await browser.newPage();
    const problems = [];
    page.on('console', (m) => { if (['error', 'warn', 'warning', 'assert'].includes(m.type())) problems.push(`console.${m.type()}: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
    page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
    await page.setViewport({ width: 760, height: 620 });
    await page.goto(`${url}/demo/`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.phongDemo?.renders > 0, { timeout: 30000 });

    const models = await page.$$eval('#model option', (os) => os.map((o) => o.value));
    const tiers = await page.$$eval('#tier option', (os) => os.map((o) => o.value));
    assert.deepEqual(models, ['phong', 'blinn-phong']);
    assert.ok(tiers.includes('faithful') && tiers.includes('exact') && tiers.includes('fast'));

    const renders = loadJson('renders.json');
    assert.ok(renders.length >= models.length * tiers.length);
    let worst = 0;
    for (const r of renders) {
      // Through the controls, as a user would.
      await page.select('#model', r.model);
      await page.select('#tier', r.tier);
      await page.$eval('#exponent', (e, v) => { e.value = String(v); e.dispatchEvent(new Event('change')); }, r.exponent);
      const got = await page.$eval('#canvas', (c) => {
        // Read back through a copy made for reading, so the page's canvas is only drawn to.
        const copy = document.createElement('canvas');
        [copy.width, copy.height] = [c.width, c.height];
        const x = copy.getContext('2d', { willReadFrequently: true });
        x.drawImage(c, 0, 0);
        const d = x.getImageData(0, 0, c.width, c.height);
        return { width: d.width, height: d.height, rgba: Array.from(d.data) };
      });
      assert.equal(got.width, r.width);
      assert.equal(got.height, r.height);
      const native = readFileSync(new URL(r.file, casesDir));
      const { max, differ } = compare(got.rgba, native);
      worst = Math.max(worst, max);
      assert.ok(max <= 1, `${r.file}: ${differ} channels differ, by up to ${max}`);
      const status = await page.$eval('#status', (e) => e.textContent);
      assert.match(status, new RegExp(`^${r.model}, ${r.tier}, α = ${r.exponent}: `));
      // The exponent controls are off exactly for the tiers that ignore the exponent.
      assert.equal(await page.$eval('#exponent', (e) => e.disabled), r.tier.startsWith('integer-'), r.tier);
    }
    console.log(`# ${renders.length} settings, largest pixel difference from the native render: ${worst}`);

    // A refused exponent is shown on the page, and the page stays usable.
    await page.$eval('#exponent', (e) => { e.value = '-1'; e.dispatchEvent(new Event('change')); });
    assert.equal(await page.$eval('#status', (e) => e.textContent), 'specular exponent is -1, but must be at least 0');
    await page.$eval('#exponent', (e) => { e.value = '100'; e.dispatchEvent(new Event('change')); });
    await page.select('#model', 'blinn-phong');
    await page.select('#tier', 'fast');
    await page.screenshot({ path: fileURLToPath(new URL('demo.png', casesDir)) });
    assert.deepEqual(problems, []);
  } finally {
    await browser.close();
    server.close();
  }
});
