/** The Chromium the browser tests drive (Debian's, WebGL2 on SwiftShader) and its flags. */
export const CHROMIUM = process.env['QUADSIM_CHROMIUM'] ?? '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
];
