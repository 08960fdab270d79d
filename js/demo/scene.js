// The demo's picture: two unit spheres side by side, the left lit by a directional light (the
// sun), the right by a point light (the bulb), seen along -z. The numbers are those of the
// scene of the crate's `pictures/src/bin/spheres.rs` (a red plastic-like sphere under a white light
// from the upper left); `src/bin/cases.rs` (`DEMO`) repeats them for the native render the
// browser test compares with.

export const PX = 160; // each panel is PX×PX pixels
export const BACKGROUND = 0.12;
export const MATERIAL = { ambient: [0.8, 0.15, 0.1], diffuse: [0.8, 0.15, 0.1], specular: [0.6, 0.6, 0.6] };
export const LIGHT = { ambient: [0.25, 0.25, 0.25], diffuse: [1, 1, 1], specular: [1, 1, 1] };
export const TOWARDS_SUN = [-1, 1, 1];
export const BULB = [-1.5, 1.5, 2];
export const VIEW = [0, 0, 1];

/**
 * The unit normals of the pixels of a px×px panel that the sphere covers (its centre at the
 * panel's centre, spanning 92% of it), computed in f64 and stored as f32, with each one's
 * pixel index (row * px + col). On a unit sphere at the origin the surface point is the normal.
 */
export function sphereNormals(px) {
  const scale = 2 / px / 0.92;
  const half = px / 2;
  const normals = [];
  const pixels = [];
  for (let row = 0; row < px; row++) {
    for (let col = 0; col < px; col++) {
      const x = (col + 0.5 - half) * scale;
      const y = (half - row - 0.5) * scale;
      const r2 = x * x + y * y;
      if (r2 < 1) {
        normals.push(x, y, Math.sqrt(1 - r2));
        pixels.push(row * px + col);
      }
    }
  }
  return { normals: new Float32Array(normals), pixels: Int32Array.from(pixels) };
}

/** A linear value in [0, 1] as an 8-bit channel. */
export const toByte = (c) => Math.round(Math.min(1, Math.max(0, c)) * 255);

/**
 * Renders the two panels into RGBA pixels (width 2·PX, height PX) with the package's classes:
 * one `Shader.shade` call per panel over the sphere's normals. Throws the package's Errors.
 */
export function render(phong, { model, tier, exponent }, sphere = sphereNormals(PX)) {
  const material = new phong.Material(MATERIAL.ambient, MATERIAL.diffuse, MATERIAL.specular, exponent);
  const shader = new phong.Shader(model, tier);
  const sun = new phong.Lights();
  sun.addDirectional(new phong.DirectionalLight(LIGHT.ambient, LIGHT.diffuse, LIGHT.specular, TOWARDS_SUN));
  const bulb = new phong.Lights();
  bulb.addPoint(new phong.PointLight(LIGHT.ambient, LIGHT.diffuse, LIGHT.specular, BULB));
  const width = 2 * PX;
  const rgba = new Uint8ClampedArray(4 * width * PX);
  const bg = toByte(BACKGROUND);
  for (let i = 0; i < rgba.length; i += 4) rgba.set([bg, bg, bg, 255], i);
  [sun, bulb].forEach((lights, panel) => {
    const colours = shader.shade(material, lights, VIEW, sphere.normals, sphere.normals);
    sphere.pixels.forEach((p, k) => {
      const i = 4 * (Math.floor(p / PX) * width + panel * PX + (p % PX));
      rgba[i] = toByte(colours[3 * k]);
      rgba[i + 1] = toByte(colours[3 * k + 1]);
      rgba[i + 2] = toByte(colours[3 * k + 2]);
    });
    lights.free();
  });
  material.free();
  shader.free();
  return { width, height: PX, rgba };
}
