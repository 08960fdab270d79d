// The demo page: renders the spheres whenever a control changes. Errors the package throws
// (an exponent it refuses) are shown on the page, not thrown.
import init, * as phong from '../pkg/phong.js';
import { render, sphereNormals, PX } from './scene.js';

await init();

const $ = (id) => document.getElementById(id);
const canvas = $('canvas');
canvas.width = 2 * PX;
canvas.height = PX;
const ctx = canvas.getContext('2d');
const sphere = sphereNormals(PX);

for (const [id, names] of [['model', phong.Shader.models()], ['tier', phong.Shader.tiers()]]) {
  for (const name of names) $(id).add(new Option(name, name));
}
$('model').value = 'blinn-phong';
$('tier').value = 'fast';

function draw() {
  const settings = { model: $('model').value, tier: $('tier').value, exponent: Number($('exponent').value) };
  // The integer-N tiers raise to their own N: the exponent controls do nothing there.
  const shader = new phong.Shader(settings.model, settings.tier);
  $('exponent').disabled = $('exponent-range').disabled = !shader.usesExponent;
  shader.free();
  try {
    const t0 = performance.now();
    const { width, height, rgba } = render(phong, settings, sphere);
    const ms = performance.now() - t0;
    ctx.putImageData(new ImageData(rgba, width, height), 0, 0);
    $('status').textContent = `${settings.model}, ${settings.tier}, α = ${settings.exponent}: ` +
      `${2 * sphere.pixels.length} pixels shaded in ${ms.toFixed(1)} ms`;
    $('status').className = '';
  } catch (e) {
    $('status').textContent = `${e.message}`;
    $('status').className = 'error';
  }
  window.phongDemo.renders++;
}

$('exponent-range').addEventListener('input', () => {
  $('exponent').value = String(Math.round(10 ** Number($('exponent-range').value) * 100) / 100);
  draw();
});
for (const id of ['model', 'tier', 'exponent']) $(id).addEventListener('change', draw);

window.phongDemo = { renders: 0, draw };
draw();
