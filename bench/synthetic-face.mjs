// A synthetic face of realistic size (a few hundred elements, ~100 KB of Facedata XML), for
// timing parse + compile + evaluate on more than the built-in face. Deterministic.
export function syntheticFace({ muscles = 40, features = 22, segmentsPerFeature = 5 } = {}) {
  let seed = 7;
  const rnd = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
  const n = (lo, hi) => (lo + rnd() * (hi - lo)).toFixed(2);
  const out = ['<?xml version="1.0" encoding="UTF-8"?>', '<facedata>'];
  out.push('  <musclegroup id="feature" color="0xd16d00" width="2" alpha="0.3" zindex="0" visible="false">');
  for (let m = 0; m < muscles; m++) {
    out.push(
      `    <muscle id="m${m}" label="muscle ${m}" inittension="${m % 5 === 0 ? 0.5 : 0}">`,
      `      <spline type="quadraticbezier"><point x="${n(-150, 150)}" y="${n(-200, 200)}"/><point x="${n(-150, 150)}" y="${n(-200, 200)}"/><point x="${n(-150, 150)}" y="${n(-200, 200)}"/></spline>`,
      '    </muscle>',
    );
  }
  out.push('  </musclegroup>');
  for (let f = 0; f < features; f++) {
    out.push(`  <feature stroked="true" filled="${f % 4 === 0}" mirrored="${f % 2 === 0}" zindex="${f % 3}">`);
    if (f % 4 === 0) {
      out.push(
        '    <fill><draw>',
        '      <beginFill color="0xffffff" alpha="1"/>',
        `      <drawCircle x="${n(-100, 100)}" y="${n(-100, 100)}" radius="${n(5, 30)}"/>`,
        '      <endFill/>',
        '    </draw>',
        `    <addmuscle group="feature" muscle="m${f % muscles}" weight="0.5"/></fill>`,
      );
    }
    for (let s = 0; s < segmentsPerFeature; s++) {
      const id = `f${f}s${s}`;
      const start =
        s === 0 ? `<point id="${id}p0" x="${n(-150, 150)}" y="${n(-200, 200)}"/>` : `<point ref="f${f}s${s - 1}p3"/>`;
      out.push(
        `    <segment id="${id}" label="segment ${s} of feature ${f}" color="0x404040" width="${n(1, 4)}" alpha="1">`,
        `      <spline type="cubicbezier">${start}<point x="${n(-150, 150)}" y="${n(-200, 200)}"/><point x="${n(-150, 150)}" y="${n(-200, 200)}"/><point id="${id}p3" x="${n(-150, 150)}" y="${n(-200, 200)}"/></spline>`,
      );
      if (s % 2 === 0)
        out.push(
          `      <strokestyle type="brush"><values startwidth="1" maxwidth="${n(2, 6)}" endwidth="1" color="0x303030" alpha="1"/></strokestyle>`,
        );
      if (s === 4)
        out.push(
          `      <alphamapping group="feature" sourcemuscle="m${(f * 3) % muscles}"><mapping type="sine"><values x0="0.2" x1="0.8" y0="0" y1="1"/></mapping></alphamapping>`,
        );
      for (let k = 0; k < 4; k++)
        out.push(
          `      <addmuscle group="feature" muscle="m${(f * 7 + s * 3 + k) % muscles}" nodenum="${k}" weight="${n(0.2, 1)}"/>`,
        );
      out.push('    </segment>');
    }
    out.push('  </feature>');
  }
  const emotions = ['anger', 'joy', 'surprise', 'disgust', 'sadness', 'fear'];
  emotions.forEach((label, e) => {
    out.push(`  <emotion id="e${e}" label="${label}">`);
    for (let k = 0; k < 25; k++) {
      const m = (e * 11 + k * 2) % muscles;
      const mapping =
        k % 3 === 0
          ? `<mapping type="sine"><values x0="${n(0, 0.3)}" x1="${n(0.6, 1)}" y0="0" y1="${n(-1, 1)}"/></mapping>`
          : k % 3 === 1
            ? `<mapping type="gauss"><values mean="${n(0.3, 0.7)}" variance="${n(0.05, 0.3)}" value="${n(0.1, 0.5)}"/></mapping>`
            : `<mapping type="polynomial"><values x0="0"/><param exponent="1" value="${n(0, 1)}"/><param exponent="2" value="${n(-0.5, 0.5)}"/></mapping>`;
      out.push(`    <addinfluence group="feature" muscle="m${m}" priority="${1 + (k % 3)}">${mapping}</addinfluence>`);
    }
    out.push('  </emotion>');
  });
  out.push('</facedata>', '');
  return out.join('\n');
}
