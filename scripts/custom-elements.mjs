// Writes custom-elements.json (the Custom Elements Manifest, schema 2.1) from the element's
// source, so editors, Storybook and framework tools see what the code has, never a copy that
// drifts: the attributes and their properties (the element's attribute table), the public
// properties and methods with their doc comments, the events (GrimaceEventMap) and the
// class's @cssprop and @csspart tags.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import ts from 'typescript';
import { attributeTable } from './attribute-types.mjs';

const ELEMENT = 'src/element/element.ts';
const MEMBERS = 'src/element/attribute-members.ts';
const EVENTS = 'src/element/grimace-types.ts';

export function customElementsManifest(root) {
  const element = parse(root, ELEMENT);
  const cls = find(element, (n) => ts.isClassDeclaration(n) && n.name?.text === 'GrimaceFaceElement');
  const table = attributeTable(root);
  const fields = table.map((a) => ({
    kind: 'field',
    name: a.property,
    type: { text: a.get },
    description: a.description,
    attribute: a.name,
  }));
  // The methods the element forwards to Grimace as they are (FORWARDED, made in MEMBERS), with Grimace's docs.
  const made = parse(root, MEMBERS);
  const list = find(made, (n) => ts.isVariableDeclaration(n) && n.name.getText(made) === 'FORWARDED');
  const forwarded = new Set([...list.initializer.getText(made).matchAll(/'(\w+)'/g)].map((m) => m[1]));
  const grimace = parse(root, 'src/element/grimace.ts');
  // Their docs are on GrimaceApi, the interface the class implements.
  const types = parse(root, EVENTS);
  const docs = new Map(
    find(types, (n) => ts.isInterfaceDeclaration(n) && n.name.text === 'GrimaceApi').members.map((m) => [
      m.name.getText(types),
      docText(m),
    ]),
  );
  const api = memberDocs(
    find(grimace, (n) => ts.isClassDeclaration(n) && n.name?.text === 'Grimace'),
    grimace,
  )
    .filter((m) => m.kind === 'method' && forwarded.has(m.name))
    .map(({ kind, name, ...rest }) => ({
      kind,
      name,
      ...(docs.get(name) ? { description: docs.get(name) } : {}),
      ...rest,
    }));
  const members = [...fields, ...memberDocs(cls, element), ...api];
  const events = eventDocs(types);
  const tags = ts.getJSDocTags(cls);
  const tagged = (name) =>
    tags
      .filter((t) => t.tagName.text === name)
      .map((t) => {
        const [, id, description] = /^\s*(\S+)\s*-\s*(.*)$/s.exec(commentText(t.comment)) ?? [];
        return { name: id, description: description?.trim() };
      });
  return {
    schemaVersion: '2.1.0',
    readme: 'README.md',
    modules: [
      {
        kind: 'javascript-module',
        path: 'dist/esm/element/element.js',
        declarations: [
          {
            kind: 'class',
            name: 'GrimaceFaceElement',
            tagName: 'grimace-face',
            customElement: true,
            description: classDoc(cls, element),
            superclass: { name: 'HTMLElement', package: 'global:' },
            attributes: table.map((a) => ({
              name: a.name,
              fieldName: a.property,
              type: { text: a.get },
              description: a.description,
            })),
            members,
            events,
            cssProperties: tagged('cssprop'),
            cssParts: tagged('csspart'),
          },
        ],
        exports: [
          {
            kind: 'js',
            name: 'GrimaceFaceElement',
            declaration: { name: 'GrimaceFaceElement', module: 'dist/esm/element/element.js' },
          },
          {
            kind: 'custom-element-definition',
            name: 'grimace-face',
            declaration: { name: 'GrimaceFaceElement', module: 'dist/esm/element/element.js' },
          },
        ],
      },
    ],
  };
}

function parse(root, file) {
  return ts.createSourceFile(file, readFileSync(join(root, file), 'utf8'), ts.ScriptTarget.ES2022, true);
}

function find(node, test) {
  if (test(node)) return node;
  let hit;
  node.forEachChild((c) => {
    hit ??= find(c, test);
  });
  return hit;
}

function commentText(comment) {
  return typeof comment === 'string' ? comment : (comment ?? []).map((c) => c.text).join('');
}

function classDoc(cls, file) {
  const doc = ts.getJSDocCommentsAndTags(cls).find(ts.isJSDoc);
  return doc ? commentText(doc.comment).trim() : '';
}

/** Public members: accessors as fields (typed by the getter), methods with their parameters. */
function memberDocs(cls, file) {
  const out = [];
  const seen = new Set();
  for (const m of cls.members) {
    const name = m.name && ts.isIdentifier(m.name) ? m.name.text : undefined;
    if (
      !name ||
      m.modifiers?.some((k) => k.kind === ts.SyntaxKind.StaticKeyword || k.kind === ts.SyntaxKind.PrivateKeyword)
    )
      continue;
    if (/^(connected|disconnected|attributeChanged)Callback$|^constructor$/.test(name)) continue;
    const doc = ts
      .getJSDocCommentsAndTags(m)
      .filter(ts.isJSDoc)
      .map((d) => commentText(d.comment).trim())
      .join(' ');
    const description = doc || undefined;
    if (ts.isGetAccessor(m) || ts.isSetAccessor(m)) {
      const entry = out.find((e) => e.name === name) ?? (out.push({ kind: 'field', name }), out[out.length - 1]);
      if (ts.isGetAccessor(m) && m.type) entry.type = { text: m.type.getText(file) };
      if (ts.isSetAccessor(m) && !entry.type && m.parameters[0]?.type)
        entry.type = { text: m.parameters[0].type.getText(file) };
      if (description) entry.description = description;
      if (ts.isGetAccessor(m) && !cls.members.some((o) => ts.isSetAccessor(o) && o.name?.getText(file) === name))
        entry.readonly = true;
    } else if (ts.isMethodDeclaration(m) && m.body && !seen.has(name)) {
      seen.add(name);
      out.push({
        kind: 'method',
        name,
        ...(description ? { description } : {}),
        parameters: m.parameters.map((p) => ({
          name: p.name.getText(file),
          ...(p.type ? { type: { text: p.type.getText(file) } } : {}),
          ...(p.questionToken || p.initializer ? { optional: true } : {}),
        })),
        ...(m.type ? { return: { type: { text: m.type.getText(file) } } } : {}),
      });
    }
  }
  return out.filter((m) => !(m.kind === 'method' && /^(add|remove)EventListener$/.test(m.name)));
}

function docText(node) {
  return ts
    .getJSDocCommentsAndTags(node)
    .filter(ts.isJSDoc)
    .map((d) => commentText(d.comment).trim())
    .join(' ');
}

function eventDocs(file) {
  const map = find(file, (n) => ts.isInterfaceDeclaration(n) && n.name.text === 'GrimaceEventMap');
  return map.members.map((m) => {
    const doc = ts
      .getJSDocCommentsAndTags(m)
      .filter(ts.isJSDoc)
      .map((d) => commentText(d.comment).trim())
      .join(' ');
    return {
      name: ts.isStringLiteral(m.name) ? m.name.text : m.name.getText(file),
      type: { text: m.type.getText(file) },
      ...(doc ? { description: doc } : {}),
    };
  });
}

export function writeCustomElementsManifest(root) {
  writeFileSync(join(root, 'custom-elements.json'), JSON.stringify(customElementsManifest(root), null, 2) + '\n');
}
