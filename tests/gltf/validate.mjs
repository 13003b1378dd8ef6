// Runs the Khronos glTF-Validator on each file given and prints its report (issues only).
// Usage: node validate.mjs NODE_MODULES_DIR FILE...
// Exits 1 if any file has an error or a warning (infos and hints are printed, not counted),
// 2 on bad usage or when a file cannot be read or parsed at all.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { basename, join } from 'node:path';

const [modules, ...files] = process.argv.slice(2);
if (!modules || files.length === 0) {
    console.error('usage: node validate.mjs NODE_MODULES_DIR FILE...');
    process.exit(2);
}
const validator = createRequire(join(modules, 'noop.js'))('gltf-validator');
const severities = ['error', 'warning', 'info', 'hint'];

let failed = 0;
for (const file of files) {
    let report;
    try {
        report = await validator.validateBytes(new Uint8Array(readFileSync(file)), {
            uri: basename(file),
            maxIssues: 0,
            externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}: none expected`)),
        });
    } catch (error) {
        console.log(`${file}: cannot validate: ${error}`);
        process.exit(2);
    }
    const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
    const bad = numErrors + numWarnings > 0;
    if (bad) failed += 1;
    console.log(`${bad ? 'FAIL' : 'ok  '} ${file}: ${numErrors} errors, ${numWarnings} warnings, ` +
                `${numInfos} infos, ${numHints} hints (validator ${report.validatorVersion})`);
    for (const m of messages) {
        console.log(`    ${severities[m.severity] ?? m.severity}: ${m.code}: ${m.message}` +
                    (m.pointer ? ` at ${m.pointer}` : m.offset !== undefined ? ` at byte ${m.offset}` : ''));
    }
}
console.log(`${files.length - failed} passed, ${failed} failed`);
process.exit(failed > 0 ? 1 : 0);
