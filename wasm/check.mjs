// The wasm half of the harness: loads the module with WebAssembly.instantiate on the file's
// bytes, evaluates every case of the table written by `cargo run --bin cases`, and compares the
// f32 result's bits with the native one. NaN matches any NaN (payloads may differ); otherwise
// the two must be within max_ulps units in the last place (default 0: bit-exact, which phong
// promises since it uses no FMA contraction and no target-specific math).
//
// Usage: node check.mjs <module.wasm> <cases.json> [max_ulps=0]   (plain node >= 18, no npm)
import { readFile } from 'node:fs/promises';

const [wasmPath, casesPath, maxUlpsArg] = process.argv.slice(2);
if (!wasmPath || !casesPath) {
  console.error('usage: node check.mjs <module.wasm> <cases.json> [max_ulps]');
  process.exit(2);
}
const maxUlps = Number(maxUlpsArg ?? 0);

const { instance } = await WebAssembly.instantiate(await readFile(wasmPath), {});
const cases = JSON.parse(await readFile(casesPath, 'utf8'));

const buf = new DataView(new ArrayBuffer(4));
const f32FromBits = (b) => { buf.setUint32(0, b >>> 0); return buf.getFloat32(0); };
const bitsOfF32 = (x) => { buf.setFloat32(0, x); return buf.getUint32(0); };
// Map f32 bits onto a monotonic integer line (+0 and -0 both at 0x80000000) so the ULP
// distance is a subtraction.
const ordered = (b) => (b & 0x80000000 ? 0x80000000 - (b & 0x7fffffff) : b + 0x80000000);
const isNanBits = (b) => (b & 0x7f800000) === 0x7f800000 && (b & 0x007fffff) !== 0;

let passed = 0, failed = 0, printed = 0;
const perFn = new Map();
for (const c of cases) {
  const f = instance.exports[c.fn];
  const count = perFn.get(c.fn) ?? { passed: 0, failed: 0 };
  perFn.set(c.fn, count);
  let ok = false, got = NaN, gotBits = 0;
  if (typeof f === 'function') {
    // Arguments go in from their exact bit patterns: an f32 widened to a JS number converts
    // back to the same f32 at the call boundary.
    const args = c.args.map(f32FromBits);
    if (c.i !== undefined) args.push(c.i);
    got = f(...args);
    gotBits = bitsOfF32(Math.fround(got));
    const exp = c.expected >>> 0;
    ok = isNanBits(exp) ? Number.isNaN(got)
       : !Number.isNaN(got) && Math.abs(ordered(gotBits) - ordered(exp)) <= maxUlps;
  }
  if (ok) { passed++; count.passed++; continue; }
  failed++; count.failed++;
  if (printed++ < 40) {
    const args = c.args.map(f32FromBits).join(', ');
    console.log(`FAIL ${c.fn}(${args})${c.i !== undefined ? `[${c.i}]` : ''}: ` +
      (typeof f !== 'function' ? 'missing export' :
       `wasm ${got} (0x${gotBits.toString(16)}), native ${f32FromBits(c.expected)} (0x${(c.expected >>> 0).toString(16)})`));
  }
}
for (const [name, c] of perFn) console.log(`  ${name}: ${c.passed} passed, ${c.failed} failed`);
console.log(`${passed} passed, ${failed} failed (max ${maxUlps} ulps)`);
process.exit(failed === 0 && passed > 0 ? 0 : 1);
