// bench_preview.mjs URL FRAMES DRAWS: milliseconds per frame in the
// texanim preview page (headless Chromium, WebGL2 on SwiftShader): the
// page draws DRAWS frames (cycling through FRAMES) into its float
// framebuffer and the canvas, then reads one pixel back, which waits for
// them all; two warm-up rounds first. Prints "ms_per_frame N".
import { launch } from './chromium.mjs';

const [url, frames, draws] = process.argv.slice(2);
const browser = await launch();
try {
  const page = await browser.newPage();
  await page.goto(url);
  await page.evaluate(() => window.taPreview.ready);
  const ms = await page.evaluate(([nf, n]) => {
    const T = window.taPreview;
    const round = () => {
      const t0 = performance.now();
      for (let i = 0; i < n; i++) T.frame(i % nf);
      T.finish();
      return (performance.now() - t0) / n;
    };
    round();
    round();
    return Math.min(round(), round(), round());
  }, [Number(frames), Number(draws)]);
  console.log('ms_per_frame ' + ms.toFixed(3));
} finally {
  await browser.close();
}
