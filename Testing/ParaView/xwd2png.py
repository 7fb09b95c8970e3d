"""xwd2png.py IN.xwd OUT.png: a 24/32-bit TrueColor X window dump to PNG
(what xwd -root writes on Xvfb), without ImageMagick, cropped to what is
not the black root window."""
import struct
import sys

import numpy as np
from PIL import Image

data = open(sys.argv[1], "rb").read()
h = struct.unpack(">25I", data[:100])
header_size, width, height = h[0], h[4], h[5]
byte_order, bits_per_pixel, bytes_per_line, ncolors = h[7], h[11], h[12], h[19]
if bits_per_pixel not in (24, 32):
    raise SystemExit("xwd2png: %d bits per pixel not handled" % bits_per_pixel)
n = bits_per_pixel // 8
start = header_size + 12 * ncolors
pix = np.frombuffer(data[start:start + bytes_per_line * height], dtype=np.uint8)
pix = pix.reshape(height, bytes_per_line)[:, :n * width].reshape(height, width, n)
# LSB first: B G R (x); MSB first: (x) R G B
rgb = pix[..., [2, 1, 0]] if byte_order == 0 else pix[..., [n - 3, n - 2, n - 1]]
rows, cols = np.nonzero(rgb.any(axis=2))
if rows.size:
    rgb = rgb[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
Image.fromarray(np.ascontiguousarray(rgb)).save(sys.argv[2])
