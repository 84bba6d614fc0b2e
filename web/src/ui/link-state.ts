// Reading a widget's state from a link. Every field is optional; a present field that is not
// acceptable is left at the widget's default and named in `problems`, which the widget shows.
// The widget checks what it owns (a step, a toggle) and the choices it offers narrower than the
// core's; the core then checks the parameters the state stands for (`restoreLink`), so a link the
// page accepts is one the core accepts.

import type { EngineApi as Engine } from '../engine/client';
import type { Kit } from './kit';

const isFiniteNumber = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);

/** A value as a message shows it: strings bare, the rest as compact JSON. */
function shown(v: unknown): string {
  return typeof v === 'string' ? v : (JSON.stringify(v) ?? String(v)).replace(/,/g, ', ');
}

/** `problem` with the default the widget keeps instead. */
export function withDefault(problem: string, value: unknown): string {
  return value === undefined ? problem : `${problem} (kept the default ${shown(value)})`;
}

/** The core's message `problem` ("illumination.ia: must be …", "light[0]: …") with the default
 * of its field in `values` (a sanitized value, which holds the default wherever a field was
 * refused). */
export function withDefaultAt(problem: string, values: unknown): string {
  const colon = problem.indexOf(': ');
  if (colon < 0) return problem;
  let v: unknown = values;
  // Own fields only: a link may name `constructor` or `__proto__`, which every object inherits.
  for (const k of problem.slice(0, colon).split('[')[0].split('.'))
    v = v !== null && typeof v === 'object' && Object.hasOwn(v, k) ? (v as Record<string, unknown>)[k] : undefined;
  return withDefault(problem, v);
}

export class LinkState {
  private readonly found: string[] = [];
  private readonly fields: Record<string, unknown>;
  /** The fields some reader asked for: the rest are not the widget's. */
  private readonly asked = new Set<string>();

  /** What was wrong, once every field has been read: each rejected field with the default it
   * keeps, and the fields no reader asked for, named and dropped. */
  get problems(): string[] {
    const unknown = Object.keys(this.fields).filter((k) => !this.asked.has(k));
    if (unknown.length === 0) return this.found;
    const names = unknown.slice(0, 5).map((k) => `'${k.length > 40 ? k.slice(0, 40) + '…' : k}'`);
    const more = unknown.length > 5 ? ` and ${unknown.length - 5} more` : '';
    return [...this.found, `${names.join(', ')}${more} ${unknown.length === 1 ? 'is not a field' : 'are not fields'} of this widget; dropped`];
  }

  /** `defaults` are named in the problems (the value each rejected field keeps). */
  constructor(
    raw: unknown,
    private readonly defaults: Record<string, unknown> = {},
  ) {
    this.fields = {};
    if (raw === undefined) return;
    if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) this.found.push('state is not an object');
    else this.fields = raw as Record<string, unknown>;
  }

  /** Hands the field to `set` when it is present and passes `ok`; otherwise records
   * "`key` must be `rule`". An absent field is no problem. */
  read<T>(key: string, ok: (v: unknown) => v is T, set: (v: T) => void, rule: string) {
    this.asked.add(key);
    if (!Object.hasOwn(this.fields, key)) return;
    const v = this.fields[key];
    if (ok(v)) set(v);
    else this.found.push(withDefault(`${key} must be ${rule}`, this.defaults[key]));
  }

  /** Marks fields that another checker reads (the core, for the parameters it names itself). */
  checkedElsewhere(keys: Iterable<string>) {
    for (const k of keys) this.asked.add(k);
  }

  /** Records a problem that a reader found by its own rule (a field fine alone, wrong with another). */
  note(problem: string) {
    this.found.push(problem);
  }

  /** Hands a present field to `set` unchecked: the core checks it (see `restoreLink`). */
  raw(key: string, set: (v: unknown) => void) {
    this.asked.add(key);
    if (Object.hasOwn(this.fields, key)) set(this.fields[key]);
  }

  number(key: string, lo: number, hi: number, set: (v: number) => void) {
    this.read(key, (v): v is number => isFiniteNumber(v) && v >= lo && v <= hi, set, `a number in [${lo}, ${hi}]`);
  }

  /** `note` is appended to the rule, e.g. "for the sphere". */
  integer(key: string, lo: number, hi: number, set: (v: number) => void, note = '') {
    const ok = (v: unknown): v is number => isFiniteNumber(v) && Number.isInteger(v) && v >= lo && v <= hi;
    this.read(key, ok, set, `an integer in [${lo}, ${hi}]${note ? ' ' + note : ''}`);
  }

  boolean(key: string, set: (v: boolean) => void) {
    this.read(key, (v): v is boolean => typeof v === 'boolean', set, 'true or false');
  }

  oneOf<T extends string | number>(key: string, options: readonly T[], set: (v: T) => void) {
    this.read(key, (v): v is T => options.includes(v as T), set, `one of ${options.join(', ')}`);
  }
}

