import type { Page } from '@playwright/test';

export interface MemoryFigures {
  changes: number;
  js_heap_bytes_before: number;
  js_heap_bytes_after: number;
  js_heap_growth_pct: number;
  wasm_bytes_before: number;
  wasm_bytes_after: number;
  wasm_growth_pct: number | null;
  wasm_levelled: boolean;
  wasm_extra_changes: number;
  wasm_ceiling_bytes: number;
  wasm_ceiling_growth_pct: number | null;
}

export function memoryStress(page: Page, options?: { count?: number; warmup?: number; seed?: number; phase?: number; maxPhases?: number }): Promise<MemoryFigures>;
