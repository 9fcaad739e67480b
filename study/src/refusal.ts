// A request refused for a reason the sender can fix: an HTTP status (4xx) and a message saying
// what was wrong. Thrown by the store and the routes, turned into a response in one place.
export class Refusal extends Error {
  override readonly name = 'Refusal';
  constructor(
    readonly status: number,
    message: string,
  ) {
    super(message);
  }
}
