// Themes: dark (the default), light, and projector (high contrast, larger type), switched with
// the T key and remembered.

const THEMES = ['dark', 'light', 'projector'] as const;
export type Theme = (typeof THEMES)[number];
const KEY = 'illum-theme';

export function currentTheme(): Theme {
  const t = document.documentElement.dataset.theme as Theme | undefined;
  return t && THEMES.includes(t) ? t : 'dark';
}

export function applyTheme(t: Theme) {
  document.documentElement.dataset.theme = t;
  document.documentElement.style.colorScheme = t === 'light' ? 'light' : 'dark';
  try {
    localStorage.setItem(KEY, t);
  } catch {
    /* not remembered */
  }
}

/** The remembered theme (or dark). */
export function restoreTheme() {
  let t: string | null = null;
  try {
    t = localStorage.getItem(KEY);
  } catch {
    /* none */
  }
  applyTheme(THEMES.includes(t as Theme) ? (t as Theme) : 'dark');
}

export function nextTheme(): Theme {
  const t = THEMES[(THEMES.indexOf(currentTheme()) + 1) % THEMES.length];
  applyTheme(t);
  return t;
}
