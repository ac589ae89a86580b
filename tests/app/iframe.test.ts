import { afterEach, describe, expect, it, vi } from 'vitest';
import type { LoadResult, Simulator, SimulatorEvents, SimulatorState } from '../../src/app/api.ts';
import { allowedOriginsFromUrl, connectToSimulator, installIframeProtocol } from '../../src/app/iframe.ts';

type Listener = (event: MessageEvent) => void;

/** A window that delivers posted messages asynchronously, with the sender's origin and a handle to reply. */
class FakeWindow {
  readonly listeners = new Set<Listener>();
  parent: unknown = this;
  readonly location: { origin: string; href: string; ancestorOrigins?: DOMStringList };
  readonly document = { referrer: '' };
  private readonly handles = new Map<
    FakeWindow,
    { postMessage(data: unknown, targetOrigin: string): void }
  >();

  constructor(origin: string, path = '/') {
    this.location = { origin, href: `${origin}${path}` };
  }
  addEventListener(_type: 'message', fn: Listener): void {
    this.listeners.add(fn);
  }
  removeEventListener(_type: 'message', fn: Listener): void {
    this.listeners.delete(fn);
  }
  /** This window as `from` sees it (the same object every time, as a WindowProxy). */
  handleFor(from: FakeWindow): { postMessage(data: unknown, targetOrigin: string): void } {
    let handle = this.handles.get(from);
    if (handle === undefined) {
      handle = {
        postMessage: (data, targetOrigin) => {
          if (targetOrigin !== '*' && targetOrigin !== this.location.origin) return; // not delivered
          const event = {
            data: structuredClone(data),
            origin: from.location.origin,
            source: from.handleFor(this),
          };
          setTimeout(() => {
            for (const fn of this.listeners) fn(event as unknown as MessageEvent);
          }, 0);
        },
      };
      this.handles.set(from, handle);
    }
    return handle;
  }
  asWindow(): Window {
    return this as unknown as Window;
  }
}

/** A simulator stub that records what it was asked. */
function stubSimulator() {
  const calls: string[] = [];
  const handlers = new Map<string, Set<(p: unknown) => void>>();
  const state = {
    timeS: 1.5,
    speed: 1,
    scene: undefined,
    drones: [],
    environment: {},
  } as unknown as SimulatorState;
  const sim = {
    loadScene: (s: string | object): Promise<LoadResult> => {
      calls.push(`loadScene ${typeof s}`);
      return Promise.resolve({ ok: false, problems: [{ path: '$', message: 'nope' }] });
    },
    command: (text: string) => {
      calls.push(`command ${text}`);
      return Promise.resolve(text === 'takeoff' ? 'ok' : 'error no');
    },
    getState: () => state,
    setSpeed: (f: number) => void calls.push(`setSpeed ${f}`),
    step: () => void calls.push('step'),
    reset: () => Promise.resolve({ ok: false, problems: [] } as LoadResult),
    on: (event: string, handler: (p: unknown) => void) => {
      const set = handlers.get(event) ?? new Set();
      handlers.set(event, set);
      set.add(handler);
      return () => set.delete(handler);
    },
  } as unknown as Simulator;
  const emit = <K extends keyof SimulatorEvents>(event: K, payload: SimulatorEvents[K]): void => {
    for (const h of handlers.get(event) ?? []) h(payload);
  };
  return { sim, calls, emit };
}

/** A host page at `hostOrigin` with the simulator page (at `frameOrigin`) in an iframe. */
function embed(hostOrigin: string, frameOrigin: string) {
  const host = new FakeWindow(hostOrigin);
  const frame = new FakeWindow(frameOrigin, '/index.html');
  frame.parent = host.handleFor(frame);
  const iframe = {
    ownerDocument: { defaultView: host },
    contentWindow: frame.handleFor(host),
  } as unknown as HTMLIFrameElement;
  return { host, frame, iframe };
}

const settle = (ms = 30): Promise<void> => new Promise((r) => setTimeout(r, ms));

afterEach(() => vi.restoreAllMocks());

