// Headless Debian Chromium driven by playwright-core (no browser download: executablePath).
import { chromium } from 'playwright-core';
import { existsSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

export const chromiumPath = process.env.LINTEL_CHROMIUM || '/usr/bin/chromium';

/// The flags a closed network and a root user need (playwright gives it a fresh profile), and
/// SwiftShader for WebGL without a GPU.
export async function launch() {
  if (!existsSync(chromiumPath)) throw new Error(`no Chromium at ${chromiumPath} (apt-get install chromium)`);
  return chromium.launch({
    executablePath: chromiumPath,
    args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
}

/// Opens `file` (a page of lintel view) and waits until the viewer has drawn its first frame.
/// Every console error and page error is collected in `errors`.
export async function openPage(browser, file, { width = 1280, height = 800 } = {}) {
  const page = await browser.newPage({ viewport: { width, height } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(pathToFileURL(file).href);
  await page.waitForFunction(() => window.lintelViewer && (window.lintelViewer.error ||
    (window.lintelViewer.ready && window.lintelViewer.frames() > 0)), null, { timeout: 60000 });
  return { page, errors };
}
