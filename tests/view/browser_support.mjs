// What the browser tests of tests/view share: the system's chromium driven by playwright-core
// (installed by scripts/install-deps with `npm ci` here), pages opened from file:// with every
// request and console error recorded, and a small CSV reader.
import fs from 'node:fs';
import { pathToFileURL } from 'node:url';

/// Debian's chromium (scripts/install-deps); HRIBENCH_CHROMIUM overrides it.
export const CHROMIUM = process.env.HRIBENCH_CHROMIUM || '/usr/bin/chromium';

/// Ends the test as skipped (ctest SKIP_RETURN_CODE 77), saying why.
export function skip(why) {
  console.log(`SKIP: ${why}`);
  process.exit(77);
}

/// rows of a CSV with a header, as objects of strings (no quoting: our tables have none)
export function parseCsv(text) {
  const lines = text.split('\n').filter((l) => l.length > 0 && !l.startsWith('#'));
  const header = lines[0].split(',');
  return lines.slice(1).map((line) => {
    const fields = line.split(',');
    return Object.fromEntries(header.map((name, k) => [name, fields[k]]));
  });
}

/// Waits until the page has drawn two more animation frames.
export function waitFrames(page) {
  return page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
}

/// Starts headless chromium. openPage(file, viewport, before) loads a page from file:// and
/// returns {page, problems, url}: `problems` collects every request other than the page
/// itself, every failed request, console error and uncaught exception, so a test can require
/// none. `before(context, page)`, when given, runs before the page is loaded.
export async function openBrowser() {
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (e) {
    console.error('playwright-core is not installed: run scripts/install-deps (npm ci in tests/view)');
    process.exit(1);
  }
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    // root in a container has no user namespaces for chromium's sandbox
    args: ['--no-sandbox', '--disable-gpu'],
  });
  async function openPage(file, viewport, before) {
    const url = pathToFileURL(fs.realpathSync(file)).href;
    const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
    const page = await context.newPage();
    const problems = [];
    page.on('request', (req) => {
      if (req.url() !== url) problems.push(`request ${req.url()}`);
    });
    page.on('requestfailed', (req) => problems.push(`failed request ${req.url()}`));
    page.on('console', (msg) => {
      if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`);
    });
    page.on('pageerror', (err) => problems.push(`uncaught: ${err.message}`));
    const close = page.close.bind(page);
    page.close = async () => {
      await close();
      await context.close();
    };
    if (before) await before(context, page);
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.hribenchViewer !== undefined);
    return { page, problems, url };
  }
  return { browser, openPage };
}
