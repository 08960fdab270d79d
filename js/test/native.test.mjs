// The package under node against the native crate: every result bit-equal to the native one
// (the same Rust code built for x86-64), every refusal a thrown Error with the crate's message.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as phong from '../node.js';
import init from '../node.js';
import { loadJson, f32, f32s, bitsOf, scene, falloffOf } from './support.mjs';

const cases = loadJson('cases.json');
/** Whether this is the full build (`FULL=1 bash build.sh`: every tier) or the default one. */
const full = phong.Shader.tiers().length > 3;

function checkPixels(list) {
  let failed = 0;
  for (const c of list) {
    const s = scene(phong, c);
    const p = c.position === null ? undefined : f32s(c.position);
    const got = s.shader.shadePixel(s.material, s.lights, f32s(c.normal), s.view, p);
    assert.ok(got instanceof Float32Array && got.length === 3);
    if (bitsOf(got).join() !== c.expected.join()) {
      if (failed++ < 10) console.log(`${c.name ?? ''} ${c.model}/${c.tier} n=${Array.from(f32s(c.normal))}: got ${Array.from(got)}, native ${Array.from(f32s(c.expected))}`);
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

test('the shared cases light with every kind of falloff, and as the constructor is called', () => {
  const kinds = new Set(cases.pixels.flatMap((c) => c.point.map((p) => (Array.isArray(p.falloff) ? 'gl' : String(p.falloff)))));
  assert.deepEqual([...kinds].sort(), ['gl', 'inverse-square', 'none', 'null']);
});

test('phong-support\'s hand-derived cases are bit-equal to the native crate at every tier', () => {
  const names = new Set(cases.hand.map((c) => c.name));
  assert.ok(names.size >= 6, [...names].join('; '));
  assert.equal(cases.hand.length, names.size * phong.Shader.tiers().length);
  assert.equal(checkPixels(cases.hand), 0);
});

test('point lights with a falloff are bit-equal to the crate\'s PointLight<f32, InverseSquare> and <f32, Gl>', () => {
  const kinds = new Set(cases.falloffReference.flatMap((c) => c.point.map((p) => (Array.isArray(p.falloff) ? 'gl' : p.falloff))));
  assert.deepEqual([...kinds].sort(), ['gl', 'inverse-square']);
  assert.ok(cases.falloffReference.length >= 400);
  assert.equal(checkPixels(cases.falloffReference), 0);
});

test('falloffAt is the crate\'s Attenuation::factor, bit for bit, at the edge distances', () => {
  assert.ok(cases.factors.length >= 50);
  for (const c of cases.factors) {
    const args = [[0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 1]];
    const light = c.falloff === null ? new phong.PointLight(...args) : new phong.PointLight(...args, falloffOf(c.falloff));
    const got = light.falloffAt(f32(c.distance));
    assert.deepEqual(bitsOf([got]), [c.expected >>> 0], `${JSON.stringify(c.falloff)} at ${f32(c.distance)}`);
  }
});

test('a falloff scales diffuse and specular, not ambient: 1/d² at d = 2 quarters an intensity', () => {
  // Rd·Ld·(n·l)·A(d) = 0.5·4·1·(1/4) = 0.5 exactly, plus Ra·La = 0.25·1 (not attenuated).
  const m = new phong.Material([0.25, 0.25, 0.25], [0.5, 0.5, 0.5], [0, 0, 0], 10);
  const at = (falloff) => {
    const lights = new phong.Lights();
    const args = [[1, 1, 1], [4, 4, 4], [4, 4, 4], [0, 0, 2]];
    lights.addPoint(falloff === undefined ? new phong.PointLight(...args) : new phong.PointLight(...args, falloff));
    return Array.from(new phong.Shader('phong', 'faithful').shadePixel(m, lights, [0, 0, 1], [0, 0, 1], [0, 0, 0]));
  };
  assert.deepEqual(at('inverse-square'), [0.75, 0.75, 0.75]);
  assert.deepEqual(at({ constant: 0, linear: 0, quadratic: 1 }), [0.75, 0.75, 0.75]);
  assert.deepEqual(at({ constant: 2, linear: 1, quadratic: 0 }), [0.75, 0.75, 0.75]); // 1/(2 + 2)
  assert.deepEqual(at(undefined), [2.25, 2.25, 2.25]);
  assert.deepEqual(at('none'), at(undefined));
  assert.deepEqual(at(null), at(undefined));
});

test('the integer-N tiers ignore the material\'s exponent; every other tier reads it', () => {
  const lights = new phong.Lights();
  lights.addDirectional(new phong.DirectionalLight([0, 0, 0], [0, 0, 0], [1, 1, 1], [0.3, 0.4, 0.866]));
  const integer = phong.Shader.tiers().filter((t) => t.startsWith('integer-'));
  assert.deepEqual(integer, full ? ['integer-8', 'integer-16', 'integer-64', 'integer-128'] : []);
  for (const tier of phong.Shader.tiers()) {
    const s = new phong.Shader('blinn-phong', tier);
    const at = (alpha) => bitsOf(s.shadePixel(new phong.Material([0, 0, 0], [0, 0, 0], [1, 1, 1], alpha), lights, [0.1, 0.2, 0.9747], [0, 0, 1])).join();
    assert.equal(s.usesExponent, !integer.includes(tier), tier);
    if (s.usesExponent) assert.notEqual(at(5), at(50), tier);
    else assert.equal(at(5), at(50), tier);
  }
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
      : c.class === 'Falloff'
        ? () => new phong.PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 1], { constant: a[0][0], linear: a[0][1], quadratic: a[0][2] })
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
  assert.ok(cases.errors.some((c) => c.class === 'Falloff' && c.message !== null && c.message.startsWith('attenuation (')));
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
  const shape = /^a falloff is "none", "inverse-square" or \{ constant, linear, quadratic \} \(three numbers\)$/;
  const point = (f) => () => new phong.PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 2], f);
  throwsWith(point('linear'), /^unknown falloff "linear"; one of: none, inverse-square$/);
  throwsWith(point('gl'), shape);
  throwsWith(point({ constant: 1, linear: 0 }), shape);
  throwsWith(point({ constant: '1', linear: 0, quadratic: 0 }), shape);
  throwsWith(point(2), shape);
  throwsWith(point({ constant: 1, linear: -0.5, quadratic: 0 }), /^attenuation \(linear\) is -0\.5/);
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
  const s = new phong.Shader('phong', 'exact');
  assert.equal(s.model, 'phong');
  assert.equal(s.tier, 'exact');
  assert.equal(s.usesExponent, true);
  if (full) assert.equal(new phong.Shader('phong', 'integer-8').usesExponent, false);
  const args = [[0, 0, 0], [1, 1, 1], [1, 1, 1], [1, 2, 3]];
  const plain = new phong.PointLight(...args);
  assert.deepEqual(Array.from(plain.position), [1, 2, 3]);
  assert.equal(plain.falloff, 'none');
  assert.equal(plain.falloffCoefficients, undefined);
  assert.equal(plain.falloffAt(1e30), 1);
  const square = new phong.PointLight(...args, 'inverse-square');
  assert.equal(square.falloff, 'inverse-square');
  assert.equal(square.falloffCoefficients, undefined);
  assert.equal(square.falloffAt(2), 0.25);
  assert.equal(square.falloffAt(0), 3.4028234663852886e38);
  const gl = new phong.PointLight(...args, { constant: 1, linear: 0.09, quadratic: 0.032 });
  assert.equal(gl.falloff, 'gl');
  assert.deepEqual(Array.from(gl.falloffCoefficients), [1, Math.fround(0.09), Math.fround(0.032)]);
  assert.equal(gl.falloffAt(Number.NaN), 0);
  // No light: black, whatever the material.
  assert.deepEqual(Array.from(s.shade(m, new phong.Lights(), [0, 0, 1], new Float32Array([0, 0, 1]))), [0, 0, 0]);
});
