"""Frames per second of other piecewise-affine warpers on the same frames.

usage: bench-warp-peers.py IMAGE MESH VERTS.csv [SECONDS]

IMAGE is the neutral image, MESH the mesh file (1-based vertices), VERTS
the deformed vertices of every frame (one row per frame: x1,y1,x2,y2,...
0-based pixels), as bench-warp writes it. Each peer warps the frames in
order until SECONDS (default 3) have passed, and one line is printed per
peer: "peer NAME FPS" or "peer NAME skipped: WHY".
"""
import sys
import time
import warnings


def read_mesh(path):
    with open(path) as f:
        tok = f.read().split()
    n = int(tok[0])
    xy = [(float(tok[1 + 2 * k]) - 1, float(tok[2 + 2 * k]) - 1)
          for k in range(n)]
    pos = 1 + 2 * n
    nt = int(tok[pos])
    tri = [tuple(int(tok[pos + 1 + 3 * k + c]) - 1 for c in range(3))
           for k in range(nt)]
    return xy, tri


def read_verts(path):
    frames = []
    with open(path) as f:
        for line in f:
            v = [float(x) for x in line.split(",")]
            frames.append([(v[2 * k], v[2 * k + 1])
                           for k in range(len(v) // 2)])
    return frames


def timed(warp_one, frames, budget):
    """Warp frames in order (cycling) until budget CPU seconds pass (CPU
    time, as bench-warp measures, so other work on the machine does not
    count)."""
    done = 0
    t0 = time.process_time()
    while True:
        warp_one(frames[done % len(frames)])
        done += 1
        t = time.process_time() - t0
        if t >= budget and done >= 3:
            return done / t


def peer_skimage(img, mesh, tri, frames, budget):
    import numpy as np
    from skimage.transform import PiecewiseAffineTransform, warp

    src = np.array(mesh)
    image = img.astype(np.float64) / 255.0

    def one(verts):
        # warp() wants the map from output to input coordinates: from
        # the deformed vertices to the neutral ones.
        t = PiecewiseAffineTransform()
        t.estimate(np.array(verts), src)
        warp(image, t, output_shape=image.shape, order=1)

    return timed(one, frames, budget)


def peer_opencv(img, mesh, tri, frames, budget):
    import numpy as np
    import cv2

    cv2.setNumThreads(1)
    src = np.array(mesh, dtype=np.float32)
    h, w = img.shape[:2]

    def one(verts):
        out = img.copy()
        dst = np.array(verts, dtype=np.float32)
        for a, b, c in tri:
            d = dst[[a, b, c]]
            x, y, bw, bh = cv2.boundingRect(d)
            x0, y0 = max(x, 0), max(y, 0)
            x1, y1 = min(x + bw, w), min(y + bh, h)
            if x1 <= x0 or y1 <= y0:
                continue
            # The inverse map: from the box's pixels to the source.
            off = np.array((x0, y0), dtype=np.float32)
            m = cv2.getAffineTransform(d - off, src[[a, b, c]])
            patch = cv2.warpAffine(img, m, (x1 - x0, y1 - y0),
                                   flags=cv2.INTER_LINEAR |
                                   cv2.WARP_INVERSE_MAP,
                                   borderMode=cv2.BORDER_REPLICATE)
            mask = np.zeros((y1 - y0, x1 - x0), dtype=np.uint8)
            cv2.fillConvexPoly(mask, np.round(d - off).astype(np.int32), 1)
            roi = out[y0:y1, x0:x1]
            np.copyto(roi, patch, where=mask.astype(bool))
        return out

    return timed(one, frames, budget)


def main(argv):
    if len(argv) < 4:
        sys.stderr.write(__doc__)
        return 2
    warnings.simplefilter("ignore")
    budget = float(argv[4]) if len(argv) > 4 else 3.0
    mesh, tri = read_mesh(argv[2])
    frames = read_verts(argv[3])
    try:
        import numpy as np
        import cv2
        img = cv2.imread(argv[1], cv2.IMREAD_UNCHANGED)
        if img is None:
            raise ImportError("cannot read " + argv[1])
    except ImportError as e:
        try:
            import numpy as np
            from skimage.io import imread
            img = np.asarray(imread(argv[1]))
        except ImportError:
            print("peer skimage skipped: %s" % e)
            print("peer opencv skipped: %s" % e)
            return 0
    for name, fn in (("skimage", peer_skimage), ("opencv", peer_opencv)):
        try:
            fps = fn(img, mesh, tri, frames, budget)
        except ImportError as e:
            print("peer %s skipped: not installed (%s)" % (name, e))
            continue
        print("peer %s %.1f" % (name, fps), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
