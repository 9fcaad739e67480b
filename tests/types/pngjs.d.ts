// The part of pngjs the tests use (the package ships no types): decode, encode, a blank image.
declare module 'pngjs' {
  export class PNG {
    constructor(options?: { width?: number; height?: number });
    width: number;
    height: number;
    /** RGBA, 4 bytes a pixel, row by row from the top left. */
    data: Buffer;
    static sync: {
      /** Decodes a PNG file (the result has the image's fields, not the stream methods). */
      read(buffer: Buffer): PNG;
      write(png: PNG): Buffer;
    };
  }
}
