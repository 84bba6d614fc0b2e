// Types of tests/pdf.mjs, the printer behind `npm run pdf`, for the Playwright specs.
import type { Page } from '@playwright/test';

export function writePdf(page: Page, path?: string): Promise<Buffer>;
export function pdfPages(bytes: Uint8Array): number;
