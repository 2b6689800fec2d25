/**
 * A small LRS and cmi5 LMS back end for the cmi5 test (node:http on 127.0.0.1): it answers the
 * one-time token fetch, serves LMS.LaunchData and keeps the AU's own State API documents, and
 * records every statement with the headers it came with. Cross-origin, as a real LMS's LRS is:
 * it answers CORS preflights.
 */
import { createServer, type IncomingMessage, type Server, type ServerResponse } from 'node:http';

/** A statement as received, with its request's headers. */
export interface Received {
  readonly statement: Record<string, any>;
  readonly authorization: string | undefined;
  readonly version: string | undefined;
}

export interface TestLrs {
  readonly origin: string;
  readonly statements: Received[];
  /** Requests to a fetch URL, by its key. */
  readonly fetches: Map<string, number>;
  /** LMS.LaunchData for the next launches. */
  launchData: Record<string, unknown>;
  /** The AU's own state documents, by stateId. */
  readonly states: Map<string, string>;
  /** The State API requests' query strings. */
  readonly stateQueries: URLSearchParams[];
  /** A fetch URL (one-time) that gives `token`. */
  fetchUrl(key: string, token: string): string;
  close(): Promise<void>;
}

function body(req: IncomingMessage): Promise<string> {
  return new Promise((ok) => {
    const chunks: Buffer[] = [];
    req.on('data', (c: Buffer) => chunks.push(c));
    req.on('end', () => ok(Buffer.concat(chunks).toString('utf8')));
  });
}

/** Starts the LRS on a free port of 127.0.0.1. */
export async function startLrs(): Promise<TestLrs> {
  const tokens = new Map<string, string>();
  const lrs: Omit<TestLrs, 'origin' | 'close' | 'fetchUrl'> & { launchData: Record<string, unknown> } = {
    statements: [], fetches: new Map(), launchData: {}, states: new Map(), stateQueries: [],
  };
  const send = (res: ServerResponse, status: number, data?: unknown): void => {
    res.writeHead(status, {
      'access-control-allow-origin': '*',
      'access-control-allow-headers': 'Authorization, Content-Type, X-Experience-API-Version',
      'access-control-allow-methods': 'GET, PUT, POST, OPTIONS',
      ...(data === undefined ? {} : { 'content-type': 'application/json' }),
    });
    res.end(data === undefined ? undefined : JSON.stringify(data));
  };
  const server: Server = createServer(async (req, res) => {
    const url = new URL(req.url ?? '/', 'http://x');
    if (req.method === 'OPTIONS') return send(res, 204);
    const text = await body(req);
    if (url.pathname.startsWith('/fetch/') && req.method === 'POST') {
      const key = url.pathname.slice('/fetch/'.length);
      const n = (lrs.fetches.get(key) ?? 0) + 1;
      lrs.fetches.set(key, n);
      const token = tokens.get(key);
      return send(res, 200, n === 1 && token ? { 'auth-token': token } : { 'error-code': '1', 'error-text': 'The authorization token has already been returned.' });
    }
    if (url.pathname === '/xapi/statements' && req.method === 'POST') {
      lrs.statements.push({ statement: JSON.parse(text), authorization: req.headers.authorization, version: req.headers['x-experience-api-version'] as string | undefined });
      return send(res, 200, [JSON.parse(text).id]);
    }
    if (url.pathname === '/xapi/activities/state') {
      lrs.stateQueries.push(url.searchParams);
      const id = url.searchParams.get('stateId') ?? '';
      if (req.method === 'GET') {
        if (id === 'LMS.LaunchData') return send(res, 200, lrs.launchData);
        const doc = lrs.states.get(id);
        return doc === undefined ? send(res, 404) : send(res, 200, JSON.parse(doc));
      }
      if (req.method === 'PUT' && id !== 'LMS.LaunchData') {
        lrs.states.set(id, text);
        return send(res, 204);
      }
    }
    send(res, 404, { error: 'no such resource' });
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address() as { port: number };
  const origin = `http://127.0.0.1:${port}`;
  return Object.assign(lrs, {
    origin,
    fetchUrl(key: string, token: string) {
      tokens.set(key, token);
      return `${origin}/fetch/${key}`;
    },
    close: () => new Promise<void>((ok) => {
      server.closeAllConnections();
      server.close(() => ok());
    }),
  });
}
