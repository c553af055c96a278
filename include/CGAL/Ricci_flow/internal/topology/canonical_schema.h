// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_CANONICAL_SCHEMA_H
#define CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_CANONICAL_SCHEMA_H

// Words in a free group (letters +-1 .. +-n, -j the inverse of j) and the reduction of the
// polygonal schema of an orientable closed surface to the canonical one, a1 b1 a1^-1 b1^-1 ...
//
// The move. Write the schema as R = x A y B x^-1 C y^-1 D, with x its first letter and y a letter
// linked with x (exactly one occurrence of y between x and x^-1; the sign of y chosen so that the
// one between is y). With
//     a = x B^-1 C^-1,    b = C B A y C^-1
// one has  a b a^-1 b^-1 = x A y B x^-1 C y^-1 A^-1 B^-1 C^-1,  so  R = [a, b] (C B A D)
// exactly in the free group. The rest C B A D holds every other letter once with each sign and
// none of x, y, so the move repeats on it, and after g moves R = [a1, b1] ... [ag, bg]. The map
// (x, y, rest) -> (a, b, rest) is a free-group automorphism (x = a C B, y = A^-1 B^-1 C^-1 b C),
// so the a_i, b_i generate the fundamental group as the x_j do. A letter of an orientable schema
// that is linked with no other bounds a subsurface with a boundary, and a rest that is not freely
// reduced comes from a polygon whose corners are not all one vertex: such schemas are refused.

#include <cstdlib>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// free reduction of a word (cancels adjacent x x^-1)
inline std::vector<int> free_reduce(const std::vector<int>& w)
{
  std::vector<int> r;
  r.reserve(w.size());
  for(int x : w) {
    if(!r.empty() && r.back() == -x) r.pop_back();
    else r.push_back(x);
  }
  return r;
}

/// the inverse of a word
inline std::vector<int> inverse_word(const std::vector<int>& w)
{
  std::vector<int> r(w.rbegin(), w.rend());
  for(int& x : r) x = -x;
  return r;
}

/// the concatenation of words
inline std::vector<int> concatenate(std::initializer_list<std::vector<int> > parts)
{
  std::vector<int> r;
  for(const std::vector<int>& p : parts) r.insert(r.end(), p.begin(), p.end());
  return r;
}

/// substitutes `images[j-1]` for letter j (and its inverse for -j) in `w`, freely reduced
inline std::vector<int> substitute(const std::vector<int>& w, const std::vector<std::vector<int> >& images)
{
  std::vector<int> r;
  for(int x : w) {
    const std::vector<int>& im = images[std::size_t(std::abs(x) - 1)];
    const std::vector<int> piece = x > 0 ? im : inverse_word(im);
    r.insert(r.end(), piece.begin(), piece.end());
  }
  return free_reduce(r);
}

/// true if every letter 1..n occurs in `w` exactly once with each sign
inline bool is_orientable_schema(const std::vector<int>& w, int n)
{
  std::vector<int> plus(std::size_t(n) + 1, 0), minus(std::size_t(n) + 1, 0);
  for(int x : w) {
    if(x == 0 || std::abs(x) > n) return false;
    ++(x > 0 ? plus : minus)[std::size_t(std::abs(x))];
  }
  for(int j = 1; j <= n; ++j) if(plus[std::size_t(j)] != 1 || minus[std::size_t(j)] != 1) return false;
  return true;
}

/// reduces the orientable schema `w` over the letters 1..n to the canonical one (see above):
/// `generators` receives a_1, b_1, ..., a_g, b_g as words in the letters of `w`, with
/// [a_1, b_1] ... [a_g, b_g] = w in the free group; false if `w` is not an orientable schema whose
/// letters are all linked
inline bool canonical_schema(const std::vector<int>& w, int n, std::vector<std::vector<int> >& generators)
{
  generators.clear();
  if(!is_orientable_schema(w, n) || w.size() % 4 != 0) return false;
  std::vector<int> R = w;
  while(!R.empty()) {
    const std::size_t m = R.size();
    auto partner = [&](std::size_t i) { for(std::size_t k = 0; k < m; ++k) if(R[k] == -R[i]) return k; return m; };
    const std::size_t k = partner(0);
    std::size_t j = m, l = m;
    for(std::size_t t = 1; t < k && j == m; ++t) {
      const std::size_t p = partner(t);
      if(p > k) { j = t; l = p; }
    }
    if(j == m) return false; // x is linked with no letter
    const int x = R[0], y = R[j];
    const std::vector<int> A(R.begin() + 1, R.begin() + long(j)), B(R.begin() + long(j) + 1, R.begin() + long(k)),
                           C(R.begin() + long(k) + 1, R.begin() + long(l)), D(R.begin() + long(l) + 1, R.end());
    generators.push_back(free_reduce(concatenate({{x}, inverse_word(B), inverse_word(C)})));
    generators.push_back(free_reduce(concatenate({C, B, A, {y}, inverse_word(C)})));
    R = concatenate({C, B, A, D});
    // a one-vertex schema stays one after the move; a cancellation here means the corners of the
    // polygon form several vertex classes (a letter would drop out of the relator)
    if(free_reduce(R).size() != R.size()) return false;
  }
  return true;
}

/// the canonical relator [a1, b1] ... [ag, bg] over the letters 1..2g (a_i = 2i - 1, b_i = 2i)
inline std::vector<int> canonical_relator(int genus)
{
  std::vector<int> r;
  for(int i = 0; i < genus; ++i) {
    const int a = 2 * i + 1, b = 2 * i + 2;
    r.insert(r.end(), {a, b, -a, -b});
  }
  return r;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_TOPOLOGY_CANONICAL_SCHEMA_H
