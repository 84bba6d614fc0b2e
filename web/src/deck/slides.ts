// Loads the lecture's slides (slides/NNN-slug.md) and parses their front matter.

export interface Slide {
  /** 0-based position in the lecture; the URL hash uses it (#/25). */
  n: number;
  /** The number printed on the original slide, where it shows one. */
  number?: number;
  title: string;
  section: string;
  widgets: string[];
  /** Markdown body with $…$ / $$…$$ math. */
  body: string;
  /** The lecturer's notes (the part of the file after a `## Notes` line), shown in the
   * presenter view only. */
  notes: string;
  file: string;
}

const files = import.meta.glob('../../../slides/*.md', {
  query: '?raw',
  import: 'default',
  eager: true,
}) as Record<string, string>;

/** Parses one scalar of our YAML subset: numbers, quoted or bare strings, flow lists. */
function parseScalar(raw: string): unknown {
  const v = raw.trim();
  if (v.startsWith('[') && v.endsWith(']')) {
    const inner = v.slice(1, -1).trim();
    return inner === '' ? [] : inner.split(',').map((s) => parseScalar(s));
  }
  if (v.startsWith('"') && v.endsWith('"') && v.length >= 2) return JSON.parse(v);
  if (v.startsWith("'") && v.endsWith("'") && v.length >= 2) return v.slice(1, -1).replace(/''/g, "'");
  if (/^-?\d+$/.test(v)) return Number(v);
  return v;
}

export function parseSlide(file: string, text: string): Slide {
  const m = /^---\r?\n([\s\S]*?)\r?\n---\r?\n?([\s\S]*)$/.exec(text);
  if (!m) throw new Error(`${file}: missing front matter`);
  const meta: Record<string, unknown> = {};
  for (const line of m[1].split(/\r?\n/)) {
    const hash = line.search(/\s#\s/);
    const clean = hash >= 0 && !line.includes('"') ? line.slice(0, hash) : line;
    const kv = /^([A-Za-z_]+):\s*(.*)$/.exec(clean);
    if (kv) meta[kv[1]] = parseScalar(kv[2]);
  }
  if (typeof meta.n !== 'number') throw new Error(`${file}: front matter needs n`);
  const [body, notes = ''] = m[2].split(/^## Notes[ \t]*\r?$/m);
  return {
    n: meta.n,
    number: typeof meta.number === 'number' ? meta.number : undefined,
    title: String(meta.title ?? ''),
    section: String(meta.section ?? ''),
    widgets: Array.isArray(meta.widgets) ? meta.widgets.map(String) : [],
    body,
    notes: notes.trim(),
    file,
  };
}

export function loadSlides(): Slide[] {
  return Object.entries(files)
    .map(([path, text]) => parseSlide(path.split('/').pop() ?? path, text))
    .sort((a, b) => a.n - b.n);
}
