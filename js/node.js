// The package's entry under node: loads the same module as the browser entry (pkg/phong.js,
// wasm-bindgen's `web` target) from the package's own files, synchronously, so an `import`
// is all a node program needs. `init()` is exported too, and does nothing, so code written for
// the browser (`await init()`) runs unchanged.
import { readFileSync } from 'node:fs';
import { initSync } from './pkg/phong.js';

initSync({ module: readFileSync(new URL('./pkg/phong_bg.wasm', import.meta.url)) });

export * from './pkg/phong.js';
export default async function init() {}
