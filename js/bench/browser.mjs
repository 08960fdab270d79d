// The shading benchmark in headless chromium (puppeteer-core), and the package's size:
//   node bench/browser.mjs [rounds]        (after `bash build.sh`; CHROMIUM overrides /usr/bin/chromium)
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import puppeteer from 'puppeteer-core';
import { serve } from '../demo/server.mjs';
import { table } from './bench.js';

const wasm = readFileSync(new URL('../pkg/phong_bg.wasm', import.meta.url));
const glue = readFileSync(new URL('../pkg/phong.js', import.meta.url));
console.log(`pkg/phong_bg.wasm: ${wasm.length} bytes (${gzipSync(wasm, { level: 9 }).length} gzipped); ` +
  `pkg/phong.js: ${glue.length} bytes (${gzipSync(glue, { level: 9 }).length} gzipped)`);

const rounds = Number(process.argv[2] ?? 30);
const { server, url } = await serve(0);
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu'],
});
try {
  const page = await browser.newPage();
  console.log(await browser.version());
  await page.goto(`${url}/bench/?rounds=${rounds}`);
  await page.waitForFunction(() => window.benchResult, { timeout: 600000 });
  console.log(table(await page.evaluate(() => window.benchResult)));
} finally {
  await browser.close();
  server.close();
}
