/**
 * The command language, parsed once into a typed command (paper Table 3 = Tello SDK 2.0, plus our
 * documented extensions). Units here are the language's own (cm, cm/s, degrees) and say so in their
 * names; the simulation converts them to SI when it executes a command.
 */

/** Read commands of the Tello SDK 2.0 (`battery?` …). */
export type ReadQuery =
  | 'battery'
  | 'speed'
  | 'height'
  | 'attitude'
  | 'baro'
  | 'tof'
  | 'time'
  | 'temp'
  | 'acceleration'
  | 'wifi'
  | 'sdk'
  | 'sn';

export type MoveDirection = 'up' | 'down' | 'left' | 'right' | 'forward' | 'back';
export type FlipDirection = 'l' | 'r' | 'f' | 'b';
export type WeatherKind = 'clear' | 'rain' | 'snow' | 'fog';
export type EnvQuantity = 'temperature' | 'pressure' | 'humidity' | 'altitude' | 'density';

/** A command addressed to one drone (Tello SDK 2.0 or a drone extension). */
export type DroneCommand =
  | { readonly kind: 'command' }
  | { readonly kind: 'takeoff' }
  | { readonly kind: 'land' }
  | { readonly kind: 'emergency' }
  | { readonly kind: 'stop' }
  | { readonly kind: 'keepalive' }
  | { readonly kind: 'move'; readonly direction: MoveDirection; readonly distanceCm: number }
  | { readonly kind: 'rotate'; readonly clockwise: boolean; readonly angleDeg: number }
  /** Relative, body frame (x forward, y left, z up), cm; speed in cm/s or undefined = current speed. */
  | {
      readonly kind: 'go';
      readonly xCm: number;
      readonly yCm: number;
      readonly zCm: number;
      readonly speedCmPerS: number | undefined;
    }
  /** Arc through point 1 to point 2, both relative, body frame, cm. */
  | {
      readonly kind: 'curve';
      readonly x1Cm: number;
      readonly y1Cm: number;
      readonly z1Cm: number;
      readonly x2Cm: number;
      readonly y2Cm: number;
      readonly z2Cm: number;
      readonly speedCmPerS: number;
    }
  | { readonly kind: 'flip'; readonly direction: FlipDirection }
  | { readonly kind: 'speed'; readonly speedCmPerS: number }
  /** Stick values −100…100: left/right, forward/back, up/down, yaw. */
  | {
      readonly kind: 'rc';
      readonly leftRight: number;
      readonly forwardBack: number;
      readonly upDown: number;
      readonly yaw: number;
    }
  | { readonly kind: 'read'; readonly query: ReadQuery }
  /** Extension: absolute target, world ENU (x east, y north, z up), cm. */
  | {
      readonly kind: 'goto';
      readonly xCm: number;
      readonly yCm: number;
      readonly zCm: number;
      readonly speedCmPerS: number | undefined;
    }
  /** Extension: open-loop rotor speeds, rad/s. */
  | { readonly kind: 'motors'; readonly rotorSpeedsRadPerS: readonly [number, number, number, number] };

/** A command that changes the shared environment; it takes no drone prefix and acts at once. */
export type EnvironmentCommand =
  | { readonly kind: 'wind'; readonly speedMps: number; readonly fromDeg: number }
  | { readonly kind: 'windOff' }
  | { readonly kind: 'weather'; readonly weather: WeatherKind; readonly intensity: number }
  | { readonly kind: 'env'; readonly quantity: EnvQuantity; readonly value: number };

export type Command = DroneCommand | EnvironmentCommand;

/** Who a command line addresses: no prefix (the only drone, or the environment), one id, or `all`. */
export type Target =
  { readonly kind: 'default' } | { readonly kind: 'all' } | { readonly kind: 'id'; readonly id: string };

/** One parsed line of the command language. */
export interface ParsedCommand {
  readonly target: Target;
  readonly command: Command;
  /** The command text without its prefix, normalised to single spaces and lower case. */
  readonly text: string;
}

export const isEnvironmentCommand = (c: Command): c is EnvironmentCommand =>
  c.kind === 'wind' || c.kind === 'windOff' || c.kind === 'weather' || c.kind === 'env';
