// The core's catalog as the front end reads it: defaults, parameter ranges and experiment
// ladders come from here (generated from the Rust entries), never from numbers copied into TS.

import type { EntryInfo, ExperimentInfo, Kind } from './generated/core';
import { catalog } from './client';

function find(list: EntryInfo[], name: string, what: string): EntryInfo {
  const e = list.find((x) => x.name === name);
  if (!e) throw new Error(`the catalog has no ${what} '${name}'`);
  return e;
}

export const scene = (name: string) => find(catalog.scenes, name, 'scene');
export const trace = (name: string) => find(catalog.traces, name, 'trace');

export function experiment(name: string): ExperimentInfo {
  const e = catalog.experiments.find((x) => x.name === name);
  if (!e) throw new Error(`the catalog has no experiment '${name}'`);
  return e;
}

/** A fresh copy of an entry's defaults (a scene's or a trace's). */
export function defaults<T>(entry: EntryInfo): T {
  return structuredClone(entry.defaults) as T;
}

/** The spec of the field at `path` (`illumination.material.kd`) of an entry's parameters. */
export function spec(entry: EntryInfo, path: string): Kind {
  let k: Kind = entry.spec;
  for (const name of path.split('.')) {
    while (k.kind === 'optional') k = k.inner;
    if (k.kind !== 'object') throw new Error(`${entry.name}: ${path} is not a field`);
    const f = k.fields.find((x) => x.name === name);
    if (!f) throw new Error(`${entry.name}: no field ${path}`);
    k = f as Kind;
  }
  while (k.kind === 'optional') k = k.inner;
  return k;
}

/** The `[min, max]` of a number, integer, colour or vector field. */
export function range(entry: EntryInfo, path: string): { min: number; max: number } {
  const k = spec(entry, path);
  if ('min' in k && 'max' in k) return { min: k.min, max: k.max };
  throw new Error(`${entry.name}: ${path} has no range`);
}

/** The options of a choice field (a choice list's items too). */
export function options(entry: EntryInfo, path: string): string[] {
  let k = spec(entry, path);
  if (k.kind === 'list') k = k.item;
  if (k.kind === 'choice') return k.options;
  throw new Error(`${entry.name}: ${path} is not a choice`);
}
