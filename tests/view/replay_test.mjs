// Browser test of the replay page (`hribench view`): Debian's chromium, driven headless by
// playwright-core, opens pages written from real runs via file:// and checks what a person
// would: nothing is fetched, no console errors, the robot and the people are drawn where
// trace.csv puts them, the controls and the events list move the one clock.
//
//   node replay_test.mjs HRIBENCH SOURCE_DIR WORK_DIR
//
// Exit 0 when every check passes, 1 when one fails, 77 (ctest's skip) when node is too old
// or chromium is missing. Screenshots go to WORK_DIR/screenshots/.
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { CHROMIUM, parseCsv, openBrowser, skip, waitFrames } from './browser_support.mjs';

const [hribench, sourceDir, workDir] = process.argv.slice(2);
if (!hribench || !sourceDir || !workDir) {
  console.error('usage: node replay_test.mjs HRIBENCH SOURCE_DIR WORK_DIR');
  process.exit(2);
}
if (!fs.existsSync(CHROMIUM)) skip(`${CHROMIUM} is missing (scripts/install-deps installs chromium)`);

let passed = 0;
let failed = 0;
function check(ok, what, detail = '') {
  if (ok) {
    passed++;
  } else {
    failed++;
    console.log(`FAIL: ${what}${detail ? ': ' + detail : ''}`);
  }
}
const near = (a, b, tol) => Math.abs(a - b) <= tol;

// ---- runs and pages ---------------------------------------------------------------------

fs.rmSync(workDir, { recursive: true, force: true });
const shots = path.join(workDir, 'screenshots');
fs.mkdirSync(shots, { recursive: true });
const scenario = (name) => path.join(sourceDir, 'scenarios', name + '.yaml');
function run(name, algorithm) {
  const dir = path.join(workDir, `${name}-${algorithm}`);
  execFileSync(hribench, ['run', scenario(name), '--algorithm', algorithm, '--out', dir]);
  return dir;
}
const s1Arm = run('paper-s1', 'arm-first');
const s1Base = run('paper-s1', 'base-first');
const wall = run('against-wall', 'arm-first');
const view = (args) => execFileSync(hribench, ['view', ...args], { encoding: 'utf8' });
view([s1Arm, '--scenario', scenario('paper-s1')]);
const bothPage = path.join(workDir, 'paper-s1-both.html');
view(['--scenario', scenario('paper-s1'), s1Arm, s1Base, '--out', bothPage]);
view([wall, '--scenario', scenario('against-wall')]);
const bare = path.join(workDir, 'bare.html');
view([s1Arm, '--out', bare]); // no scenario: default geometry

// missed pings (missed_pings.csv) are events too: a copy of a run with two written by hand
const missed = path.join(workDir, 'missed-run');
fs.cpSync(s1Arm, missed, { recursive: true });
fs.writeFileSync(path.join(missed, 'missed_pings.csv'),
  't_s,sensor,person_m,reported_m\n3.250000,2,0.410,\n7.500000,5,0.330,0.720\n');
view([missed, '--scenario', scenario('paper-s1')]);

// a name that would end the data's <script> element if it were embedded as it is
const evil = path.join(workDir, 'evil-run');
fs.cpSync(s1Arm, evil, { recursive: true });
const evilName = 'x</script><script>window.pwned = 1</script><!--';
{
  const summary = JSON.parse(fs.readFileSync(path.join(evil, 'summary.json'), 'utf8'));
  summary.scenario = evilName;
  fs.writeFileSync(path.join(evil, 'summary.json'), JSON.stringify(summary));
}
view([evil]);

// trace.csv as the test reads it, independently of the page
function readRun(dir) {
  const trace = parseCsv(fs.readFileSync(path.join(dir, 'trace.csv'), 'utf8'));
  const events = parseCsv(fs.readFileSync(path.join(dir, 'events.csv'), 'utf8'));
  const summary = JSON.parse(fs.readFileSync(path.join(dir, 'summary.json'), 'utf8'));
  return { trace, events, summary };
}
function rowAt(trace, t) {
  let i = 0;
  while (i + 1 < trace.length && Number(trace[i + 1].t_s) <= t + 1e-9) ++i;
  return trace[i];
}

// ---- bad input: a clear message with file:line:col, exit 2, nothing written --------------

