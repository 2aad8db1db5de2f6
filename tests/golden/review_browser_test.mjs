// `mmm golden review` in a real browser: Debian's headless Chromium driven by puppeteer-core.
// A suite of three scenes, two of them failing; the test clicks Accept on one and Reject on
// the other, then Done, and checks that exactly the accepted scene's expected.png changed (and
// now matches), that nothing else in the suite did, that requests without the token or for a
// path outside the listed images get nothing, and that the server ended.
//
// Usage: node review_browser_test.mjs MMM CHROMIUM NODE_MODULES WORK_DIR
// Exits 77 (CTest's skip) saying why when chromium or puppeteer-core is not installed.
import { spawn, spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const [mmm, chromium, nodeModules, work] = process.argv.slice(2);
function skip(why) {
  console.log('golden.review_browser skipped: ' + why);
  process.exit(77);
}
if (!chromium || !fs.existsSync(chromium)) skip('no chromium (tools/install-deps.sh installs Debian\'s)');
let puppeteer;
try {
  puppeteer = createRequire(path.join(nodeModules, 'noop.js'))('puppeteer-core');
} catch (e) {
  skip('no puppeteer-core in ' + nodeModules + ' (tools/install-deps.sh installs it)');
}

const env = { ...process.env };
delete env.CI;  // Accept is golden update, which CI refuses
function run(...args) {
  const r = spawnSync(mmm, args, { env, encoding: 'utf8' });
  if (r.status !== 0 && r.status !== 1) throw new Error(args.join(' ') + ': ' + r.stdout + r.stderr);
  return r;
}
function check(ok, what) {
  if (!ok) throw new Error('FAILED: ' + what);
  console.log('ok: ' + what);
}

const golden = path.join(work, 'golden');
fs.rmSync(work, { recursive: true, force: true });
const scene = (eye) => JSON.stringify({ mesh_a: 'tri.obj', size: [24, 24], lighting: false,
                                         camera: { eye: [0, 0, eye], target: [0, 0, 0] } });
for (const name of ['accepted', 'rejected', 'same']) {
  fs.mkdirSync(path.join(golden, name), { recursive: true });
  fs.writeFileSync(path.join(golden, name, 'tri.obj'), 'v -0.8 -0.7 0 1 0 0\nv 0.9 -0.5 0 0 1 0\nv -0.1 0.85 0 0 0 1\nf 1 2 3\n');
  fs.writeFileSync(path.join(golden, name, 'scene.json'), scene(2.5));
}
run('golden', 'update', '--all', '--golden-dir', golden);
for (const name of ['accepted', 'rejected']) fs.writeFileSync(path.join(golden, name, 'scene.json'), scene(2.8));

function hashes() {
  const out = {};
  const walk = (dir) => {
    for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
      const p = path.join(dir, entry.name);
      if (entry.isDirectory()) walk(p);
      else out[path.relative(golden, p)] = createHash('sha256').update(fs.readFileSync(p)).digest('hex');
    }
  };
  walk(golden);
  return out;
}
const before = hashes();

const results = path.join(work, 'results');
run('golden', 'check', '--golden-dir', golden, '--report-dir', results);
const server = spawn(mmm, ['golden', 'review', results, '--golden-dir', golden], { env });
let output = '';
server.stderr.on('data', (d) => { output += d; });
const exited = new Promise((resolve) => server.on('exit', (code) => resolve(code)));
process.on('exit', () => server.kill());  // a failed check must not leave the server running
const url = await new Promise((resolve, reject) => {
  server.stdout.on('data', (d) => {
    output += d;
    const m = /open (http:\/\/127\.0\.0\.1:\d+\/[0-9a-f]{32}\/)/.exec(output);
    if (m) resolve(m[1]);
  });
  server.on('exit', () => reject(new Error('review ended early: ' + output)));
});
check(true, 'the server printed ' + url.replace(/[0-9a-f]{32}/, 'TOKEN'));

function request(method, target) {
  return new Promise((resolve, reject) => {
    const u = new URL(url);
    const r = http.request({ host: '127.0.0.1', port: u.port, method, path: target }, (res) => {
      res.resume();
      res.on('end', () => resolve(res.statusCode));
    });
    r.on('error', reject);
    r.end(method === 'POST' ? 'scene=accepted' : undefined);
  });
}
const token = new URL(url).pathname.split('/')[1];
check(await request('GET', '/') === 404, 'the page without the token: 404');
check(await request('POST', '/accept') === 404, 'accept without the token: 404');
check(await request('POST', '/' + 'f'.repeat(32) + '/accept') === 404, 'accept with a wrong token: 404');
check(await request('GET', '/' + token + '/../golden/accepted/expected.png') === 404, 'a path out of the folder: 404');
check(await request('GET', '/' + token + '/summary.json') === 404, 'a file the page does not show: 404');
check(await request('GET', '/' + token + '/accept') === 404, 'accept by GET: nothing there');
check(JSON.stringify(hashes()) === JSON.stringify(before), 'those requests changed nothing');

const browser = await puppeteer.launch({
  executablePath: chromium, headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update'],
});
try {
  const page = await browser.newPage();
  await page.goto(url, { waitUntil: 'load' });
  const title = await page.$eval('h1', (h) => h.textContent);
  check(title === 'mmm golden review: 2 of 3 scenes failed', 'title: ' + title);
  await page.waitForFunction(() => /^All \d+ images loaded\.$/.test(document.getElementById('image-check').textContent));
  check(true, await page.$eval('#image-check', (p) => p.textContent));
  const decision = (name) => page.$eval(`p.review[data-scene="${name}"] .decision`, (s) => s.textContent);
  await page.click('p.review[data-scene="accepted"] button.accept');
  await page.waitForFunction(() => document.querySelector('p.review[data-scene="accepted"] .decision').textContent.startsWith('accepted'));
  check((await decision('accepted')).startsWith('accepted'), 'Accept answered: ' + await decision('accepted'));
  await page.click('p.review[data-scene="rejected"] button.reject');
  await page.waitForFunction(() => document.querySelector('p.review[data-scene="rejected"] .decision').textContent.startsWith('rejected'));
  check((await decision('rejected')).startsWith('rejected'), 'Reject answered: ' + await decision('rejected'));
  await page.click('#done');
  await page.waitForFunction(() => document.body.dataset.done === 'yes');
} finally {
  await browser.close();
}
const code = await exited;
check(code === 0, 'Done ended the server with exit 0 (got ' + code + ')');
check(/accepted: accepted; rejected: rejected; undecided: none/.test(output), 'the server printed the decisions');

const after = hashes();
const changed = Object.keys(before).filter((f) => before[f] !== after[f]).sort();
check(JSON.stringify(changed) === JSON.stringify(['accepted/expected.png']), 'exactly accepted/expected.png changed: ' + changed);
check(JSON.stringify(Object.keys(after).sort()) === JSON.stringify(Object.keys(before).sort()), 'no file added or removed');
const again = run('golden', 'check', '--golden-dir', golden, '--report-dir', path.join(work, 'again'));
check(/golden: accepted\s+ok/.test(again.stdout) && /golden: rejected\s+FAIL/.test(again.stdout),
      'a new check: accepted matches, rejected still fails');
console.log('golden.review_browser: passed');
