// Bundles the viewer (three.js and src/) into one HTML page template: the style and the script
// inline, and the placeholder <!--LINTEL_VIEW_DATA--> that `lintel view` replaces with a map.
//   node build.mjs OUT.html
// Run by the CMake build (LINTEL_BUILD_VIEWER); nothing is fetched: the packages are those
// `npm ci` installed from package-lock.json.
import { build } from 'esbuild';
import { readFileSync, writeFileSync, renameSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT.html');
  process.exit(2);
}

const bundle = await build({
  entryPoints: [join(here, 'src/main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'eof',  // three.js's MIT licence notice stays in the page
  write: false,
  logLevel: 'warning',
});
const script = bundle.outputFiles[0].text;
const style = readFileSync(join(here, 'src/style.css'), 'utf8');
// The page holds them inline: a closing tag inside would end its element early.
for (const [name, text, tag] of [['script', script, '</script'], ['style', style, '</style']]) {
  if (text.toLowerCase().includes(tag)) {
    console.error(`build.mjs: the ${name} contains ${tag}, which would end it inside the page`);
    process.exit(1);
  }
}
const template = readFileSync(join(here, 'src/index.html'), 'utf8');
const page = template
  .replace('<!--LINTEL_VIEW_STYLE-->', () => `<style>\n${style}</style>`)
  .replace('<!--LINTEL_VIEW_SCRIPT-->', () => `<script>\n${script}</script>`);
writeFileSync(`${out}.tmp`, page);
renameSync(`${out}.tmp`, out);
