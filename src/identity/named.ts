// The named identities of the built-in face, each an identity string in its readable spelling
// (code.ts): people for quick use (`face="ada"`, createFace('ada')), varied in age,
// presentation and skin tone, and rosa, the second built-in face's person in this space (her
// parameters fitted to facedata/faces/rosa's neutral geometry by least squares on the code's
// steps, then held within ±0.8).
// BUILT_IN_FACES lists the same names (src/faces/built-in-faces.ts; a test holds them equal).

/** Named identities: name → identity string. */
export const NAMED_IDENTITIES: Readonly<Record<string, string>> = Object.freeze({
  rosa: 'face_width:-0.23 jaw:-0.8 chin:0.16 cheeks:0.1 forehead:0.23 eye_spacing:0.1 eye_tilt:0.35 lid_fold:-0.35 brow_thickness:-0.16 brow_arch:0.74 brow_height:0.8 nose_width:-0.8 nose_tip:-0.48 mouth_width:-0.8 lip_fullness:0.8 ears:0.23 hair:long beard:none glasses:none skin:#f4c9a6 hair:#8a4a2b iris:#5f8a4e',
  ada: 'face_width:-0.2 jaw:-0.4 chin:0.1 cheeks:0.3 forehead:0.2 eye_size:0.3 brow_thickness:-0.35 brow_arch:0.4 nose_length:-0.2 nose_tip:0.2 lip_fullness:0.25 age:0.3 hair:bun beard:none glasses:round skin:#f3d2bc hair:#4a3020 iris:#4a7bb7',
  kofi: 'face_width:0.3 jaw:0.5 chin:0.2 cheeks:-0.1 eye_size:-0.1 eye_spacing:0.15 brow_thickness:0.45 brow_height:-0.2 nose_width:0.35 nose_length:0.1 mouth_width:0.25 lip_fullness:0.3 ears:0.1 age:0.3 hair:buzz beard:stubble glasses:none skin:#623824 hair:#17120f iris:#2e1c12',
  mei: 'face_width:-0.1 jaw:-0.3 chin:-0.2 cheeks:0.35 forehead:0.1 eye_size:0.1 eye_tilt:0.2 lid_fold:0.3 brow_thickness:-0.25 brow_arch:0.2 nose_length:-0.25 nose_width:-0.1 mouth_width:-0.15 lip_fullness:0.1 age:0.2 hair:bob beard:none glasses:none skin:#edc3a5 hair:#17120f iris:#4b2e1a',
  arjun:
    'face_width:0.1 jaw:0.3 chin:0.1 forehead:-0.1 eye_size:0.15 brow_thickness:0.4 brow_arch:-0.1 nose_length:0.35 nose_tip:-0.2 mouth_width:0.1 lip_fullness:-0.05 ears:0.15 age:0.45 hair:short beard:moustache glasses:rectangular skin:#a36744 hair:#17120f iris:#4b2e1a',
  elena:
    'face_width:0.05 jaw:-0.25 chin:0.15 cheeks:-0.1 forehead:0.15 eye_size:-0.05 lid_fold:0.25 brow_thickness:-0.3 brow_arch:0.45 nose_length:0.2 nose_tip:-0.1 lip_fullness:0.05 age:0.6 hair:ponytail beard:none glasses:cat_eye skin:#d9a27c hair:#6e6862 iris:#6a4524',
  tom: 'face_width:0.2 jaw:0.35 chin:0.3 cheeks:-0.3 forehead:0.3 eye_size:-0.2 lid_fold:0.35 brow_thickness:0.2 brow_height:-0.1 nose_length:0.4 nose_width:0.2 mouth_width:0.05 lip_fullness:-0.35 ears:0.4 age:0.85 hair:receding beard:full glasses:none skin:#e4b28e hair:#c9c4bd iris:#6f8089',
});
