// chromium.mjs: Debian's Chromium, headless, through playwright-core (no
// browser download; playwright gives it a new empty profile). $CHROMIUM
// names another executable; otherwise the first `chromium` on PATH.
// WebGL2 runs on SwiftShader (ANGLE's Vulkan back end on the CPU), as
// Chromium does on a machine without a GPU; the flags keep it off the
// network.
import { accessSync, constants } from 'node:fs';
import { delimiter, join } from 'node:path';
import { chromium } from 'playwright-core';

// $CHROMIUM, else the first `chromium` on PATH (as tests/require.sh finds it).
function findChromium() {
  if (process.env.CHROMIUM) return process.env.CHROMIUM;
  for (const dir of (process.env.PATH || '').split(delimiter)) {
    if (!dir) continue;
    try {
      accessSync(join(dir, 'chromium'), constants.X_OK);
      return join(dir, 'chromium');
    } catch {
      // not here
    }
  }
  return '/usr/bin/chromium';
}

export const executable = findChromium();

export function launch() {
  return chromium.launch({
    executablePath: executable,
    headless: true,
    args: [
      '--no-sandbox', // root in CI, no user namespaces
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync',
    ],
  });
}
