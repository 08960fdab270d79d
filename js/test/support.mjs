// Shared by the tests: the cases written by the native generator
// (`cargo run --release --bin cases -- target/js-cases`), read back from their bit patterns.
import { readFileSync } from 'node:fs';

export const casesDir = new URL('../target/js-cases/', import.meta.url);

export function loadJson(name) {
  return JSON.parse(readFileSync(new URL(name, casesDir), 'utf8'));
}

const word = new DataView(new ArrayBuffer(4));
/** The f32 of a bit pattern, as a JS number (exactly). */
export const f32 = (b) => { word.setUint32(0, b >>> 0); return word.getFloat32(0); };
/** A Float32Array from bit patterns (NaN payloads included: the bits are copied). */
export const f32s = (bits) => new Float32Array(Uint32Array.from(bits, (b) => b >>> 0).buffer);
/** The bit patterns of a Float32Array. */
export const bitsOf = (xs) => Array.from(new Uint32Array(Float32Array.from(xs).buffer));

/**
 * A falloff as the cases write it (a name, or the bit patterns of the GL coefficients) as the
 * package takes it: the name, or `{ constant, linear, quadratic }`.
 */
export function falloffOf(f) {
  if (typeof f === 'string') return f;
  const [constant, linear, quadratic] = f.map(f32);
  return { constant, linear, quadratic };
}

/** The JS objects of one case's scene, built with the package's classes. */
export function scene(phong, c) {
  const m = f32s(c.material);
  const material = new phong.Material(m.subarray(0, 3), m.subarray(3, 6), m.subarray(6, 9), m[9]);
  const lights = new phong.Lights();
  for (const bits of c.directional) {
    const a = f32s(bits);
    lights.addDirectional(new phong.DirectionalLight(a.subarray(0, 3), a.subarray(3, 6), a.subarray(6, 9), a.subarray(9, 12)));
  }
  for (const { args, falloff } of c.point) {
    const a = f32s(args);
    const light = falloff === null
      ? new phong.PointLight(a.subarray(0, 3), a.subarray(3, 6), a.subarray(6, 9), a.subarray(9, 12))
      : new phong.PointLight(a.subarray(0, 3), a.subarray(3, 6), a.subarray(6, 9), a.subarray(9, 12), falloffOf(falloff));
    lights.addPoint(light);
  }
  return { material, lights, view: f32s(c.view), shader: new phong.Shader(c.model, c.tier) };
}
