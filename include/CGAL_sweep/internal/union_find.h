// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_UNION_FIND_H
#define CGAL_SWEEP_INTERNAL_UNION_FIND_H

// Union-find over 0..n-1, plain and with parity: the parity version keeps, for every element, its
// bit relative to its root, so that constraints "bit(a) xor bit(b) == p" can be added one by one
// and a contradiction is seen at once. Used for the sweep direction of linking surfaces (Table I
// check of White & Tautges 2000, Theorem 1(b)/(c)) and for the source/target alignment of
// assemblies (Shepherd et al. 2000, §3.2). The smaller root stays the root, so results do not
// depend on the order of the constraints beyond which ones conflict.

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

class Union_find
{
public:
  explicit Union_find(std::size_t n = 0) { reset(n); }
  void reset(std::size_t n)
  {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), std::size_t(0));
  }
  std::size_t find(std::size_t x)
  {
    while(parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if(a != b) parent_[(std::max)(a, b)] = (std::min)(a, b);
  }

private:
  std::vector<std::size_t> parent_;
};

class Parity_union_find
{
public:
  explicit Parity_union_find(std::size_t n = 0) { reset(n); }
  void reset(std::size_t n)
  {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), std::size_t(0));
    parity_.assign(n, 0);
  }
  // the root of x and the bit of x relative to it
  std::pair<std::size_t, int> find(std::size_t x) const
  {
    int p = 0;
    while(parent_[x] != x) {
      p ^= parity_[x];
      x = parent_[x];
    }
    return {x, p};
  }
  // bit(a) ^ bit(b) == p; false on contradiction (nothing changes then)
  bool unite(std::size_t a, std::size_t b, int p)
  {
    auto fa = find(a), fb = find(b);
    if(fa.first == fb.first) return (fa.second ^ fb.second) == p;
    if(fa.first < fb.first) std::swap(fa, fb);
    parent_[fa.first] = fb.first;
    parity_[fa.first] = fa.second ^ fb.second ^ p;
    return true;
  }

private:
  std::vector<std::size_t> parent_;
  std::vector<int> parity_;
};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
