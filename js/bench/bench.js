// Shading speed: the package's `Shader.shadeInto` over a buffer of sphere normals, and
// `Shader.shadeFrame` over a `Frame` holding the same normals in the module's memory (no copy
// across the boundary), at every tier the build offers, against the same Blinn-Phong loop written in plain JavaScript (f64 arithmetic,
// Math.pow: the formula of the default tier, `faithful`). One directional light, viewer on +z,
// α = 100 (the integer-N tiers ignore α and raise to N).
// Runs in the browser (bench/index.html, driven by bench/browser.mjs) and under node
// (bench/node.mjs). Each figure is the best of `rounds` rounds, the candidates interleaved
// within each round; each timing covers REPEATS calls: one where the clock is fine (node, and
// chromium on a cross-origin isolated page, as demo/server.mjs serves it), four where it is
// coarsened to 0.1 ms steps, so that it resolves 0.14 ns per pixel rather than 0.57. Short
// timings are more often free of other processes on a shared machine.
import { sphereNormals, MATERIAL, LIGHT, TOWARDS_SUN, VIEW } from '../demo/scene.js';

const ALPHA = 100;

/** Calls per timing: 1 with a fine clock, 4 with chromium's coarsened one. */
const REPEATS = globalThis.crossOriginIsolated === false ? 4 : 1;

/** The plain-JavaScript loop: Ra·La + Rd·Ld·max(0, n·l) + Rs·Ls·max(0, n·h)^α where n·l > 0. */
function shadeJs(normals, out, l, h, alpha) {
  const [ar, ag, ab] = MATERIAL.ambient.map((r, k) => r * LIGHT.ambient[k]);
  const [dr, dg, db] = MATERIAL.diffuse.map((r, k) => r * LIGHT.diffuse[k]);
  const [sr, sg, sb] = MATERIAL.specular.map((r, k) => r * LIGHT.specular[k]);
  const [lx, ly, lz] = l, [hx, hy, hz] = h;
  for (let i = 0; i < normals.length; i += 3) {
    const nx = normals[i], ny = normals[i + 1], nz = normals[i + 2];
    const nl = nx * lx + ny * ly + nz * lz;
    const d = nl > 0 ? Math.min(nl, 1) : 0;
    const nh = nx * hx + ny * hy + nz * hz;
    const s = nl > 0 && nh > 0 ? Math.pow(Math.min(nh, 1), alpha) : 0;
    out[i] = ar + dr * d + sr * s;
    out[i + 1] = ag + dg * d + sg * s;
    out[i + 2] = ab + db * d + sb * s;
  }
}

const unit = (v) => { const n = Math.hypot(...v); return v.map((x) => x / n); };

export function runBench(phong, { px = 512, rounds = 30 } = {}) {
  const { normals } = sphereNormals(px);
  const pixels = normals.length / 3;
  const out = new Float32Array(normals.length);
  const material = new phong.Material(MATERIAL.ambient, MATERIAL.diffuse, MATERIAL.specular, ALPHA);
  const lights = new phong.Lights();
  lights.addDirectional(new phong.DirectionalLight(LIGHT.ambient, LIGHT.diffuse, LIGHT.specular, TOWARDS_SUN));
  const l = unit(TOWARDS_SUN);
  const h = unit(l.map((x, k) => x + VIEW[k]));
  const candidates = phong.Shader.tiers().map((tier) => {
    const shader = new phong.Shader('blinn-phong', tier);
    const note = shader.usesExponent ? '' : ` (c^${tier.slice('integer-'.length)}, α not used)`;
    return { tier, name: `wasm blinn-phong ${tier}${note}`, run: () => shader.shadeInto(material, lights, VIEW, normals, null, out) };
  });
  // The zero-copy path: the normals written into the frame's view once, before the rounds
  // (a renderer writes its G-buffer there directly); the colours stay in the module's memory.
  const frame = new phong.Frame(pixels);
  phong.Shader.tiers().forEach((tier) => {
    const shader = new phong.Shader('blinn-phong', tier);
    candidates.push({ tier, frame: true, name: `wasm blinn-phong ${tier}, Frame (no copies)`, run: () => shader.shadeFrame(material, lights, VIEW, frame) });
  });
  // shadeInto copies its arrays into the module's memory, which may grow it on its first
  // call and detach the frame's views: run each once first, then fill the frame.
  candidates.forEach((c) => c.run());
  frame.normals.set(normals);
  const jsOut = new Float32Array(normals.length);
  candidates.push({ name: 'plain JavaScript loop (f64, Math.pow)', run: () => shadeJs(normals, jsOut, l, h, ALPHA) });
  const best = candidates.map(() => Infinity);
  for (let r = 0; r < rounds; r++) {
    candidates.forEach((c, k) => {
      const t0 = performance.now();
      for (let i = 0; i < REPEATS; i++) c.run();
      best[k] = Math.min(best[k], (performance.now() - t0) / REPEATS);
    });
  }
  // The JS loop computes in f64; its largest difference from the default tier's f32 result.
  candidates.find((c) => c.tier === 'faithful' && !c.frame).run();
  let diff = 0;
  for (let i = 0; i < out.length; i++) diff = Math.max(diff, Math.abs(out[i] - jsOut[i]));
  // The frame's colours are the buffer call's, bit for bit.
  candidates.find((c) => c.tier === 'faithful' && c.frame).run();
  const colours = frame.colours;
  for (let i = 0; i < out.length; i++) if (!Object.is(colours[i], out[i])) throw new Error(`frame differs at ${i}`);
  const js = best[best.length - 1];
  return {
    pixels,
    rounds,
    isolated: globalThis.crossOriginIsolated,
    maxDiffJsVsFaithful: diff,
    rows: candidates.map((c, k) => ({ name: c.name, nsPerPixel: (best[k] * 1e6) / pixels, vsJs: js / best[k] })),
  };
}

/** The result as a markdown table. */
export function table(result) {
  const lines = [
    `${result.pixels} sphere normals, one directional light, α = 100, best of ${result.rounds} interleaved rounds of ${REPEATS} call${REPEATS > 1 ? 's' : ''}` +
      (result.isolated === undefined ? '' : `, cross-origin isolated: ${result.isolated}`),
    '',
    '| loop | ns/pixel | speed vs plain JS |',
    '|---|---:|---:|',
    ...result.rows.map((r) => `| ${r.name} | ${r.nsPerPixel.toFixed(2)} | ${r.vsJs.toFixed(2)}× |`),
    '',
    `largest difference, plain JS (f64) vs the faithful tier (f32): ${result.maxDiffJsVsFaithful.toExponential(2)}`,
  ];
  return lines.join('\n');
}
