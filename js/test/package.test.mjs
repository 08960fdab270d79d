// The npm package as a JS project gets it: `npm pack` it, install the tarball into a fresh
// project, import it under node, and type-check TypeScript that uses it (and TypeScript that
// misuses it, which must not compile).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as phong from '../node.js';

const pkgDir = fileURLToPath(new URL('..', import.meta.url));
const tsc = join(pkgDir, 'node_modules', 'typescript', 'bin', 'tsc');

const use = `
import init, { Material, DirectionalLight, PointLight, Lights, Shader, Frame, type Tier, type Falloff } from 'phong';
await init();
const tier: Tier = 'fast';
const m = new Material([0.1, 0.1, 0.1], [0.8, 0.2, 0.2], [0.5, 0.5, 0.5], 100);
const lights = new Lights();
lights.addDirectional(new DirectionalLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 1, 1]));
lights.addPoint(new PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 3]));
const falloff: Falloff = { constant: 1, linear: 0.09, quadratic: 0.032 };
lights.addPoint(new PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 2, 3], falloff));
lights.addPoint(new PointLight([0, 0, 0], [9, 9, 9], [9, 9, 9], [2, 0, 3], 'inverse-square'));
const s = new Shader('blinn-phong', tier);
const px: Float32Array = s.shadePixel(m, lights, [0, 0, 1], [0, 0, 1], [0, 0, 0]);
const normals = new Float32Array([0, 0, 1, 0, 0.6, 0.8]);
const out: Float32Array = s.shade(m, lights, [0, 0, 1], normals, normals);
const tiers: Tier[] = Shader.tiers();
// The zero-copy path: views of the frame's memory, read after the last allocating call.
const frame = new Frame(2, true);
frame.normals.set(normals);
frame.positions.set(normals);
s.shadeFrame(m, lights, [0, 0, 1], frame);
const colours: Float32Array = frame.colours;
const same = colours.every((c, i) => Object.is(c, out[i]));
console.log(JSON.stringify({ px: Array.from(px), n: out.length, tiers: tiers.length, lights: lights.length, same }));
`;

test('npm pack makes a package that a fresh project installs, imports and type-checks', () => {
  const dir = mkdtempSync(join(tmpdir(), 'phong-pack-'));
  try {
    const packed = JSON.parse(execFileSync('npm', ['pack', '--json', '--pack-destination', dir], { cwd: pkgDir, encoding: 'utf8' }));
    const files = packed[0].files.map((f) => f.path).sort();
    for (const f of ['node.js', 'package.json', 'pkg/phong.js', 'pkg/phong.d.ts', 'pkg/phong_bg.wasm', 'README.md']) {
      assert.ok(files.includes(f), `${f} missing from the tarball: ${files}`);
    }
    const project = join(dir, 'project');
    execFileSync('mkdir', ['-p', project]);
    writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
    execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', join(dir, packed[0].filename)], { cwd: project, stdio: 'pipe' });

    // Plain JavaScript under node.
    const js = use.replace(', type Tier, type Falloff', '').replaceAll(': Float32Array', '').replaceAll(': Tier[]', '')
      .replaceAll(': Tier', '').replaceAll(': Falloff', '');
    writeFileSync(join(project, 'use.mjs'), js);
    const ran = JSON.parse(execFileSync('node', ['use.mjs'], { cwd: project, encoding: 'utf8' }));
    assert.equal(ran.px.length, 3);
    assert.ok(ran.px.every((c) => c > 0));
    assert.equal(ran.n, 6);
    assert.equal(ran.tiers, phong.Shader.tiers().length);
    assert.equal(ran.same, true);
    assert.equal(ran.lights, 4);

    // TypeScript, with the package's own definitions.
    const tsArgs = ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--lib', 'es2022,esnext.disposable,dom'];
    writeFileSync(join(project, 'use.ts'), use);
    const ok = spawnSync('node', [tsc, ...tsArgs, 'use.ts'], { cwd: project, encoding: 'utf8' });
    assert.equal(ok.status, 0, ok.stdout + ok.stderr);
    writeFileSync(join(project, 'bad.ts'), `import { Shader } from 'phong';\nnew Shader('phong', 'slow');\n`);
    const bad = spawnSync('node', [tsc, ...tsArgs, 'bad.ts'], { cwd: project, encoding: 'utf8' });
    assert.notEqual(bad.status, 0);
    assert.match(bad.stdout, /"slow"/);
    writeFileSync(join(project, 'bad-falloff.ts'), `import { PointLight } from 'phong';\n` +
      `new PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 1], 'linear');\n` +
      `new PointLight([0, 0, 0], [1, 1, 1], [1, 1, 1], [0, 0, 1], { constant: 1, linear: 0 });\n`);
    const badFalloff = spawnSync('node', [tsc, ...tsArgs, 'bad-falloff.ts'], { cwd: project, encoding: 'utf8' });
    assert.notEqual(badFalloff.status, 0);
    assert.match(badFalloff.stdout, /bad-falloff\.ts\(2,.*"linear"/);
    assert.match(badFalloff.stdout, /bad-falloff\.ts\(3,[^]*'quadratic' is missing/);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
