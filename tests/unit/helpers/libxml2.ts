// libxml2 (the library behind xmllint), built to WebAssembly (the libxml2-wasm package), as a
// second opinion on XML: DTD validation against dtd/facedata.dtd and well-formedness. From npm,
// so the tests need no system xmllint. (xmllint-wasm's build leaves out DTD validation.)
// Documents are parsed without the network and without loading external DTDs or entities.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { DtdValidator, XmlDocument, XmlDtd, XmlLibError } from 'libxml2-wasm';

const DTD_FILE = join(import.meta.dirname, '../../../dtd/facedata.dtd');

let validator: DtdValidator | undefined;

/** What libxml2 says about a failure, as xmllint prints it: "file:line: message", one a line. */
function describe(e: unknown, name: string): string {
  if (e instanceof XmlLibError)
    return e.details.map((d) => `${d.file ?? name}:${d.line}: ${d.message.trim()}`).join('\n');
  throw e;
}

/** The document's well-formedness error ('' when it is well-formed XML). */
export function wellFormedErrors(xml: string, name = 'document.xml'): string {
  try {
    XmlDocument.fromString(xml, { url: name }).dispose();
    return '';
  } catch (e) {
    return describe(e, name);
  }
}

/** The files' errors against dtd/facedata.dtd, file by file ('' for a valid one). */
export function dtdErrorsByFile(files: readonly { name: string; xml: string }[]): string[] {
  validator ??= new DtdValidator(XmlDtd.fromString(readFileSync(DTD_FILE, 'utf8')));
  return files.map(({ name, xml }) => {
    let doc: XmlDocument | undefined;
    try {
      doc = XmlDocument.fromString(xml, { url: name });
      validator!.validate(doc);
      return '';
    } catch (e) {
      return describe(e, name);
    } finally {
      doc?.dispose();
    }
  });
}

/** All the files' errors against dtd/facedata.dtd, in one text ('' when every file is valid). */
export function dtdErrors(files: readonly { name: string; xml: string }[]): string {
  return dtdErrorsByFile(files).filter(Boolean).join('\n');
}
