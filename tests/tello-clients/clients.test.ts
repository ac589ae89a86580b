/**
 * Real-client tests: unmodified djitellopy 2.5.0 and tello-asyncio 2.1.3 (PyPI, in .venv/tello,
 * scripts/setup-python.sh) fly `quadsim serve` through the same-machine route
 * (scripts/tello-netns.sh): the server runs in a network namespace with one address per drone, the
 * client on the host binds 8889/8890 (and 11111) itself as it always does.
 *
 * The clients' answers are asserted, and so are the drones' positions in the simulation: at every
 * checkpoint the Python script waits while the test asks the server (serve-probe.ts: startServer,
 * the code behind `quadsim serve`) where every drone is. Two tests start `quadsim serve` itself, as
 * the README tells users to. The harness (namespace, server, client runs): harness.ts.
 *
 * Runs as root on Linux with `ip netns` (CI is root); skipped with the reason otherwise. One file,
 * so the tests share one namespace and never run at once; the namespace goes down afterwards, also
 * on failure.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ensureBuild } from '../e2e/dist.ts';
import { LIB_BIN, exclusive } from '../support/lock.ts';
import {
  M,
  MOVE_CM,
  NsProcess,
  SKIP,
  Server,
  at,
  blueness,
  droneIp,
  expectNear,
  flyClient,
  redness,
  setUp,
  tearDown,
  videoServer,
} from './harness.ts';

describe.skipIf(SKIP !== undefined)(
  'unmodified djitellopy 2.5.0 and tello-asyncio 2.1.3 through the namespace helper',
  () => {
    let python = '';
    beforeAll(() => void (python = setUp(3)), 300_000);
    afterAll(tearDown);

    it('Tello: connect, takeoff, up, forward, cw, height, battery, land — replies and simulated positions', async () => {
      const { run, result, why } = await flyClient(
        python,
        await Server.start('scenes/tello.json', ['alpha']),
        'single.py',
        [droneIp(1), String(MOVE_CM)],
        150_000,
      );
      expect(run.code, why).toBe(0);
      // Every command went out once: no djitellopy retry (it resends after 7 s without an answer).
      expect(result['sent'], why).toEqual([
        'command',
        'takeoff',
        'up 50',
        `forward ${MOVE_CM}`,
        'cw 90',
        'height?',
        'tof?',
        'battery?',
        'land',
      ]);
      const steps = Object.fromEntries(
        (result['steps'] as { call: string; value: unknown }[]).map((s) => [s.call, s.value]),
      );
      expect(result['state_keys'], why).toEqual(
        [
          'mid',
          'x',
          'y',
          'z',
          'mpry',
          'pitch',
          'roll',
          'yaw',
          'vgx',
          'vgy',
          'vgz',
          'templ',
          'temph',
          'tof',
          'h',
          'bat',
          'baro',
          'time',
          'agx',
          'agy',
          'agz',
        ].sort(),
      );
      expect(Math.abs((steps['get_height'] as number) - 130), why).toBeLessThanOrEqual(10);
      // A real Tello's `height?` answer carries its unit (13dm): djitellopy's query_height cannot read it,
      // on a real drone as here; query_distance_tof reads `tof?` (1300mm → 130 cm).
      expect(result['query_height_error'], why).toMatch(
        /invalid literal for int\(\) with base 10: '1[234]dm'/,
      );
      expect(Math.abs((steps['query_distance_tof'] as number) - 130), why).toBeLessThanOrEqual(10);
      for (const k of ['get_battery@start', 'get_battery', 'query_battery']) {
        expect(steps[k], `${k}\n${why}`).toBeGreaterThanOrEqual(90);
        expect(steps[k], `${k}\n${why}`).toBeLessThanOrEqual(100);
      }
      expect(Math.abs(Math.abs(steps['get_yaw'] as number) - 90), why).toBeLessThanOrEqual(2);

      // The drone in the simulation (scene: alpha at the origin facing east, +x).
      expectNear(at(run, 'connect')['alpha'], { x: 0, y: 0, z: 0 }, 'after connect');
      expectNear(at(run, 'takeoff')['alpha'], { x: 0, y: 0, z: 0.8 }, 'after takeoff');
      expectNear(at(run, 'move_up(50)')['alpha'], { x: 0, y: 0, z: 1.3 }, 'after up 50');
      expectNear(at(run, 'move_forward')['alpha'], { x: M, y: 0, z: 1.3 }, `after forward ${MOVE_CM}`);
      const turned = at(run, 'rotate_clockwise(90)')['alpha'];
      expect(turned).toBeDefined();
      expectNear(turned, { x: M, y: 0, z: 1.3 }, 'after cw 90');
      expect(
        Math.abs((turned?.yawDeg ?? NaN) - -90),
        'cw 90 from east faces south (ENU yaw −90°)',
      ).toBeLessThan(1.5);
      expectNear(at(run, 'land')['alpha'], { x: M, y: 0, z: 0 }, 'after land');
      console.info(`djitellopy single: ${JSON.stringify(result['steps'])}`);
    }, 200_000);

    it('mission pads: mon, mdirection, go/curve … mid, jump, the state line’s pad fields, a pad out of view', async () => {
      const { run, result, why } = await flyClient(
        python,
        await Server.start('scenes/tello-pads.json', ['alpha']),
        'pads.py',
        [droneIp(1)],
        150_000,
      );
      const pads = result['pads'] as Record<string, Record<string, unknown>>;
      // SDK 3.0: detection off → mid −2, x/y/z −200; on, nothing seen (on the ground) → −1, −100.
      expect(pads['connected'], why).toEqual({ mid: -2, x: -200, y: -200, z: -200, mpry: '0,0,0' });
      expect(pads['mon on the ground'], why).toEqual({ mid: -1, x: -100, y: -100, z: -100, mpry: '0,0,0' });
      // x, y, z within 8 cm: the 5 cm arrival rule, rounding, and the drone still settling.
      const near = (
        got: Record<string, unknown> | undefined,
        want: Record<string, number>,
        what: string,
      ): void => {
        expect(got?.['mid'], `${what}\n${why}`).toBe(want['mid']);
        for (const k of ['x', 'y', 'z'])
          expect(Math.abs(Number(got?.[k]) - (want[k] ?? NaN)), `${what} ${k}\n${why}`).toBeLessThanOrEqual(
            8,
          );
      };
      // mpry: pitch and roll small (the drone settles), yaw within 2° of `deg`.
      const mpryYaw = (got: Record<string, unknown> | undefined, deg: number, what: string): void => {
        const [p = NaN, r = NaN, y = NaN] = String(got?.['mpry']).split(',').map(Number);
        expect(Math.max(Math.abs(p), Math.abs(r)), `${what}\n${why}`).toBeLessThanOrEqual(5);
        expect(Math.abs(y - deg), `${what}\n${why}`).toBeLessThanOrEqual(2);
      };
      near(pads['over pad 1'], { mid: 1, x: 0, y: 0, z: 80 }, 'after takeoff');
      near(pads['over pad 3'], { mid: 3, x: 0, y: 0, z: 100 }, 'over pad 3');
      mpryYaw(pads['over pad 3'], 90, 'facing east, pad 3’s rocket north');
      // At pad 3's (30, −20, 90) pad 4 is nearer: its frame (rocket west) gives (−20, 20, 90).
      near(pads['pad 3 frame'], { mid: 4, x: -20, y: 20, z: 90 }, "pad 3's (30, -20, 90)");
      near(pads['over pad 4'], { mid: 4, x: 0, y: 0, z: 100 }, 'after jump');
      mpryYaw(pads['over pad 4'], 90, 'turned 90° clockwise of pad 4’s rocket');
      expect(String(result['out_of_view']), why).toContain('Not valid marker');
      expect(pads['moff'], why).toEqual({ mid: -2, x: -200, y: -200, z: -200, mpry: '0,0,0' });
      // Where the drone was in the simulation (scene: pads 1–4 at (0,0), (0.5,0), (1,0), (1,0.5)).
      expectNear(at(run, 'takeoff')['alpha'], { x: 0, y: 0, z: 0.8 }, 'after takeoff');
      expectNear(at(run, 'go_xyz_speed_mid(100, 0, 100, 50, 1)')['alpha'], { x: 1, y: 0, z: 1 }, 'go m1');
      expectNear(
        at(run, 'go_xyz_speed_mid(30, -20, 90, 40, 3)')['alpha'],
        { x: 1.2, y: 0.3, z: 0.9 },
        'go m3',
      );
      const jumped = at(run, 'go_xyz_speed_yaw_mid(50, 0, 100, 50, 90, 3, 4)')['alpha'];
      expectNear(jumped, { x: 1, y: 0.5, z: 1 }, 'jump m3 m4');
      expect(Math.abs((jumped?.yawDeg ?? NaN) - 90), why).toBeLessThan(2); // north
      const curved = at(run, 'curve_xyz_speed_mid(-50, -30, 100, -100, 0, 100, 60, 4)')['alpha'];
      expectNear(curved, { x: 2, y: 0.5, z: 1 }, 'curve m4');
      expectNear(at(run, 'out of view')['alpha'], { x: 2, y: 0.5, z: 1 }, 'stays when the pad is not seen');
      expect(at(run, 'land')['alpha']?.phase, why).toBe('grounded');
    }, 180_000);

    it('tello-asyncio 2.1.3 mission pads: enable, DOWN detection, go_to … mission_pad, jump, the state’s pad', async () => {
      const { run, result, why } = await flyClient(
        python,
        await Server.start('scenes/tello-pads.json', ['alpha']),
        'asyncio_pads.py',
        [droneIp(1)],
        120_000,
      );
      expect(result['sent'], why).toEqual([
        'command',
        'battery?',
        'mon',
        'mdirection 0',
        'takeoff',
        'go 50 0 100 50 m1',
        'jump 50 0 100 50 90 m2 m3',
        'moff',
        'mon',
        'go 0 0 100 50 m5',
        'land', // tello-asyncio's own, on the error
      ]);
      const pads = result['pads'] as Record<string, { mid: number; x: number; y: number; z: number }>;
      expect(pads['connected'], why).toEqual({ mid: -2, x: -200, y: -200, z: -200 });
      const near = (name: string, want: { mid: number; x: number; y: number; z: number }): void => {
        const got = pads[name];
        expect(got?.mid, `${name}\n${why}`).toBe(want.mid);
        expect(
          Math.hypot((got?.x ?? NaN) - want.x, (got?.y ?? NaN) - want.y, (got?.z ?? NaN) - want.z),
          name,
        ).toBeLessThan(8);
      };
      near('over pad 1', { mid: 1, x: 0, y: 0, z: 80 });
      near('over pad 2', { mid: 2, x: 0, y: 0, z: 100 });
      near('over pad 3', { mid: 3, x: 0, y: 0, z: 100 });
      expect(String(result['out_of_view']), why).toContain('Not valid marker');
      expect(pads['moff'], why).toEqual({ mid: -2, x: -200, y: -200, z: -200 });
      expectNear(at(run, 'go_to m1')['alpha'], { x: 0.5, y: 0, z: 1 }, 'go_to m1');
      const jumped = at(run, 'jump m2 m3')['alpha'];
      expectNear(jumped, { x: 1, y: 0, z: 1 }, 'jump m2 m3');
      // 90° clockwise of pad 3's rocket (north): east, ENU yaw 0.
      expect(Math.abs(jumped?.yawDeg ?? NaN), why).toBeLessThan(2);
      expect(at(run, 'after the error')['alpha']?.phase, why).toBe('grounded');
    }, 150_000);

    it('TelloSwarm.fromIps of three drones flies a square together — replies and simulated positions', async () => {
      const ids = ['alpha', 'bravo', 'charlie'];
      const { run, result, why } = await flyClient(
        python,
        await Server.start('scenes/tello-swarm.json', ids),
        'swarm.py',
        [String(MOVE_CM), droneIp(1), droneIp(2), droneIp(3)],
        240_000,
      );
      expect(run.code, why).toBe(0);
      const sent = result['sent'] as string[];
      for (const c of [
        'command',
        'takeoff',
        `forward ${MOVE_CM}`,
        `left ${MOVE_CM}`,
        `back ${MOVE_CM}`,
        `right ${MOVE_CM}`,
        'battery?',
        'land',
      ]) {
        expect(sent.filter((s) => s === c).length, `'${c}' sent once per drone\n${why}`).toBe(3);
      }
      expect(sent.length, why).toBe(24);
      for (const b of result['query_battery'] as number[]) expect(b, why).toBeGreaterThanOrEqual(90);
      for (const h of result['height'] as number[]) expect(Math.abs(h - 80), why).toBeLessThanOrEqual(10);

      // Scene: alpha, bravo, charlie at y = −3, 0, 3, facing east; forward = +x, left = +y.
      const start: Record<string, number> = { alpha: -3, bravo: 0, charlie: 3 };
      const corners: [string, number, number, number][] = [
        ['takeoff', 0, 0, 0.8],
        ['move_forward', M, 0, 0.8],
        ['move_left', M, M, 0.8],
        ['move_back', 0, M, 0.8],
        ['move_right', 0, 0, 0.8],
        ['land', 0, 0, 0],
      ];
      for (const [name, dx, dy, z] of corners) {
        const p = at(run, name);
        for (const id of ids)
          expectNear(p[id], { x: dx, y: (start[id] ?? NaN) + dy, z }, `${id} after ${name}`);
      }
      for (const id of ids) expect(at(run, 'land')[id]?.phase, `${id} landed`).toBe('grounded');
      console.info(`djitellopy swarm: ${JSON.stringify(result['legs'])}`);
    }, 300_000);

    it('tello-asyncio 2.1.3: connect, takeoff, forward, reads, stop() during a move, land — replies and simulated positions', async () => {
      const { run, result, why } = await flyClient(
        python,
        await Server.start('scenes/tello.json', ['alpha']),
        'asyncio_single.py',
        [droneIp(1), String(MOVE_CM)],
        90_000,
      );
      expect(run.code, why).toBe(0);
      // Each command once; tello-asyncio takes only an exact `ok` as success.
      expect(result['sent'], why).toEqual([
        'command',
        'battery?',
        'takeoff',
        `forward ${MOVE_CM}`,
        'battery?',
        'speed?',
        'wifi?',
        'forward 300',
        'stop',
        'land',
      ]);
      const steps = Object.fromEntries(
        (result['steps'] as { call: string; value: unknown }[]).map((s) => [s.call, s.value]),
      );
      expect(steps['query_battery'], why).toBeGreaterThanOrEqual(90);
      expect(steps['speed'], why).toBe(100); // float('100.0')
      expect(steps['wifi_signal_to_noise_ratio'], why).toBe(90);
      expect(Math.abs((result['state_height'] as number) - 80), why).toBeLessThanOrEqual(10);
      expectNear(at(run, 'takeoff')['alpha'], { x: 0, y: 0, z: 0.8 }, 'after takeoff');
      expectNear(at(run, 'move_forward')['alpha'], { x: M, y: 0, z: 0.8 }, `after forward ${MOVE_CM}`);
      // `forward 300` cut by `stop()` after 1 s: both answered `ok` (the script's step raised nothing),
      // the drone hovers on the way, and lands there.
      const stopped = at(run, 'stop')['alpha'];
      const stopX = stopped?.x ?? NaN;
      expect(stopX, why).toBeGreaterThan(M + 0.2);
      expect(stopX, why).toBeLessThan(M + 2);
      expectNear(stopped, { x: stopX, y: 0, z: 0.8 }, 'after stop');
      expectNear(at(run, 'land')['alpha'], { x: stopX, y: 0, z: 0 }, 'after land');
      console.info(`tello-asyncio single: ${JSON.stringify(result['steps'])}`);
    }, 120_000);

    it('`quadsim serve` as the README starts it: djitellopy connects, reads battery, distance and height', async () => {
      // `npm run quadsim` rebuilds lib/bin/ first (prequadsim): not while another test's CLI runs from it.
      const {
        server,
        flight: { run, result, why },
      } = await exclusive(
        LIB_BIN,
        async () => {
          // The README's command line, stopped as the README's user stops it: Ctrl-C.
          const server = NsProcess.spawn([
            'npm',
            'run',
            '--silent',
            'quadsim',
            '--',
            'serve',
            'scenes/tello.json',
            '--address',
            `alpha=${droneIp(1)}`,
          ]);
          const ready = (): Promise<string> =>
            server.line(
              (l) => l.startsWith(`alpha: udp ${droneIp(1)}:8889`),
              // `npm run quadsim` bundles the CLI first (prequadsim: npm run build:cli), seconds on a loaded 2-core machine.
              120_000,
              'quadsim serve listening',
            );
          return {
            server,
            flight: await flyClient(python, server, 'connect.py', [droneIp(1)], 60_000, ready),
          };
        },
        60_000,
      ); // waits 60 s at most for the lock: inside the test's 260 s with the 120 + 60 s above
      expect(run.code, why).toBe(0);
      expect(result['sent'], why).toEqual(['command', 'battery?', 'tof?']);
      expect(result['query_battery'], why).toBeGreaterThanOrEqual(90);
      expect(result['query_distance_tof'], why).toBe(10); // 100mm on the ground
      expect(result['get_height'], why).toBe(0);
      expect(server.out, server.tail()).toContain('stopped');
    }, 260_000);

    it('`quadsim serve --video`: djitellopy streamon, get_frame_read gives 960×720 frames that follow the drone', async () => {
      ensureBuild(); // the renderer is the built page's video.html
      const { server, ready } = videoServer('scenes/tello-video.json');
      const { result: r, why } = await flyClient(python, server, 'video.py', [droneIp(1)], 90_000, ready);
      expect(r['shape'], why).toEqual([720, 960, 3]);
      expect(r['sent'], why).toEqual([
        'command',
        'streamon',
        'takeoff',
        'cw 180',
        'cw 180',
        'streamoff',
        'land',
      ]);
      // The wall (#e01010) fills most of the picture ahead.
      const facing = redness(r['facing']);
      const away = redness(r['away']);
      const back = redness(r['back']);
      // Measured: about 85–90 facing it, −12 turned away (sky and grass); the margin is for frames in flight.
      expect(away, `turned away\n${why}`).toBeLessThan(20);
      expect(facing - away, `facing the wall\n${why}`).toBeGreaterThan(30);
      expect(back - away, `facing it again\n${why}`).toBeGreaterThan(30);
      console.info(`djitellopy video: ${JSON.stringify(r)}`);
    }, 150_000);

    it('`quadsim serve --video`: tello-asyncio start_video frames decode to 960×720 and follow the drone and downvision', async () => {
      ensureBuild();
      const { server, ready } = videoServer('scenes/tello-video.json');
      const { result: r, why } = await flyClient(
        python,
        server,
        'asyncio_video.py',
        [droneIp(1)],
        90_000,
        ready,
      );
      expect(r['shape'], why).toEqual([720, 960, 3]);
      expect(r['sent'], why).toEqual([
        'command',
        'battery?',
        'streamon',
        'takeoff',
        'downvision 1',
        'downvision 0',
        'cw 180',
        'streamoff',
        'land',
      ]);
      const [facing, down, away] = [r['facing'], r['down'], r['away']];
      // Ahead the red wall; straight down the blue floor patch (#1040e0, 1.2 m square: at 0.8 m the
      // downward camera's picture, about 1.1 × 0.85 m, lies within it); turned away neither.
      expect(redness(facing) - redness(away), `facing the wall\n${why}`).toBeGreaterThan(30);
      expect(blueness(down), `downvision 1 sees the patch\n${why}`).toBeGreaterThan(80);
      expect(blueness(facing), `the forward camera does not\n${why}`).toBeLessThan(20);
      expect(blueness(away), `downvision 0: forward again\n${why}`).toBeLessThan(20);
      console.info(`tello-asyncio video: ${JSON.stringify(r)}`);
    }, 150_000);
  },
);

if (SKIP !== undefined) {
  describe('unmodified djitellopy 2.5.0 and tello-asyncio 2.1.3 through the namespace helper', () => {
    it.skip(`skipped: ${SKIP}`, () => undefined);
  });
}
