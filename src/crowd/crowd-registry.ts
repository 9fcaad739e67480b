// A worker crowd's faces, in the order they were added and by id: a worker names a face by its
// id in its messages, and a face that has left is no longer found.
export interface FaceRegistry<M extends { readonly id: number }> {
  /** The faces, in the order added. */
  readonly list: readonly M[];
  /** The id for the next face: 1, 2, 3, … (never given twice). */
  nextId(): number;
  get(id: number): M | undefined;
  add(face: M): void;
  /** Takes a face out; false if it was not in (it had left already). */
  remove(face: M): boolean;
  clear(): void;
}

export function faceRegistry<M extends { readonly id: number }>(): FaceRegistry<M> {
  const list: M[] = [];
  const byId = new Map<number, M>();
  let ids = 0;
  return {
    list,
    nextId: () => ++ids,
    get: (id) => byId.get(id),
    add(face) {
      list.push(face);
      byId.set(face.id, face);
    },
    remove(face) {
      const i = list.indexOf(face);
      if (i < 0) return false;
      list.splice(i, 1);
      byId.delete(face.id);
      return true;
    },
    clear() {
      list.length = 0;
      byId.clear();
    },
  };
}
