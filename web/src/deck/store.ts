// Widget states remembered per slide in the browser's storage: the print view shows every widget
// as it was last left, and a reload of any window finds what its URL does not hold.

const KEY = 'illum-widget-states';

type Store = Record<string, Record<string, unknown>>;

function load(): Store {
  try {
    const v = JSON.parse(localStorage.getItem(KEY) ?? '{}');
    return v && typeof v === 'object' && !Array.isArray(v) ? (v as Store) : {};
  } catch {
    return {};
  }
}

export function remember(n: number, id: string, state: unknown) {
  try {
    const s = load();
    const slide = Object.hasOwn(s, String(n)) ? s[String(n)] : {};
    slide[id] = state;
    s[String(n)] = slide;
    localStorage.setItem(KEY, JSON.stringify(s));
  } catch {
    /* storage full or unavailable: nothing to remember */
  }
}

export function recall(n: number, id: string): unknown {
  const slide = load()[String(n)];
  return slide && Object.hasOwn(slide, id) ? slide[id] : undefined;
}
