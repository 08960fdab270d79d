// The shading benchmark under node:  node bench/node.mjs [rounds]
import * as phong from '../node.js';
import { runBench, table } from './bench.js';

console.log(`node ${process.version}`);
console.log(table(runBench(phong, { rounds: Number(process.argv[2] ?? 30) })));
