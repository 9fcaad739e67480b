// Every public export of `grimace-face` (src/index.ts), `grimace-face/element`
// (src/element/entry.ts) and `grimace-face/tools` (src/tools.ts) has a doc comment: the API reference (`npm run docs:api`) is generated
// from them, so an export without one is a blank in it. Read with the TypeScript compiler, not
// TypeDoc, so that it takes seconds.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { ROOT } from '../readme-blocks.js';

/** The node whose doc comment documents a declaration (a `const` list shares its statement's). */
function documentedNode(decl: ts.Declaration): ts.Node {
  if (
    ts.isVariableDeclaration(decl) &&
    ts.isVariableDeclarationList(decl.parent) &&
    ts.isVariableStatement(decl.parent.parent)
  )
    return decl.parent.parent;
  return decl;
}

function hasDocComment(decl: ts.Declaration): boolean {
  return ts
    .getJSDocCommentsAndTags(documentedNode(decl))
    .some((doc) => ts.isJSDoc(doc) && (ts.getTextOfJSDocComment(doc.comment) ?? '').trim() !== '');
}

/** Each export of the entries that has no doc comment, as `entry: name (file:line)`. */
export function undocumentedExports(entries: readonly string[], options: ts.CompilerOptions): string[] {
  const program = ts.createProgram(entries, { ...options, noEmit: true });
  const checker = program.getTypeChecker();
  const missing: string[] = [];
  for (const entry of entries) {
    const source = program.getSourceFile(entry);
    const module = source && checker.getSymbolAtLocation(source);
    if (!module) throw new Error(`not a module: ${entry}`);
    for (const exported of checker.getExportsOfModule(module)) {
      const symbol = exported.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(exported) : exported;
      const decls = symbol.declarations ?? [];
      if (decls.some(hasDocComment)) continue;
      const where = decls.map((d) => {
        const file = d.getSourceFile();
        return `${relative(ROOT, file.fileName)}:${file.getLineAndCharacterOfPosition(d.getStart()).line + 1}`;
      });
      missing.push(`${relative(ROOT, entry)}: ${exported.name} (${where.join(', ') || 'no declaration'})`);
    }
  }
  return missing.sort();
}

function projectOptions(): ts.CompilerOptions {
  const config = ts.getParsedCommandLineOfConfigFile(
    join(ROOT, 'tsconfig.json'),
    {},
    {
      ...ts.sys,
      onUnRecoverableConfigFileDiagnostic: (d) => {
        throw new Error(ts.flattenDiagnosticMessageText(d.messageText, '\n'));
      },
    },
  );
  if (!config) throw new Error('tsconfig.json cannot be read');
  return config.options;
}

describe('doc comments on the public exports', () => {
  it('finds an export without one, through a re-export too', () => {
    const dir = mkdtempSync(join(tmpdir(), 'grimace-doc-comments-'));
    try {
      writeFileSync(join(dir, 'b.ts'), '/** Documented. */\nexport const kept = 1;\nexport function bare(): void {}\n');
      writeFileSync(
        join(dir, 'a.ts'),
        [
          "export { kept, bare } from './b.js';",
          '/** Both sides. */',
          'export const LEFT = 0, RIGHT = 1;',
          '/** */',
          'export interface Empty {}',
          'export type Plain = string;',
          '// A line comment is not a doc comment.',
          'export class Quiet {}',
        ].join('\n'),
      );
      const found = undocumentedExports([join(dir, 'a.ts')], {
        module: ts.ModuleKind.ESNext,
        moduleResolution: ts.ModuleResolutionKind.Bundler,
        target: ts.ScriptTarget.ES2022,
        noLib: true,
        types: [],
      }).map((line) => line.split(': ')[1]!.split(' ')[0]);
      expect(found.sort()).toEqual(['Empty', 'Plain', 'Quiet', 'bare']);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('every export of grimace-face and grimace-face/element has one', () => {
    const entries = [join(ROOT, 'src/index.ts'), join(ROOT, 'src/element/entry.ts'), join(ROOT, 'src/tools.ts')];
    expect(undocumentedExports(entries, projectOptions())).toEqual([]);
  }, 120_000);
});
