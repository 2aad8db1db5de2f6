// The glTF agreement test: Khronos glTF-Validator is the oracle for what a strict glTF reader
// refuses. For every .gltf / .glb under the folders given:
//   - the validator reports an error (severity 0) whose code is not tolerated in
//     exceptions.txt  ->  `mmm info FILE` must refuse it (exit 1);
//   - the validator reports no error  ->  `mmm render FILE` must draw it (exit 0).
// Files listed in exceptions.txt by name are expected the other way round, each with a reason.
// Usage: node agreement.mjs VALIDATOR_DIR MMM EXCEPTIONS OUT_DIR FOLDER...
import { readFileSync, readdirSync, statSync, mkdirSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import path from 'node:path';

const [validatorDir, mmm, exceptionsFile, outDir, ...folders] = process.argv.slice(2);
const validator = createRequire(import.meta.url)(path.resolve(validatorDir));

/// exceptions.txt: `code CODE  reason` (a validator error mmm's picture does not depend on) and
/// `file NAME  reason` (a file, by its path relative to its folder, expected the other way).
function readExceptions(file) {
  const codes = new Map(), files = new Map();
  for (const [n, line] of readFileSync(file, 'utf8').split('\n').entries()) {
    const text = line.trim();
    if (text === '' || text.startsWith('#')) continue;
    const m = /^(code|file)\s+(\S+)\s+(.+)$/.exec(text);
    if (!m) throw new Error(`${file}:${n + 1}: expected "code CODE reason" or "file NAME reason"`);
    (m[1] === 'code' ? codes : files).set(m[2], m[3]);
  }
  return { codes, files };
}

function* modelFiles(folder) {
  for (const name of readdirSync(folder).sort()) {
    const full = path.join(folder, name);
    if (statSync(full).isDirectory()) yield* modelFiles(full);
    else if (/\.(gltf|glb)$/i.test(name)) yield full;
  }
}

async function validate(file) {
  const bytes = new Uint8Array(readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        try {
          resolve(new Uint8Array(readFileSync(path.resolve(path.dirname(file), decodeURIComponent(uri)))));
        } catch (e) {
          reject(String(e));
        }
      }),
  });
  return report.issues.messages.filter((m) => m.severity === 0);
}

const { codes, files } = readExceptions(exceptionsFile);
mkdirSync(outDir, { recursive: true });
let checked = 0, refusedAgreed = 0, renderedAgreed = 0;
const failures = [];
const usedFileExceptions = new Set();
for (const folder of folders) {
  for (const file of modelFiles(folder)) {
    const name = path.relative(folder, file);
    const errors = await validate(file).catch((e) => [{ code: 'VALIDATOR_FAILED', message: String(e), pointer: '' }]);
    const decisive = errors.filter((e) => !codes.has(e.code));
    let mustRefuse = decisive.length > 0;
    if (files.has(name)) {
      mustRefuse = !mustRefuse;
      usedFileExceptions.add(name);
    }
    const run = mustRefuse
      ? spawnSync(mmm, ['info', file], { encoding: 'utf8' })
      : spawnSync(mmm, ['render', file, '--size', '32x32', '--force', '-o', path.join(outDir, 'render.png')], { encoding: 'utf8' });
    ++checked;
    const what = decisive.map((e) => `${e.code} at ${e.pointer}`).slice(0, 3).join(', ');
    if (mustRefuse && run.status === 1) ++refusedAgreed;
    else if (!mustRefuse && run.status === 0) ++renderedAgreed;
    else
      failures.push(`${file}: validator ${mustRefuse ? 'errors: ' + what : 'passes (errors ' + (errors.map((e) => e.code).join(' ') || 'none') + ')'}; ` +
                    `mmm ${mustRefuse ? 'info' : 'render'} exit ${run.status}: ` +
                    ((run.stderr || '').split('\n').find((l) => l.includes(': error: ')) || '(no error printed)'));
  }
}
for (const name of files.keys())
  if (!usedFileExceptions.has(name)) failures.push(`exceptions.txt: file ${name} was not met (remove it)`);
console.log(`${checked} files: ${refusedAgreed} refused as the validator refuses them, ${renderedAgreed} drawn as it passes them`);
for (const f of failures) console.log('DISAGREE ' + f);
process.exit(failures.length === 0 && checked > 0 ? 0 : 1);
