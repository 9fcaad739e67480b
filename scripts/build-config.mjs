// How the bundles are built, shared by the build (scripts/build.mjs) and the benchmark's size
// breakdown (bench/size-breakdown.mjs), so the breakdown measures the bundle the build makes.

/** esbuild options every bundle shares. */
export const common = {
  bundle: true,
  format: 'esm',
  platform: 'neutral',
  target: 'es2022',
  mainFields: ['module', 'main'],
  legalComments: 'none',
  logLevel: 'warning',
};

/**
 * The light entry's lazily loaded parts: import specifier → [source, file]. The Facedata
 * reader, the capture code, the debug drawing, the canvas renderer and the built-in faces besides the default, which it imports dynamically, become files
 * of their own next to it (each self-contained), so the page loads them only when
 * loadFacedata() or capture() is called or the debug drawing is shown.
 */
export const lazy = {
  './facedata-reader.js': ['src/element/facedata-reader.ts', 'grimace-face.reader.js'],
  './capture.js': ['src/element/capture.ts', 'grimace-face.capture.js'],
  './scene-debug.js': ['src/render/scene-debug.ts', 'grimace-face.debug.js'],
  './canvas-part.js': ['src/element/canvas-part.ts', 'grimace-face.canvas.js'],
  // the size rule for small faces (src/render/live.ts imports it when an SVG view is shown small)
  './plan-size.js': ['src/render/plan-size.ts', 'grimace-face.small.js'],
  // gaze and idle life (src/element/grimace.ts imports it with the first lookAt or setLife)
  './life-controller.js': ['src/element/life-controller.ts', 'grimace-face.life.js'],
  // speech: speak, playVisemes, lipSyncAudio (src/element/grimace.ts imports it with the first call)
  './speech-controller.js': ['src/element/speech-controller.ts', 'grimace-face.speech.js'],
  // the second built-in face (src/faces/built-in-faces.ts imports it when a page asks for it)
  './face-rosa.js': ['src/faces/face-rosa.ts', 'grimace-face.face-rosa.js'],
  // identities: the parameter table, the short code, the seeded generator and applyIdentity
  // (src/faces/create-face.ts imports it with the first createFace, randomFace or identity)
  './identity.js': ['src/faces/identity.ts', 'grimace-face.identity.js'],
};

/** An esbuild plugin: the dynamic imports of `lazy` stay imports, of the files next to the bundle. */
export const lazyFiles = {
  name: 'lazy-files',
  setup(b) {
    b.onResolve({ filter: /^\.\/[\w-]+\.js$/ }, (a) =>
      a.kind === 'dynamic-import' && Object.hasOwn(lazy, a.path)
        ? { path: './' + lazy[a.path][1], external: true }
        : undefined,
    );
  },
};
