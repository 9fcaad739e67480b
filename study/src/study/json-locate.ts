// A JSON parser that remembers where each value starts, so that the study reader can report
// problems as file:line:column (as the Facedata reader does). JSON.parse gives no positions.

/** 1-based line and column of a character. */
export interface Position {
  readonly line: number;
  readonly column: number;
}

export interface LocatedJson {
  readonly value: unknown;
  /** JSON Pointer (`/stimuli/3/emotions`) → where that value starts. */
  readonly values: ReadonlyMap<string, Position>;
  /** JSON Pointer of a member → where its key starts (for "unknown property" problems). */
  readonly keys: ReadonlyMap<string, Position>;
}

export class JsonSyntaxError extends Error {
  override readonly name = 'JsonSyntaxError';
  constructor(
    message: string,
    readonly position: Position,
  ) {
    super(message);
  }
}

/** RFC 6901: `~` and `/` escaped in a pointer segment. */
export function pointerSegment(key: string | number): string {
  return String(key).replace(/~/g, '~0').replace(/\//g, '~1');
}

/** Parses `text` (a leading BOM is allowed). Throws JsonSyntaxError; duplicate keys are errors too. */
export function parseLocated(text: string): LocatedJson {
  const values = new Map<string, Position>();
  const keys = new Map<string, Position>();
  let i = text.charCodeAt(0) === 0xfeff ? 1 : 0;
  // Line starts, found once, so a position is a binary search rather than a rescan.
  const lineStarts = [0];
  for (let k = 0; k < text.length; k++) if (text[k] === '\n') lineStarts.push(k + 1);
  const at = (offset: number): Position => {
    let lo = 0;
    let hi = lineStarts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (lineStarts[mid]! <= offset) lo = mid;
      else hi = mid - 1;
    }
    return { line: lo + 1, column: offset - lineStarts[lo]! + 1 };
  };
  const fail = (message: string, offset = i): never => {
    throw new JsonSyntaxError(message, at(offset));
  };
  const describe = (offset: number): string =>
    offset >= text.length ? 'the end of the file' : JSON.stringify(text[offset]);
  const space = (): void => {
    while (i < text.length && ' \t\n\r'.includes(text[i]!)) i++;
  };

  const string = (): string => {
    const start = i++;
    let out = '';
    for (;;) {
      if (i >= text.length) fail('unterminated string', start);
      const c = text[i]!;
      if (c === '"') {
        i++;
        return out;
      }
      if (c < ' ') fail('control character in a string (write it as an escape such as \\n)');
      if (c === '\\') {
        const e = text[i + 1];
        const simple: Record<string, string> = {
          '"': '"',
          '\\': '\\',
          '/': '/',
          b: '\b',
          f: '\f',
          n: '\n',
          r: '\r',
          t: '\t',
        };
        if (e !== undefined && e in simple) {
          out += simple[e];
          i += 2;
        } else if (e === 'u' && /^[0-9a-fA-F]{4}$/.test(text.slice(i + 2, i + 6))) {
          out += String.fromCharCode(parseInt(text.slice(i + 2, i + 6), 16));
          i += 6;
        } else fail('bad escape in a string');
      } else {
        out += c;
        i++;
      }
    }
  };

  const NUMBER = /-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?/y;
  const value = (pointer: string, depth: number): unknown => {
    if (depth > 64) fail('nested too deeply');
    space();
    values.set(pointer, at(i));
    const c = text[i];
    if (c === '{') {
      i++;
      const obj: Record<string, unknown> = {};
      space();
      if (text[i] === '}') {
        i++;
        return obj;
      }
      for (;;) {
        space();
        if (text[i] !== '"') fail(`expected a property name in double quotes, found ${describe(i)}`);
        const keyAt = i;
        const key = string();
        const child = `${pointer}/${pointerSegment(key)}`;
        if (Object.prototype.hasOwnProperty.call(obj, key))
          fail(`property ${JSON.stringify(key)} is given twice`, keyAt);
        keys.set(child, at(keyAt));
        space();
        if (text[i] !== ':') fail(`expected ":" after the property name, found ${describe(i)}`);
        i++;
        // defineProperty: a key "__proto__" is plain data, not the prototype.
        Object.defineProperty(obj, key, {
          value: value(child, depth + 1),
          enumerable: true,
          writable: true,
          configurable: true,
        });
        space();
        if (text[i] === ',') {
          i++;
          continue;
        }
        if (text[i] === '}') {
          i++;
          return obj;
        }
        fail(`expected "," or "}" in an object, found ${describe(i)}`);
      }
    }
    if (c === '[') {
      i++;
      const arr: unknown[] = [];
      space();
      if (text[i] === ']') {
        i++;
        return arr;
      }
      for (;;) {
        arr.push(value(`${pointer}/${arr.length}`, depth + 1));
        space();
        if (text[i] === ',') {
          i++;
          continue;
        }
        if (text[i] === ']') {
          i++;
          return arr;
        }
        fail(`expected "," or "]" in an array, found ${describe(i)}`);
      }
    }
    if (c === '"') return string();
    for (const [word, v] of [
      ['true', true],
      ['false', false],
      ['null', null],
    ] as const) {
      if (text.startsWith(word, i)) {
        i += word.length;
        return v;
      }
    }
    NUMBER.lastIndex = i;
    const m = NUMBER.exec(text);
    if (m && m[0] !== '-') {
      i += m[0].length;
      return Number(m[0]);
    }
    return fail(`expected a value, found ${describe(i)}`);
  };

  const result = value('', 0);
  space();
  if (i < text.length) fail(`unexpected ${describe(i)} after the end of the JSON value`);
  return { value: result, values, keys };
}
