/**
 * A tiny static file server (node:http) for the embed tests: it serves a built dist/ under a
 * sub-folder prefix such as /courses/geometry/, the way a course site would host it, and 404s
 * everything else — so a root-relative URL anywhere in the build fails the tests. It also serves
 * extra in-memory pages (test host pages) under the same origin or a second one.
 */
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize, resolve, sep } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.ts': 'text/plain; charset=utf-8',
};

export interface StaticServer {
  /** e.g. http://127.0.0.1:PORT */
  readonly origin: string;
  /** Every path requested, in order (for "nothing loaded from the root" checks). */
  readonly requests: string[];
  /** Pages served from memory: path → HTML. */
  readonly pages: Map<string, string>;
  /** Headers added to every file served from `dir` (e.g. Access-Control-Allow-Origin); empty by default. */
  readonly headers: Map<string, string>;
  close(): Promise<void>;
}

/** Serves `dir` at `prefix` (which starts and ends with '/') on a free port of 127.0.0.1. */
export async function serveStatic(dir: string, prefix: string): Promise<StaticServer> {
  const rootDir = resolve(dir);
  const requests: string[] = [];
  const pages = new Map<string, string>();
  const headers = new Map<string, string>();
  const server: Server = createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://x');
    const path = decodeURIComponent(url.pathname);
    requests.push(path);
    const page = pages.get(path);
    if (page !== undefined) {
      res.writeHead(200, { 'content-type': TYPES['.html'], 'cache-control': 'no-store' });
      res.end(page);
      return;
    }
    if (!path.startsWith(prefix)) {
      res.writeHead(404).end('not under the prefix');
      return;
    }
    let file = normalize(join(rootDir, path.slice(prefix.length)));
    if (file !== rootDir && !file.startsWith(rootDir + sep)) {
      res.writeHead(403).end();
      return;
    }
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) {
      res.writeHead(404).end('not found');
      return;
    }
    res.writeHead(200, { ...Object.fromEntries(headers), 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' });
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address() as { port: number };
  return {
    origin: `http://127.0.0.1:${port}`,
    requests,
    pages,
    headers,
    close: () => new Promise<void>((ok) => {
      server.closeAllConnections();
      server.close(() => ok());
    }),
  };
}
