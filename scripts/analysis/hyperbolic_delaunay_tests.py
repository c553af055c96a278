#!/usr/bin/env python3
# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Three Delaunay tests of an edge ij of hyperbolic triangles (i, j, k), (j, i, l), compared on
random convex quads of points of the hyperbolic plane (standard-library Python):

  1. Leibon's angle condition: alpha_k + alpha_l <= the four angles of the two faces at i and j;
  2. the lambda-length test of the library (flip_to_delaunay.h) on sinh(l/2):
     (a^2 + b^2 - e^2)/(a b) + (c^2 + d^2 - e^2)/(c d) >= 0;
  3. the empty circumdisk in the hyperboloid model: l lies on the far side of the plane through
     i, j, k from the origin.

They must agree on every sample (ties excluded). This is why `is_delaunay_edge(itr, lengths, e,
Flip_rule::HYPERBOLIC)` is the Euclidean exact test applied to sinh(l/2), and why test_flips
(section "hyperbolic flips") may take the hyperboloid side test as the oracle of the library's
hyperbolic Delaunay triangulation. A negative control shows that the sample discriminates: the
same lambda-length test on the lengths l themselves (the Euclidean test on hyperbolic lengths)
must disagree with Leibon's condition on some quads.

Usage: hyperbolic_delaunay_tests.py [--check] [samples]      (default 20000 draws)
"""
import math
import random
import sys


def lift(x, y):
    """a point of the Poincare disk on the hyperboloid x0^2 - x1^2 - x2^2 = 1"""
    r2 = x * x + y * y
    return ((1 + r2) / (1 - r2), 2 * x / (1 - r2), 2 * y / (1 - r2))


def dist(a, b):
    """hyperbolic distance, from the Minkowski norm of the chord: 2 asinh(|a - b| / 2)"""
    d = [a[t] - b[t] for t in range(3)]
    c2 = d[1] * d[1] + d[2] * d[2] - d[0] * d[0]
    return 2 * math.asinh(math.sqrt(max(0.0, c2)) / 2)


def angle(a, b, c):
    """the angle at a of the hyperbolic triangle abc (cosine law)"""
    A, B, C = dist(b, c), dist(a, c), dist(a, b)
    x = (math.cosh(B) * math.cosh(C) - math.cosh(A)) / (math.sinh(B) * math.sinh(C))
    return math.acos(max(-1.0, min(1.0, x)))


def det3(a, b, c):
    return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
            a[2] * (b[0] * c[1] - b[1] * c[0]))


def lambda_test(lik, ljk, lil, ljl, lij):
    return (lik ** 2 + ljk ** 2 - lij ** 2) / (lik * ljk) + (lil ** 2 + ljl ** 2 - lij ** 2) / (lil * ljl)


def compare(draws, seed=1):
    random.seed(seed)
    compared = disagree = control = 0
    for _ in range(draws):
        R = random.choice([0.3, 0.7, 0.95])  # Poincare radius: small to large hyperbolic quads

        def point():
            while True:
                x, y = random.uniform(-R, R), random.uniform(-R, R)
                if x * x + y * y < R * R:
                    return lift(x, y)
        I, J, K, L = point(), point(), point(), point()
        # geodesics are the planes through the origin: k left of ij, l right, i and j on both sides of kl
        if det3(I, J, K) * det3(I, J, L) >= 0:
            continue
        if det3(I, J, K) < 0:
            K, L = L, K
        if det3(K, L, I) * det3(K, L, J) >= 0:
            continue
        leibon = (angle(I, J, K) + angle(J, I, K) + angle(I, J, L) + angle(J, I, L)) - (angle(K, I, J) + angle(L, I, J))
        sh = lambda a, b: math.sinh(dist(a, b) / 2)
        lam = lambda_test(sh(I, K), sh(J, K), sh(I, L), sh(J, L), sh(I, J))
        euclid = lambda_test(dist(I, K), dist(J, K), dist(I, L), dist(J, L), dist(I, J))
        sub = lambda a, b: (a[0] - b[0], a[1] - b[1], a[2] - b[2])
        side = -det3(sub(J, I), sub(K, I), sub(L, I)) * det3(sub(J, I), sub(K, I), sub((0, 0, 0), I))
        if abs(leibon) < 1e-9 or abs(lam) < 1e-9 or abs(side) < 1e-12 or abs(euclid) < 1e-9:
            continue  # near-ties: rounding decides
        compared += 1
        if not ((leibon > 0) == (lam > 0) == (side > 0)):
            disagree += 1
        if (euclid > 0) != (leibon > 0):
            control += 1
    return compared, disagree, control


def main(argv):
    check = '--check' in argv
    rest = [a for a in argv if a != '--check']
    draws = int(rest[0]) if rest else 20000
    compared, disagree, control = compare(draws)
    print('%d convex quads compared, %d disagreements among the three tests; the test on l instead of sinh(l/2) disagrees on %d'
          % (compared, disagree, control))
    # at least 1000 quads (about a quarter of the 20000 draws survive the convexity and tie
    # filters; 1000 is a safe floor), all in agreement, and the control disagreeing somewhere
    if check and (compared < 1000 or disagree != 0 or control == 0):
        print('FAILED')
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
