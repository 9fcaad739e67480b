// The pages: two small HTML shells, their scripts (bundled from src/client with esbuild when
// the server starts, held in memory) and one stylesheet. The face itself is the library's
// element bundle, served from the repository's dist/.
import { build } from 'esbuild';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { STUDY_DIR } from '../paths.js';

export interface Asset {
  readonly body: string;
  readonly type: string;
}

/** The participant page's language and its first text, from the study file. */
export interface PageLanguage {
  readonly lang: string;
  readonly loading: string;
}

export async function buildAssets(
  language: PageLanguage = { lang: 'en', loading: 'Loading…' },
): Promise<Map<string, Asset>> {
  const out = await build({
    entryPoints: {
      participant: join(STUDY_DIR, 'src/client/participant.ts'),
      researcher: join(STUDY_DIR, 'src/client/researcher.ts'),
    },
    bundle: true,
    format: 'esm',
    platform: 'browser',
    target: 'es2022',
    write: false,
    outdir: '/assets',
    minify: true,
    legalComments: 'none',
    logLevel: 'silent',
  });
  const assets = new Map<string, Asset>();
  for (const f of out.outputFiles) assets.set(f.path, { body: f.text, type: 'text/javascript; charset=utf-8' });
  assets.set('/assets/study.css', {
    body: readFileSync(join(STUDY_DIR, 'src/client/study.css'), 'utf8'),
    type: 'text/css; charset=utf-8',
  });
  assets.set('/', { body: page('Study', 'participant', language), type: 'text/html; charset=utf-8' });
  assets.set('/researcher', {
    body: page('Study results', 'researcher', { lang: 'en', loading: 'Loading…' }),
    type: 'text/html; charset=utf-8',
  });
  return assets;
}

const escape = (text: string): string => text.replace(/[&<>"]/g, (c) => `&#${c.charCodeAt(0)};`);

function page(title: string, script: string, language: PageLanguage): string {
  return `<!doctype html>
<html lang="${escape(language.lang)}">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>${title}</title>
<link rel="icon" href="data:,">
<link rel="stylesheet" href="/assets/study.css">
<script type="module" src="/lib/grimace-face.element.js"></script>
<script type="module" src="/assets/${script}.js"></script>
</head>
<body class="${script}">
<main id="app" aria-live="polite"><p class="loading">${escape(language.loading)}</p></main>
</body>
</html>
`;
}
