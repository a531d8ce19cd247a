// How fast a long replay opens and plays in the test browser: a 600 s run (60 001 trace
// rows, two people) is written as a page, opened from file:// three times, then played at
// 1x and 8x while the page counts animation frames.
//
//   node replay_performance.mjs HRIBENCH SOURCE_DIR WORK_DIR
//
// Prints the measurements (also WORK_DIR/performance.json); the checks are at the end. 77
// without chromium.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { CHROMIUM, openBrowser, skip } from './browser_support.mjs';

const [hribench, sourceDir, workDir] = process.argv.slice(2);
if (!hribench || !sourceDir || !workDir) {
  console.error('usage: node replay_performance.mjs HRIBENCH SOURCE_DIR WORK_DIR');
  process.exit(2);
}
if (!fs.existsSync(CHROMIUM)) skip(`${CHROMIUM} is missing (scripts/install-deps installs chromium)`);
fs.rmSync(workDir, { recursive: true, force: true });
fs.mkdirSync(workDir, { recursive: true });

// 600 s: two people walk squares around the robot, 15 laps; the inner one keeps coming
// inside the safe distance (34 laps of 18 s), so the robot keeps reacting
const lap = (s) =>
  [
    [s, s],
    [-s, s],
    [-s, -s],
    [s, -s],
  ]
    .map(([x, y]) => `      - go: [${x}, ${y}]\n        speed_mps: 0.4\n`)
    .join('');
const scenarioFile = path.join(workDir, 'long-walk.yaml');
fs.writeFileSync(
  scenarioFile,
  `name: long-walk
duration_s: 600
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [2.0, -2.0]
    path:
${lap(2).repeat(15)}  - start: [-0.9, 0.9]
    radius_m: 0.25
    path:
${lap(0.9).repeat(34)}`,
);
const run = path.join(workDir, 'long-walk');
execFileSync(hribench, ['run', scenarioFile, '--out', run]);
execFileSync(hribench, ['view', run, '--scenario', scenarioFile]);
const page = path.join(run, 'replay.html');
const rows = fs.readFileSync(path.join(run, 'trace.csv'), 'utf8').trim().split('\n').length - 1;
const pageBytes = fs.statSync(page).size;

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const quantile = (xs, q) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(xs.length * q))];

const { browser, openPage } = await openBrowser();
const result = { rows, page_bytes: pageBytes, chromium: browser.version(), cpus: os.cpus().length };
const problems = [];
try {
  const loads = [];
  const readies = [];
  const cpu = [];
  for (let k = 0; k < 3; ++k) {
    let cdp;
    const t0 = Date.now();
    // main-thread CPU time (thread ticks), which other jobs on the machine do not inflate
    const opened = await openPage(page, { width: 1280, height: 1000 }, async (context, pg) => {
      cdp = await context.newCDPSession(pg);
      await cdp.send('Performance.enable', { timeDomain: 'threadTicks' });
    });
    loads.push(Date.now() - t0);
    readies.push(await opened.page.evaluate(() => window.hribenchViewer.state().ready_ms));
    const metrics = Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
    cpu.push({ task: Math.round(metrics.TaskDuration * 1000), script: Math.round(metrics.ScriptDuration * 1000),
      layout: Math.round((metrics.LayoutDuration + metrics.RecalcStyleDuration) * 1000) });
    problems.push(...opened.problems);
    if (k < 2) await opened.page.close();
    else result.page = opened.page;
  }
  result.main_thread_cpu_ms = cpu;
  result.first_frame_ms = readies.map(Math.round);
  result.marks_ms = await result.page.evaluate(() =>
    Object.fromEntries(performance.getEntriesByType('mark').map((e) => [e.name, Math.round(e.startTime)])));
  result.open_ms = loads;
  const p = result.page;
  delete result.page;
  for (const speed of [1, 8]) {
    const measured = await p.evaluate(
      (speed) =>
        new Promise((resolve) => {
          const v = window.hribenchViewer;
          v.setSpeed(speed);
          v.seek(60);
          v.play();
          let frames = 0;
          const start = performance.now();
          const count = (now) => {
            frames++;
            if (now - start < 3000) {
              requestAnimationFrame(count);
            } else {
              v.pause();
              resolve({ fps: (frames * 1000) / (now - start), draw_ms: v.drawTimes().slice(-frames) });
            }
          };
          requestAnimationFrame(count);
        }),
      speed,
    );
    result[`fps_${speed}x`] = Math.round(measured.fps * 10) / 10;
    result[`draw_ms_median_${speed}x`] = Math.round(median(measured.draw_ms) * 100) / 100;
    result[`draw_ms_p95_${speed}x`] = Math.round(quantile(measured.draw_ms, 0.95) * 100) / 100;
  }
  await p.close();
} finally {
  await browser.close();
}
const load = os.loadavg()[0];
result.load_average = Math.round(load * 10) / 10;
fs.writeFileSync(path.join(workDir, 'performance.json'), JSON.stringify(result, null, 2) + '\n');
console.log(JSON.stringify(result, null, 2));

let failed = 0;
const check = (ok, what) => {
  if (!ok) {
    failed++;
    console.log(`FAIL: ${what}`);
  }
};
check(rows === 60001, `a 600 s trace has 60001 rows (has ${rows})`);
// The page's own work is checked always: main-thread CPU time to the first frame under 2 s,
// and drawing a frame (p95) well inside a 60 Hz frame. Wall-clock load time and frame rate
// depend on what else the machine runs, so they are held to 2 s and 45 fps only on a machine
// that is not oversubscribed (1-minute load average at most its CPUs); otherwise printed.
check(Math.min(...result.main_thread_cpu_ms.map((c) => c.task)) < 2000, 'main-thread CPU time to the first frame under 2 s');
check(result.draw_ms_p95_1x < 16.7 && result.draw_ms_p95_8x < 16.7, 'a frame draws within 16.7 ms (p95)');
if (load <= os.cpus().length) {
  check(Math.min(...result.first_frame_ms) < 2000, 'the first frame is drawn within 2 s of navigation');
  check(result.fps_1x >= 45 && result.fps_8x >= 45, 'plays at 45 frames per second or more');
} else {
  console.log(`not checked: wall-clock load time and fps (load average ${load.toFixed(1)} on ${os.cpus().length} CPUs)`);
}
check(problems.length === 0, `no request and no console error (${problems.join('; ')})`);
const total = load <= os.cpus().length ? 5 : 3;
console.log(`${total - failed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
