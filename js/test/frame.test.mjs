// The zero-copy path: a Frame's buffers live in the module's memory, the caller fills and reads
// Float32Array views of them, and Shader.shadeFrame shades them in place. Its colours must be
// the native crate's bits (the shared buffer cases), and a view made stale by the memory's
// growth must never pass silently.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as phong from '../node.js';
import { loadJson, f32s, bitsOf, scene } from './support.mjs';

const cases = loadJson('cases.json');

test('shadeFrame is bit-equal to the native crate on the shared buffer cases', () => {
  assert.ok(cases.buffers.length > 0);
  let withPoints = 0;
  for (const c of cases.buffers) {
    const s = scene(phong, c);
    const normals = f32s(c.normals), positions = f32s(c.positions);
    const pixels = normals.length / 3;
    const frame = new phong.Frame(pixels, true);
    assert.equal(frame.pixels, pixels);
    assert.ok(frame.hasPositions);
    // Every view read after the last call that could allocate (the frame's construction).
    const [n, p, out] = [frame.normals, frame.positions, frame.colours];
    assert.ok(n instanceof Float32Array && p instanceof Float32Array && out instanceof Float32Array);
    assert.equal(n.length, 3 * pixels);
    assert.equal(out.length, 3 * pixels);
    assert.ok(out.every((x) => x === 0));
    n.set(normals);
    p.set(positions);
    s.shader.shadeFrame(s.material, s.lights, s.view, frame);
    assert.deepEqual(bitsOf(frame.colours), c.expected.map((b) => b >>> 0), `${c.model}/${c.tier}`);
    // The view read before the call shows the same memory.
    assert.deepEqual(bitsOf(out), bitsOf(frame.colours));
    withPoints += s.lights.length > 0 && c.point.length > 0 ? 1 : 0;
    frame.free();
  }
  assert.ok(withPoints > 0, 'some buffer cases have point lights');
});

test('a frame without positions: directional lights shade it, point lights are refused', () => {
  const m = new phong.Material([0.1, 0.1, 0.1], [0.5, 0.5, 0.5], [0.5, 0.5, 0.5], 10);
  const lights = new phong.Lights();
  lights.addDirectional(new phong.DirectionalLight([1, 1, 1], [1, 1, 1], [1, 1, 1], [0, 1, 1]));
  const shader = new phong.Shader('phong', 'fast');
  const normals = new Float32Array([0, 0, 1, 0, 0.6, 0.8, 1, 0, 0]);
  const frame = new phong.Frame(3);
  assert.equal(frame.hasPositions, false);
  assert.throws(() => frame.positions, /made without positions/);
  frame.normals.set(normals);
  shader.shadeFrame(m, lights, [0, 0, 2], frame);
  assert.deepEqual(bitsOf(frame.colours), bitsOf(shader.shade(m, lights, [0, 0, 2], normals)));
  // The view is read element by element: any array-like of three numbers.
  shader.shadeFrame(m, lights, { length: 3, 0: 0, 1: 0, 2: 2 }, frame);
  assert.deepEqual(bitsOf(frame.colours), bitsOf(shader.shade(m, lights, [0, 0, 2], normals)));
  assert.throws(() => shader.shadeFrame(m, lights, [0, 0], frame), /view needs 3 numbers, got 2/);
  assert.throws(() => shader.shadeFrame(m, lights, [0, 0, 0], frame), /zero vector/);
  lights.addPoint(new phong.PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 3]));
  assert.throws(() => shader.shadeFrame(m, lights, [0, 0, 1], frame), /positions/);
  const empty = new phong.Frame(0);
  assert.equal(empty.normals.length, 0);
  shader.shadeFrame(m, new phong.Lights(), [0, 0, 1], empty);
});

test('a view made stale by the memory\'s growth is refused, not shaded silently', () => {
  const m = new phong.Material([0.1, 0.1, 0.1], [0.5, 0.5, 0.5], [0.5, 0.5, 0.5], 10);
  const lights = new phong.Lights();
  lights.addPoint(new phong.PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 3]));
  const shader = new phong.Shader('blinn-phong', 'faithful');
  const frame = new phong.Frame(2, true);
  const n = frame.normals;
  const p = frame.positions;
  n.set([0, 0, 1, 0, 0.6, 0.8]);
  shader.shadeFrame(m, lights, [0, 0, 1], frame);
  const before = bitsOf(frame.colours);
  // Grow the memory: frames of 1 M pixels (36 MB each with positions) do not fit in it.
  const big = [new phong.Frame(1 << 20, true), new phong.Frame(1 << 20, true)];
  assert.equal(n.length, 0, 'the old view is detached');
  n[0] = 1; // ignored by the detached view: this write is lost
  assert.throws(() => shader.shadeFrame(m, lights, [0, 0, 1], frame), /memory grew after frame\.normals was read/);
  frame.normals; // read again: the contents were kept
  assert.throws(() => shader.shadeFrame(m, lights, [0, 0, 1], frame), /memory grew after frame\.positions was read/);
  assert.equal(p.length, 0);
  assert.deepEqual(Array.from(frame.positions), [0, 0, 0, 0, 0, 0]);
  assert.deepEqual(Array.from(frame.normals), [0, 0, 1, 0, 0.6000000238418579, 0.800000011920929]);
  shader.shadeFrame(m, lights, [0, 0, 1], frame);
  assert.deepEqual(bitsOf(frame.colours), before);
  // Without point lights the positions view is not read, so its staleness does not matter.
  const sun = new phong.Lights();
  sun.addDirectional(new phong.DirectionalLight([1, 1, 1], [1, 1, 1], [1, 1, 1], [0, 1, 1]));
  big.push(new phong.Frame(1 << 21, true));
  const fresh = frame.normals;
  assert.equal(fresh.length, 6);
  shader.shadeFrame(m, sun, [0, 0, 1], frame);
  for (const f of big) f.free();
});

test('the default build offers faithful, exact and fast, and names the full build for the rest', () => {
  if (phong.Shader.tiers().length > 3) {
    // The full build (`FULL=1 bash build.sh`).
    assert.equal(phong.Shader.tiers().length, 12);
    assert.deepEqual(phong.Shader.tiers().slice(0, 3), ['faithful', 'exact', 'fast']);
    return;
  }
  assert.deepEqual(phong.Shader.tiers(), ['faithful', 'exact', 'fast']);
  assert.throws(() => new phong.Shader('phong', 'schlick'), /tier "schlick" is in the full build of the package only \(`FULL=1 bash build.sh`\); this build offers: faithful, exact, fast/);
  assert.throws(() => new phong.Shader('phong', 'slow'), /unknown tier "slow"; one of: faithful, exact, fast, near-mirror/);
});
