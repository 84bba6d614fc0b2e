import { defineConfig } from '@playwright/test';

// Drives Debian's chromium (never a downloaded browser) against the production build in dist/,
// served from a sub-path by a plain static server.
// PORT lets two checkouts run their suites side by side.
const port = Number(process.env.PORT ?? 4173);

export default defineConfig({
  testDir: 'tests',
  testMatch: /.*\.spec\.ts/,
  timeout: 60_000,
  expect: { timeout: 15_000 },
  workers: 2,
  // Tests, not files, are shared out: no spec depends on the order of its tests, and a file of
  // 133 per-slide tests run by one worker left the other idle for the last five minutes.
  fullyParallel: true,
  reporter: [['list']],
  retries: 0,
  use: {
    baseURL: `http://127.0.0.1:${port}/some/sub/path/`,
    viewport: { width: 1280, height: 720 },
    launchOptions: {
      executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
      args: ['--no-sandbox', '--disable-background-networking', '--disable-dev-shm-usage'],
    },
  },
  webServer: {
    command: `node tests/serve.mjs ${port} /some/sub/path/`,
    url: `http://127.0.0.1:${port}/some/sub/path/index.html`,
    reuseExistingServer: !process.env.CI,
    timeout: 30_000,
  },
});
