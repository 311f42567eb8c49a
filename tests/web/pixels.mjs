// Pixel checks run inside the page: the 3D canvas (WebGL, drawn with preserveDrawingBuffer) and
// the tactile canvases are copied to a 2D canvas and counted. No reference images: we ask for
// properties a blank or broken view cannot have (many colours, the object's hue present, a pad
// that is not one flat colour).

// Hue in degrees of an [r, g, b, (a)] colour with components in 0..1.
export function hueOf([r, g, b]) {
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  if (max === min) return 0;
  const d = max - min;
  const h = max === r ? ((g - b) / d) % 6 : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
  return (h * 60 + 360) % 360;
}

// {distinct: colours after 4-bit quantisation, objectPixels: saturated pixels within 15° of the
// object's hue, width, height}.
export function canvasStats(page, selector, objectHue) {
  return page.evaluate(
    ({ selector, objectHue }) => {
      const src = document.querySelector(selector);
      const c = document.createElement('canvas');
      c.width = src.width;
      c.height = src.height;
      const g = c.getContext('2d');
      g.drawImage(src, 0, 0);
      const data = g.getImageData(0, 0, c.width, c.height).data;
      const colours = new Set();
      let objectPixels = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, gr, b] = [data[i], data[i + 1], data[i + 2]];
        colours.add(((r >> 4) << 8) | ((gr >> 4) << 4) | (b >> 4));
        const max = Math.max(r, gr, b);
        const min = Math.min(r, gr, b);
        if (max < 40 || (max - min) / max < 0.4) continue; // dark or grey: no reliable hue
        const d = max - min;
        const h6 = max === r ? ((gr - b) / d) % 6 : max === gr ? (b - r) / d + 2 : (r - gr) / d + 4;
        const hue = (h6 * 60 + 360) % 360;
        const diff = Math.min(Math.abs(hue - objectHue), 360 - Math.abs(hue - objectHue));
        if (diff < 15) objectPixels += 1;
      }
      return { distinct: colours.size, objectPixels, width: c.width, height: c.height };
    },
    { selector, objectHue },
  );
}

// Per tactile canvas: {name, distinct colours}.
export function padStats(page) {
  return page.$$eval('canvas.pad', (canvases) =>
    canvases.map((c) => {
      const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      const colours = new Set();
      for (let i = 0; i < data.length; i += 4) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
      return { name: c.dataset.pad, distinct: colours.size };
    }),
  );
}
