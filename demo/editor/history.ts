// An undo history of immutable values: the editor's one definition and every step back and
// forward. Pure (no DOM), so the Node tests drive it directly.
//
// A commit that carries a merge key replaces the step before it when that step has the same
// key and nothing sealed it: a drag (every pointer move, one key per gesture) or typing in one
// field becomes one undo step. seal() ends the merging (pointer up, a field losing focus).

export interface Step<T> {
  readonly value: T;
  readonly label: string;
}

export class History<T> {
  #past: Step<T>[] = [];
  #future: Step<T>[] = [];
  #present: Step<T>;
  #mergeKey: string | undefined;
  readonly limit: number;

  constructor(present: T, { limit = 500, label = 'open' }: { limit?: number; label?: string } = {}) {
    this.#present = { value: present, label };
    this.limit = limit;
  }

  get present(): T {
    return this.#present.value;
  }

  /** What the step that made the present did ("move lid_upper:3"). */
  get label(): string {
    return this.#present.label;
  }

  get canUndo(): boolean {
    return this.#past.length > 0;
  }

  get canRedo(): boolean {
    return this.#future.length > 0;
  }

  /** The label of the step undo would take back, or undefined. */
  get undoLabel(): string | undefined {
    return this.#past.length ? this.#present.label : undefined;
  }

  get redoLabel(): string | undefined {
    return this.#future[this.#future.length - 1]?.label;
  }

  /** Steps back and forward, for display. */
  get depth(): { past: number; future: number } {
    return { past: this.#past.length, future: this.#future.length };
  }

  /**
   * Makes `value` the present. A value identical to the present changes nothing (returns
   * false). With `mergeKey` equal to the last commit's and no seal() since, the last step is
   * replaced rather than a new one added. Clears the redo steps.
   */
  commit(value: T, label: string, mergeKey?: string): boolean {
    if (Object.is(value, this.#present.value)) return false;
    const merge = mergeKey !== undefined && mergeKey === this.#mergeKey && this.#past.length > 0;
    if (!merge) {
      this.#past.push(this.#present);
      if (this.#past.length > this.limit) this.#past.shift();
    }
    this.#present = { value, label };
    this.#future = [];
    this.#mergeKey = mergeKey;
    return true;
  }

  /** Ends merging: the next commit is a step of its own. */
  seal(): void {
    this.#mergeKey = undefined;
  }

  undo(): boolean {
    const step = this.#past.pop();
    if (!step) return false;
    this.#future.push(this.#present);
    this.#present = step;
    this.#mergeKey = undefined;
    return true;
  }

  redo(): boolean {
    const step = this.#future.pop();
    if (!step) return false;
    this.#past.push(this.#present);
    this.#present = step;
    this.#mergeKey = undefined;
    return true;
  }

  /** Starts over from `value` (a face opened): no steps back or forward. */
  reset(value: T, label = 'open'): void {
    this.#past = [];
    this.#future = [];
    this.#present = { value, label };
    this.#mergeKey = undefined;
  }
}
