// Runs the tools in this folder (not part of `npm test`):
//   npx playwright test --config tests/tools/survey.config.ts
// against the production build in dist/, like the suite.
import base from '../../playwright.config';
import { defineConfig } from '@playwright/test';

export default defineConfig({
  ...base,
  testDir: '.',
  testMatch: /.*\.pw\.ts/,
  workers: 1,
  timeout: 900_000,
  webServer: { ...(base.webServer as object), cwd: '../..' } as typeof base.webServer,
});
