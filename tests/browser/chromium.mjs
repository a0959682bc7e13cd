// chromium.mjs: Debian's Chromium, headless, through playwright-core (no
// browser download; playwright gives it a new empty profile). $CHROMIUM
// names another executable. WebGL2 runs on SwiftShader (ANGLE's Vulkan
// back end on the CPU), as Chromium does on a machine without a GPU; the
// flags keep it off the network.
import { chromium } from 'playwright-core';

export const executable = process.env.CHROMIUM || '/usr/bin/chromium';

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