{
  const bad = path.join(workDir, 'bad-run');
  fs.mkdirSync(bad);
  fs.copyFileSync(path.join(s1Arm, 'summary.json'), path.join(bad, 'summary.json'));
  fs.copyFileSync(path.join(s1Arm, 'events.csv'), path.join(bad, 'events.csv'));
  const lines = fs.readFileSync(path.join(s1Arm, 'trace.csv'), 'utf8').split('\n').slice(0, 40);
  lines[29] = lines[29].replace(/^([^,]*),[^,]*/, '$1,oops'); // line 30, robot_x_m
  fs.writeFileSync(path.join(bad, 'trace.csv'), lines.join('\n') + '\n');
  const r = spawnSync(hribench, ['view', bad], { encoding: 'utf8' });
  check(r.status === 2, 'a malformed trace exits 2', `status ${r.status}`);
  check(/trace\.csv:30:\d+: .*oops/.test(r.stderr), 'the message names trace.csv:30:COLUMN', r.stderr);
  check(!fs.existsSync(path.join(bad, 'replay.html')), 'nothing is written for bad input');
  const other = spawnSync(hribench, ['view', s1Arm, '--scenario', scenario('paper-s2'), '--out', path.join(workDir, 'x.html')], { encoding: 'utf8' });
  check(other.status === 2 && /paper-s2/.test(other.stderr), 'a scenario of another run is refused', other.stderr);
  check(!fs.existsSync(path.join(workDir, 'x.html')), 'nothing is written for a wrong scenario');
}

// ---- the browser ------------------------------------------------------------------------

