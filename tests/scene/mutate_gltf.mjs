// mutate_gltf.mjs SEED COUNT OUTDIR SCENE... - COUNT scenes made from the
// given .gltf (embedded buffers only) and .glb files by one to three random
// edits of their JSON each: a value replaced by one of a list of glTF's edge
// values, a key or element removed, a number nudged, an element repeated
// (buffer uris are left alone).  A .glb stays one, and a quarter of the
// others become one (buffer 0's data uri made the BIN chunk); of those, a
// third get a header or chunk length nudged, or lose their last bytes.  The
// same SEED gives the same files (mulberry32), OUTDIR/mN.gltf or .glb, for
// tests/scene/test_gltf_validator.sh to read with the validator and the loader.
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

// a scene as its JSON and its BIN chunk (null for a .gltf)
const read = (file) => {
    const b = readFileSync(file);
    if (b.toString('latin1', 0, 4) !== 'glTF')
        return { json: b.toString('utf8'), bin: null };
    const n = b.readUInt32LE(12), binAt = 20 + n;
    return { json: b.toString('utf8', 20, binAt), bin: b.length >= binAt + 8 ? b.subarray(binAt + 8, binAt + 8 + b.readUInt32LE(binAt)) : null };
};
const glb = (json, bin) => { // the container, each chunk padded to 4 bytes (glTF 2.0, 4.4)
    const chunk = (data, type, fill) => {
        const padded = Buffer.concat([data, Buffer.alloc((4 - data.length % 4) % 4, fill)]), head = Buffer.alloc(8);
        head.writeUInt32LE(padded.length, 0);
        head.write(type, 4, 'latin1');
        return Buffer.concat([head, padded]);
    };
    const body = Buffer.concat([chunk(Buffer.from(json), 'JSON', 0x20), ...(bin ? [chunk(bin, 'BIN\0', 0)] : [])]), head = Buffer.alloc(12);
    head.write('glTF', 0, 'latin1');
    head.writeUInt32LE(2, 4);
    head.writeUInt32LE(12 + body.length, 8);
    return Buffer.concat([head, body]);
};
function* paths(o) { // every [parent, key] below o, but a buffer's uri
    if (o === null || typeof o !== 'object') return;
    for (const k of Object.keys(o)) {
        if (k === 'uri') continue;
        yield [o, Array.isArray(o) ? Number(k) : k];
        yield* paths(o[k]);
    }
}
const bases = scenes.map(read);
for (let n = 0; n < Number(count); n++) {
    const base = pick(bases), m = JSON.parse(base.json);
    for (let e = 1 + Math.floor(random() * 3); e > 0; e--) {
        const [parent, key] = pick([...paths(m)]);
        const r = random(), v = parent[key];
        if (r < 0.5) parent[key] = structuredClone(pick(values));
        else if (r < 0.7) Array.isArray(parent) ? parent.splice(key, 1) : delete parent[key];
        else if (r < 0.85 && typeof v === 'number') parent[key] = v + pick([-1, 1, 2, -2, 4, 12, -12, 100]);
        else if (Array.isArray(parent)) parent.push(structuredClone(v));
    }
    if (!base.bin && random() >= 0.25) {
        writeFileSync(`${out}/m${n}.gltf`, JSON.stringify(m));
        continue;
    }
    let bin = base.bin;
    const uri = m.buffers?.[0]?.uri;
    if (!bin && typeof uri === 'string' && uri.startsWith('data:')) {
        bin = Buffer.from(uri.slice(uri.indexOf(',') + 1), 'base64');
        delete m.buffers[0].uri;
    }
    let file = glb(JSON.stringify(m), bin);
    if (random() < 1 / 3) {
        const jsonEnd = 20 + file.readUInt32LE(12), at = pick([4, 8, 12, jsonEnd, jsonEnd + 4]);
        if (random() < 0.7 && at + 4 <= file.length)
            file.writeUInt32LE((file.readUInt32LE(at) + pick([-8, -4, -1, 1, 4, 8, 1 << 20])) >>> 0, at);
        else
            file = file.subarray(0, file.length - pick([1, 4, 8]));
    }
    writeFileSync(`${out}/m${n}.glb`, file);
}
