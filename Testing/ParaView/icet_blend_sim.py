"""IceT's 8-bit ordered compositing against one rounding of the exact
colour, on random rays crossing 2 or 4 rank pieces (docs/SCALING.md,
"Compositing precision").  Each piece is rounded to 8 bits, then the
pieces are blended pairwise in visibility order (binary swap) the way
IceT's ICET_BLEND_UBYTE does: back * (255 - front alpha) / 255 + front,
in integers.  python icet_blend_sim.py [RAYS]"""
import sys

import numpy as np


def blend(front, back):
    (fc, fa), (bc, ba) = front, back
    return (bc * (255 - fa)) // 255 + fc, (ba * (255 - fa)) // 255 + fa


def main():
    rays = int(sys.argv[1]) if len(sys.argv) > 1 else 1000000
    rng = np.random.default_rng(1)
    for pieces in (2, 4):
        alpha = rng.uniform(0, 1, (rays, pieces)) ** rng.choice([1, 3, 8], (rays, 1))
        alpha *= rng.uniform(0, 1, (rays, pieces)) < 0.8  # some pieces empty
        color = alpha * rng.uniform(0, 1, (rays, pieces))  # premultiplied
        exact, transmit = np.zeros(rays), np.ones(rays)
        for i in range(pieces):
            exact += transmit * color[:, i]
            transmit *= 1 - alpha[:, i]
        images = [(np.rint(color[:, i] * 255).astype(np.int64),
                   np.rint(alpha[:, i] * 255).astype(np.int64)) for i in range(pieces)]
        while len(images) > 1:
            images = [blend(images[j], images[j + 1]) for j in range(0, len(images), 2)]
        d = images[0][0] - np.rint(exact * 255)
        print("%d pieces: IceT minus one rounding from %+d to %+d/255, mean %+.2f, "
              "%d of %d rays over 2/255" % (pieces, d.min(), d.max(), d.mean(),
                                           (abs(d) > 2).sum(), rays))


if __name__ == "__main__":
    main()
