// The URL hash: `#/25` names a slide; `#/25?lambert-sphere={...}` adds a widget's state.

export interface Location {
  n: number;
  widgets: Record<string, unknown>;
}

export function formatHash(loc: Location): string {
  const params = new URLSearchParams();
  for (const [id, state] of Object.entries(loc.widgets)) params.set(id, JSON.stringify(state));
  const q = params.toString();
  return `#/${loc.n}${q ? '?' + q : ''}`;
}

/** Parses the hash; a malformed one gives a message instead (the deck shows it and goes on). */
export function parseHash(hash: string): Location | { error: string } {
  if (hash === '' || hash === '#' || hash === '#/') return { n: 0, widgets: {} };
  const m = /^#\/(\d{1,6})(?:\?(.*))?$/.exec(hash);
  if (!m) return { error: `Could not read the link "${hash.slice(0, 60)}"; showing the title slide.` };
  const entries: [string, unknown][] = [];
  const params = new URLSearchParams(m[2] ?? '');
  for (const [id, text] of params) {
    try {
      entries.push([id, JSON.parse(text)]);
    } catch {
      // Not JSON: the widget receives the raw text, rejects it with a message and uses defaults.
      entries.push([id, text]);
    }
  }
  // fromEntries makes every key an own property, `__proto__` included (an assignment would
  // set the object's prototype instead).
  return { n: Number(m[1]), widgets: Object.fromEntries(entries) };
}
