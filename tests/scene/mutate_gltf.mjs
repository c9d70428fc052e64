// mutate_gltf.mjs SEED COUNT OUTDIR SCENE... - COUNT scenes made from the
// given .gltf files (embedded buffers only) by one to three random edits
// each: a value replaced by one of a list of glTF's edge values, a key or
// element removed, a number nudged, an element repeated; buffer uris are left
// alone.  The same SEED gives the same files (mulberry32), written as
// OUTDIR/mN.gltf.  tests/scene/test_gltf_validator.sh reads them with the
// validator and the loader.
import { readFileSync, writeFileSync } from 'node:fs';

const [seed, count, out, ...scenes] = process.argv.slice(2);
let state = Number(seed) >>> 0;
const random = () => { // mulberry32
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const pick = (a) => a[Math.floor(random() * a.length)];
const values = [0, 1, 2, 3, -1, 4, 5, 7, 100, 65535, 2 ** 31, 0.5, 1.5, -0, 1e-30, 3.5e38, null, true, 'x', [], {}, [0],
    [0, 0, 0], [1, 0, 0, 0], 5120, 5121, 5122, 5123, 5125, 5126, 34962, 34963, 'VEC2', 'VEC3', 'VEC4', 'SCALAR', 'MAT4', 6];
const bases = scenes.map((f) => readFileSync(f, 'utf8'));
function* paths(o, p = []) { // every [parent, key] below o, but a buffer's uri
    if (o === null || typeof o !== 'object') return;
    for (const k of Object.keys(o)) {
        if (k === 'uri') continue;
        yield [o, Array.isArray(o) ? Number(k) : k];
        yield* paths(o[k]);
    }
}
for (let n = 0; n < Number(count); n++) {
    const m = JSON.parse(pick(bases));
    for (let e = 1 + Math.floor(random() * 3); e > 0; e--) {
        const [parent, key] = pick([...paths(m)]);
        const r = random(), v = parent[key];
        if (r < 0.5) parent[key] = structuredClone(pick(values));
        else if (r < 0.7) Array.isArray(parent) ? parent.splice(key, 1) : delete parent[key];
        else if (r < 0.85 && typeof v === 'number') parent[key] = v + pick([-1, 1, 2, -2, 4, 12, -12, 100]);
        else if (Array.isArray(parent)) parent.push(structuredClone(v));
    }
    writeFileSync(`${out}/m${n}.gltf`, JSON.stringify(m));
}
