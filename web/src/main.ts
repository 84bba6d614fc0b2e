// Entry point: the deck (or, with `?presenter`, the presenter view; with `?print`, the print
// view). Widgets and the wasm engine load lazily.

import './styles.css';
import { Deck } from './deck/deck';
import { printView } from './deck/print';
import { loadSlides } from './deck/slides';
import { restoreTheme } from './deck/theme';
import { engine } from './engine/client';

const app = document.getElementById('app')!;
try {
  restoreTheme();
  const query = new URLSearchParams(location.search);
  const slides = loadSlides();
  let deck: Deck | null = null;
  if (query.has('print')) void printView(app, slides);
  else {
    deck = new Deck(app, slides, query.has('presenter') ? 'presenter' : 'audience');
    deck.start();
  }
  // A handle for tests and for curious students in the console.
  (window as unknown as { illum: unknown }).illum = {
    deck,
    engine,
    testPanic: (message = 'injected') =>
      engine.request('test-panic', { kind: 'test-panic', message }).catch((e: unknown) => String(e)),
  };
} catch (e) {
  app.textContent = `Illum could not start: ${e instanceof Error ? e.message : e}`;
}
