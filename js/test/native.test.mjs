// The package under node against the native crate: every result bit-equal to the native one
// (the same Rust code built for x86-64), every refusal a thrown Error with the crate's message.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as phong from '../node.js';
import init from '../node.js';
import { loadJson, f32, f32s, bitsOf, scene } from './support.mjs';

const cases = loadJson('cases.json');

function checkPixels(list) {
  let failed = 0;
  for (const c of list) {
    const s = scene(phong, c);
    const p = c.position === null ? undefined : f32s(c.position);
    const got = s.shader.shadePixel(s.material, s.lights, f32s(c.normal), s.view, p);
    assert.ok(got instanceof Float32Array && got.length === 3);
    if (bitsOf(got).join() !== c.expected.join()) {
      if (failed++ < 10) console.log(`${c.model}/${c.tier} n=${Array.from(f32s(c.normal))}: got ${Array.from(got)}, native ${Array.from(f32s(c.expected))}`);
    }
  }
  return failed;
}

test('init() resolves under node too (the module is loaded on import)', async () => {
  await init();
  assert.deepEqual(phong.Shader.models(), ['phong', 'blinn-phong']);
  assert.ok(phong.Shader.tiers().includes('fast'));
});

test('shadePixel is bit-equal to the native crate on the shared cases', () => {
  assert.ok(cases.pixels.length > 1000);
  const tiers = new Set(cases.pixels.map((c) => `${c.model}/${c.tier}`));
  assert.equal(tiers.size, phong.Shader.models().length * phong.Shader.tiers().length);
  assert.equal(checkPixels(cases.pixels), 0);
});

test('the default tier is bit-equal to the crate\'s phong() and blinn_phong()', () => {
  assert.ok(cases.reference.length > 100);
  assert.equal(checkPixels(cases.reference), 0);
});

test('a whole buffer shaded is bit-equal to the native crate, and to shadePixel per pixel', () => {
  assert.ok(cases.buffers.length > 0);
  for (const c of cases.buffers) {
    const s = scene(phong, c);
    const normals = f32s(c.normals), positions = f32s(c.positions);
    const out = s.shader.shade(s.material, s.lights, s.view, normals, positions);
    assert.ok(out instanceof Float32Array);
    assert.equal(out.length, normals.length);
    assert.deepEqual(bitsOf(out), c.expected.map((b) => b >>> 0), `${c.model}/${c.tier}`);
    const into = new Float32Array(normals.length).fill(-1);
    s.shader.shadeInto(s.material, s.lights, s.view, normals, positions, into);
    assert.deepEqual(bitsOf(into), bitsOf(out));
    for (const i of [0, 1, 255, 256, 257, normals.length / 3 - 1]) {
      const px = s.shader.shadePixel(s.material, s.lights, normals.subarray(3 * i, 3 * i + 3), s.view, positions.subarray(3 * i, 3 * i + 3));
      assert.deepEqual(bitsOf(px), bitsOf(out.subarray(3 * i, 3 * i + 3)));
    }
  }
});

test('constructors throw an Error with the crate\'s message exactly where the crate refuses', () => {
  let thrown = 0;
  for (const c of cases.errors) {
    const a = c.args.map(f32s);
    const build = c.class === 'Material'
      ? () => new phong.Material(a[0], a[1], a[2], f32(c.exponent))
      : () => new phong[c.class](a[0], a[1], a[2], a[3]);
    if (c.message === null) {
      assert.doesNotThrow(build, `${c.class}(${a.map((x) => Array.from(x))})`);
    } else {
      assert.throws(build, (e) => e instanceof Error && e.message === c.message,
        `${c.class}(${a.map((x) => Array.from(x))}) should throw "${c.message}"`);
      thrown++;
    }
  }
  assert.ok(thrown > 50, `${thrown} refusals`);
});

test('wrong shapes and unknown names throw Errors that say what is wrong', () => {
  const m = new phong.Material([0.1, 0.1, 0.1], [0.5, 0.5, 0.5], [0.5, 0.5, 0.5], 10);
  const sun = new phong.DirectionalLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 1]);
  const bulb = new phong.PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 2]);
  const lights = new phong.Lights();
  lights.addDirectional(sun);
  const s = new phong.Shader('blinn-phong', 'fast');
  const throwsWith = (f, re) => assert.throws(f, (e) => e instanceof Error && re.test(e.message));
  throwsWith(() => new phong.Material([0.1, 0.1], [0.5, 0.5, 0.5], [0.5, 0.5, 0.5], 10), /^ambient reflectance needs 3 numbers, got 2$/);
  throwsWith(() => new phong.Material([0.1, 0.1, 0.1], [1.5, 0.5, 0.5], [0.5, 0.5, 0.5], 10), /^diffuse reflectance \(r\) is 1\.5/);
  throwsWith(() => m.withExponent(-1), /^specular exponent is -1, but must be at least 0$/);
  throwsWith(() => new phong.Shader('gouraud', 'fast'), /^unknown model "gouraud"; one of: phong, blinn-phong$/);
  throwsWith(() => new phong.Shader('phong', 'slow'), /^unknown tier "slow"; one of: faithful, exact, fast/);
  throwsWith(() => new phong.DirectionalLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 0]), /zero vector/);
  throwsWith(() => s.shadePixel(m, lights, [0, 0, 1], [0, 0, 0]), /zero vector/);
  throwsWith(() => s.shadePixel(m, lights, [0, 0], [0, 0, 1]), /^normal needs 3 numbers, got 2$/);
  throwsWith(() => s.shade(m, lights, [0, 0, 1], new Float32Array(5)), /multiple of 3, got 5$/);
  throwsWith(() => s.shadeInto(m, lights, [0, 0, 1], new Float32Array(6), null, new Float32Array(3)), /as long as the normals \(6\), got 3$/);
  lights.addPoint(bulb);
  assert.equal(lights.length, 2);
  throwsWith(() => s.shade(m, lights, [0, 0, 1], new Float32Array(6)), /^point lights need the surface points' positions$/);
  throwsWith(() => s.shade(m, lights, [0, 0, 1], new Float32Array(6), new Float32Array(3)), /as long as the normals \(6\), got 3$/);
  throwsWith(() => s.shadePixel(m, lights, [0, 0, 1], [0, 0, 1]), /^point lights need the surface point's position$/);
  // Nothing was shaded by a refused call, and the objects stay usable.
  const c = s.shadePixel(m, lights, [0, 0, 1], [0, 0, 1], [0, 0, 0]);
  assert.ok(c.every((x) => x > 0));
});

test('getters read back the validated values', () => {
  const m = new phong.Material([0.1, 0.2, 0.3], [0.5, 0.5, 0.5], [0.25, 0.25, 0.25], 10);
  assert.deepEqual(Array.from(m.ambient), [Math.fround(0.1), Math.fround(0.2), Math.fround(0.3)]);
  assert.equal(m.withExponent(40).exponent, 40);
  assert.equal(m.exponent, 10);
  const sun = new phong.DirectionalLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 5]);
  assert.deepEqual(Array.from(sun.direction), [0, 0, 1]);
  const s = new phong.Shader('phong', 'schlick');
  assert.equal(s.model, 'phong');
  assert.equal(s.tier, 'schlick');
  // No light: black, whatever the material.
  assert.deepEqual(Array.from(s.shade(m, new phong.Lights(), [0, 0, 1], new Float32Array([0, 0, 1]))), [0, 0, 0]);
});
