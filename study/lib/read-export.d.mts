/** One answer read back from an export: what was shown and what was answered, as emotion sets. */
export interface ReadBack {
  readonly stimulusId: string;
  readonly kind: string;
  readonly participant: string;
  /** The study file's version the answer belongs to. */
  readonly version: number;
  readonly practice: boolean;
  readonly shown: Record<string, number>;
  /** The person shown, as the identity's short code ('' when the stimulus names none). */
  readonly identity: string;
  readonly answered: Record<string, number>;
  readonly rtMs: number;
  readonly demoLink: string;
}

export function parseCsv(text: string): Record<string, string>[];
export function readExport(text: string): ReadBack[];
