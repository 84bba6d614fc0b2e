// Two windows of the same deck (the audience view and the presenter view) follow each other
// through a BroadcastChannel: the slide, both ways, and every widget's state, both ways. Each
// window ignores its own messages; a window applying a message does not send it on.

type Message =
  | { kind: 'slide'; from: string; n: number }
  | { kind: 'state'; from: string; n: number; id: string; state: unknown };

export class Sync {
  private readonly channel: BroadcastChannel | null;
  private readonly me = Math.random().toString(36).slice(2);

  constructor(
    onSlide: (n: number) => void,
    onState: (n: number, id: string, state: unknown) => void,
  ) {
    this.channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel('illum-deck') : null;
    if (this.channel)
      this.channel.onmessage = (ev: MessageEvent<Message>) => {
        const m = ev.data;
        if (!m || m.from === this.me) return;
        if (m.kind === 'slide' && Number.isInteger(m.n)) onSlide(m.n);
        else if (m.kind === 'state' && typeof m.id === 'string') onState(m.n, m.id, m.state);
      };
  }

  slide(n: number) {
    this.channel?.postMessage({ kind: 'slide', from: this.me, n } satisfies Message);
  }

  state(n: number, id: string, state: unknown) {
    this.channel?.postMessage({ kind: 'state', from: this.me, n, id, state } satisfies Message);
  }

  close() {
    this.channel?.close();
  }
}
