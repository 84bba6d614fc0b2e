// The mapping widgets by id: one generic widget (./mapping) configured per slide.

import type { MountFn } from '../ui/registry';
import { widget, type Config } from './mapping';
import { ENV_PRESETS } from './mapping-presets-env';
import { FILTER_PRESETS } from './mapping-presets-filter';
import { TEXTURE_PRESETS } from './mapping-presets-texture';

const PRESETS: Record<string, Config> = { ...ENV_PRESETS, ...TEXTURE_PRESETS, ...FILTER_PRESETS };

export function mountFor(id: string): MountFn {
  const cfg = PRESETS[id];
  if (!cfg) throw new Error(`no mapping widget '${id}'`);
  return widget(id, cfg);
}
