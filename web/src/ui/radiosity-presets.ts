// Per-slide settings of the radiosity widgets that serve several slides: each slide opens its
// widget in the setting that makes that slide's point (a link or a remembered state still wins),
// and a "setting" menu switches between them. A preset only names widget state; the widget
// computes everything as usual.

import { select } from './controls';

export interface Preset<S> {
  key: string;
  /** The menu's text. */
  text: string;
  /** The slides that open in this setting. */
  slides: number[];
  state: Partial<S>;
  /** One sentence: what to look at in this setting. */
  point: string;
}

/** The slide the widget is shown on (the deck and the print view mark an ancestor), or null. */
export function slideOf(root: HTMLElement): number | null {
  const v = root.closest<HTMLElement>('[data-slide]')?.dataset.slide;
  const n = v === undefined ? NaN : Number(v);
  return Number.isInteger(n) ? n : null;
}

/** The preset of the widget's slide (the first one elsewhere). */
export function presetOf<S>(presets: Preset<S>[], root: HTMLElement): Preset<S> {
  const n = slideOf(root);
  return presets.find((p) => n !== null && p.slides.includes(n)) ?? presets[0];
}

/** The widget's defaults in the setting of its slide. */
export function withPreset<S extends object>(defaults: S, preset: Preset<S>): S {
  return { ...structuredClone(defaults), ...structuredClone(preset.state) };
}

/** The presets whose fields `s` has (every field any preset sets but those in `ignore`, compared
 * with the preset's value or else the default); none for a setting of the user's own. */
export function matching<S extends object>(presets: Preset<S>[], defaults: S, s: S, ignore: string[] = []): Preset<S>[] {
  const keys = [...new Set(presets.flatMap((p) => Object.keys(p.state)))].filter((k) => !ignore.includes(k)) as (keyof S)[];
  const full = (p: Preset<S>) => withPreset(defaults, p);
  return presets.filter((p) => keys.every((k) => JSON.stringify(full(p)[k]) === JSON.stringify(s[k])));
}

export interface PresetControl<S> {
  el: HTMLElement;
  /** Shows the preset the state matches (and its point), or "own setting". */
  sync(s: S): void;
}

/** The "setting" menu and the line with the setting's point; `apply` gets the chosen preset.
 * Fields in `ignore` (a camera the user turns) do not leave the setting. */
export function presetControl<S extends object>(
  root: HTMLElement,
  presets: Preset<S>[],
  defaults: S,
  apply: (p: Preset<S>) => void,
  ignore: string[] = [],
): PresetControl<S> {
  const OWN = '';
  // Where several presets fit (they differ only in ignored fields), the one last chosen — at
  // first the slide's own — is shown; the choice outlives a rebuild of the controls.
  const chosen = () => presets.find((p) => p.key === root.dataset.presetChosen) ?? presetOf(presets, root);
  const options = [...presets.map((p) => ({ value: p.key, text: p.text })), { value: OWN, text: 'own setting' }];
  const menu = select('preset', 'setting', options, presets[0].key, (v) => {
    const p = presets.find((x) => x.key === v);
    if (!p) return;
    root.dataset.presetChosen = p.key;
    apply(p);
  });
  const point = document.createElement('p');
  point.className = 'rad-note rad-point';
  point.dataset.role = 'point';
  const el = document.createElement('div');
  el.className = 'rad-preset';
  el.append(menu, point);
  return {
    el,
    sync(s: S) {
      const fits = matching(presets, defaults, s, ignore);
      const p = fits.includes(chosen()) ? chosen() : (fits[0] ?? null);
      (menu.querySelector('select') as HTMLSelectElement).value = p?.key ?? OWN;
      point.textContent = p?.point ?? 'Your own setting: choose a setting above to return to one of the slides’ examples.';
      root.dataset.preset = p?.key ?? '';
    },
  };
}
