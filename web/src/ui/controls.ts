// Shared parameter controls: a labelled slider with its value, a select, a toggle; and the range
// a control offers, never beyond what the core accepts.

import { range } from '../engine/catalog';
import type { EntryInfo } from '../engine/generated/core';

/** The part of `ui` (the range a control offers: an interactive choice) that the core accepts at
 * `path` of `entry`. */
export function offered<R extends { min: number; max: number }>(entry: EntryInfo, path: string, ui: R): R {
  const core = range(entry, path);
  return { ...ui, min: Math.max(ui.min, core.min), max: Math.min(ui.max, core.max) };
}

export interface SliderSpec {
  key: string;
  label: string; // may contain simple HTML (sub/sup)
  min: number;
  max: number;
  step: number;
  value: number;
  /** Decimals of the value shown beside the slider (default 2). */
  digits?: number;
  /** How the value is shown, when not as a decimal (a slider over log₁₀ n showing n). */
  format?: (v: number) => string;
}

export function slider(spec: SliderSpec, onInput: (v: number) => void): { el: HTMLElement; set(v: number): void } {
  const el = document.createElement('label');
  el.className = 'control';
  const name = document.createElement('span');
  name.className = 'control-name';
  name.innerHTML = spec.label;
  const input = document.createElement('input');
  input.type = 'range';
  input.min = String(spec.min);
  input.max = String(spec.max);
  input.step = String(spec.step);
  input.value = String(spec.value);
  input.dataset.param = spec.key;
  input.setAttribute('aria-label', spec.key);
  const out = document.createElement('output');
  const show = (v: number) => (out.textContent = spec.format ? spec.format(v) : v.toFixed(spec.digits ?? 2));
  show(spec.value);
  input.addEventListener('input', () => {
    const v = Number(input.value);
    show(v);
    onInput(v);
  });
  el.append(name, input, out);
  return {
    el,
    set(v: number) {
      input.value = String(v);
      show(v);
    },
  };
}

export function select(
  key: string,
  label: string,
  options: { value: string; text: string }[],
  value: string,
  onChange: (v: string) => void,
): HTMLElement {
  const el = document.createElement('label');
  el.className = 'control';
  const name = document.createElement('span');
  name.className = 'control-name';
  name.textContent = label;
  const sel = document.createElement('select');
  sel.dataset.param = key;
  sel.setAttribute('aria-label', key);
  for (const o of options) {
    const opt = document.createElement('option');
    opt.value = o.value;
    opt.textContent = o.text;
    sel.append(opt);
  }
  sel.value = value;
  sel.addEventListener('change', () => onChange(sel.value));
  el.append(name, sel);
  return el;
}

/** A labelled checkbox. */
export function toggle(key: string, label: string, checked: boolean, onChange: (v: boolean) => void): { el: HTMLElement; set(v: boolean): void } {
  const el = document.createElement('label');
  el.className = 'control control-toggle';
  const input = document.createElement('input');
  input.type = 'checkbox';
  input.checked = checked;
  input.dataset.param = key;
  input.setAttribute('aria-label', key);
  input.addEventListener('change', () => onChange(input.checked));
  const name = document.createElement('span');
  name.className = 'control-name';
  name.innerHTML = label;
  el.append(input, name);
  return {
    el,
    set(v: boolean) {
      input.checked = v;
    },
  };
}
