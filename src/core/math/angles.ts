/** Angle helpers. Radians inside the core; degrees only at the edges and in the paper's PID loops. */

export const DEG_PER_RAD = 180 / Math.PI;
export const RAD_PER_DEG = Math.PI / 180;
export const RAD_PER_S_PER_RPM = (2 * Math.PI) / 60;

/** Wraps an angle to (−π, π], rad. */
export function wrapPi(angleRad: number): number {
  const wrapped = angleRad - 2 * Math.PI * Math.floor((angleRad + Math.PI) / (2 * Math.PI));
  return wrapped === -Math.PI ? Math.PI : wrapped;
}

export function clamp(value: number, min: number, max: number): number {
  return value < min ? min : value > max ? max : value;
}