describe('iframe protocol', () => {
  it('reads the allow-list from the page URL', () => {
    expect(
      allowedOriginsFromUrl('https://sim.example/?allow=https://a.example,https://b.example:8443/x'),
    ).toEqual(['https://a.example', 'https://b.example:8443']);
    vi.spyOn(console, 'warn').mockImplementation(() => undefined);
    expect(allowedOriginsFromUrl('https://sim.example/?allow=nonsense,,')).toEqual([]);
    expect(allowedOriginsFromUrl('https://sim.example/')).toEqual([]);
  });

  it('lets an allowed host drive the simulator and forwards events to it', async () => {
    const { frame, iframe } = embed('https://host.example', 'https://sim.example');
    const { sim, calls, emit } = stubSimulator();
    installIframeProtocol(sim, ['https://host.example'], frame.asWindow());
    const client = connectToSimulator(iframe, 'https://sim.example');
    const replies: string[] = [];
    client.on('reply', (r) => replies.push(r.reply));
    await expect(client.command('takeoff')).resolves.toBe('ok');
    await expect(client.getState()).resolves.toMatchObject({ timeS: 1.5 });
    await expect(client.loadScene({ metadata: {} })).resolves.toMatchObject({ ok: false });
    await client.setSpeed(Number.POSITIVE_INFINITY);
    await client.step();
    expect(calls).toEqual(['command takeoff', 'loadScene object', 'setSpeed Infinity', 'step']);
    emit('reply', { command: 'takeoff', id: 'alpha', reply: 'ok', timeS: 2 });
    await settle();
    expect(replies).toEqual(['ok']);
    client.dispose();
  });

  it('refuses a foreign origin: nothing happens and a warning is logged', async () => {
    const { frame, iframe } = embed('https://evil.example', 'https://sim.example');
    const { sim, calls, emit } = stubSimulator();
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => undefined);
    installIframeProtocol(sim, ['https://host.example'], frame.asWindow());
    const client = connectToSimulator(iframe, 'https://sim.example');
    const answered = vi.fn();
    const events = vi.fn();
    client.on('reply', events);
    void client.command('takeoff').then(answered, answered);
    await settle(200);
    emit('reply', { command: 'takeoff', id: 'alpha', reply: 'ok', timeS: 2 });
    await settle();
    expect(calls).toEqual([]);
    expect(answered).not.toHaveBeenCalled();
    expect(events).not.toHaveBeenCalled();
    expect(warn).toHaveBeenCalled();
    expect(String(warn.mock.calls[0]?.[0])).toMatch(/refused a message from https:\/\/evil\.example/);
    client.dispose();
    await settle();
    expect(answered).toHaveBeenCalledTimes(1); // rejected: connection closed
  });

  it('always allows the page’s own origin and answers unknown operations with an error', async () => {
    const { frame, iframe } = embed('https://sim.example', 'https://sim.example');
    const { sim } = stubSimulator();
    installIframeProtocol(sim, [], frame.asWindow());
    const host = (iframe.ownerDocument.defaultView as unknown as FakeWindow) ?? undefined;
    const answers: unknown[] = [];
    host.addEventListener('message', (e) => answers.push(e.data));
    frame.handleFor(host).postMessage({ quadsim: 1, id: 9, op: 'fly', args: [] }, 'https://sim.example');
    await settle();
    expect(answers).toContainEqual({ quadsim: 1, id: 9, ok: false, error: "unknown operation 'fly'" });
    const client = connectToSimulator(iframe, 'https://sim.example');
    await expect(client.command('up 10')).resolves.toBe('error no');
    client.dispose();
  });

  it('ignores answers from another origin than the simulator’s', async () => {
    const { host, iframe } = embed('https://host.example', 'https://sim.example');
    const intruder = new FakeWindow('https://evil.example');
    const client = connectToSimulator(iframe, 'https://sim.example');
    const pending = client.command('takeoff');
    const seen = vi.fn();
    pending.then(seen, seen);
    host.handleFor(intruder).postMessage({ quadsim: 1, id: 1, ok: true, result: 'ok' }, '*');
    await settle();
    expect(seen).not.toHaveBeenCalled();
    client.dispose();
    await expect(pending).rejects.toThrow('connection closed');
  });
});
