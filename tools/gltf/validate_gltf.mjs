// validate_gltf.mjs MODULES_DIR FILE... - each glTF or GLB file through
// Khronos's glTF-Validator (npm gltf-validator, installed in MODULES_DIR by
// tools/gltf/install_validator.sh), with its external buffers read from
// beside it (none outside the file's folder).  One line a file, "FILE: E errors, W warnings", then each
// error and warning, indented, as "E CODE POINTER message" (W for a
// warning); a file the validator cannot finish (its JSON reader recurses:
// tests/malformed/deep-nesting.gltf) gives "FILE: not validated: ERROR".
// Exit 0 once every file is reported, 69 when the module is not there.
import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

const [modules, ...files] = process.argv.slice(2);
let validator;
try {
    validator = createRequire(path.resolve(modules) + '/')('gltf-validator');
} catch (e) {
    console.error(`validate_gltf: no gltf-validator in ${modules} (make deps)`);
    process.exit(69);
}
// a message as one line of printable ASCII: a file's own bytes escaped
const printable = (s) => String(s).replace(/[^\x20-\x7e]/g, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);

// The validator throws some errors outside its promise (a stack overflow
// in its JSON reader): they end the file they came from, not the run.
let escaped = null;
process.on('uncaughtException', (e) => escaped && escaped(e));
for (const file of files) {
    try {
        const thrown = new Promise((_, reject) => { escaped = reject; });
        const dir = path.dirname(file);
        const report = await Promise.race([thrown, validator.validateBytes(new Uint8Array(await readFile(file)), {
            uri: path.basename(file),
            maxIssues: 0, // all of them
            externalResourceFunction: async (uri) => {
                const name = decodeURIComponent(uri), at = path.resolve(dir, name); // as the loader: never outside the file's folder
                if (path.isAbsolute(name) || path.relative(path.resolve(dir), at).startsWith('..'))
                    throw new Error(`${uri}: outside the file's folder, not read`);
                return new Uint8Array(await readFile(at));
            },
        })]);
        const { numErrors, numWarnings, messages } = report.issues;
        console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings`);
        for (const m of messages)
            if (m.severity <= 1)
                console.log(`  ${m.severity === 0 ? 'E' : 'W'} ${m.code} ${m.pointer ?? '-'} ${printable(m.message)}`);
    } catch (e) {
        console.log(`${file}: not validated: ${String(e).split('\n')[0]}`);
    }
}
