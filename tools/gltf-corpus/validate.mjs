// Runs Khronos' glTF-Validator (npm `gltf-validator`) over every file of tests/data/gltf-corpus
// and writes its verdicts, trimmed to the issue list (code, severity, pointer), to
// tests/data/gltf-corpus/validator-reports.json. The ctest `gltf.validator_agreement` reads
// that file, so CI needs no npm; `gltf.validator_reports_current` reruns this with --check.
//
//   cd tools/gltf-corpus && npm ci && node validate.mjs          (rewrites the reports)
//   node validate.mjs --check                                     (exit 1 if they are stale)
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import validator from 'gltf-validator';

const here = path.dirname(fileURLToPath(import.meta.url));
const corpus = path.resolve(here, '../../tests/data/gltf-corpus');
const reportsFile = path.join(corpus, 'validator-reports.json');
const check = process.argv.includes('--check');

// Severity numbers are the validator's: 0 error, 1 warning, 2 information, 3 hint.
async function validate(name) {
    const bytes = new Uint8Array(fs.readFileSync(path.join(corpus, name)));
    const report = await validator.validateBytes(bytes, {
        uri: name,
        maxIssues: 0,
        externalResourceFunction: (uri) => new Promise((resolve, reject) => {
            fs.readFile(path.join(corpus, decodeURIComponent(uri)), (err, data) => {
                if (err) reject(err.toString()); else resolve(new Uint8Array(data));
            });
        }),
    });
    const issues = report.issues.messages.map(m => ({code: m.code, severity: m.severity, pointer: m.pointer ?? ''}));
    return {errors: report.issues.numErrors, warnings: report.issues.numWarnings, issues};
}

const names = fs.readdirSync(corpus).filter(n => /\.(gltf|glb)$/.test(n)).sort();
const files = {};
for (const name of names) files[name] = await validate(name);
const text = JSON.stringify({validator: 'gltf-validator ' + validator.version(), files}, null, 1) + '\n';

if (check) {
    const old = fs.existsSync(reportsFile) ? fs.readFileSync(reportsFile, 'utf8') : '';
    if (old !== text) {
        console.error(`${reportsFile} is stale: rerun node tools/gltf-corpus/validate.mjs and commit it`);
        process.exit(1);
    }
    console.log(`${names.length} reports current (gltf-validator ${validator.version()})`);
} else {
    fs.writeFileSync(reportsFile + '.tmp', text);
    fs.renameSync(reportsFile + '.tmp', reportsFile);
    console.log(`${names.length} reports written to ${reportsFile}`);
}
