#!/usr/bin/python3
"""portrait.py: a portrait drawn for the tests, with its mouth where the
test knows it: a shaded face with hair, brows, eyes, a nose and closed
lips, softened as a photo is.

portrait.py OUT.png WIDTH HEIGHT CX CY SCALE prints the mouth it drew:
"X1 Y1 X2 Y2 TOP BOTTOM" (the corners, and the outer edges of the upper
and the lower lip at the middle, 0-based pixels). portrait.py OUT.png
WIDTH HEIGHT none draws the same light and background without a face.
"""
import sys

import cv2
import numpy as np


def background(w, h):
    img = np.zeros((h, w, 3), np.uint8)
    for y in range(h):
        img[y, :] = (180 + y * 40 // h, 170 + y * 30 // h, 150)
    return img


def draw_face(img, cx, cy, s, open_mouth=False):
    aa = cv2.LINE_AA

    def p(v):
        return int(round(v * s))

    cv2.ellipse(img, (cx, cy), (p(95), p(125)), 0, 0, 360, (150, 175, 215),
                -1, aa)
    cv2.ellipse(img, (cx, cy - p(85)), (p(100), p(60)), 0, 180, 360,
                (40, 50, 60), -1, aa)
    for side in (-1, 1):
        ex, ey = cx + side * p(38), cy - p(25)
        cv2.ellipse(img, (ex, ey - p(18)), (p(22), p(5)), 0, 180, 360,
                    (50, 60, 70), -1, aa)
        cv2.ellipse(img, (ex, ey), (p(17), p(8)), 0, 0, 360,
                    (235, 235, 235), -1, aa)
        cv2.circle(img, (ex, ey), p(7), (60, 50, 40), -1, aa)
        cv2.circle(img, (ex, ey), p(3), (10, 10, 10), -1, aa)
    cv2.line(img, (cx, cy - p(10)), (cx - p(6), cy + p(25)), (120, 140, 180),
             max(1, p(3)), aa)
    cv2.ellipse(img, (cx, cy + p(28)), (p(14), p(5)), 0, 0, 180,
                (110, 130, 170), max(1, p(3)), aa)
    my, hw = cy + p(62), p(30)
    top, bottom = my - p(6), my + p(12)
    upper = [[cx - hw, my], [cx - hw // 2, my - p(9)], [cx, top],
             [cx + hw // 2, my - p(9)], [cx + hw, my]]
    lower = [[cx + hw, my], [cx + hw // 2, my + p(10)], [cx, bottom],
             [cx - hw // 2, my + p(10)], [cx - hw, my]]
    cv2.fillPoly(img, [np.array(upper + lower, np.int32)], (80, 70, 170), aa)
    inner = None
    if open_mouth:
        # The opening: a lens from corner to corner, its upper teeth a
        # band under the upper lip.
        itop, ibottom = my - p(2), my + p(6)
        lens = [[cx - hw + p(4), my]] + \
            [[cx + k * p(4), itop + abs(k) * p(0.25)] for k in range(-5, 6)] + \
            [[cx + hw - p(4), my]] + \
            [[cx - k * p(4), ibottom - abs(k) * p(0.7)] for k in range(-5, 6)]
        mask = np.zeros(img.shape[:2], np.uint8)
        cv2.fillPoly(mask, [np.array(lens, np.int32)], 255, aa)
        dark = np.zeros_like(img)
        dark[:] = (35, 30, 55)
        dark[itop:itop + p(3), :] = (225, 230, 235)
        a = mask.astype(np.float32)[..., None] / 255
        img[:] = (img * (1 - a) + dark * a).astype(np.uint8)
        inner = (itop, ibottom)
    else:
        cv2.line(img, (cx - hw, my), (cx + hw, my), (50, 40, 110),
                 max(1, int(1.5 * s)), aa)
    # The shadows of the eye sockets and under the nose, as light makes
    # them on a face.
    shade = np.zeros(img.shape[:2], np.float32)
    for side in (-1, 1):
        cv2.ellipse(shade, (cx + side * p(38), cy - p(22)), (p(30), p(20)),
                    0, 0, 360, 1.0, -1)
    cv2.ellipse(shade, (cx, cy + p(30)), (p(22), p(10)), 0, 0, 360, 0.5, -1)
    shade = cv2.GaussianBlur(shade, (0, 0), 8 * s)
    img[:] = (img.astype(np.float32) * (1 - 0.35 * shade[..., None])).clip(
        0, 255).astype(np.uint8)
    return (cx - hw, my, cx + hw, my, top, bottom) + (inner or ())


def main():
    out, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    img = background(w, h)
    mouth = None
    if sys.argv[4] != "none":
        cx, cy, s = int(sys.argv[4]), int(sys.argv[5]), float(sys.argv[6])
        mouth = draw_face(img, cx, cy, s, len(sys.argv) > 7 and
                          sys.argv[7] == "open")
        img = cv2.GaussianBlur(img, (0, 0), 1.2 * s)
    cv2.imwrite(out, img)
    if mouth:
        print(" ".join(str(v) for v in mouth))


main()