/** How a widget's state stands for the parameters of a catalog entry. */
export interface CoreParams<S> {
  entry: string;
  /** The entry's parameters that state `s` stands for. */
  params: (s: S) => unknown;
  /** The state field behind each parameter path, matched by prefix (`scene.illumination.lights`
   * → `light`), so that the core's messages name the field the link wrote. */
  fields: Record<string, keyof S & string>;
}

/** The state field behind the core's message `problem` ("scene.mesh: unknown value …"), and the
 * message in the state's words. */
function blame<S>(problem: string, fields: CoreParams<S>['fields']): { field?: keyof S & string; text: string } {
  const colon = problem.indexOf(': ');
  const path = colon < 0 ? '' : problem.slice(0, colon);
  const prefix = Object.keys(fields)
    .filter((p) => path === p || path.startsWith(p + '.') || path.startsWith(p + '['))
    .sort((a, b) => b.length - a.length)[0];
  if (prefix === undefined) return { text: problem };
  return { field: fields[prefix], text: `${fields[prefix]}: ${problem.slice(colon + 2)}` };
}

/** Restores a widget's state from a link's `raw` JSON. `read` takes what the widget checks itself
 * (fields it owns, choices it offers narrower than the core's) into a copy of `defaults`; then the
 * core checks the parameters that state stands for, and each field behind a parameter it refuses
 * goes back to its default. Every problem names the field and the default kept. */
export async function restoreLink<S extends object>(
  engine: Engine,
  raw: unknown,
  defaults: S,
  read: (link: LinkState, s: S) => void,
  core: CoreParams<S>,
): Promise<{ state: S; problems: string[] }> {
  const fallback = defaults as Record<string, unknown>;
  const link = new LinkState(raw, fallback);
  const state = structuredClone(defaults);
  read(link, state);
  const problems = [...link.problems];
  // Twice at most: a field put back to its default could, in principle, clash with another.
  for (let round = 0; round < 2; round++) {
    let checked;
    try {
      checked = await engine.sanitize(core.entry, core.params(state));
    } catch (e) {
      problems.push(`the link could not be checked (${e instanceof Error ? e.message : e})`);
      return { state: structuredClone(defaults), problems };
    }
    if (checked.problems.length === 0) return { state, problems };
    for (const p of checked.problems) {
      const { field, text } = blame(p, core.fields);
      if (field === undefined) {
        problems.push(text);
        return { state: structuredClone(defaults), problems };
      }
      (state as Record<string, unknown>)[field] = structuredClone(fallback[field]);
      problems.push(withDefault(text, fallback[field]));
    }
  }
  return { state: structuredClone(defaults), problems };
}

/** Starts a widget from its link: restores the state (`restoreLink`), shows what was ignored, and
 * hands the state to `start`, unless the widget was destroyed meanwhile. */
export function startFromLink<S extends object>(
  kit: Kit,
  defaults: S,
  read: (link: LinkState, s: S) => void,
  core: CoreParams<S>,
  start: (s: S) => void,
) {
  void restoreLink(kit.ctx.engine, kit.ctx.initialState, defaults, read, core).then((r) => {
    if (kit.destroyed) return;
    kit.showProblems(r.problems);
    start(r.state);
  });
}
