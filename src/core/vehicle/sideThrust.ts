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

/** Table 1, N, row-major by rpm, columns at 1…5 m/s (paper-tables.md). */
const TABLE_1_N = new Float64Array([
  0.0107, 0.0211, 0.0318, 0.0429, 0.0541, 0.0131, 0.0253, 0.038, 0.0511, 0.0645, 0.0154, 0.0296, 0.0443,
  0.0593, 0.0748, 0.0178, 0.034, 0.0506, 0.0676, 0.085, 0.0201, 0.0384, 0.057, 0.076, 0.0953,
]);

/** Side thrust of one row (rpm index `row`) at in-plane airspeed `windMps`, N; linear past 5 m/s. */
function rowAt(row: number, windMps: number): number {
  const base = row * WIND_COLUMNS;
  const position = windMps / WIND_STEP_MPS; // 0 … ∞, columns sit at 1 … 5
  if (position <= 1) return (TABLE_1_N[base] ?? 0) * position;
  const lower = position >= WIND_COLUMNS ? WIND_COLUMNS - 2 : Math.floor(position) - 1;
  const a = TABLE_1_N[base + lower] ?? 0;
  const b = TABLE_1_N[base + lower + 1] ?? 0;
  return a + (b - a) * (position - 1 - lower);
}

/**
 * Side thrust of one APC 10×4.7SF rotor at reference density, N (paper Table 1).
 * @param rotorRpm rotor speed, rpm (≥ 0)
 * @param inPlaneAirspeedMps airspeed in the rotor plane, m/s (≥ 0)
 */
export function tableSideThrustN(rotorRpm: number, inPlaneAirspeedMps: number): number {
  if (!(inPlaneAirspeedMps > 0) || !(rotorRpm > 0)) return 0;
  const first = RPM_ROWS[0];
  if (rotorRpm <= first) return Math.max(0, rowAt(0, inPlaneAirspeedMps) * (rotorRpm / first));
  const position = (rotorRpm - first) / RPM_STEP; // rows at 0 … 4
  const lower = position >= RPM_ROWS.length - 1 ? RPM_ROWS.length - 2 : Math.floor(position);
  const a = rowAt(lower, inPlaneAirspeedMps);
  const b = rowAt(lower + 1, inPlaneAirspeedMps);
  const value = a + (b - a) * (position - lower);
  return value > 0 ? value : 0;
}

/** The advance ratio above which the edgewise-lift gain is held constant (blade-element theory's range). */
const MAX_ADVANCE_RATIO = 0.4;

/**
 * Fractional extra lift of a fixed-pitch rotor in edgewise flow, from blade-element theory:
 * C_T ∝ θ/3·(1 + 3/2·μ²), μ = V/(ωR). The paper lists "extra lift" (§3.2.2) but gives no table.
 */
export function edgewiseLiftGain(
  rotorSpeedRadPerS: number,
  inPlaneAirspeedMps: number,
  propRadiusM: number,
): number {
  const tipSpeed = rotorSpeedRadPerS * propRadiusM;
  if (!(tipSpeed > 1)) return 0;
  let mu = inPlaneAirspeedMps / tipSpeed;
  if (mu > MAX_ADVANCE_RATIO) mu = MAX_ADVANCE_RATIO;
  return 1.5 * mu * mu;
}
