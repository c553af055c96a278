#!/usr/bin/env python3
# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""How far the discrete Riemann map of a thin zigzag strip crowds, with and without flips across
the boundary (standard-library Python, decimal arithmetic of 500 digits).

The strip: 42 boundary vertices (0.025 i, h if i is odd else 0), 40 triangles, no interior vertex
(robustness/synthetic_sliver_strip has h = 1e-7). Its discrete Riemann map is an ideal polygon
inscribed in the unit circle.

 * Without flips across the boundary (the flow on the strip, with or without interior flips: the
   strip has no interior vertex, and its interior edges are Delaunay), the map's class is given by
   the strip's own lengths.
 * With flips across the boundary (the flow on the symmetric double), the class is that of the
   double's Euclidean Delaunay triangulation (Gu, Luo, Sun, Wu 2018): Lawson flips of the double
   with exact Euclidean lengths, self-folded triangles allowed (Intrinsic_triangulation refuses
   them), then Ptolemy flips back to the strip's own triangulation, which give the Penner
   coordinates of that class there (the mirror's shears come out 0: the class is symmetric).

Either way the ideal polygon is developed on the real line from the length cross-ratios, and the
crowding bound of test_riemann_map (section 8) is computed: for faces F and G with sides ab and cd,
|a - b| |c - d| = cr |a - c| |b - d| <= 4 cr on the unit circle, so in every normalisation one of F
and G has all its sides below S = 2 sqrt(max cr); the smallest such S over the face pairs is
printed. Below about 1e-7 no double-precision layout orients that face.

The Lawson flips are done twice, in two orders (the first non-Delaunay edge by index, and the
last), and must end in the same triangulation with the same number of flips and self-folded
faces: the Delaunay triangulation of the double's metric is unique (no cocircular quad here), so
these counts are properties of the metric, not of an order. test_flips (section "self-folded
Delaunay triangulations") compares the library's Euclidean flips of the same double with them.

Usage: zigzag_strip_crowding.py [h ...]      (default: a table from h = 0.3 down to 1e-7)
       zigzag_strip_crowding.py --check      (asserts the figures of the manual, Ricci_flow.txt,
                                              RFWarmStart, and those test_flips relies on; exit
                                              code 1 if one differs)
"""
import copy
import sys
from decimal import Decimal as D, getcontext
getcontext().prec = 500

def strip(h, n=42):
    pts = [(D('0.025') * i, D(h) if i % 2 else D(0)) for i in range(n)]
    tris = []
    for i in range(n - 2):
        tris.append((i, i + 2, i + 1) if i % 2 == 0 else (i, i + 1, i + 2))
    return pts, tris

def dist(a, b): return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2).sqrt()

class Tri:
    """A triangulation by halfedges 3 f + c (origin, twin, edge; a length per edge). With `copies`,
    the faces are a surface and its mirror copy, glued along the surface's boundary (the double).
    A flip needs only two distinct faces: self-folded triangles (a face holding both halfedges of
    an edge, around a vertex of degree 1) are allowed."""
    def __init__(self, nv, faces, lengths_of_pair, copies=True):
        self.org = []; self.tw = []; self.edge = []; self.L = []
        for f, (a, b, c) in enumerate(faces):
            for k, (u, v) in enumerate(((a, b), (b, c), (c, a))):
                self.org.append(u); self.tw.append(None); self.edge.append(None)
        nh = len(self.org); half = nh // 2 if copies else nh
        def pair(g, hh):
            self.tw[hh] = g; self.tw[g] = hh
            e = len(self.L); self.edge[hh] = self.edge[g] = e
            self.L.append(lengths_of_pair(self.org[hh], self.org[self.nx(hh)]))
        for lo, hi in ((0, half), (half, nh)):  # within each copy
            key = {}
            for hh in range(lo, hi): key[(self.org[hh], self.org[self.nx(hh)])] = hh
            for hh in range(lo, hi):
                u, v = self.org[hh], self.org[self.nx(hh)]
                g = key.get((v, u))
                if g is not None and self.tw[hh] is None: pair(g, hh)
        if copies:  # the boundary: glued to the mirror copy
            key = {}
            for hh in range(half, nh):
                if self.tw[hh] is None: key[(self.org[hh], self.org[self.nx(hh)])] = hh
            for hh in range(0, half):
                if self.tw[hh] is None:
                    u, v = self.org[hh], self.org[self.nx(hh)]
                    pair(key[(v, u)], hh)
        assert all(t is not None for t in self.tw)
    @staticmethod
    def nx(h): return 3 * (h // 3) + (h + 1) % 3
    @staticmethod
    def pv(h): return 3 * (h // 3) + (h + 2) % 3
    def halfedge_of(self, e): return self.edge.index(e)
    def quad(self, e):
        h = self.halfedge_of(e); t = self.tw[h]
        return h, t, self.L[self.edge[self.pv(h)]], self.L[self.edge[self.nx(h)]], self.L[self.edge[self.nx(t)]], self.L[self.edge[self.pv(t)]]
    def flip(self, e):
        # faces (h, hn, hp) = (i->j, j->k, k->i), (t, tn, tp) = (j->i, i->l, l->j) -> (k->i, i->l, l->k), (l->j, j->k, k->l)
        h = self.halfedge_of(e); t = self.tw[h]
        if h // 3 == t // 3: return False
        hn, hp, tn, tp = self.nx(h), self.pv(h), self.nx(t), self.pv(t)
        i, j, k, l = self.org[h], self.org[t], self.org[hp], self.org[tp]
        fa, fb = h // 3, t // 3
        # new face fa: slots (3fa, 3fa+1, 3fa+2) = (k->i [was hp], i->l [was tn], l->k [new])
        # new face fb: (l->j [was tp], j->k [was hn], k->l [new])
        old = {x: (self.org[x], self.tw[x], self.edge[x]) for x in (h, hn, hp, t, tn, tp)}
        newslot = {hp: 3 * fa, tn: 3 * fa + 1, tp: 3 * fb, hn: 3 * fb + 1}
        A, B = 3 * fa + 2, 3 * fb + 2
        def remap(g):
            return newslot.get(g, g)
        for src, dst in newslot.items():
            o, tw_, ed = old[src]
            self.org[dst] = o; self.edge[dst] = ed
            self.tw[dst] = remap(tw_)
            if tw_ not in newslot: self.tw[tw_] = dst
        self.org[A] = l; self.org[B] = k; self.tw[A] = B; self.tw[B] = A; self.edge[A] = self.edge[B] = e
        for s in (A, B): assert self.org[self.nx(s)] == (k if s == A else l)
        return True

def delaunay_sum(q):
    lik, ljk, lil, ljl, lij = q
    return (lik * lik + ljk * ljk - lij * lij) / (lik * ljk) + (lil * lil + ljl * ljl - lij * lij) / (lil * ljl)

def euclid_len(q):
    lik, ljk, lil, ljl, lij = q
    xk = (lij * lij + lik * lik - ljk * ljk) / (2 * lij); yk = (lik * lik - xk * xk).sqrt()
    xl = (lij * lij + lil * lil - ljl * ljl) / (2 * lij); yl = (lil * lil - xl * xl).sqrt()
    return ((xk - xl) ** 2 + (yk + yl) ** 2).sqrt()

def run(h, order='first'):
    """the double's Delaunay class pulled back to the strip: (T, lambda, F, flips, self-folded halfedges, asymmetry, points);
    `order`: each Lawson flip takes the first non-Delaunay edge by index, or the last"""
    pts, tris = strip(h)
    n = len(pts); F = len(tris)
    faces = tris + [(c, b, a) for (a, b, c) in tris]   # the double: all vertices on the mirror
    T = Tri(n, faces, lambda u, v: dist(pts[u], pts[v]))
    snaps = []
    selffolded = 0
    edges = range(len(T.L)) if order == 'first' else range(len(T.L) - 1, -1, -1)
    for sweep in range(10000):
        bad = None
        for e in edges:
            h_, t_, lik, ljk, lil, ljl = T.quad(e)
            if h_ // 3 == t_ // 3: continue
            if delaunay_sum((lik, ljk, lil, ljl, T.L[e])) < D('-1e-60'): bad = e; break
        if bad is None: break
        q = T.quad(bad)
        newl = euclid_len((q[2], q[3], q[4], q[5], T.L[bad]))
        snaps.append((bad, copy.deepcopy((T.org, T.tw, T.edge))))
        assert T.flip(bad)
        T.L[bad] = newl
    for f in range(len(T.org) // 3):
        for c in range(3):
            g = 3 * f + c
            if T.tw[g] // 3 == f: selffolded += 1
    flips = len(snaps)
    delaunay_edges = sorted((min(T.org[T.halfedge_of(e)], T.org[T.nx(T.halfedge_of(e))]),
                             max(T.org[T.halfedge_of(e)], T.org[T.nx(T.halfedge_of(e))]), round(T.L[e], 100)) for e in range(len(T.L)))
    T.delaunay_edges = delaunay_edges  # the Delaunay triangulation as vertex pairs with their lengths (for the order check)
    # Ptolemy back to the double's own triangulation
    lam = list(T.L)
    for e, (org, tw, ed) in reversed(snaps):
        # current: edge e = k-l in faces (k->i, i->l, l->k), (l->j, j->k, k->l); back to i-j
        hA = T.halfedge_of(e); hB = T.tw[hA]
        # sides: in face of hA: prev(hA) and next(hA)
        s = [T.edge[T.nx(hA)], T.edge[T.pv(hA)], T.edge[T.nx(hB)], T.edge[T.pv(hB)]]
        # quad k, i, l, j (cyclic): diagonals kl and ij: lam_ij lam_kl = lam_ki lam_lj + lam_il lam_jk
        # face of hA = (l->k, k->i, i->l): next(hA) = k->i, prev(hA) = i->l; face of hB = (k->l, l->j, j->k)
        lam_ij = (lam[s[0]] * lam[s[2]] + lam[s[1]] * lam[s[3]]) / lam[e]
        T.org, T.tw, T.edge = [list(x) for x in (org, tw, ed)]
        lam[e] = lam_ij
    # the strip's half: faces 0..F-1, on the original triangulation; symmetry check
    half = [[lam[T.edge[3 * f + c]] for c in range(3)] for f in range(F)]
    mirror = [[lam[T.edge[3 * (F + f) + c]] for c in range(3)] for f in range(F)]
    asym = max(abs(a - b) / a for f in range(F) for a, b in zip(sorted(half[f]), sorted(mirror[f])))
    return T, lam, F, flips, selffolded, asym, pts

def develop(T, lam, F):
    """the ideal polygon on the real line: positions of the vertices of faces 0..F-1 from the lambda lengths"""
    # ideal polygon on the real line from the lambda lengths of the half (faces 0..F-1)
    x = {}; hgt = {}
    f0 = F // 2
    a, b, c = (T.org[3 * f0 + k] for k in range(3))
    x[a], x[b], x[c] = D(-1), D(1), D(0)  # any three distinct points (c between: the face's order is checked by the bound only)
    lamf = lambda g: lam[T.edge[g]]
    def heights(f):
        v = [T.org[3 * f + k] for k in range(3)]
        l01, l12, l20 = lamf(3 * f), lamf(3 * f + 1), lamf(3 * f + 2)
        d01, d12, d20 = abs(x[v[0]] - x[v[1]]), abs(x[v[1]] - x[v[2]]), abs(x[v[2]] - x[v[0]])
        hgt[v[0]] = d01 * d20 * l12 / (l01 * l20 * d12)
        hgt[v[1]] = d01 * d12 * l20 / (l01 * l12 * d20)
        hgt[v[2]] = d12 * d20 * l01 / (l12 * l20 * d01)
    done = {f0}; heights(f0)
    stack = [f0]
    while stack:
        f = stack.pop()
        for c in range(3):
            g = 3 * f + c; t = T.tw[g]; fg = t // 3
            if fg >= F or fg in done: continue
            i, j = T.org[g], T.org[T.nx(g)]
            k = T.org[T.pv(g)]; l = T.org[T.pv(t)]
            # |x_l - x_i| / |x_l - x_j| = (lam_il / lam_jl) sqrt(h_i / h_j)
            lil = lam[T.edge[T.nx(t)]]; ljl = lam[T.edge[T.pv(t)]]
            rho = (lil / ljl) * (hgt[i] / hgt[j]).sqrt()
            k_inside = (x[k] - x[i]) * (x[k] - x[j]) < 0
            if k_inside: xl = (x[i] - rho * x[j]) / (1 - rho)
            else: xl = (x[i] + rho * x[j]) / (1 + rho)
            x[l] = xl
            done.add(fg); heights(fg); stack.append(fg)
    return x

def bound(T, x, F):
    """min over face pairs of 2 sqrt(max cross-ratio): one face of the pair has all sides below it, in every normalisation"""
    fv = [[T.org[3 * f + k] for k in range(3)] for f in range(F)]
    best = None
    for f in range(F):
        for g in range(f + 1, F):
            m = D(0)
            for s in range(3):
                a, b = fv[f][s], fv[f][(s + 1) % 3]
                for r in range(3):
                    c, d = fv[g][r], fv[g][(r + 1) % 3]
                    if len({a, b, c, d}) < 4: continue
                    cr = abs(x[a] - x[b]) * abs(x[c] - x[d]) / (abs(x[a] - x[c]) * abs(x[b] - x[d]))
                    cr2 = abs(x[a] - x[b]) * abs(x[c] - x[d]) / (abs(x[a] - x[d]) * abs(x[b] - x[c]))
                    m = max(m, cr, cr2)
            if m == 0: continue
            S = 2 * m.sqrt()
            best = S if best is None or S < best else best
    return best


def classes(h, both_orders=False):
    """(flips, self-folded halfedges, asymmetry, bound of the input class, bound of the Delaunay class, orders agree)"""
    pts, tris = strip(h)
    F = len(tris)
    Tin = Tri(len(pts), tris + [(c, b, a) for (a, b, c) in tris], lambda u, v: dist(pts[u], pts[v]))
    b_in = bound(Tin, develop(Tin, Tin.L, F), F)
    T, lam, F, flips, sf, asym, _ = run(h)
    b_dt = bound(T, develop(T, lam, F), F)
    same = True
    if both_orders:
        T2, _, _, flips2, sf2, _, _ = run(h, 'last')
        same = flips2 == flips and sf2 == sf and T2.delaunay_edges == T.delaunay_edges
    return flips, sf, asym, b_in, b_dt, same

# the manual's table (Ricci_flow.txt, RFWarmStart): flips to the double's Delaunay triangulation,
# its self-folded faces, and the two crowding bounds to two digits; test_flips uses the flip and
# self-folded counts of 0.03, 0.01 and 0.001
TABLE = {'0.1': (0, 0, '4.5e-04', '4.5e-04'), '0.03': (0, 0, '5.3e-10', '5.3e-10'), '0.02': (40, 2, '7.3e-12', '4.1e-12'),
         '0.01': (40, 2, '1.1e-13', '3.7e-18'), '0.001': (40, 2, '1.6e-14', '3.5e-52'), '0.0000001': (40, 2, '1.6e-14', '3.8e-200')}

def main(argv):
    check = '--check' in argv
    heights = [a for a in argv if a != '--check'] or ['0.3', '0.1', '0.03', '0.02', '0.01', '0.005', '0.001', '0.0000001']
    if check: heights = ['0.1', '0.03', '0.02', '0.01', '0.001', '0.0000001']
    failures = 0
    print('%-10s %8s %12s %22s %26s %14s' % ('height', 'flips', 'self-folded', 'bound, no boundary flips', 'bound, flips across it',
                                          'two orders' if check else ''))
    for h in heights:
        flips, sf, asym, b_in, b_dt, same = classes(h, both_orders=check)
        print('%-10s %8d %12d %22s %26s %14s' % (h, flips, sf // 2, '%.3e' % b_in, '%.3e' % b_dt,
                                                 ('the same' if same else 'DIFFER') if check else ''))
        if not check: continue
        ref = TABLE[h]
        ok = asym < D('1e-100') and same
        ok = ok and (flips, sf // 2, '%.1e' % b_in, '%.1e' % b_dt) == ref
        if h in ('0.1', '0.03'):   # the double is Delaunay: one class; the values of test_riemann_map, section 8
            interval = {'0.1': (D('4.46e-4'), D('4.47e-4')), '0.03': (D('5.31e-10'), D('5.32e-10'))}[h]
            ok = ok and b_in == b_dt and interval[0] < b_in < interval[1]
        elif h == '0.0000001':     # the sliver strip: out of double precision in both classes
            ok = ok and D('1.6e-14') < b_in < D('1.62e-14') and b_dt < D('1e-150')
        else:                      # obtuse apices: self-folded triangles, and a class that crowds more
            ok = ok and b_dt < b_in < D('1e-7')
        if not ok:
            failures += 1
            print('  FAILED: the figures for h = %s are not the manual\'s (expected %d flips, %d self-folded faces, bounds %s, %s; '
                  'both flip orders the same)' % ((h,) + ref))
    return 1 if failures else 0

if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
