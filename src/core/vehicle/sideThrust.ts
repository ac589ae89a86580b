/**
 * Rotor side thrust (H-force) in wind, from the paper's Table 1 (APC 10×4.7SF, §3.2.2), and the extra
 * lift of a rotor in edgewise flow.
 *
 * Interpolation: bilinear in rotor speed and in-plane airspeed, with an implicit zero column at 0 m/s
 * (no wind, no side thrust). Extrapolation, chosen because both the rows and the columns of Table 1 are
 * linear to within 2 %: past 4500 rpm and past 5 m/s linearly from the last two rows/columns; below
 * 2500 rpm proportionally to rotor speed (a stopped rotor gives no H-force; the body drag covers it).
 * Results are never negative.
 */

const RPM_ROWS = [2500, 3000, 3500, 4000, 4500] as const;
const RPM_STEP = 500;
const WIND_STEP_MPS = 1;
const WIND_COLUMNS = 5;

/** Table 1, N, row-major by rpm, columns at 1…5 m/s (docs/paper-tables.md). */
const TABLE_1_N = new Float64Array([
  0.0107, 0.0211, 0.0318, 0.0429, 0.0541, 0.0131, 0.0253, 0.038, 0.0511, 0.0645, 0.0154, 0.0296, 0.0443,
  0.0593, 0.0748, 0.0178, 0.034, 0.0506, 0.0676, 0.085, 0.0201, 0.0384, 0.057, 0.076, 0.0953,
]);

/** Entries per rotor speed in `sideThrustColumns`: the side thrust at 0, 1, …, 5 m/s. */
export const SIDE_THRUST_COLUMNS = WIND_COLUMNS + 1;

/**
 * Table 1 at one rotor speed: the side thrust at in-plane airspeeds 0, 1, …, 5 m/s, N, written to
 * `out[offset … offset + 5]` (interpolated or extrapolated in rpm as the module comment says). With
 * `sideThrustAt` it is the bilinear interpolation of the table, split so the rpm part — constant over
 * a physics step — is done once per step.
 */
export function sideThrustColumns(rotorRpm: number, out: Float64Array, offset: number): void {
  out[offset] = 0;
  const first = RPM_ROWS[0];
  if (!(rotorRpm > 0)) {
    for (let k = 1; k < SIDE_THRUST_COLUMNS; k++) out[offset + k] = 0;
    return;
  }
  if (rotorRpm <= first) {
    const scale = rotorRpm / first;
    for (let k = 1; k < SIDE_THRUST_COLUMNS; k++) out[offset + k] = (TABLE_1_N[k - 1] ?? 0) * scale;
    return;
  }
  const position = (rotorRpm - first) / RPM_STEP; // rows at 0 … 4
  const lower = position >= RPM_ROWS.length - 1 ? RPM_ROWS.length - 2 : Math.floor(position);
  const fraction = position - lower;
  for (let k = 1; k < SIDE_THRUST_COLUMNS; k++) {
    const a = TABLE_1_N[lower * WIND_COLUMNS + k - 1] ?? 0;
    const b = TABLE_1_N[(lower + 1) * WIND_COLUMNS + k - 1] ?? 0;
    out[offset + k] = a + (b - a) * fraction;
  }
}

/**
 * Entries `column` and `column + 1` (column 0 … 4) of `sideThrustColumns` at the rotor speed
 * `rpm[at]`, written to `out[offset]` and `out[offset + 1]`: the same arithmetic for the two columns a
 * stage interpolates between, so the same values to the bit.
 */
export function sideThrustColumnPair(
  rpm: Float64Array,
  at: number,
  column: number,
  out: Float64Array,
  offset: number,
): void {
  const rotorRpm = rpm[at] ?? 0;
  const first = RPM_ROWS[0];
  const position = (rotorRpm - first) / RPM_STEP; // rows at 0 … 4
  const lower = position >= RPM_ROWS.length - 1 ? RPM_ROWS.length - 2 : Math.floor(position);
  const fraction = position - lower;
  for (let j = 0; j < 2; j++) {
    const k = column + j;
    if (k === 0 || !(rotorRpm > 0)) {
      out[offset + j] = 0;
    } else if (rotorRpm <= first) {
      out[offset + j] = (TABLE_1_N[k - 1] ?? 0) * (rotorRpm / first);
    } else {
      const a = TABLE_1_N[lower * WIND_COLUMNS + k - 1] ?? 0;
      const b = TABLE_1_N[(lower + 1) * WIND_COLUMNS + k - 1] ?? 0;
      out[offset + j] = a + (b - a) * fraction;
    }
  }
}

/** The column of `sideThrustColumns` below an airspeed (the last but one past 5 m/s: extrapolation). */
export function sideThrustColumn(inPlaneAirspeedMps: number): number {
  const position = inPlaneAirspeedMps / WIND_STEP_MPS;
  return position >= WIND_COLUMNS - 1 ? WIND_COLUMNS - 1 : position > 0 ? Math.floor(position) : 0;
}

/** Side thrust at an in-plane airspeed from one rotor's columns, N (linear past 5 m/s, never < 0). */
export function sideThrustAt(columns: Float64Array, offset: number, inPlaneAirspeedMps: number): number {
  if (!(inPlaneAirspeedMps > 0)) return 0;
  const position = inPlaneAirspeedMps / WIND_STEP_MPS;
  const lower = sideThrustColumn(inPlaneAirspeedMps);
  const a = columns[offset + lower] ?? 0;
  const b = columns[offset + lower + 1] ?? 0;
  const value = a + (b - a) * (position - lower);
  return value > 0 ? value : 0;
}

const _columns = new Float64Array(SIDE_THRUST_COLUMNS);

/**
 * Side thrust of one APC 10×4.7SF rotor at reference density, N (paper Table 1).
 * @param rotorRpm rotor speed, rpm (≥ 0)
 * @param inPlaneAirspeedMps airspeed in the rotor plane, m/s (≥ 0)
 */
export function tableSideThrustN(rotorRpm: number, inPlaneAirspeedMps: number): number {
  sideThrustColumns(rotorRpm, _columns, 0);
  return sideThrustAt(_columns, 0, inPlaneAirspeedMps);
}

/** The advance ratio above which the edgewise-lift gain is held constant (blade-element theory's range). */
export const MAX_ADVANCE_RATIO = 0.4;

/**
 * Fractional extra lift of a fixed-pitch rotor in edgewise flow, from blade-element theory:
 * C_T ∝ θ/3·(1 + 3/2·μ²), with the advance ratio μ = V/(ωR) (capped at 0.4). The paper lists "extra
 * lift" (§3.2.2) but gives no table.
 */
export function edgewiseLiftGain(advanceRatio: number): number {
  const mu = advanceRatio > MAX_ADVANCE_RATIO ? MAX_ADVANCE_RATIO : advanceRatio > 0 ? advanceRatio : 0;
  return 1.5 * mu * mu;
}

/** The advance ratio V/(ωR) of a rotor; 0 when the tip speed is below 1 m/s (a stopped rotor). */
export function advanceRatio(
  rotorSpeedRadPerS: number,
  inPlaneAirspeedMps: number,
  propRadiusM: number,
): number {
  const tipSpeed = rotorSpeedRadPerS * propRadiusM;
  return tipSpeed > 1 ? inPlaneAirspeedMps / tipSpeed : 0;
}