const { browser, openPage } = await openBrowser();
try {
  // one run: drawn positions at given times
  {
    const { page, problems } = await openPage(path.join(s1Arm, 'replay.html'), { width: 1280, height: 1000 });
    const { trace } = readRun(s1Arm);
    for (const t of [0, 2.5, 3.73, 8.2, 14.0, 20.0]) {
      await page.evaluate((t) => window.hribenchViewer.seek(t), t);
      await waitFrames(page);
      const st = await page.evaluate(() => window.hribenchViewer.state());
      const run = st.runs[0];
      const row = rowAt(trace, t);
      check(near(run.t_row, Number(row.t_s), 1e-9), `t=${t}: the row shown is trace.csv's`, `${run.t_row} vs ${row.t_s}`);
      check(near(run.robot.x, Number(row.robot_x_m), 1e-9) && near(run.robot.y, Number(row.robot_y_m), 1e-9),
        `t=${t}: the robot is at trace.csv's position`, JSON.stringify(run.robot));
      check(near(run.people[0].x, Number(row.h1_x_m), 1e-9) && near(run.people[0].y, Number(row.h1_y_m), 1e-9),
        `t=${t}: the person is at trace.csv's position`, JSON.stringify(run.people[0]));
      // the pixels: person fill at the person's centre, robot fill inside the disc away from
      // the heading line, wheels and arm (at least two of three spots)
      const colours = await page.evaluate(({ run, x, y, hx, hy, heading }) => {
        const v = window.hribenchViewer;
        const canvas = document.querySelector('.run canvas.scene');
        const ctx = canvas.getContext('2d');
        const dpr = canvas.width / canvas.clientWidth;
        const at = (p) => {
          const d = ctx.getImageData(Math.round(p.px * dpr), Math.round(p.py * dpr), 1, 1).data;
          return '#' + [d[0], d[1], d[2]].map((c) => c.toString(16).padStart(2, '0')).join('');
        };
        const person = at(v.toPixel(run, hx, hy));
        const robot = [90, 210, 330].map((b) => {
          const a = heading + (b * Math.PI) / 180;
          return at(v.toPixel(run, x + 0.11 * Math.cos(a), y + 0.11 * Math.sin(a)));
        });
        return { person, robot };
      }, { run: 0, x: run.robot.x, y: run.robot.y, hx: Number(row.h1_x_m), hy: Number(row.h1_y_m), heading: Number(row.robot_heading_rad) });
      check(colours.person === st.colors.personFill, `t=${t}: the person's colour is drawn at trace.csv's position`, colours.person);
      check(colours.robot.filter((c) => c === st.colors.robotFill).length >= 2,
        `t=${t}: the robot's colour is drawn at trace.csv's position`, colours.robot.join(' '));
      if (t === 3.73) await page.screenshot({ path: path.join(shots, 'single-run-3.73s.png'), fullPage: true });
    }
    // to scale: a metre is as long across as up
    const scale = await page.evaluate(() => {
      const v = window.hribenchViewer;
      const o = v.toPixel(0, 0, 0), ex = v.toPixel(0, 1, 0), ey = v.toPixel(0, 0, 1);
      return { sx: ex.px - o.px, sy: o.py - ey.py };
    });
    check(scale.sx > 10 && near(scale.sx, scale.sy, 1e-9), 'x and y share one scale, y up', JSON.stringify(scale));

    // the time display: the slider seeks
    await page.evaluate(() => {
      const s = document.getElementById('slider');
      s.value = '5';
      s.dispatchEvent(new Event('input'));
    });
    await waitFrames(page);
    let shown = await page.textContent('#time');
    check(shown.startsWith('t = 5.00 s') && shown.includes('step 6 of 21'), 'the slider seeks; time and step are shown', shown);

    // one log period on and back
    await page.keyboard.press('ArrowRight');
    await waitFrames(page);
    check((await page.textContent('#time')).startsWith('t = 5.01 s'), 'right arrow steps one log period', await page.textContent('#time'));
    await page.click('#step-back');
    await waitFrames(page);
    check((await page.textContent('#time')).startsWith('t = 5.00 s'), 'the step button steps back', await page.textContent('#time'));

    // clicking a plot seeks
    const st = await page.evaluate(() => window.hribenchViewer.state());
    const box = await page.locator('.run canvas.plots').boundingBox();
    const plot = st.runs[0].plot;
    await page.mouse.click(box.x + plot.left + plot.width * 0.75, box.y + 40);
    await waitFrames(page);
    const tPlot = (await page.evaluate(() => window.hribenchViewer.state())).t;
    check(near(tPlot, 15, 20 / plot.width + 1e-6), 'a click at 3/4 of the plot seeks to 15 s', String(tPlot));

    // the events list: as many entries as events.csv and the trace's episodes; a click seeks
    const { events, summary } = readRun(s1Arm);
    let episodes = 0;
    let unsafe = false;
    let contact = false;
    for (const row of trace) {
      const c = Number(row.clearance_m);
      if ((c < summary.safe_distance_m) !== unsafe) episodes++;
      if ((c <= 0) !== contact) episodes++;
      unsafe = c < summary.safe_distance_m;
      contact = c <= 0;
    }
    const links = page.locator('.run .events a');
    check((await links.count()) === events.length + episodes, 'one list entry per command and episode',
      `${await links.count()} vs ${events.length} + ${episodes}`);
    const third = links.nth(2);
    const tEvent = Number(await third.getAttribute('data-t'));
    await third.click();
    await waitFrames(page);
    shown = await page.textContent('#time');
    check(shown.startsWith(`t = ${tEvent.toFixed(2)} s`), 'clicking an event seeks to it', `${shown} for ${tEvent}`);
    check((await page.locator('.run .events li.current a').getAttribute('data-t')) === String(tEvent),
      'the event clicked is marked current');
    // next event from the start
    await page.keyboard.press('Home');
    await page.keyboard.press('n');
    await waitFrames(page);
    const first = Number(await links.nth(0).getAttribute('data-t'));
    check((await page.evaluate(() => window.hribenchViewer.state().t)) === first, 'n jumps to the first event');

    // play: about one second of run per second at 1x, four at 4x
    await page.evaluate(() => window.hribenchViewer.seek(2));
    await page.keyboard.press('Space');
    await page.waitForTimeout(1000);
    await page.keyboard.press('Space');
    const t1 = (await page.evaluate(() => window.hribenchViewer.state())).t - 2;
    check(t1 > 0.6 && t1 < 1.6, 'space plays at 1x and pauses', `${t1.toFixed(3)} s in 1 s`);
    await page.selectOption('#speed', '4');
    await page.evaluate(() => window.hribenchViewer.seek(2));
    await page.click('#play');
    await page.waitForTimeout(1000);
    check((await page.textContent('#play')) === 'Pause', 'the play button says Pause while playing');
    await page.click('#play');
    const t4 = (await page.evaluate(() => window.hribenchViewer.state())).t - 2;
    check(t4 > 2.4 && t4 < 6.4, 'at 4x about four seconds pass in one', `${t4.toFixed(3)} s in 1 s`);
    check(problems.length === 0, 'single run: no request and no console error', problems.join('; '));
    await page.close();
  }

  // side by side: one clock for both runs
  {
    const { page, problems } = await openPage(bothPage, { width: 1500, height: 1100 });
    const arm = readRun(s1Arm).trace;
    const base = readRun(s1Base).trace;
    await page.evaluate(() => window.hribenchViewer.seek(12.34));
    await waitFrames(page);
    let st = await page.evaluate(() => window.hribenchViewer.state());
    check(st.runs.length === 2, 'two runs on the page');
    const ra = rowAt(arm, 12.34);
    const rb = rowAt(base, 12.34);
    check(near(st.runs[0].robot.x, Number(ra.robot_x_m), 1e-9) && near(st.runs[1].robot.x, Number(rb.robot_x_m), 1e-9),
      'side by side: each robot where its own trace puts it at the one time');
    check(Number(ra.robot_x_m) !== Number(rb.robot_x_m), 'the two algorithms have moved the robot differently by 12.34 s');
    await page.screenshot({ path: path.join(shots, 'side-by-side-12.34s.png'), fullPage: true });
    await page.click('#play');
    await page.waitForTimeout(700);
    await page.click('#play');
    st = await page.evaluate(() => window.hribenchViewer.state());
    check(st.runs[0].t_row === st.runs[1].t_row && st.t > 12.34, 'side by side: playing moves both on one clock',
      `${st.runs[0].t_row} ${st.runs[1].t_row}`);
    // an event of the second run seeks both
    const link = page.locator('.run[data-run="1"] .events a').nth(1);
    const t = Number(await link.getAttribute('data-t'));
    await link.click();
    await waitFrames(page);
    st = await page.evaluate(() => window.hribenchViewer.state());
    check(st.t === t && near(st.runs[0].t_row, Number(rowAt(arm, t).t_s), 1e-9), "the second run's event seeks the first run too");
    check(problems.length === 0, 'side by side: no request and no console error', problems.join('; '));
    await page.close();
  }

  // walls are drawn where the scenario puts them
  {
    const { page, problems } = await openPage(path.join(wall, 'replay.html'), { width: 1100, height: 1000 });
    await page.evaluate(() => window.hribenchViewer.seek(9.0));
    await waitFrames(page);
    const st = await page.evaluate(() => window.hribenchViewer.state());
    const wallColour = await page.evaluate(() => {
      const v = window.hribenchViewer;
      const canvas = document.querySelector('.run canvas.scene');
      const dpr = canvas.width / canvas.clientWidth;
      const p = v.toPixel(0, -0.4, -1.5); // inside the wall behind the robot, x in [-0.45, -0.35]
      const d = canvas.getContext('2d').getImageData(Math.round(p.px * dpr), Math.round(p.py * dpr), 1, 1).data;
      return '#' + [d[0], d[1], d[2]].map((c) => c.toString(16).padStart(2, '0')).join('');
    });
    check(wallColour === st.colors.box, 'the wall is drawn at its place', wallColour);
    await page.screenshot({ path: path.join(shots, 'against-wall-9s.png'), fullPage: true });
    check(problems.length === 0, 'against-wall: no request and no console error', problems.join('; '));
    await page.close();
  }

  // embedded text stays text
  {
    const { page, problems } = await openPage(path.join(evil, 'replay.html'), { width: 1000, height: 900 });
    check((await page.evaluate(() => window.pwned)) === undefined, "a '</script>' in the data runs nothing");
    check((await page.textContent('.run h2')).startsWith(evilName), 'and is shown as it is', await page.textContent('.run h2'));
    check(problems.length === 0, 'escaped page: no request and no console error', problems.join('; '));
    await page.close();
  }

  // missed pings are listed where they happened, and seek like every event
  {
    const { page, problems } = await openPage(path.join(missed, 'replay.html'), { width: 1000, height: 900 });
    const items = page.locator('.run .events li.kind-missed-ping a');
    check((await items.count()) === 2, 'both missed pings are in the events list', String(await items.count()));
    check((await items.nth(0).textContent()) === '3.25 s · missed ping: s2, person at 0.41 m, no echo',
      'a missed ping without echo says so', await items.nth(0).textContent());
    check((await items.nth(1).textContent()) === '7.50 s · missed ping: s5, person at 0.33 m, read 0.72 m',
      'a missed ping with a too-far reading gives it', await items.nth(1).textContent());
    await items.nth(1).click();
    await waitFrames(page);
    check((await page.evaluate(() => window.hribenchViewer.state().t)) === 7.5, 'clicking a missed ping seeks to it');
    check(problems.length === 0, 'missed pings page: no request and no console error', problems.join('; '));
    await page.close();
  }

  // without the scenario the page still plays, and says what it left out
  {
    const { page, problems } = await openPage(bare, { width: 1000, height: 900 });
    check((await page.locator('.run .note').count()) === 1, 'a page drawn without the scenario says so');
    check(problems.length === 0, 'bare page: no request and no console error', problems.join('; '));
    await page.close();
  }
} finally {
  await browser.close();
}

console.log(`screenshots: ${shots}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
