/** Environment module of the pure core (paper §3.4, §4.7, Table 5). */
export type * from './types.ts';
export * from './atmosphere.ts';
export * from './weather.ts';
export * from './wind.ts';
export * from './environment.ts';
