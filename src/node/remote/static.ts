/**
 * Serves the built page (`dist/`) over plain HTTP: GET and HEAD only, a MIME type per extension,
 * `/` and directories as their `index.html`, never a file outside the root (the decoded path is
 * resolved and then its real path checked, so `..`, encoded `%2e%2e`, backslashes and symlinks leading
 * out are all refused), 404 for anything missing.
 */
import { createReadStream } from 'node:fs';
import { realpath, stat } from 'node:fs/promises';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { extname, join, resolve, sep } from 'node:path';

/** Content types by file extension. */
export const MIME_TYPES: Readonly<Record<string, string>> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.wasm': 'application/wasm',
  '.woff': 'font/woff',
  '.woff2': 'font/woff2',
};

function plain(res: ServerResponse, status: number, text: string, extra: Record<string, string> = {}): void {
  res.writeHead(status, {
    'Content-Type': 'text/plain; charset=utf-8',
    'Content-Length': String(Buffer.byteLength(text)),
    ...extra,
  });
  res.end(text);
}

/** True when `path` is `root` or inside it. */
const inside = (root: string, path: string): boolean => path === root || path.startsWith(root + sep);

/**
 * The file under `root` that `urlPath` (the request target, query included) names, or a status to
 * answer with instead.
 */
export async function resolveStatic(
  root: string,
  urlPath: string,
): Promise<{ file: string; size: number } | { status: 400 | 403 | 404 }> {
  const pathname = urlPath.split(/[?#]/, 1)[0] ?? '/';
  let decoded: string;
  try {
    decoded = decodeURIComponent(pathname);
  } catch {
    return { status: 400 };
  }
  if (decoded.includes('\0') || decoded.includes('\\') || !decoded.startsWith('/')) return { status: 400 };
  const base = resolve(root);
  const candidate = resolve(base, `.${decoded}`);
  if (!inside(base, candidate)) return { status: 403 };
  try {
    let file = candidate;
    let info = await stat(file);
    if (info.isDirectory()) {
      file = join(file, 'index.html');
      info = await stat(file);
    }
    if (!info.isFile()) return { status: 404 };
    const real = await realpath(file);
    if (!inside(await realpath(base), real)) return { status: 403 };
    return { file: real, size: info.size };
  } catch {
    return { status: 404 };
  }
}

/** Answers one HTTP request with a file of `root`. */
export async function serveStatic(root: string, req: IncomingMessage, res: ServerResponse): Promise<void> {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    plain(res, 405, 'method not allowed\n', { Allow: 'GET, HEAD' });
    return;
  }
  const found = await resolveStatic(root, req.url ?? '/');
  if ('status' in found) {
    const text = { 400: 'bad request', 403: 'forbidden', 404: 'not found' }[found.status];
    plain(res, found.status, `${text}\n`);
    return;
  }
  res.writeHead(200, {
    'Content-Type': MIME_TYPES[extname(found.file).toLowerCase()] ?? 'application/octet-stream',
    'Content-Length': String(found.size),
    'X-Content-Type-Options': 'nosniff',
    'Cache-Control': 'no-cache',
  });
  if (req.method === 'HEAD') {
    res.end();
    return;
  }
  const stream = createReadStream(found.file);
  stream.on('error', () => res.destroy());
  stream.pipe(res);
}
