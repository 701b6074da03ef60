# face.py: pixel checks for the face tests (run by /usr/bin/python3 with
# OpenCV and NumPy; the shell tests skip when they are missing).
#
#   face.py enlarge IN.png OUT.png N     N times larger by pixel copies,
#                                        in colour (R = gray, G, B less)
#   face.py fitted SHOW.json MESH N TOL  every vertex of "show --json"
#                                        within TOL px of the mesh file's
#                                        vertex carried to the N x image
#   face.py match A.png B.png MASK.png   A (gray) against channel R of B
#                                        on MASK's non-black pixels eroded
#                                        by one: mean |A - B| <= 1 and at
#                                        least 97 % within one level
#   face.py inside OPEN SOURCE BLACK     the opening (where SOURCE and
#                                        BLACK differ) in OPEN is darker
#                                        than the lips around it (mean,
#                                        and median by 20 levels) and no
#                                        copy of SOURCE there
#   face.py tinted OPEN SOURCE BLACK     the opening of OPEN is blue
#   face.py png W H R G B OUT.png        a solid colour image
#   face.py pad IN OUT W H X Y           IN placed at X, Y in a W x H
#                                        picture, its edges carried on
import json
import sys

import cv2
import numpy as np


def load(path):
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is None:
        sys.exit("face.py: cannot read " + path)
    if img.ndim == 3:
        img = img[:, :, ::-1]   # RGB
    return img.astype(np.int64)


def gray(img):
    return img if img.ndim == 2 else img[:, :, 0]


def enlarge(src, out, n):
    g = cv2.imread(src, cv2.IMREAD_GRAYSCALE).astype(np.int64)
    big = np.repeat(np.repeat(g, n, 0), n, 1)
    rgb = np.dstack([big, big * 200 // 255, big * 170 // 255])
    cv2.imwrite(out, rgb[:, :, ::-1].astype(np.uint8))


def mesh_vertices(path):
    tok = open(path).read().split()
    n = int(tok[0])
    return [(float(tok[1 + 2 * k]) - 1, float(tok[2 + 2 * k]) - 1)
            for k in range(n)]


def fitted(show, mesh, n, tol):
    got = json.load(open(show))["mesh"]["vertices"]
    want = mesh_vertices(mesh)
    worst = 0.0
    for v, (x, y) in zip(got, want):
        ex, ey = n * x + (n - 1) / 2, n * y + (n - 1) / 2
        worst = max(worst, float(np.hypot(v["x"] - ex, v["y"] - ey)))
    print("worst vertex %.3f px from the scaled mesh" % worst)
    return len(got) == len(want) and worst <= tol


def match(a, b, mask):
    a, b = gray(load(a)), gray(load(b))
    m = gray(load(mask)) > 0
    m = cv2.erode(m.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    d = np.abs(a - b)[m]
    within = float((d <= 1).mean())
    print("covered %d: mean %.3f, within one level %.4f, max %d"
          % (m.sum(), d.mean(), within, d.max()))
    return d.mean() <= 1 and within >= 0.97


def opening(source, black):
    s, b = load(source), load(black)
    diff = np.abs(s - b)
    return (diff if diff.ndim == 2 else diff.max(axis=2)) > 0


def inside(open_, source, black):
    m = opening(source, black)
    o, s = gray(load(open_)).astype(float), gray(load(source)).astype(float)
    ring = cv2.dilate(m.astype(np.uint8), np.ones((7, 7), np.uint8)) > 0
    ring &= ~m
    inner, lips = o[m].mean(), o[ring].mean()
    imed, lmed = np.median(o[m]), np.median(o[ring])
    copy = np.corrcoef(o[m], s[m])[0, 1]
    diff = np.abs(o[m] - s[m]).mean()
    print("opening %d px: mean %.1f (median %.0f), lips around %.1f (median "
          "%.0f); against the neutral image: correlation %.2f, mean "
          "difference %.1f" % (m.sum(), inner, imed, lips, lmed, copy, diff))
    return (m.sum() > 50 and inner < lips and imed < lmed - 20 and
            copy < 0.5 and diff > 20)


def tinted(open_, source, black):
    m = opening(source, black)
    o = load(open_)
    r, b = o[:, :, 0][m].mean(), o[:, :, 2][m].mean()
    print("opening: mean red %.1f, blue %.1f" % (r, b))
    return b > r + 40


def main(argv):
    cmd = argv[1]
    if cmd == "enlarge":
        enlarge(argv[2], argv[3], int(argv[4]))
        return 0
    if cmd == "pad":
        img = cv2.imread(argv[2], cv2.IMREAD_UNCHANGED)
        w, h, x, y = (int(v) for v in argv[4:8])
        out = cv2.copyMakeBorder(img, y, h - y - img.shape[0], x,
                                 w - x - img.shape[1], cv2.BORDER_REPLICATE)
        cv2.imwrite(argv[3], out)
        return 0
    if cmd == "png":
        w, h = int(argv[2]), int(argv[3])
        img = np.zeros((h, w, 3), np.uint8)
        img[:, :] = (int(argv[6]), int(argv[5]), int(argv[4]))
        cv2.imwrite(argv[7], img)
        return 0
    ok = {"fitted": lambda: fitted(argv[2], argv[3], int(argv[4]),
                                   float(argv[5])),
          "match": lambda: match(argv[2], argv[3], argv[4]),
          "inside": lambda: inside(argv[2], argv[3], argv[4]),
          "tinted": lambda: tinted(argv[2], argv[3], argv[4])}[cmd]()
    return 0 if ok else 1


sys.exit(main(sys.argv))
